//! The physical model: the paper's idea of keyframe times as variables, with Newton's laws exact by construction
//! instead of an objective. The joints follow their keyframe curves; the root flies freely under its conserved
//! angular momentum ([`super::free_flight`]). Variables: the take-off angular momentum and the interior keyframe
//! times. Objective: the keyframes' root orientations missed, squared (the landing weighted). Last, Newton's
//! method on the momentum lands the flight in the last keyframe's orientation where that is near enough. The
//! take-off is raised or lowered until the take-off pose stands on its surface (the bed, or the platform), and the
//! flight lasts until the landing pose reaches its surface (the keyframe times scaled to fit).

use std::cell::RefCell;

use nalgebra::DVector;

use super::free_flight::{
    design_angles, flight_misses, fly_on, free_motion, grid_misses, land, mean_momentum, twisting_start,
    weighted_misses, JointGrid, FIT_STEPS_PER_SECOND, JACOBIAN_STEP, STEPS_PER_SECOND,
};
use super::least_squares::{levenberg_marquardt, FitEnd};
use super::sqp::{Options, Progress, Status};
use super::state::MotionState;
use crate::dynamics::{centre_of_mass, forward_pass, Gravity, Workspace};
use crate::math::Vec3;
use crate::model::capacity::joint_capacity;
use crate::model::{Body, NSEG};
use crate::motion::angles::joint_angles;
use crate::motion::contact::{lowest_point, surfaces};
use crate::motion::trajectory::curve_states;
use crate::motion::{Motion, Move, MIN_KEYFRAME_GAP};

/// Samples per second of flight at which the joints' range of motion is held.
const RANGE_SAMPLES_PER_SECOND: f64 = 50.0;
/// Weight of a joint's excursion past its range (rad, at each sample) against a keyframe's orientation missed.
const RANGE_WEIGHT: f64 = 3.0;

/// Each joint's excursion past its range of motion (rad, per axis, at samples of the flight), weighted
/// [`RANGE_WEIGHT`], of the keyframe curves before the joints' stops hold them: the curves between retimed
/// keyframes can overshoot a hinge past straight, and a fit that leaves the stops little to do moves more like the
/// design.
fn range_excursions(motion: &Motion<f64>) -> impl Iterator<Item = f64> + '_ {
    let t_end = motion.flight_time();
    let n = (t_end * RANGE_SAMPLES_PER_SECOND).ceil() as usize;
    let mut near = [[0.0; 3]; NSEG];
    (0..=n).flat_map(move |k| {
        let states = curve_states(&motion.knots, &motion.curves, t_end * k as f64 / n as f64);
        let mut out = [0.0; 3 * (NSEG - 1)];
        for j in 1..NSEG {
            near[j] = joint_angles(j, &states[j].q, near[j]);
            let cap = joint_capacity(j).expect("every joint has a range");
            for a in 0..3 {
                out[3 * (j - 1) + a] = RANGE_WEIGHT * cap.excess(a, near[j][a], near[j][a]).to_radians();
            }
        }
        out
    })
}

/// The joints' motion at some keyframe times, its range excursions and its states on the fit's flight grid.
type Retimed = (Motion<f64>, Vec<f64>, JointGrid);

/// Difference step of a keyframe time (s).
const TIME_STEP: f64 = 1e-5;

#[derive(Clone, Debug)]
pub struct PhysicalOutcome {
    /// The free flight at the fitted times.
    pub motion: Motion<f64>,
    /// The take-off angular momentum about the centre of mass (world, kg m^2/s).
    pub momentum: Vec3<f64>,
    /// `Converged`: the landing orientation met; `Infeasible`: stationary, the landing not met; or a limit.
    pub status: Status,
    pub iterations: usize,
    pub seconds: f64,
    /// The fit's objective: the weighted squared root-orientation misses (rad^2).
    pub objective: f64,
    /// The landing orientation missed (rad).
    pub landing_miss: f64,
    pub variables: usize,
    /// The take-off centre of mass's height (m): the move's, and the one at which the take-off pose stands on its
    /// surface, which the flight starts from.
    pub takeoff_height_before: f64,
    pub takeoff_height_after: f64,
}

/// How far to raise the take-off (m) so that the take-off pose's lowest point rests on the surface it leaves.
fn standing_lift(body: &Body<f64>, m: &Move, start: &Motion<f64>) -> f64 {
    surfaces(m.takeoff_position().y).0.level - heights(body, start, start.times[0]).0
}

/// The pose's lowest point and its centre of mass's height (m) at time t of `motion`.
fn heights(body: &Body<f64>, motion: &Motion<f64>, t: f64) -> (f64, f64) {
    let mut ws = Workspace::default();
    let s = motion.sample(body, t, &mut ws);
    forward_pass(body, &s, Gravity::Excluded, &mut ws.kin);
    (lowest_point(body, &ws.kin), centre_of_mass(body, &ws.kin)[0].y)
}

/// The flight time at which the ballistic centre of mass, leaving `lift` higher than the move says, brings the
/// landing pose's lowest point to the surface it lands on: the later root of
/// y0 + vy T + g T^2 / 2 = level + (centre of mass above lowest point). The move's own time where none exists
/// (the landing surface is never reached).
fn landing_flight_time(body: &Body<f64>, m: &Move, start: &Motion<f64>, lift: f64) -> f64 {
    let t_end = start.flight_time();
    let (lowest, com) = heights(body, start, t_end);
    let above = com - lowest;
    let target = surfaces(m.takeoff_position().y).1.level + above;
    let (y0, vy, g) = (start.com_path.s0.y + lift, start.com_path.v0.y, body.gravity.y);
    // g T^2 / 2 + vy T + (y0 - target) = 0 with g < 0: the later root.
    let disc = vy * vy - 2.0 * g * (y0 - target);
    if g >= 0.0 || disc < 0.0 {
        return t_end;
    }
    (-vy - disc.sqrt()) / g
}

/// The move with every keyframe time scaled so that the flight lasts `flight_time`.
fn scaled(m: &Move, flight_time: f64) -> Move {
    let k = flight_time / m.flight_time();
    let mut out = m.clone();
    out.times = m.times.iter().map(|t| t * k).collect();
    out
}

/// The move with its keyframes at `times`, its joints' curves refitted (their stops on) and its take-off raised by `lift`; `None`
/// where the times break the move's rules (order, the minimum gap) or a curve cannot be fitted.
fn retimed(m: &Move, body: &Body<f64>, times: &[f64], lift: f64) -> Option<Motion<f64>> {
    retimed_near(m, body, times, lift, None)
}

/// [`retimed`], the curves fitted from `near`'s (the same move at nearby times).
fn retimed_near(
    m: &Move,
    body: &Body<f64>,
    times: &[f64],
    lift: f64,
    near: Option<&Motion<f64>>,
) -> Option<Motion<f64>> {
    if times.windows(2).any(|w| w[1] - w[0] < MIN_KEYFRAME_GAP) {
        return None;
    }
    let mut moved = m.clone();
    moved.times = times.to_vec();
    let mut motion = Motion::interpolate_near(&moved, body, near).ok()?;
    motion.com_path.s0.y += lift;
    motion.stops = true;
    Some(motion)
}

/// Keyframe times with the interior ones from `x` (after the three momentum components).
fn times_of(m: &Move, x: &DVector<f64>) -> Vec<f64> {
    let n = m.times.len();
    let mut t = m.times.clone();
    t[1..n - 1].copy_from_slice(&x.as_slice()[3..]);
    t
}

/// Runs the physical model on a move from its keyframe interpolation.
pub fn solve_physical(
    m: &Move,
    body: &Body<f64>,
    options: &Options,
    progress: &mut dyn FnMut(&Progress<MotionState>),
) -> Result<PhysicalOutcome, String> {
    let started = (options.clock)();
    let design = design_angles(m);
    let start = Motion { stops: true, ..Motion::interpolate(m, body)? };
    let lift = standing_lift(body, m, &start);
    let m = &scaled(m, landing_flight_time(body, m, &start, lift));
    let Some(joints0) = retimed(m, body, &m.times, lift) else {
        return Err(format!(
            "move '{}': its keyframes do not fit a flight of {:.3} s, the time from standing take-off to landing",
            m.id(),
            m.flight_time()
        ));
    };
    let h0 = twisting_start(body, &joints0, &design, mean_momentum(body, &start));
    let n = m.times.len();
    let mut x0 = DVector::zeros(3 + n - 2);
    x0.as_mut_slice()[..3].copy_from_slice(h0.as_slice());
    x0.as_mut_slice()[3..].copy_from_slice(&m.times[1..n - 1]);
    let mut steps = vec![JACOBIAN_STEP; 3];
    steps.resize(x0.len(), TIME_STEP);
    // The joints' curves, range excursions and grid states of the last times asked for: the momentum's Jacobian
    // columns and the trial steps that keep the times reuse them instead of refitting and re-evaluating the curves
    // (each as costly as a flight).
    let last_retimed: RefCell<Option<(Vec<f64>, Option<Retimed>)>> = RefCell::new(None);
    let residual = |x: &DVector<f64>| {
        let times = times_of(m, x);
        let mut memo = last_retimed.borrow_mut();
        if memo.as_ref().is_none_or(|(t, _)| *t != times) {
            let near = memo.as_ref().and_then(|(_, f)| f.as_ref()).map(|(motion, ..)| motion).unwrap_or(&joints0);
            let fitted = retimed_near(m, body, &times, lift, Some(near)).map(|motion| {
                let range: Vec<f64> = range_excursions(&motion).collect();
                let grid = JointGrid::new(&motion, FIT_STEPS_PER_SECOND);
                (motion, range, grid)
            });
            *memo = Some((times, fitted));
        }
        let (motion, range, grid) = memo.as_ref().and_then(|(_, f)| f.as_ref())?;
        let h = Vec3::new(x[0], x[1], x[2]);
        let misses = weighted_misses(&grid_misses(body, motion, grid, &design, &h));
        Some(DVector::from_iterator(misses.len() + range.len(), misses.iter().chain(range).copied()))
    };
    let stopper = options.stopper(started + options.time_budget);
    let mut report = |iteration: usize, objective: f64, x: &DVector<f64>| {
        if let Some(motion) = retimed(m, body, &times_of(m, x), lift) {
            let state = MotionState::from_motion(&motion);
            let elapsed = (options.clock)() - started;
            progress(&Progress {
                iteration,
                objective,
                max_violation: 0.0,
                elapsed,
                radius: 0.0,
                mu: 0.0,
                state: &state,
            });
        }
    };
    let fit = levenberg_marquardt(x0, &steps, residual, options.max_iterations, &*stopper, &mut report);
    let times = times_of(m, &fit.x);
    let joints = retimed(m, body, &times, lift).expect("the fit keeps its times allowed");
    let h_fit = Vec3::new(fit.x[0], fit.x[1], fit.x[2]);
    let (h, landed, landing_iterations) = land(body, &joints, &design, h_fit);
    let status = match fit.end {
        FitEnd::Stopped if (options.cancel)() => Status::Cancelled,
        FitEnd::Stopped => Status::TimeLimit,
        FitEnd::IterationLimit => Status::IterationLimit,
        FitEnd::Stationary if landed => Status::Converged,
        FitEnd::Stationary => Status::Infeasible,
    };
    // One grid of the landed motion for both its flight and its misses.
    let grid = JointGrid::new(&joints, STEPS_PER_SECOND);
    let flight = fly_on(body, &grid, grid.takeoff(), h);
    let misses = flight_misses(&joints, &design, &flight);
    Ok(PhysicalOutcome {
        motion: free_motion(body, &joints, flight),
        momentum: h,
        status,
        iterations: fit.iterations + landing_iterations,
        seconds: (options.clock)() - started,
        objective: weighted_misses(&misses).norm_squared(),
        landing_miss: misses.last().expect("two keyframes or more").norm(),
        variables: 3 + n - 2,
        takeoff_height_before: start.com_path.s0.y,
        takeoff_height_after: start.com_path.s0.y + lift,
    })
}
