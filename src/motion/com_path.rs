//! The path of the centre of mass in flight: s(t) = s0 + v0 t + a t^2 / 2. With a = g it is the ballistic path of
//! the paper's eq. 9; the optimiser may offset s0, v0 and a (a != g then shows up as a residual force).

use crate::math::{c, Real, Vec3};

#[derive(Clone, Copy, Debug)]
pub struct ComPath<T: Real> {
    pub s0: Vec3<T>,
    pub v0: Vec3<T>,
    pub acceleration: Vec3<T>,
}

impl<T: Real> ComPath<T> {
    /// The ballistic path from take-off position and velocity under gravity `g`.
    pub fn ballistic(s0: Vec3<T>, v0: Vec3<T>, g: Vec3<T>) -> Self {
        Self { s0, v0, acceleration: g }
    }

    pub fn position(&self, t: T) -> Vec3<T> {
        self.s0 + self.v0 * t + self.acceleration * (t * t * c(0.5))
    }

    pub fn velocity(&self, t: T) -> Vec3<T> {
        self.v0 + self.acceleration * t
    }
}
