//! B-spline unit-quaternion curves (cumulative form) on keyframe-time knots, and their fitting to keyframes.

pub mod fit;
pub mod knots;
pub mod quat_curve;

pub use fit::{fit_curve, fit_curve_near, FitError, FitJacobian, TimesProblem};
pub use knots::{CumulativeBasis, Knots};
pub use quat_curve::QuatCurve;
