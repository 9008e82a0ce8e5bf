//! What to draw, as instance data for the solid shader: the athletes (one ellipsoid per segment), the keyframe
//! ghosts, the centre-of-mass path and the surroundings (trampoline or platform and water). Pure data, no GPU.

use glam::{Quat, Vec3};

/// Floats per instance: position (3), rotation `[w, x, y, z]` (4), scale (3), colour RGBA (4).
pub const INSTANCE_FLOATS: usize = 14;
pub use salto_layout::{POSE_FLOATS, SHAPE_FLOATS};
use salto_layout::{POSE_ORIGIN as O, POSE_ROTATION as R, SHAPE_AXES as A};

/// FIG trampoline: bed 4.28 m x 2.14 m, 1.155 m above the floor; the bed is the world's y = 0 (the athlete's
/// centre of mass starts about 1 m above it), its long side along the direction of travel (z).
const BED_HALF: [f32; 2] = [1.07, 2.14];
const BED_HEIGHT: f32 = 1.155;
const FRAME_PAD: f32 = 0.38;
/// 5 m platform: its top at y = 5 behind the take-off point (the dive travels towards -z), water at y = 0.
const PLATFORM_TOP: f32 = 5.0;
const COM_DOT_RADIUS: f32 = 0.022;

const GHOST_COLOUR: [f32; 4] = [0.92, 0.94, 1.0, 0.16];
const PATH_COLOUR: [f32; 4] = [1.0, 0.78, 0.15, 1.0];
const SUIT: [[f32; 4]; 2] = [[0.16, 0.36, 0.78, 1.0], [0.85, 0.36, 0.12, 1.0]];
const SKIN: [f32; 4] = [0.93, 0.74, 0.60, 1.0];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Environment {
    Trampoline,
    Dive,
}

impl Environment {
    pub fn parse(name: &str) -> Result<Self, String> {
        match name {
            "trampoline" => Ok(Self::Trampoline),
            "dive" => Ok(Self::Dive),
            other => Err(format!("scene must be trampoline or dive, got '{other}'")),
        }
    }
}

/// One body: its solids and its current segment poses.
#[derive(Clone, Debug, Default)]
pub struct Athlete {
    pub shapes: Vec<f32>,
    pub poses: Vec<f32>,
}

impl Athlete {
    pub fn new(shapes: &[f32], poses: &[f32]) -> Result<Self, String> {
        if shapes.is_empty() || !shapes.len().is_multiple_of(SHAPE_FLOATS) {
            return Err(format!("shapes: expected a multiple of {SHAPE_FLOATS} floats, got {}", shapes.len()));
        }
        let segments = shapes.len() / SHAPE_FLOATS;
        if poses.len() != segments * POSE_FLOATS {
            return Err(format!(
                "poses: expected {} floats for {segments} segments, got {}",
                segments * POSE_FLOATS,
                poses.len()
            ));
        }
        if !shapes.iter().chain(poses).all(|v| v.is_finite()) {
            return Err("shapes and poses must be finite numbers".into());
        }
        Ok(Self { shapes: shapes.to_vec(), poses: poses.to_vec() })
    }

    pub fn segments(&self) -> usize {
        self.shapes.len() / SHAPE_FLOATS
    }
}

#[derive(Clone, Debug)]
pub struct Scene {
    pub athletes: [Option<Athlete>; 2],
    /// keyframes x segments x POSE_FLOATS, drawn with athlete 0's shapes.
    pub ghosts: Vec<f32>,
    /// points x 3.
    pub path: Vec<f32>,
    pub environment: Environment,
}

impl Default for Scene {
    fn default() -> Self {
        Self { athletes: [None, None], ghosts: Vec::new(), path: Vec::new(), environment: Environment::Trampoline }
    }
}

fn push(out: &mut Vec<f32>, position: Vec3, rotation: Quat, scale: Vec3, colour: [f32; 4]) {
    out.extend_from_slice(&[position.x, position.y, position.z]);
    out.extend_from_slice(&[rotation.w, rotation.x, rotation.y, rotation.z]);
    out.extend_from_slice(&[scale.x, scale.y, scale.z]);
    out.extend_from_slice(&colour);
}

/// Is this segment in the suit? Indices of the core's tree order (`SEGMENT_NAMES`): abdomen, pelvis, thorax.
fn clothed(segment: usize) -> bool {
    matches!(segment, 0 | 1 | 8)
}

/// Ellipsoid instances of one body in the given poses.
fn push_body(out: &mut Vec<f32>, shapes: &[f32], poses: &[f32], colour: impl Fn(usize) -> [f32; 4]) {
    for (i, (shape, pose)) in shapes.chunks_exact(SHAPE_FLOATS).zip(poses.chunks_exact(POSE_FLOATS)).enumerate() {
        let rotation = Quat::from_xyzw(pose[R + 1], pose[R + 2], pose[R + 3], pose[R]).normalize();
        let centre = Vec3::from_slice(&pose[O..O + 3]) + rotation * Vec3::from_slice(&shape[..3]);
        push(out, centre, rotation, Vec3::from_slice(&shape[A..A + 3]), colour(i));
    }
}

impl Scene {
    /// Opaque ellipsoids: the athletes and the centre-of-mass path.
    pub fn opaque_spheres(&self) -> Vec<f32> {
        let mut out = Vec::new();
        for (slot, a) in self.athletes.iter().enumerate() {
            if let Some(a) = a {
                push_body(&mut out, &a.shapes, &a.poses, |i| if clothed(i) { SUIT[slot] } else { SKIN });
            }
        }
        for p in self.path.chunks_exact(3) {
            push(&mut out, Vec3::new(p[0], p[1], p[2]), Quat::IDENTITY, Vec3::splat(COM_DOT_RADIUS), PATH_COLOUR);
        }
        out
    }

    /// Faint keyframe poses.
    pub fn ghost_spheres(&self) -> Vec<f32> {
        let mut out = Vec::new();
        if let Some(a) = &self.athletes[0] {
            let stride = a.segments() * POSE_FLOATS;
            for pose in self.ghosts.chunks_exact(stride) {
                push_body(&mut out, &a.shapes, pose, |_| GHOST_COLOUR);
            }
        }
        out
    }

    /// Opaque boxes of the surroundings.
    pub fn opaque_boxes(&self) -> Vec<f32> {
        let mut out = Vec::new();
        let id = Quat::IDENTITY;
        match self.environment {
            Environment::Trampoline => {
                let [bx, bz] = BED_HALF;
                push(
                    &mut out,
                    Vec3::new(0.0, -BED_HEIGHT - 0.02, 0.0),
                    id,
                    Vec3::new(8.0, 0.02, 8.0),
                    [0.55, 0.57, 0.6, 1.0],
                );
                push(&mut out, Vec3::new(0.0, -0.01, 0.0), id, Vec3::new(bx, 0.01, bz), [0.12, 0.12, 0.14, 1.0]);
                let pad = [0.2, 0.35, 0.8, 1.0];
                let (fx, fz) = (bx + FRAME_PAD, bz + FRAME_PAD);
                let h = FRAME_PAD / 2.0;
                push(&mut out, Vec3::new(0.0, -0.03, bz + h), id, Vec3::new(fx, 0.03, h), pad);
                push(&mut out, Vec3::new(0.0, -0.03, -bz - h), id, Vec3::new(fx, 0.03, h), pad);
                push(&mut out, Vec3::new(bx + h, -0.03, 0.0), id, Vec3::new(h, 0.03, bz), pad);
                push(&mut out, Vec3::new(-bx - h, -0.03, 0.0), id, Vec3::new(h, 0.03, bz), pad);
                for (sx, sz) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                    let leg = Vec3::new(sx * (fx - 0.05), -BED_HEIGHT / 2.0 - 0.03, sz * (fz - 0.05));
                    push(&mut out, leg, id, Vec3::new(0.04, BED_HEIGHT / 2.0, 0.04), [0.4, 0.4, 0.42, 1.0]);
                }
            }
            Environment::Dive => {
                let concrete = [0.78, 0.76, 0.72, 1.0];
                push(&mut out, Vec3::new(0.0, PLATFORM_TOP - 0.15, 3.1), id, Vec3::new(1.0, 0.15, 3.0), concrete);
                push(
                    &mut out,
                    Vec3::new(0.0, PLATFORM_TOP / 2.0 - 1.0, 5.0),
                    id,
                    Vec3::new(1.0, PLATFORM_TOP / 2.0 + 1.0, 1.0),
                    concrete,
                );
                push(&mut out, Vec3::new(0.0, -4.0, 0.0), id, Vec3::new(10.0, 0.05, 10.0), [0.2, 0.45, 0.6, 1.0]);
            }
        }
        out
    }

    /// Translucent boxes: the water's surface.
    pub fn translucent_boxes(&self) -> Vec<f32> {
        let mut out = Vec::new();
        if self.environment == Environment::Dive {
            push(
                &mut out,
                Vec3::new(0.0, -2.0, 0.0),
                Quat::IDENTITY,
                Vec3::new(10.0, 2.0, 10.0),
                [0.15, 0.5, 0.85, 0.45],
            );
        }
        out
    }

    /// Where the camera should look: the first athlete's first segment, else the origin.
    pub fn focus(&self) -> Vec3 {
        match &self.athletes[0] {
            Some(a) => Vec3::new(a.poses[0], a.poses[1], a.poses[2]),
            None => Vec3::ZERO,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_segments() -> (Vec<f32>, Vec<f32>) {
        let shapes = vec![0.0, 0.1, 0.0, 0.1, 0.2, 0.1, 0.0, -0.2, 0.0, 0.05, 0.2, 0.05];
        // Segment 1 turned a quarter about z: its centre offset (0, -0.2, 0) ends up at (0.2, 0, 0).
        let s = std::f32::consts::FRAC_1_SQRT_2;
        let poses = vec![0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, s, 0.0, 0.0, s];
        (shapes, poses)
    }

    #[test]
    fn solids_sit_at_the_rotated_centres() {
        let (shapes, poses) = two_segments();
        let scene = Scene { athletes: [Some(Athlete::new(&shapes, &poses).unwrap()), None], ..Scene::default() };
        let inst = scene.opaque_spheres();
        assert_eq!(inst.len(), 2 * INSTANCE_FLOATS);
        let second = &inst[INSTANCE_FLOATS..];
        assert!((second[0] - 0.2).abs() < 1e-6 && (second[1] - 1.0).abs() < 1e-6 && second[2].abs() < 1e-6);
        assert_eq!(&second[7..10], &[0.05, 0.2, 0.05]);
    }

    #[test]
    fn ghosts_follow_the_keyframes_and_bad_sizes_are_refused() {
        let (shapes, poses) = two_segments();
        let mut scene = Scene { athletes: [Some(Athlete::new(&shapes, &poses).unwrap()), None], ..Scene::default() };
        scene.ghosts = [poses.clone(), poses.clone(), poses.clone()].concat();
        assert_eq!(scene.ghost_spheres().len(), 3 * 2 * INSTANCE_FLOATS);
        assert!(Athlete::new(&shapes, &poses[..13]).unwrap_err().contains("poses"));
        assert!(Athlete::new(&shapes[..5], &poses).unwrap_err().contains("shapes"));
        assert!(Athlete::new(&shapes, &[f32::NAN; 14]).is_err());
        assert!(Environment::parse("moon").is_err());
    }

    #[test]
    fn the_dive_has_water_and_the_trampoline_has_none() {
        let mut scene = Scene::default();
        assert!(scene.translucent_boxes().is_empty());
        scene.environment = Environment::Dive;
        assert_eq!(scene.translucent_boxes().len(), INSTANCE_FLOATS);
    }
}
