//! File formats: the trajectory export (parameter and move files live with their types).

pub mod trajectory_json;

pub use trajectory_json::{export_trajectory, TrajectoryExport, TRAJECTORY_FORMAT};
