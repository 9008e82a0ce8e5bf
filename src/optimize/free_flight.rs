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

use nalgebra::{DVector, Matrix3};

use super::least_squares::levenberg_marquardt;

use crate::dynamics::RootInertia;
use crate::math::{c, rotation_matrix, Quat, Real, Vec3};
use crate::model::{Body, NSEG};
use crate::motion::angles::root_angles;
use crate::motion::trajectory::RootRule;
use crate::motion::{Motion, Move};

/// Integration steps per second of flight (classic fourth-order Runge-Kutta on the root's quaternion). At 500 the
/// landing orientation of M1-M7 moves by less than 1e-8 rad when the rate is doubled.
pub const STEPS_PER_SECOND: f64 = 500.0;
/// Integration steps per second of the flights the fit of the take-off momentum and keyframe times evaluates: the
/// misses it sees differ from those at [`STEPS_PER_SECOND`] by at most 3e-5 rad (0.002 degrees) on M1-M7 and the
/// dive at their mean momentum, far below the degrees it fits. The landing's Newton steps and the motion returned use the full rate.
pub const FIT_STEPS_PER_SECOND: f64 = 100.0;
/// Shooting stops when the landing orientation is this close to the target (rad) ...
pub const LANDING_TOLERANCE: f64 = 1e-8;
/// ... or after this many Newton steps.
pub const MAX_SHOOTING_STEPS: usize = 40;
/// The landing's weight against each other keyframe in the fits: enough to bring the flight near its last keyframe,
/// where Newton's method on the momentum then lands it exactly. At 10 the landing's twist, the flight's least
/// linear residual, held the technique fit's steps short (M4 40 iterations against 30, M7 60 against 44).
pub const LANDING_WEIGHT: f64 = 5.0;
/// Central-difference step of the shooting Jacobian (kg m^2/s).
pub const JACOBIAN_STEP: f64 = 1e-4;
/// Samples of the keyframe motion averaged for the first guess of the take-off momentum.
const GUESS_SAMPLES: usize = 51;
/// The twist scan of the first guess: momentum added along the take-off long axis in this many steps each way ...
const TWIST_SCAN_STEPS: usize = 15;
/// ... of this share of the mean momentum each.
const TWIST_SCAN_STEP: f64 = 0.05;

/// A flight: at each time, the root's world orientation (its rates follow from it, see [`free_motion`]).
#[derive(Clone, Debug)]
pub struct Flight {
    pub times: Vec<f64>,
    pub orientations: Vec<Quat<f64>>,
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
    flight_times_at(keyframe_times, STEPS_PER_SECOND)
}

/// [`flight_times`] at [`FIT_STEPS_PER_SECOND`]: the times of the fit's flights.
pub fn fit_flight_times(keyframe_times: &[f64]) -> Vec<f64> {
    flight_times_at(keyframe_times, FIT_STEPS_PER_SECOND)
}

/// [`flight_times`] at `rate` steps per second.
pub fn flight_times_at(keyframe_times: &[f64], rate: f64) -> Vec<f64> {
    let mut out = vec![keyframe_times[0]];
    for w in keyframe_times.windows(2) {
        let n = ((w[1] - w[0]) * rate).ceil().max(1.0) as usize;
        out.extend((1..n).map(|k| w[0] + (w[1] - w[0]) * k as f64 / n as f64));
        out.push(w[1]);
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
    let [start, middle, end] = [t, t + dt / 2.0, t + dt].map(|t| RootInertia::of(body, motion.joint_states(t), ws));
    rk4_step_through([&start, &middle, &end], h, q, dt)
}

/// [`rk4_step`] with the joints' [`RootInertia`] at the step's start, middle and end already known: the stages
/// share them (two stages meet at the middle, and a step's end is the next one's start), and a flight of one joint
/// motion with many momenta computes them once. Over any scalar: dual numbers carry the flight's derivatives.
pub fn rk4_step_through<T: Real>(
    [start, middle, end]: [&RootInertia<T>; 3],
    h: &Vec3<T>,
    q: Quat<T>,
    dt: T,
) -> Quat<T> {
    // dq/dt = q (0, w) / 2 with w the root rate (root axes) that the momentum asks for at q.
    let half = dt * c(0.5);
    let rate = |inertia: &RootInertia<T>, q: Quat<T>| -> Quat<T> {
        let w: Quat<T> = Quat::from_imag(inertia.rate(&q, h));
        (q * w) * c::<T>(0.5)
    };
    let k1 = rate(start, q);
    let k2 = rate(middle, q + k1 * half);
    let k3 = rate(middle, q + k2 * half);
    let k4 = rate(end, q + k3 * dt);
    let sum: Quat<T> = k1 + k2 * c::<T>(2.0) + k3 * c::<T>(2.0) + k4;
    (q + sum * (dt / c::<T>(6.0))).normalize()
}

/// A flight's time grid with the joints' states at each of its times and at each step's middle, worked out once:
/// one joint motion is flown with many take-off momenta (the fit's momentum columns, the landing's Newton steps,
/// the twist scan), and the joints' curves are most of a flight's cost.
pub struct JointGrid {
    pub times: Vec<f64>,
    /// The joints' states at `times[k]` (index 2 k) and at the middle of step k (index 2 k + 1).
    pub states: Vec<[JointState<f64>; NSEG]>,
    /// The joints' [`RootInertia`] at each of `states`.
    pub inertia: Vec<RootInertia<f64>>,
}

impl JointGrid {
    /// The grid of `motion` at `rate` Runge-Kutta steps per second ([`flight_times`] at that rate).
    pub fn new(body: &Body<f64>, motion: &Motion<f64>, rate: f64) -> Self {
        let times = flight_times_at(&motion.times, rate);
        let mut states = Vec::with_capacity(2 * times.len() - 1);
        states.push(motion.joint_states(times[0]));
        for w in times.windows(2) {
            states.push(motion.joint_states(w[0] + (w[1] - w[0]) / 2.0));
            states.push(motion.joint_states(w[1]));
        }
        let mut ws = Workspace::default();
        let inertia = states.iter().map(|s| RootInertia::of(body, *s, &mut ws)).collect();
        Self { times, states, inertia }
    }

    /// The root's orientation at take-off as the joints' motion gives it.
    pub fn takeoff(&self) -> Quat<f64> {
        self.states[0][0].q
    }

    /// The time of state p: grid time p / 2, or the middle of step (p - 1) / 2 for odd p.
    pub fn state_time(&self, p: usize) -> f64 {
        let k = p / 2;
        if p.is_multiple_of(2) {
            self.times[k]
        } else {
            self.times[k] + (self.times[k + 1] - self.times[k]) / 2.0
        }
    }

    /// The grid's k-th time and the joints' states there.
    pub fn at(&self, k: usize) -> (f64, &[JointState<f64>; NSEG]) {
        (self.times[k], &self.states[2 * k])
    }
}

/// The root's orientation at each time of `grid` when the flight starts in `q0` with angular momentum `h`.
fn orientations(grid: &JointGrid, q0: Quat<f64>, h: &Vec3<f64>) -> Vec<Quat<f64>> {
    let mut out = Vec::with_capacity(grid.times.len());
    out.push(q0);
    for (k, w) in grid.times.windows(2).enumerate() {
        let inertia = [&grid.inertia[2 * k], &grid.inertia[2 * k + 1], &grid.inertia[2 * k + 2]];
        let q = rk4_step_through(inertia, h, out[out.len() - 1], w[1] - w[0]);
        out.push(q);
    }
    out
}

/// The flight from `q0` with angular momentum `h`.
pub fn fly(body: &Body<f64>, motion: &Motion<f64>, q0: Quat<f64>, h: Vec3<f64>) -> Flight {
    fly_on(&JointGrid::new(body, motion, STEPS_PER_SECOND), q0, h)
}

/// The flight on a grid of the joints' states from `q0` with angular momentum `h`.
pub fn fly_on(grid: &JointGrid, q0: Quat<f64>, h: Vec3<f64>) -> Flight {
    Flight { times: grid.times.clone(), orientations: orientations(grid, q0, &h), momentum: h }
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

/// The take-off momentum to start the fit from: the keyframe motion's mean momentum `h0` plus the momentum along
/// the take-off body's long axis (a contact twist) that makes the flight pass nearest the design. The misses are
/// far from convex in that component: each whole twist more or less is its own basin, and the mean momentum of
/// keyframes that twist without the tilt a twist needs lies in the wrong one. So the component is scanned in steps
/// of [`TWIST_SCAN_STEP`] of |h0|, [`TWIST_SCAN_STEPS`] each way, and the best start kept.
pub fn twisting_start(body: &Body<f64>, motion: &Motion<f64>, design: &[[f64; 3]], h0: Vec3<f64>) -> Vec3<f64> {
    let grid = JointGrid::new(body, motion, FIT_STEPS_PER_SECOND);
    let q0 = grid.takeoff();
    let long_axis = rotation_matrix(&q0) * Vec3::y();
    let cost = |h: &Vec3<f64>| weighted_misses(&grid_misses(motion, &grid, design, h)).norm_squared();
    let n = TWIST_SCAN_STEPS as i32;
    (-n..=n)
        .map(|k| h0 + long_axis * (k as f64 * TWIST_SCAN_STEP * h0.norm()))
        .map(|h| (cost(&h), h))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map_or(h0, |(_, h)| h)
}

/// The design's root angles at each keyframe, [somersault, tilt, twist] in degrees as the move file gives them
/// (whole turns included).
pub fn design_angles(m: &Move) -> Vec<[f64; 3]> {
    m.spec.keyframes.iter().map(|k| [k.root.somersault, k.root.tilt, k.root.twist]).collect()
}

/// The misses (rad, [somersault, tilt, twist]) of the flight from the motion's take-off orientation with momentum
/// `h` at keyframes 1.. against the design's angles (keyframe 0 is met by construction). The flight's angles are
/// followed continuously from take-off, so a twist short by a whole turn misses by a whole turn even where the
/// orientation itself would match.
pub fn keyframe_misses(body: &Body<f64>, motion: &Motion<f64>, design: &[[f64; 3]], h: &Vec3<f64>) -> Vec<Vec3<f64>> {
    grid_misses(motion, &JointGrid::new(body, motion, STEPS_PER_SECOND), design, h)
}

/// [`keyframe_misses`] of the flight on `grid` (the joints' states of `motion`).
pub fn grid_misses(motion: &Motion<f64>, grid: &JointGrid, design: &[[f64; 3]], h: &Vec3<f64>) -> Vec<Vec3<f64>> {
    flight_misses(motion, design, &fly_on(grid, grid.takeoff(), *h))
}

/// [`keyframe_misses`] of a flight of `motion` already flown.
pub fn flight_misses(motion: &Motion<f64>, design: &[[f64; 3]], flight: &Flight) -> Vec<Vec3<f64>> {
    let mut angles = root_angles(&flight.orientations[0], design[0]);
    let mut next = 1;
    let mut out = Vec::with_capacity(design.len() - 1);
    for (t, q) in flight.times.iter().zip(&flight.orientations).skip(1) {
        angles = root_angles(q, angles);
        if next < design.len() && *t == motion.times[next] {
            out.push(Vec3::from_fn(|i, _| (angles[i] - design[next][i]).to_radians()));
            next += 1;
        }
    }
    out
}

/// The misses stacked into one residual, the landing's weighted [`LANDING_WEIGHT`] times.
pub fn weighted_misses(misses: &[Vec3<f64>]) -> DVector<f64> {
    let n = misses.len();
    DVector::from_iterator(
        3 * n,
        misses.iter().enumerate().flat_map(|(i, v)| (v * if i + 1 == n { LANDING_WEIGHT } else { 1.0 }).data.0[0]),
    )
}

/// The flight that starts in the motion's take-off orientation and passes as near its keyframes' root
/// angles `design` as Newton's laws allow, landing in the last one when that can be reached.
///
/// Two stages. First a Levenberg-Marquardt fit of the take-off momentum to every keyframe's orientation, the
/// landing weighted: from the keyframe motion's mean momentum it finds the flight nearest the design, whatever the
/// landing. Then [`land`] from there.
pub fn shoot(body: &Body<f64>, motion: &Motion<f64>, design: &[[f64; 3]]) -> Shot {
    let h0 = twisting_start(body, motion, design, mean_momentum(body, motion));
    let grid = JointGrid::new(body, motion, STEPS_PER_SECOND);
    let fit = levenberg_marquardt(
        DVector::from_column_slice(h0.as_slice()),
        &[JACOBIAN_STEP; 3],
        |x| Some(weighted_misses(&grid_misses(motion, &grid, design, &Vec3::new(x[0], x[1], x[2])))),
        MAX_SHOOTING_STEPS,
        &|| false,
        &mut |_, _, _| {},
    );
    let h_fit = Vec3::new(fit.x[0], fit.x[1], fit.x[2]);
    let (h, landed, landing_iterations) = land(body, motion, design, h_fit);
    let flight = fly_on(&grid, grid.takeoff(), h);
    let miss = flight_misses(motion, design, &flight).last().expect("two keyframes or more").norm();
    let status = if landed { ShotStatus::Converged } else { ShotStatus::Stalled };
    Shot { flight, status, iterations: fit.iterations + landing_iterations, landing_miss: miss }
}

/// Newton's method on the landing alone from the momentum `h_fit`: the momentum (`h_fit` where it does not land),
/// whether it lands within [`LANDING_TOLERANCE`], and the steps taken. However far the landed momentum lies from
/// `h_fit`, the skill is the designed one: the angles are followed continuously from take-off, so landing in the
/// last keyframe's angles means the designed somersaults and twists, whole turns included.
///
/// Newton's method runs on flights at the fit's rate first (a fifth as costly, their landing within 3e-5 rad of
/// the full rate's), then on full-rate flights from where it landed, which takes a step or two. A landing the
/// coarse flights cannot reach is not tried at the full rate: the two differ by far less than what Newton's method
/// leaves where it stalls.
pub fn land(body: &Body<f64>, motion: &Motion<f64>, design: &[[f64; 3]], h_fit: Vec3<f64>) -> (Vec3<f64>, bool, usize) {
    let landing_miss =
        |grid: &JointGrid, h: &Vec3<f64>| *grid_misses(motion, grid, design, h).last().expect("two keyframes or more");
    let coarse = JointGrid::new(body, motion, FIT_STEPS_PER_SECOND);
    let (h_coarse, landed, coarse_steps) = newton(h_fit, |h| landing_miss(&coarse, h));
    if !landed {
        return (h_fit, false, coarse_steps);
    }
    let fine = JointGrid::new(body, motion, STEPS_PER_SECOND);
    match newton(h_coarse, |h| landing_miss(&fine, h)) {
        (h, true, it) => (h, true, coarse_steps + it),
        (_, _, it) => (h_fit, false, coarse_steps + it),
    }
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
        let q =
            rk4_step(&body, &joints_only, &flight.momentum, times[i], flight.orientations[i], t - times[i], &mut ws);
        let mut joints = *states;
        joints[0].q = q;
        joints[0].omega = root_rate_for_momentum(&body, joints, &flight.momentum, &mut ws);
        joints[0].omega_dot = root_acceleration_for_free_flight(&body, joints, &mut ws);
        joints[0]
    };
    Motion { root_rule: Some(RootRule(Arc::new(rule))), ..motion.clone() }
}
