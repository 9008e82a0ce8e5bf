//! The ballistic path of the centre of mass in flight: s(t) = s0 + v t + g t^2 / 2 (paper eq. 9).

use crate::math::{c, Real, Vec3};

#[derive(Clone, Copy, Debug)]
pub struct Ballistic<T: Real> {
    pub s0: Vec3<T>,
    pub v0: Vec3<T>,
    pub g: Vec3<T>,
}

impl<T: Real> Ballistic<T> {
    pub fn position(&self, t: T) -> Vec3<T> {
        self.s0 + self.v0 * t + self.g * (t * t * c(0.5))
    }

    pub fn velocity(&self, t: T) -> Vec3<T> {
        self.v0 + self.g * t
    }
}

/// Time after take-off at which a centre of mass leaving at height y0 with vertical speed vy (gravity -g along y)
/// is back at height y_land; None if it never gets there.
pub fn landing_time(y0: f64, vy: f64, g: f64, y_land: f64) -> Option<f64> {
    // y0 + vy t - g t^2/2 = y_land, the later root.
    let disc = vy * vy + 2.0 * g * (y0 - y_land);
    (g > 0.0 && disc >= 0.0).then(|| (vy + disc.sqrt()) / g)
}
