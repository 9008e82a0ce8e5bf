//! File formats: the trajectory export and BVH motion capture (parameter and move files live with their types).

pub mod bvh;
pub mod bvh_motion;
pub mod trajectory_json;

pub use trajectory_json::{export_trajectory, TrajectoryExport, TRAJECTORY_FORMAT};
