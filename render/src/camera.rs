//! Orbit camera: yaw and pitch about a target, at a distance; preset views of a coach (side, front, top).

use glam::{Mat4, Vec3};

pub const FIELD_OF_VIEW_Y: f32 = 0.75;
const NEAR: f32 = 0.05;
const FAR: f32 = 200.0;
/// Pitch stays short of the poles, where the look-at frame degenerates.
pub const MAX_PITCH: f32 = 1.55;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Radians about the world's y axis; 0 looks along -x (the side view of a somersault about x).
    pub yaw: f32,
    pub pitch: f32,
    pub distance: f32,
    pub target: Vec3,
}

impl Default for Orbit {
    fn default() -> Self {
        Self { yaw: 0.0, pitch: 0.25, distance: 9.0, target: Vec3::new(0.0, 2.5, 0.0) }
    }
}

impl Orbit {
    pub fn new(yaw: f32, pitch: f32, distance: f32, target: Vec3) -> Self {
        Self { yaw, pitch: pitch.clamp(-MAX_PITCH, MAX_PITCH), distance: distance.clamp(1.0, 100.0), target }
    }

    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + self.distance * Vec3::new(cp * cy, sp, cp * sy)
    }

    /// Clip-space transform (depth 0 to 1, as WebGPU).
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let proj = Mat4::perspective_rh(FIELD_OF_VIEW_Y, aspect.max(1e-3), NEAR, FAR);
        proj * Mat4::look_at_rh(self.eye(), self.target, Vec3::Y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_is_at_the_centre_and_nearer_points_are_shallower() {
        let o = Orbit::new(0.7, 0.3, 8.0, Vec3::new(0.0, 2.0, 1.0));
        let m = o.view_proj(1.5);
        let c = m.project_point3(o.target);
        assert!(c.x.abs() < 1e-5 && c.y.abs() < 1e-5 && c.z > 0.0 && c.z < 1.0);
        let nearer = m.project_point3(o.target + (o.eye() - o.target) * 0.5);
        assert!(nearer.z < c.z);
        // Up in the world is up on the screen.
        assert!(m.project_point3(o.target + Vec3::Y * 0.5).y > 0.0);
        assert!((o.eye() - o.target).length() - 8.0 < 1e-4);
    }

    #[test]
    fn pitch_and_distance_are_kept_in_range() {
        let o = Orbit::new(0.0, 3.0, 0.01, Vec3::ZERO);
        assert!(o.pitch <= MAX_PITCH && o.distance >= 1.0);
    }
}
