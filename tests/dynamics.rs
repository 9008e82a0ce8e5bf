//! Inverse dynamics against physics computed another way.
#![allow(clippy::needless_range_loop)] // index loops over the body tree, as in the library

mod common;

use common::*;
use salto::curve::{Knots, QuatCurve};
use salto::dynamics::{centroidal_momentum, rest_pass, rnea, root_wrench, JointState, MotionSample, Workspace};
use salto::math::{exp_rv, rotation_matrix, skew, Mat3, Quat, Vec3};
use salto::model::{segment_index, Body, ParameterSet, NSEG, PARENT};
use salto::motion::{library_move, Motion};

fn body() -> Body {
    Body::new(&ParameterSet::default()).unwrap()
}

/// Scale of forces in these tests: body weight (N), and body weight times a metre for moments.
fn weight(b: &Body) -> f64 {
    b.total_mass * b.gravity.norm()
}

/// A pose held rigid: fixed joint rotations, no joint motion.
fn locked_pose(rng: &mut Rng) -> [Quat<f64>; NSEG] {
    std::array::from_fn(|i| if i == 0 { Quat::identity() } else { exp_rv(&rng.vec3(0.8)) })
}

/// Composite centre of mass and inertia about it, in the root frame, for a locked pose (own composition).
fn composite(body: &Body, pose: &[Quat<f64>; NSEG]) -> (Vec3<f64>, Mat3<f64>) {
    let mut rot = [Mat3::identity(); NSEG];
    let mut org = [Vec3::zeros(); NSEG];
    for i in 1..NSEG {
        let p = PARENT[i].unwrap();
        rot[i] = rot[p] * rotation_matrix(&pose[i]);
        org[i] = org[p] + rot[p] * body.joint_offset[i];
    }
    let com: Vec3<f64> =
        (0..NSEG).map(|i| (org[i] + rot[i] * body.com[i]) * body.mass[i]).sum::<Vec3<f64>>() / body.total_mass;
    let mut inertia = Mat3::zeros();
    for i in 0..NSEG {
        let d = org[i] + rot[i] * body.com[i] - com;
        inertia += rot[i] * body.inertia_com[i] * rot[i].transpose()
            + (Mat3::identity() * d.norm_squared() - d * d.transpose()) * body.mass[i];
    }
    (com, inertia)
}

/// Torque-free rigid body, integrated from Euler's equations by classical Runge-Kutta.
struct FreeRotation {
    inertia: Mat3<f64>,
    inv: Mat3<f64>,
}

impl FreeRotation {
    fn omega_dot(&self, w: &Vec3<f64>) -> Vec3<f64> {
        self.inv * (-w.cross(&(self.inertia * w)))
    }

    fn step(&self, q: Quat<f64>, w: Vec3<f64>, dt: f64) -> (Quat<f64>, Vec3<f64>) {
        let f = |q: &Quat<f64>, w: &Vec3<f64>| (q * Quat::from_imag(*w) * 0.5, self.omega_dot(w));
        let (k1q, k1w) = f(&q, &w);
        let (k2q, k2w) = f(&(q + k1q * (dt / 2.0)), &(w + k1w * (dt / 2.0)));
        let (k3q, k3w) = f(&(q + k2q * (dt / 2.0)), &(w + k2w * (dt / 2.0)));
        let (k4q, k4w) = f(&(q + k3q * dt), &(w + k3w * dt));
        let q = q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (dt / 6.0);
        (q.normalize(), w + (k1w + k2w * 2.0 + k3w * 2.0 + k4w) * (dt / 6.0))
    }
}

#[test]
fn free_flight_of_a_locked_body_needs_no_root_wrench() {
    // A rigid body in free flight (centre of mass ballistic, rotation torque-free by Euler's equations) is
    // physically valid, so inverse dynamics must find no residual wrench. What remains is rounding: the wrench is
    // a sum of terms of the size of the segments' weights and inertial forces (a few hundred N), computed in f64,
    // so we allow 1e-9 of body weight.
    let b = body();
    let mut rng = Rng(0x5eed_1234);
    let pose = locked_pose(&mut rng);
    let (c_b, inertia) = composite(&b, &pose);
    let free = FreeRotation { inertia, inv: inertia.try_inverse().unwrap() };
    let s0 = Vec3::new(0.0, 1.0, 0.0);
    let v0 = Vec3::new(0.15, 10.0, 0.15);
    let (mut q, mut w) = (exp_rv(&Vec3::new(0.2, -0.4, 0.1)), Vec3::new(4.0, 1.5, -2.0));
    let dt = 1e-3;
    let mut ws = Workspace::default();
    for step in 0..=1000 {
        let t = step as f64 * dt;
        if step % 100 == 0 {
            let r = rotation_matrix(&q);
            let wd = free.omega_dot(&w);
            let mut s = MotionSample::rest();
            for i in 1..NSEG {
                s.joints[i] = JointState { q: pose[i], ..JointState::rest() };
            }
            s.joints[0] = JointState { q, omega: w, omega_dot: wd };
            s.root_position = s0 + v0 * t + b.gravity * (0.5 * t * t) - r * c_b;
            s.root_velocity = v0 + b.gravity * t - r * w.cross(&c_b);
            s.root_acceleration = b.gravity - r * (wd.cross(&c_b) + w.cross(&w.cross(&c_b)));
            let f = rnea(&b, &s, &mut ws);
            let tol = 1e-9 * weight(&b);
            assert!(f.force.norm() < tol, "t = {t}: force {}", f.force.norm());
            assert!(f.moment.norm() < tol, "t = {t}: moment {}", f.moment.norm());
        }
        (q, w) = free.step(q, w, dt);
    }
}

#[test]
fn a_body_at_rest_needs_its_weight_at_the_root() {
    // Standing still: the root must carry the whole weight, and the moment of the weight about the root origin.
    let b = body();
    let mut rng = Rng(77);
    let pose = locked_pose(&mut rng);
    let (c_b, _) = composite(&b, &pose);
    let mut s = MotionSample::rest();
    for i in 1..NSEG {
        s.joints[i].q = pose[i];
    }
    let f = rnea(&b, &s, &mut Workspace::default());
    let weight_force = -b.gravity * b.total_mass;
    assert!((f.force - weight_force).norm() < 1e-10);
    assert!((f.moment - c_b.cross(&weight_force)).norm() < 1e-10);
}

/// A random smooth motion: random joint curves and a non-ballistic root translation.
struct RandomMotion {
    knots: Knots<f64>,
    curves: Vec<QuatCurve<f64>>,
    p0: Vec3<f64>,
    p1: Vec3<f64>,
    p2: Vec3<f64>,
}

impl RandomMotion {
    fn new(seed: u64) -> Self {
        let mut rng = Rng(seed);
        let times = [0.0, 0.35, 0.6, 1.1, 1.4, 2.0];
        let knots = Knots::from_times(&times);
        let curves = (0..NSEG)
            .map(|_| {
                let incs: Vec<Vec3<f64>> = (0..times.len() + 1).map(|_| rng.vec3(1.2)).collect();
                QuatCurve::from_increments(exp_rv(&rng.vec3(2.0)), &incs)
            })
            .collect();
        Self { knots, curves, p0: rng.vec3(1.0), p1: rng.vec3(3.0), p2: rng.vec3(2.0) }
    }

    fn sample(&self, t: f64) -> MotionSample<f64> {
        let mut s = MotionSample::rest();
        for (j, c) in s.joints.iter_mut().zip(&self.curves) {
            *j = c.eval_at(&self.knots, t);
        }
        let (st, ct) = (t.sin(), t.cos());
        s.root_position = self.p0 + self.p1 * t + self.p2 * st;
        s.root_velocity = self.p1 + self.p2 * ct;
        s.root_acceleration = -self.p2 * st;
        s
    }
}

/// Segment `top` and everything below it in the tree.
fn subtree(top: usize) -> Vec<usize> {
    let descends = |mut i: usize| loop {
        if i == top {
            return true;
        }
        match PARENT[i] {
            Some(p) => i = p,
            None => return false,
        }
    };
    (0..NSEG).filter(|&i| descends(i)).collect()
}

/// Linear momentum and angular momentum about the world origin of the part of the body at or below segment
/// `top`, from segment positions differentiated numerically.
fn momentum(b: &Body, m: &RandomMotion, top: usize, t: f64) -> [f64; 6] {
    let h = 1e-5;
    let here = world_poses(b, &m.sample(t));
    let coms = segment_coms(b, &m.sample(t));
    let (mut lin, mut ang) = (Vec3::zeros(), Vec3::zeros());
    for i in subtree(top) {
        let v = Vec3::from(derivative(|t| arr(&segment_coms(b, &m.sample(t))[i]), t, h));
        let w = world_angular_velocity(|t| world_poses(b, &m.sample(t))[i].0, t, h);
        let r = here[i].0;
        lin += v * b.mass[i];
        ang += coms[i].cross(&(v * b.mass[i])) + r * b.inertia_com[i] * r.transpose() * w;
    }
    [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]
}

/// Wrench the rest of the world must apply at segment `top`'s joint for its subtree to move as it does:
/// rate of change of the subtree's momentum minus gravity on it. Force in world axes, moment about the joint
/// origin.
fn wrench_from_momentum(b: &Body, m: &RandomMotion, top: usize, t: f64) -> (Vec3<f64>, Vec3<f64>) {
    let rate = derivative(|t| momentum(b, m, top, t), t, 1e-3);
    let s = m.sample(t);
    let coms = segment_coms(b, &s);
    let mut grav_f = Vec3::zeros();
    let mut grav_m = Vec3::zeros();
    for i in subtree(top) {
        grav_f += b.gravity * b.mass[i];
        grav_m += coms[i].cross(&(b.gravity * b.mass[i]));
    }
    let force = Vec3::new(rate[0], rate[1], rate[2]) - grav_f;
    let moment_origin = Vec3::new(rate[3], rate[4], rate[5]) - grav_m;
    let joint_origin = world_poses(b, &s)[top].1;
    (force, moment_origin - joint_origin.cross(&force))
}

#[test]
fn root_and_joint_wrenches_equal_the_rate_of_change_of_momentum() {
    let b = body();
    let mut ws = Workspace::default();
    for seed in [3, 11, 2024] {
        let m = RandomMotion::new(seed);
        for &t in &[0.2, 0.75, 1.3, 1.8] {
            let s = m.sample(t);
            let root = rnea(&b, &s, &mut ws);
            let (f, n) = wrench_from_momentum(&b, &m, 0, t);
            // Nested central differences leave ~1e-7 relative error; the wrenches here reach ~1e4.
            let scale = 1.0 + root.force.norm() + root.moment.norm();
            assert!((root.force - f).norm() < 1e-6 * scale, "seed {seed} t {t}: force {:?} vs {:?}", root.force, f);
            assert!((root.moment - n).norm() < 1e-6 * scale, "seed {seed} t {t}: moment {:?} vs {:?}", root.moment, n);
            // Joints of the paper's Fig. 8 and the thorax: the wrench is reported in child axes.
            let poses = world_poses(&b, &s);
            for name in ["thigh_r", "upper_arm_r", "thorax", "foot_l"] {
                let i = segment_index(name).unwrap();
                let w = ws.joint_wrench(i);
                let r = poses[i].0;
                let (f, n) = wrench_from_momentum(&b, &m, i, t);
                let scale = 1.0 + w.force.norm() + w.moment.norm();
                assert!((r * w.force - f).norm() < 1e-6 * scale, "{name}: force");
                assert!((r * w.moment - n).norm() < 1e-6 * scale, "{name}: moment");
            }
        }
    }
}

#[test]
fn skew_matches_cross_product() {
    let a = Vec3::new(0.3, -1.0, 2.0);
    let v = Vec3::new(-0.7, 0.4, 1.1);
    assert!((skew(&a) * v - a.cross(&v)).norm() < 1e-15);
}

#[test]
fn the_one_pass_root_wrench_equals_full_inverse_dynamics() {
    // objective::root_wrench_at takes the root at rest and shifts accelerations (Galilean invariance); rnea on the
    // full sample (with the real root velocity) must agree to rounding.
    let b = body();
    let mut ws = Workspace::default();
    for id in ["M2", "M7"] {
        let m = salto::motion::library_move(id).unwrap();
        let motion = salto::motion::Motion::interpolate(&m, &b).unwrap();
        for k in 0..=20 {
            let t = m.flight_time() * k as f64 / 20.0;
            let full = rnea(&b, &motion.sample(&b, t, &mut ws), &mut ws);
            let fast = salto::objective::root_wrench_at(&b, &motion, t, &mut ws);
            let scale = 1.0 + full.force.norm() + full.moment.norm();
            assert!((full.force - fast.force).norm() < 1e-10 * scale * weight(&b), "{id} t {t}");
            assert!((full.moment - fast.moment).norm() < 1e-10 * scale * weight(&b), "{id} t {t}");
        }
    }
}

#[test]
fn joint_loads_scale_with_mass_when_the_proportions_stay() {
    // Doubling every mass and inertia leaves the motion (centre of mass, root translation) unchanged and doubles
    // every force and moment; thighs +50% change the thigh's load more than the upper arm's.
    use salto::analysis::{compare_loads, joint_by_name, joint_load};
    let p = ParameterSet::default();
    let mut doubled = p.clone();
    for s in &mut doubled.segments {
        s.mass *= 2.0;
        s.inertia = s.inertia.map(|i| i * 2.0);
    }
    let m = salto::motion::library_move("M7").unwrap();
    let load = |p: &ParameterSet, joint: &str| {
        let b = Body::new(p).unwrap();
        let motion = salto::motion::Motion::interpolate(&m, &b).unwrap();
        joint_load(&b, &motion, joint_by_name(joint).unwrap(), 21)
    };
    let (_, s) = compare_loads(&load(&p, "hip_r"), &load(&doubled, "thigh_r"));
    assert!((s.ratio_mean_force - 2.0).abs() < 1e-9 && (s.ratio_mean_moment - 2.0).abs() < 1e-9, "{s:?}");
    let thigh = p.with_thighs_scaled(1.5).unwrap();
    let (_, hip) = compare_loads(&load(&p, "thigh_r"), &load(&thigh, "thigh_r"));
    let (_, arm) = compare_loads(&load(&p, "upper_arm_r"), &load(&thigh, "upper_arm_r"));
    assert!(hip.ratio_mean_force - 1.0 > 2.0 * (arm.ratio_mean_force - 1.0).abs(), "{hip:?} {arm:?}");
    assert!(joint_by_name("tail").is_err() && joint_by_name("abdomen").is_err());
}

#[test]
fn the_rate_of_angular_momentum_is_the_residual_moment_about_the_centre_of_mass() {
    // Along M7's keyframe interpolation (which does not conserve H): dH/dt by central differences equals the
    // root wrench's moment taken to the centre of mass, M_c = M_O - c x F (root at the origin, at rest).
    let body = body();
    let motion = Motion::interpolate(&library_move("M7").unwrap(), &body).unwrap();
    let mut ws = Workspace::default();
    let h_at = |t: f64, ws: &mut Workspace<f64>| {
        let (_, [c, _, _]) = rest_pass(&body, motion.joint_states(t), ws);
        centroidal_momentum(&body, &ws.kin, &c).angular
    };
    for t in [0.3, 0.9, 1.45] {
        let dt = 1e-5;
        let rate = (h_at(t + dt, &mut ws) - h_at(t - dt, &mut ws)) / (2.0 * dt);
        let (_, [c, _, _]) = rest_pass(&body, motion.joint_states(t), &mut ws);
        let w = root_wrench(&body, motion.joint_states(t), motion.com_path.acceleration, &mut ws);
        let moment_c = w.moment - c.cross(&w.force);
        assert!(rate.norm() > 1.0, "the test needs a motion that breaks conservation");
        assert!((rate - moment_c).norm() < 1e-4 * rate.norm(), "t {t}: dH/dt {rate} vs M_c {moment_c}");
    }
}
