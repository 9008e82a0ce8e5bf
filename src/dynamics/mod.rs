//! Rigid-body dynamics of the 14-segment body: one algorithm a file, plain functions over an immutable
//! [`crate::model::Body`] and a reusable workspace.

pub mod adjoint;
pub mod free_flight;
pub mod kinematics;
pub mod momentum;
pub mod rnea;
pub mod root_wrench;
pub mod state;

pub use free_flight::{composite_inertia, root_acceleration_for_free_flight, root_rate_for_momentum, RootInertia};
pub use kinematics::{centre_of_mass, forward_pass, point_acceleration, Gravity, Kinematics};
pub use momentum::{centroidal_momentum, Momentum};
pub use rnea::{backward_pass, rnea, Workspace, Wrench};
pub use root_wrench::{rest_pass, root_wrench, shift_accelerations};
pub use state::{JointState, MotionSample};
