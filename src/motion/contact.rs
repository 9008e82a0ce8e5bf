//! The surfaces a flight leaves and reaches, and the body's lowest point above them: a trampoline take-off leaves
//! the bed and lands on it; a take-off from high up leaves the 5 m platform and enters the water. The renderer
//! draws the same surfaces (render/src/scene.rs), at the heights of `salto_layout`.

use crate::dynamics::Kinematics;
use crate::model::{Body, NSEG};

/// Height of the bed, and of the water's surface (m), and of the platform's top: the renderer draws the same.
pub use salto_layout::{BED_LEVEL, PLATFORM_TOP};
/// A take-off whose centre of mass is at least this high (m) leaves from the platform (top at [`PLATFORM_TOP`]),
/// not the bed, and enters water at height 0.
pub const PLATFORM_TAKEOFF_HEIGHT: f64 = 3.0;

/// A surface by name and height (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    pub name: &'static str,
    pub level: f64,
}

/// The surfaces at take-off and at landing for a take-off centre of mass at `height` (m).
pub fn surfaces(height: f64) -> (Surface, Surface) {
    if height >= PLATFORM_TAKEOFF_HEIGHT {
        (Surface { name: "platform", level: PLATFORM_TOP }, Surface { name: "water", level: BED_LEVEL })
    } else {
        (Surface { name: "bed", level: BED_LEVEL }, Surface { name: "bed", level: BED_LEVEL })
    }
}

/// The lowest world height of the segments' solids (`body.solids`, ellipsoids about each centre of mass) in the
/// pose of the forward pass `k`.
pub fn lowest_point(body: &Body, k: &Kinematics<f64>) -> f64 {
    (0..NSEG)
        .map(|i| {
            let rot = &k.rot_world[i];
            let centre = k.pos_world[i] + rot * body.com[i];
            // Support function of an ellipsoid in -y: the row of R times the semi-axes, in norm.
            let reach = (0..3).map(|c| (rot[(1, c)] * body.solids[i][c]).powi(2)).sum::<f64>().sqrt();
            centre.y - reach
        })
        .fold(f64::INFINITY, f64::min)
}
