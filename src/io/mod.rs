//! The trajectory export (salto-trajectory/1): the body and a sampled motion with its wrenches, for other tools.
//! Parameter and move files live with their types; BVH lives in the `bvh` and `capture` modules above this one.

pub mod trajectory_json;

pub use trajectory_json::{export_trajectory, TrajectoryExport, TRAJECTORY_FORMAT};
