//! The root's orientation in free flight: the joints move as their curves say, the angular momentum about the
//! centre of mass stays what it was at take-off, and the root turns as that demands
//! ([`crate::dynamics::free_flight`]). Newton's laws then hold by construction; what is left to choose is the
//! take-off angular momentum, found by shooting: Newton's method on the three components until the flight lands
//! in the last keyframe's orientation.

use crate::dynamics::{
    centre_of_mass, centroidal_momentum, forward_pass, root_acceleration_for_free_flight, root_rate_for_momentum,
    Gravity, JointState, Workspace,
};
use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Matrix3};

use crate::math::{log_rv, Quat, Vec3};
use crate::model::Body;
use crate::motion::trajectory::RootRule;
use crate::motion::Motion;

/// Integration steps per second of flight (classic fourth-order Runge-Kutta on the root's quaternion). At 500 the
/// landing orientation of M1-M7 moves by less than 1e-8 rad when the rate is doubled.
pub const STEPS_PER_SECOND: f64 = 500.0;
/// Shooting stops when the landing orientation is this close to the target (rad) ...
pub const LANDING_TOLERANCE: f64 = 1e-8;
/// ... or after this many Newton steps.
pub const MAX_SHOOTING_STEPS: usize = 40;
/// The landing's weight against each other keyframe in the fit of the take-off momentum.
pub const LANDING_WEIGHT: f64 = 10.0;
/// The fit stops when a step lowers its squared misses by less than this share ...
const FIT_DECREASE: f64 = 1e-10;
/// ... or moves the momentum by less than this share of it.
const FIT_STEP: f64 = 1e-10;
/// Landing exactly may change the fitted take-off momentum by at most this share of it.
pub const MAX_LANDING_CORRECTION: f64 = 0.25;
/// Central-difference step of the shooting Jacobian (kg m^2/s).
const JACOBIAN_STEP: f64 = 1e-4;
/// Samples of the keyframe motion averaged for the first guess of the take-off momentum.
const GUESS_SAMPLES: usize = 51;

/// A flight: at each time, the root's world orientation, angular velocity and acceleration (root axes).
#[derive(Clone, Debug)]
pub struct Flight {
    pub times: Vec<f64>,
    pub root: Vec<JointState<f64>>,
    /// The angular momentum about the centre of mass (world, kg m^2/s), constant in flight.
    pub momentum: Vec3<f64>,
}

/// How the shooting ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShotStatus {
    /// The flight lands within [`LANDING_TOLERANCE`] of the last keyframe's orientation.
    Converged,
    /// The landing cannot be reached near the design: the flight is the best fit to the keyframes.
    Stalled,
}

#[derive(Clone, Debug)]
pub struct Shot {
    pub flight: Flight,
    pub status: ShotStatus,
    pub iterations: usize,
    /// Rotation angle between the flight's landing orientation and the target (rad).
    pub landing_miss: f64,
}

/// Times from 0 to the flight time in steps of at most 1 / [`STEPS_PER_SECOND`], every keyframe time among them.
pub fn flight_times(keyframe_times: &[f64]) -> Vec<f64> {
    let mut out = vec![keyframe_times[0]];
    for w in keyframe_times.windows(2) {
        let n = ((w[1] - w[0]) * STEPS_PER_SECOND).ceil().max(1.0) as usize;
        out.extend((1..=n).map(|k| w[0] + (w[1] - w[0]) * k as f64 / n as f64));
    }
    out
}

/// One fourth-order Runge-Kutta step of the root's orientation from `(t, q)` by `dt`.
fn rk4_step(
    body: &Body<f64>,
    motion: &Motion<f64>,
    h: &Vec3<f64>,
    t: f64,
    q: Quat<f64>,
    dt: f64,
    ws: &mut Workspace<f64>,
) -> Quat<f64> {
    // dq/dt = q (0, w) / 2 with w the root rate (root axes) that the momentum asks for at (t, q).
    let mut rate = |t: f64, q: Quat<f64>| {
        let mut joints = motion.joint_states(t);
        joints[0].q = q;
        q * Quat::from_imag(root_rate_for_momentum(body, joints, h, ws)) * 0.5
    };
    let k1 = rate(t, q);
    let k2 = rate(t + dt / 2.0, q + k1 * (dt / 2.0));
    let k3 = rate(t + dt / 2.0, q + k2 * (dt / 2.0));
    let k4 = rate(t + dt, q + k3 * dt);
    (q + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0)).normalize()
}

/// The root's orientation at each of `times` when the flight starts in `q0` with angular momentum `h`.
fn orientations(body: &Body<f64>, motion: &Motion<f64>, times: &[f64], q0: Quat<f64>, h: &Vec3<f64>) -> Vec<Quat<f64>> {
    let mut ws = Workspace::default();
    let mut out = Vec::with_capacity(times.len());
    out.push(q0);
    for w in times.windows(2) {
        let q = rk4_step(body, motion, h, w[0], out[out.len() - 1], w[1] - w[0], &mut ws);
        out.push(q);
    }
    out
}

/// The flight from `q0` with angular momentum `h`, with the root's rates at every time.
pub fn fly(body: &Body<f64>, motion: &Motion<f64>, q0: Quat<f64>, h: Vec3<f64>) -> Flight {
    let times = flight_times(&motion.times);
    let qs = orientations(body, motion, &times, q0, &h);
    let mut ws = Workspace::default();
    let root = times
        .iter()
        .zip(&qs)
        .map(|(&t, &q)| {
            let mut joints = motion.joint_states(t);
            joints[0].q = q;
            joints[0].omega = root_rate_for_momentum(body, joints, &h, &mut ws);
            joints[0].omega_dot = root_acceleration_for_free_flight(body, joints, &mut ws);
            joints[0]
        })
        .collect();
    Flight { times, root, momentum: h }
}

/// The mean angular momentum about the centre of mass of `motion` (world): the first guess for the shooting.
pub fn mean_momentum(body: &Body<f64>, motion: &Motion<f64>) -> Vec3<f64> {
    let mut ws = Workspace::default();
    let t_end = motion.flight_time();
    let mut sum = Vec3::zeros();
    for k in 0..GUESS_SAMPLES {
        let s = motion.sample(body, t_end * k as f64 / (GUESS_SAMPLES - 1) as f64, &mut ws);
        forward_pass(body, &s, Gravity::Excluded, &mut ws.kin);
        let [com, _, _] = centre_of_mass(body, &ws.kin);
        sum += centroidal_momentum(body, &ws.kin, &com).angular;
    }
    sum / GUESS_SAMPLES as f64
}

/// The flight that starts in the motion's take-off orientation and passes as near its keyframes' root
/// orientations as Newton's laws allow, landing in the last one when that can be reached.
///
/// Two stages. First a damped Gauss-Newton fit (Levenberg-Marquardt) of the take-off momentum to every keyframe's
/// orientation, the landing weighted [`LANDING_WEIGHT`] times: it starts from the keyframe motion's mean momentum
/// and finds the flight nearest the design, whatever the landing. Then Newton's method from there on the landing
/// alone, kept when it lands within [`LANDING_TOLERANCE`] with a momentum within [`MAX_LANDING_CORRECTION`] of the
/// fit's (a flight that lands only by a much larger spin is not the designed skill).
pub fn shoot(body: &Body<f64>, motion: &Motion<f64>, keys: &[Quat<f64>]) -> Shot {
    let times = flight_times(&motion.times);
    let q0 = motion.joint_states(times[0])[0].q;
    let at_keys: Vec<usize> = motion
        .times
        .iter()
        .map(|t| times.iter().position(|x| x == t).expect("keyframe times are flight times"))
        .collect();
    let target = *keys.last().expect("a move has keyframes");
    let misses = |h: &Vec3<f64>| -> Vec<Vec3<f64>> {
        let qs = orientations(body, motion, &times, q0, h);
        at_keys.iter().zip(keys).skip(1).map(|(&i, k)| log_rv(&(k.conjugate() * qs[i]))).collect()
    };
    let weighted = |m: &[Vec3<f64>]| -> DVector<f64> {
        let n = m.len();
        DVector::from_iterator(
            3 * n,
            m.iter().enumerate().flat_map(|(i, v)| {
                let w = if i + 1 == n { LANDING_WEIGHT } else { 1.0 };
                (v * w).iter().copied().collect::<Vec<_>>()
            }),
        )
    };
    let (h_fit, fit_iterations) = levenberg_marquardt(mean_momentum(body, motion), |h| weighted(&misses(h)));
    let landing_miss = |h: &Vec3<f64>| *misses(h).last().expect("a move has two keyframes or more");
    let (h, status, landing_iterations) = match newton(h_fit, landing_miss) {
        (h, true, it) if (h - h_fit).norm() <= MAX_LANDING_CORRECTION * h_fit.norm().max(1.0) => {
            (h, ShotStatus::Converged, it)
        }
        (_, _, it) => (h_fit, ShotStatus::Stalled, it),
    };
    let flight = fly(body, motion, q0, h);
    let landing = flight.root.last().expect("a flight has times").q;
    let miss = log_rv(&(target.conjugate() * landing)).norm();
    Shot { flight, status, iterations: fit_iterations + landing_iterations, landing_miss: miss }
}

/// Levenberg-Marquardt on the residual `r` over the take-off momentum (forward-difference Jacobian).
fn levenberg_marquardt(mut h: Vec3<f64>, r: impl Fn(&Vec3<f64>) -> DVector<f64>) -> (Vec3<f64>, usize) {
    let mut res = r(&h);
    let mut lambda = 1e-3;
    for it in 0..MAX_SHOOTING_STEPS {
        let mut jac = DMatrix::zeros(res.len(), 3);
        for c in 0..3 {
            let mut e = Vec3::zeros();
            e[c] = JACOBIAN_STEP;
            jac.set_column(c, &((r(&(h + e)) - &res) / JACOBIAN_STEP));
        }
        let jtj = jac.transpose() * &jac;
        let g = jac.transpose() * &res;
        loop {
            let mut a = jtj.clone();
            for d in 0..3 {
                a[(d, d)] += lambda * jtj[(d, d)].max(1e-12);
            }
            let Some(step) = a.lu().solve(&-&g) else { return (h, it) };
            let trial = h + Vec3::new(step[0], step[1], step[2]);
            let r_trial = r(&trial);
            if r_trial.norm_squared() < res.norm_squared() {
                let gain = 1.0 - r_trial.norm_squared() / res.norm_squared();
                (h, res) = (trial, r_trial);
                lambda = (lambda / 3.0).max(1e-12);
                if gain < FIT_DECREASE || step.norm() < FIT_STEP * (1.0 + h.norm()) {
                    return (h, it + 1);
                }
                break;
            }
            lambda *= 4.0;
            if lambda > 1e12 {
                return (h, it + 1);
            }
        }
    }
    (h, MAX_SHOOTING_STEPS)
}

/// Newton's method with backtracking on a square residual `r` over the take-off momentum: the momentum, whether
/// `r` fell below [`LANDING_TOLERANCE`], and the steps taken.
fn newton(mut h: Vec3<f64>, r: impl Fn(&Vec3<f64>) -> Vec3<f64>) -> (Vec3<f64>, bool, usize) {
    let mut res = r(&h);
    for it in 0..MAX_SHOOTING_STEPS {
        if res.norm() < LANDING_TOLERANCE {
            return (h, true, it);
        }
        let mut jac = Matrix3::zeros();
        for c in 0..3 {
            let mut e = Vec3::zeros();
            e[c] = JACOBIAN_STEP;
            jac.set_column(c, &((r(&(h + e)) - r(&(h - e))) / (2.0 * JACOBIAN_STEP)));
        }
        let Some(step) = jac.lu().solve(&-res) else { return (h, false, it) };
        let mut scale = 1.0;
        loop {
            let trial = h + step * scale;
            let r_trial = r(&trial);
            if r_trial.norm() < res.norm() {
                (h, res) = (trial, r_trial);
                break;
            }
            scale /= 2.0;
            if scale < 1e-4 {
                return (h, false, it + 1);
            }
        }
    }
    (h, res.norm() < LANDING_TOLERANCE, MAX_SHOOTING_STEPS)
}

/// `motion` with its root flying freely as `flight` says: at any time t the orientation is one Runge-Kutta step
/// from the flight's last time at or before t (so the stored times are met exactly and the path is continuous),
/// and the rates are those the conserved momentum demands there. Every sample then obeys Newton's laws to
/// rounding, wherever it is taken.
pub fn free_motion(body: &Body<f64>, motion: &Motion<f64>, flight: Flight) -> Motion<f64> {
    let joints_only = Motion { root_rule: None, ..motion.clone() };
    let body = body.clone();
    let rule = move |t: f64, states: &[JointState<f64>; crate::model::NSEG]| {
        let times = &flight.times;
        let i = times.partition_point(|&x| x <= t).clamp(1, times.len()) - 1;
        let mut ws = Workspace::default();
        let q = rk4_step(&body, &joints_only, &flight.momentum, times[i], flight.root[i].q, t - times[i], &mut ws);
        let mut joints = *states;
        joints[0].q = q;
        joints[0].omega = root_rate_for_momentum(&body, joints, &flight.momentum, &mut ws);
        joints[0].omega_dot = root_acceleration_for_free_flight(&body, joints, &mut ws);
        joints[0]
    };
    Motion { root_rule: Some(RootRule(Arc::new(rule))), ..motion.clone() }
}
