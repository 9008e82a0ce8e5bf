//! Test-side kinematics, written apart from the library's forward pass so that tests check one against the other,
//! and the solver options the physical model's tests share.
#![allow(dead_code)]

use salto::dynamics::MotionSample;
use salto::math::{rotation_matrix, Mat3, Quat, Vec3};
use salto::model::{Body, NSEG, PARENT};

/// World rotation and origin of every segment, composed joint by joint.
pub fn world_poses(body: &Body, s: &MotionSample<f64>) -> [(Mat3<f64>, Vec3<f64>); NSEG] {
    let mut out = [(Mat3::identity(), Vec3::zeros()); NSEG];
    out[0] = (rotation_matrix(&s.joints[0].q), s.root_position);
    for i in 1..NSEG {
        let p = PARENT[i].unwrap();
        let (rp, op) = out[p];
        out[i] = (rp * rotation_matrix(&s.joints[i].q), op + rp * body.joint_offset[i]);
    }
    out
}

/// World centres of mass of every segment.
pub fn segment_coms(body: &Body, s: &MotionSample<f64>) -> [Vec3<f64>; NSEG] {
    let poses = world_poses(body, s);
    std::array::from_fn(|i| poses[i].1 + poses[i].0 * body.com[i])
}

/// Whole-body centre of mass.
pub fn body_com(body: &Body, s: &MotionSample<f64>) -> Vec3<f64> {
    let c = segment_coms(body, s);
    (0..NSEG).map(|i| c[i] * body.mass[i]).sum::<Vec3<f64>>() / body.total_mass
}

/// Five-point central difference of a vector function of time.
pub fn derivative<const N: usize>(f: impl Fn(f64) -> [f64; N], t: f64, h: f64) -> [f64; N] {
    let (a, b, c, d) = (f(t - 2.0 * h), f(t - h), f(t + h), f(t + 2.0 * h));
    std::array::from_fn(|k| (a[k] - 8.0 * b[k] + 8.0 * c[k] - d[k]) / (12.0 * h))
}

/// Angular velocity (world frame) of a rotation-matrix-valued function, from R' R^T.
pub fn world_angular_velocity(r: impl Fn(f64) -> Mat3<f64>, t: f64, h: f64) -> Vec3<f64> {
    let d = derivative(|t| flat(&r(t)), t, h);
    let w = Mat3::from_column_slice(&d) * r(t).transpose();
    Vec3::new(w[(2, 1)] - w[(1, 2)], w[(0, 2)] - w[(2, 0)], w[(1, 0)] - w[(0, 1)]) * 0.5
}

pub fn flat(m: &Mat3<f64>) -> [f64; 9] {
    let mut out = [0.0; 9];
    out.copy_from_slice(m.as_slice());
    out
}

pub fn arr(v: &Vec3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Body angular velocity of a unit-quaternion function, 2 vec(q^-1 q').
pub fn body_angular_velocity(q: impl Fn(f64) -> Quat<f64>, t: f64, h: f64) -> Vec3<f64> {
    let d = derivative(|t| q(t).coords.into(), t, h);
    let qd = Quat::new(d[3], d[0], d[1], d[2]);
    (q(t).conjugate() * qd).imag() * 2.0
}

/// A small deterministic generator (xorshift), so tests need no extra crate and repeat exactly.
pub struct Rng(pub u64);

impl Rng {
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    pub fn vec3(&mut self, scale: f64) -> Vec3<f64> {
        Vec3::new(self.range(-scale, scale), self.range(-scale, scale), self.range(-scale, scale))
    }
}

/// Solver options for tests: 80 iterations a fit, a budget no test reaches, never cancelled.
pub fn solver_options() -> salto::optimize::sqp::Options {
    let start = std::time::Instant::now();
    salto::optimize::sqp::Options {
        max_iterations: 80,
        time_budget: 600.0,
        clock: std::sync::Arc::new(move || start.elapsed().as_secs_f64()),
        cancel: std::sync::Arc::new(|| false),
    }
}
