//! One instant of a motion: what inverse dynamics reads.

use crate::math::{c, Quat, Real, Vec3};
use crate::model::NSEG;

/// A ball joint's rotation and its rate. For the root: world orientation, and angular velocity and acceleration
/// in the root frame. For the others: rotation of the child frame relative to the parent frame, and the relative
/// angular velocity and acceleration in the child frame.
#[derive(Clone, Copy, Debug)]
pub struct JointState<T: Real> {
    pub q: Quat<T>,
    pub omega: Vec3<T>,
    pub omega_dot: Vec3<T>,
}

impl<T: Real> JointState<T> {
    pub fn rest() -> Self {
        Self { q: Quat::identity(), omega: Vec3::zeros(), omega_dot: Vec3::zeros() }
    }
}

impl JointState<f64> {
    /// The same state over another scalar (dual numbers whose derivatives are zero: a constant).
    pub fn cast<T: Real>(&self) -> JointState<T> {
        JointState { q: Quat::from(self.q.coords.map(c)), omega: self.omega.map(c), omega_dot: self.omega_dot.map(c) }
    }
}

/// Root translation (world frame, of the root frame's origin) and every joint's state.
#[derive(Clone, Copy, Debug)]
pub struct MotionSample<T: Real> {
    pub root_position: Vec3<T>,
    pub root_velocity: Vec3<T>,
    pub root_acceleration: Vec3<T>,
    pub joints: [JointState<T>; NSEG],
}

impl<T: Real> MotionSample<T> {
    /// Standing still at the origin in the reference pose.
    pub fn rest() -> Self {
        Self {
            root_position: Vec3::zeros(),
            root_velocity: Vec3::zeros(),
            root_acceleration: Vec3::zeros(),
            joints: [JointState::rest(); NSEG],
        }
    }
}
