//! The solid of each segment: the ellipsoid of its mass and principal moments, centred on its centre of mass in
//! segment axes. What the page draws and what the physics check takes for the body's outline (its lowest point on
//! the bed).

use super::params::ParameterSet;
use super::segments::NSEG;

/// A solid's semi-axis is never longer than this share of its segment's length (the inertia-equivalent
/// ellipsoid of a long segment would poke through the neighbouring joints).
pub const MAX_AXIS_OVER_LENGTH: f64 = 0.55;

/// Semi-axes of the solid ellipsoid of the segment's mass and principal moments (I_x = m (b^2 + c^2) / 5 ...),
/// each capped at [`MAX_AXIS_OVER_LENGTH`] of the length. The parameter set's triangle inequality keeps the
/// radicands non-negative; `max(0)` only guards rounding.
pub fn ellipsoid_semi_axes(mass: f64, inertia: [f64; 3], length: f64) -> [f64; 3] {
    let [ix, iy, iz] = inertia;
    let k = 2.5 / mass;
    let cap = MAX_AXIS_OVER_LENGTH * length;
    [iy + iz - ix, ix + iz - iy, ix + iy - iz].map(|r| (k * r).max(0.0).sqrt().min(cap))
}

/// Every segment's semi-axes (segment x, y, z).
pub fn segment_semi_axes(params: &ParameterSet) -> [[f64; 3]; NSEG] {
    std::array::from_fn(|i| {
        let s = &params.segments[i];
        ellipsoid_semi_axes(s.mass, s.inertia, s.length)
    })
}
