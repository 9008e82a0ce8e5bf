//! The physical model: the paper's idea of keyframe times as variables, with Newton's laws exact by construction
//! instead of an objective. The joints follow their keyframe curves; the root flies freely under its conserved
//! angular momentum ([`super::free_flight`]). Variables: the take-off angular momentum and the interior keyframe
//! times. Objective: the keyframes' root orientations missed, squared (the landing weighted). Last, Newton's
//! method on the momentum lands the flight in the last keyframe's orientation where that is near enough. Where a
//! keyframe is missed by far, a second fit adds an arm action ([`ArmAction`]) and its motion is kept where the
//! physics check finds it better. The take-off is raised or lowered until the take-off pose stands on its surface
//! (the bed, or the platform), and the flight lasts until the landing pose reaches its surface (the keyframe times
//! scaled to fit), unless the move keeps its flight time.

use std::cell::RefCell;
use std::sync::Arc;

use nalgebra::DVector;

use super::free_flight::{
    design_angles, fit_flight_times, flight_misses, fly_on, free_motion, land, mean_momentum, twisting_start,
    weighted_misses, Flight, JointGrid, FIT_STEPS_PER_SECOND, JACOBIAN_STEP, STEPS_PER_SECOND,
};
use super::least_squares::{levenberg_marquardt, Fit, FitEnd};
use super::sqp::{Options, Progress, Status};
use super::state::MotionState;
use crate::check::{check_motion, PhysicsCheck};
use crate::dynamics::{
    centre_of_mass, forward_pass, rnea, root_acceleration_for_free_flight, root_rate_for_momentum, Gravity, Workspace,
};
use crate::limits::FLIGHT_TIME_RANGE;
use crate::math::Vec3;
use crate::model::capacity::{joint_capacity, mass_scale};
use crate::model::{Body, NSEG};
use crate::motion::angles::{joint_angles, range_reading};
use crate::motion::arm_action::ArmAction;
use crate::motion::contact::{lowest_point, surfaces};
use crate::motion::grip::joint_loads;
use crate::motion::trajectory::complete_sample;
use crate::motion::{too_close, Motion, Move, MIN_KEYFRAME_GAP};
use crate::text::{printable, short};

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
        let states = motion.unheld_states(t_end * k as f64 / n as f64);
        let mut out = [0.0; 3 * (NSEG - 1)];
        for j in 1..NSEG {
            near[j] = joint_angles(j, &states[j].q, near[j]);
            let cap = joint_capacity(j).expect("every joint has a range");
            for (a, x) in range_reading(near[j], cap).into_iter().enumerate() {
                out[3 * (j - 1) + a] = x.map_or(0.0, |x| RANGE_WEIGHT * cap.excess(a, x, x).to_radians());
            }
        }
        out
    })
}

/// The joints' motion at some keyframe times, its range excursions and its states on the fit's flight grid.
type Retimed = (Motion<f64>, Vec<f64>, JointGrid);
/// The keyframe times and arm-action heights last asked for, and their [`Retimed`] (`None`: not allowed).
type LastAsked = Option<(Vec<f64>, Vec<f64>, Option<Retimed>)>;

/// Difference step of a keyframe time (s).
const TIME_STEP: f64 = 1e-5;
/// Bumps of the arm action ([`ArmAction`]) over the flight, ...
const ARM_BUMPS: usize = 3;
/// ... the weight of each bump's height (rad) against a keyframe's orientation missed (rad), ...
const ARM_WEIGHT: f64 = 0.5;
/// ... the difference step of a height (rad), ...
const ARM_STEP: f64 = 1e-5;
/// ... and how much lower the orientation misses must be for the motion with the action to be kept.
const ARM_GAIN: f64 = 0.9;
/// The arm fit holds every joint's moment within this share of its strength ...
const STRENGTH_SHARE: f64 = 0.95;
/// ... by a residual of this weight per share past it (against a keyframe's orientation missed, rad) ...
const STRENGTH_WEIGHT: f64 = 10.0;
/// ... at every this-many steps of the fit's flight (about 25 a second). Swinging arms load the shoulders, elbows
/// and trunk; in the first fit the joints follow their keyframes, and a strength term over the times alone moved
/// M7's lumbar load rather than lowering it (docs/benchmarks.md).
const STRENGTH_STRIDE: usize = 4;
/// An arm action is tried where the first fit misses a keyframe's orientation by more than this (degrees, an
/// eighth of a turn): a twist out of step with its keyframes, not a matter of timing.
const ARM_TRY_DEGREES: f64 = 45.0;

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
    /// The arm action's bump heights (degrees) where the fit swings the arms; `None` where it does not.
    pub arm_action: Option<Vec<f64>>,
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

/// Rounding allowed in the landing's discriminant (m^2/s^2).
const DISCRIMINANT_ROUNDING: f64 = 1e-9;

/// The flight time at which the ballistic centre of mass, leaving `lift` higher than the move says, brings the
/// landing pose's lowest point to the surface it lands on: the later root of
/// y0 + vy T + g T^2 / 2 = level + (centre of mass above lowest point), gravity pointing down (the parameter set's
/// rule). An error naming the take-off where no such flight is one a move may have ([`FLIGHT_TIME_RANGE`]).
fn landing_flight_time(body: &Body<f64>, m: &Move, start: &Motion<f64>, lift: f64) -> Result<f64, String> {
    let (lowest, com) = heights(body, start, start.flight_time());
    let landing = surfaces(m.takeoff_position().y).1;
    let target = landing.level + (com - lowest);
    let (y0, vy, g) = (start.com_path.s0.y + lift, start.com_path.v0.y, body.gravity.y);
    let takeoff = format!("move '{}': a take-off at {} m/s upward", printable(m.id()), short(vy));
    // g T^2 / 2 + vy T + (y0 - target) = 0 with g < 0: the later root.
    // A discriminant below zero by rounding alone (a standing take-off that lands at once) is zero.
    let disc = vy * vy - 2.0 * g * (y0 - target);
    if disc < -DISCRIMINANT_ROUNDING {
        return Err(format!(
            "{takeoff} rises {:.3} m, short of the {:.3} m at which the landing pose's lowest point reaches the {}",
            vy * vy / (-2.0 * g),
            target - y0,
            landing.name
        ));
    }
    let t = (-vy - disc.max(0.0).sqrt()) / g;
    let (lo, hi) = FLIGHT_TIME_RANGE;
    if !(lo..=hi).contains(&t) {
        return Err(format!(
            "{takeoff} flies {t:.3} s from standing take-off until the landing pose reaches the {}; a flight lasts \
             from {lo} to {hi} s (set keep_flight_time to fly the move's own {} s)",
            landing.name,
            m.flight_time()
        ));
    }
    Ok(t)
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
    if times.windows(2).any(|w| too_close(w[1] - w[0])) {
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
    t[1..n - 1].copy_from_slice(&x.as_slice()[3..n + 1]);
    t
}

/// The arm action's bump heights in `x` (rad, after the momentum and the interior times; none in the first fit).
fn amplitudes_of(m: &Move, x: &DVector<f64>) -> Vec<f64> {
    x.as_slice()[m.times.len() + 1..].to_vec()
}

/// `motion` with its arms swung by bumps of these heights; as it is where there are none.
fn with_action(mut motion: Motion<f64>, amplitudes: &[f64]) -> Motion<f64> {
    if !amplitudes.is_empty() {
        let action = ArmAction { amplitudes: amplitudes.to_vec(), flight_time: motion.flight_time() };
        motion.arm_action = Some(Arc::new(action));
    }
    motion
}

/// The grid steps at which [`strength_excess`] samples a flight of `steps` steps: every [`STRENGTH_STRIDE`]-th,
/// `count` of them, the last step repeated where the grid is shorter. The grid's step count changes with the
/// keyframe times; the least-squares residual must keep its length.
fn strength_samples(steps: usize, count: usize) -> impl Iterator<Item = usize> {
    (0..count).map(move |i| (i * STRENGTH_STRIDE).min(steps - 1))
}

/// Every joint's moment past [`STRENGTH_SHARE`] of its strength (as a share of it, per axis), weighted
/// [`STRENGTH_WEIGHT`], at `count` [`strength_samples`] of `grid` flown as `flight`: full inverse dynamics of the
/// free flight with the hands' grip on the shins, as the physics check does it.
fn strength_excess(
    body: &Body<f64>,
    motion: &Motion<f64>,
    grid: &JointGrid,
    flight: &Flight,
    count: usize,
) -> Vec<f64> {
    let mass_scale = mass_scale(body.total_mass);
    let mut ws = Workspace::default();
    let mut out = Vec::new();
    for k in strength_samples(flight.times.len(), count) {
        let (t, states) = grid.at(k);
        let mut joints = *states;
        joints[0].q = flight.orientations[k];
        joints[0].omega = root_rate_for_momentum(body, joints, &flight.momentum, &mut ws);
        joints[0].omega_dot = root_acceleration_for_free_flight(body, joints, &mut ws);
        let s = complete_sample(body, joints, &motion.com_path, t, &mut ws);
        rnea(body, &s, &mut ws);
        let loads = joint_loads(body, &ws, mass_scale);
        for j in 1..NSEG {
            let cap = joint_capacity(j).expect("every joint has an envelope");
            for a in 0..3 {
                let share = cap.share(a, loads.moments[j][a], mass_scale);
                out.push(STRENGTH_WEIGHT * (share - STRENGTH_SHARE).max(0.0));
            }
        }
    }
    out
}

/// What every fit of one move shares: the move scaled to its flight, its body, the design's root angles, the
/// take-off's lift and the keyframe motion the first curve fits start from.
struct Setup<'a> {
    m: &'a Move,
    body: &'a Body<f64>,
    design: Vec<[f64; 3]>,
    lift: f64,
    joints0: Motion<f64>,
}

/// One fit and its landing.
struct Stage {
    fit: Fit,
    momentum: Vec3<f64>,
    landed: bool,
    landing_iterations: usize,
    /// The free flight of the joints' motion at the fitted times and arm action, with `momentum`.
    motion: Motion<f64>,
    /// The weighted squared root-orientation misses (rad^2), the landing's and the largest (rad).
    objective: f64,
    landing_miss: f64,
    worst_miss: f64,
}

impl Setup<'_> {
    /// Fits the momentum, the interior times and as many arm bumps as `x0` holds past them, from `x0`; then lands.
    fn stage(
        &self,
        x0: DVector<f64>,
        options: &Options,
        stopper: &dyn Fn() -> bool,
        report: &mut dyn FnMut(usize, f64, &DVector<f64>),
    ) -> Stage {
        let (m, body, design, lift) = (self.m, self.body, &self.design, self.lift);
        let n = m.times.len();
        let mut steps = vec![JACOBIAN_STEP; 3];
        steps.resize(n + 1, TIME_STEP);
        steps.resize(x0.len(), ARM_STEP);
        // As many strength samples in every flight of the fit as in its first.
        let strength_count = fit_flight_times(&times_of(m, &x0)).len().div_ceil(STRENGTH_STRIDE);
        // The joints' curves, range excursions and grid states of the last times and action asked for: the
        // momentum's Jacobian columns and the trial steps that keep them reuse these instead of refitting and
        // re-evaluating the curves (each as costly as a flight); a change of the action alone keeps the curves.
        let last: RefCell<LastAsked> = RefCell::new(None);
        let residual = |x: &DVector<f64>| {
            let (times, amplitudes) = (times_of(m, x), amplitudes_of(m, x));
            let mut memo = last.borrow_mut();
            if memo.as_ref().is_none_or(|(t, a, _)| *t != times || *a != amplitudes) {
                let near = memo.as_ref().and_then(|(.., f)| f.as_ref()).map(|(motion, ..)| motion);
                let same_times = near.is_some() && memo.as_ref().is_some_and(|(t, ..)| *t == times);
                let curves = match near {
                    Some(near) if same_times => Some(near.clone()),
                    _ => retimed_near(m, body, &times, lift, Some(near.unwrap_or(&self.joints0))),
                };
                let fitted = curves.map(|motion| {
                    let motion = with_action(motion, &amplitudes);
                    let range: Vec<f64> = range_excursions(&motion).collect();
                    let grid = JointGrid::new(&motion, FIT_STEPS_PER_SECOND);
                    (motion, range, grid)
                });
                *memo = Some((times, amplitudes.clone(), fitted));
            }
            let (motion, range, grid) = memo.as_ref().and_then(|(.., f)| f.as_ref())?;
            let h = Vec3::new(x[0], x[1], x[2]);
            let flight = fly_on(body, grid, grid.takeoff(), h);
            let misses = weighted_misses(&flight_misses(motion, design, &flight));
            let strength = if amplitudes.is_empty() {
                Vec::new()
            } else {
                strength_excess(body, motion, grid, &flight, strength_count)
            };
            let size = misses.len() + range.len() + amplitudes.len() + strength.len();
            let effort = amplitudes.iter().map(|a| ARM_WEIGHT * a);
            Some(DVector::from_iterator(size, misses.iter().chain(range).copied().chain(effort).chain(strength)))
        };
        let fit = levenberg_marquardt(x0, &steps, residual, options.max_iterations, stopper, report);
        let times = times_of(m, &fit.x);
        let curves = retimed(m, body, &times, lift).expect("the fit keeps its times allowed");
        let joints = with_action(curves, &amplitudes_of(m, &fit.x));
        let h_fit = Vec3::new(fit.x[0], fit.x[1], fit.x[2]);
        let (momentum, landed, landing_iterations) = land(body, &joints, design, h_fit);
        // One grid of the landed motion for both its flight and its misses.
        let grid = JointGrid::new(&joints, STEPS_PER_SECOND);
        let flight = fly_on(body, &grid, grid.takeoff(), momentum);
        let misses = flight_misses(&joints, design, &flight);
        Stage {
            motion: free_motion(body, &joints, flight),
            objective: weighted_misses(&misses).norm_squared(),
            landing_miss: misses.last().expect("two keyframes or more").norm(),
            worst_miss: misses.iter().map(|m| m.norm()).fold(0.0, f64::max),
            fit,
            momentum,
            landed,
            landing_iterations,
        }
    }

    /// Whether the fit with an arm action is the better motion: it lands where the one without does, keeps the
    /// skill where that one does, asks no joint for more of its strength or range than that one (or than a human
    /// has), and misses the keyframes' orientations clearly less.
    fn arms_help(&self, plain: &Stage, armed: &Stage) -> bool {
        let judged = |s: &Stage| check_motion(self.body, self.m, &s.motion).map(|c| Judged::of(&c));
        let (Ok(before), Ok(after)) = (judged(plain), judged(armed)) else { return false };
        armed.fit.end == FitEnd::Stationary
            && armed.landed >= plain.landed
            && after.skill_kept >= before.skill_kept
            && after.strength <= before.strength.max(1.0)
            && after.range_excess <= before.range_excess
            && armed.objective < plain.objective * ARM_GAIN
    }
}

/// What the choice between two fits weighs of their physics checks.
struct Judged {
    skill_kept: bool,
    /// The largest joint moment as a share of its strength.
    strength: f64,
    /// The largest excursion past a joint's range (degrees).
    range_excess: f64,
}

impl Judged {
    fn of(c: &PhysicsCheck) -> Self {
        Self {
            skill_kept: c.verdict.skill_kept,
            strength: c.joint_moments.iter().map(|j| j.ratio).fold(0.0, f64::max),
            range_excess: c.joint_ranges.iter().map(|r| r.excess).fold(0.0, f64::max),
        }
    }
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
    let flight_time =
        if m.spec.keep_flight_time { m.flight_time() } else { landing_flight_time(body, m, &start, lift)? };
    let m = &scaled(m, flight_time);
    let Some(joints0) = retimed(m, body, &m.times, lift) else {
        let gap = m.times.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        let why = match Motion::interpolate(m, body) {
            Err(e) if !too_close(gap) => e.problem.to_string(),
            _ => {
                format!("its closest keyframes would be {gap:.3} s apart, under the {MIN_KEYFRAME_GAP} s a move allows")
            }
        };
        return Err(format!(
            "move '{}': its keyframes do not fit a flight of {:.3} s, the time from standing take-off to landing: {why}",
            printable(m.id()),
            m.flight_time()
        ));
    };
    let h0 = twisting_start(body, &joints0, &design, mean_momentum(body, &start));
    let n = m.times.len();
    let mut x0 = DVector::zeros(3 + n - 2);
    x0.as_mut_slice()[..3].copy_from_slice(h0.as_slice());
    x0.as_mut_slice()[3..].copy_from_slice(&m.times[1..n - 1]);
    let setup = Setup { m, body, design, lift, joints0 };
    let stopper = options.stopper(started + options.time_budget);
    let done = std::cell::Cell::new(0);
    let mut report = |iteration: usize, objective: f64, x: &DVector<f64>| {
        let Some(curves) = retimed(m, body, &times_of(m, x), lift) else { return };
        let state = MotionState::from_motion(&curves);
        let elapsed = (options.clock)() - started;
        progress(&Progress {
            iteration: done.get() + iteration,
            objective,
            max_violation: 0.0,
            elapsed,
            radius: 0.0,
            mu: 0.0,
            state: &state,
        });
    };
    let plain = setup.stage(x0.clone(), options, &*stopper, &mut report);
    let mut iterations = plain.fit.iterations + plain.landing_iterations;
    // Where a keyframe's orientation is missed by far, the arms may swing to tilt the body as an athlete does;
    // that fit starts where this one did, the action at rest (from this one's end it stays in this one's basin).
    let chosen = if plain.fit.end == FitEnd::Stationary && plain.worst_miss > ARM_TRY_DEGREES.to_radians() {
        done.set(iterations);
        let mut x = x0.as_slice().to_vec();
        x.resize(x.len() + ARM_BUMPS, 0.0);
        let armed = setup.stage(DVector::from_vec(x), options, &*stopper, &mut report);
        iterations += armed.fit.iterations + armed.landing_iterations;
        if setup.arms_help(&plain, &armed) {
            armed
        } else {
            plain
        }
    } else {
        plain
    };
    let status = match chosen.fit.end {
        FitEnd::Stopped if (options.cancel)() => Status::Cancelled,
        FitEnd::Stopped => Status::TimeLimit,
        FitEnd::IterationLimit => Status::IterationLimit,
        FitEnd::Stationary if chosen.landed => Status::Converged,
        FitEnd::Stationary => Status::Infeasible,
    };
    let arm_action = chosen.motion.arm_action.as_ref().map(|a| a.amplitudes.iter().map(|x| x.to_degrees()).collect());
    Ok(PhysicalOutcome {
        variables: chosen.fit.x.len(),
        motion: chosen.motion,
        momentum: chosen.momentum,
        status,
        iterations,
        seconds: (options.clock)() - started,
        objective: chosen.objective,
        landing_miss: chosen.landing_miss,
        arm_action,
        takeoff_height_before: start.com_path.s0.y,
        takeoff_height_after: start.com_path.s0.y + lift,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_strength_term_samples_as_many_instants_whatever_the_grid() {
        // Retimed keyframes change the grid's step count; the least-squares residual must keep its length.
        let count = 52;
        for steps in [2, 7, 200, 204, 205, 229] {
            let k: Vec<usize> = strength_samples(steps, count).collect();
            assert_eq!(k.len(), count, "{steps} steps");
            assert!(k.iter().all(|&k| k < steps) && k[0] == 0, "{k:?}");
            assert!(k.windows(2).all(|w| w[0] <= w[1] && w[1] - w[0] <= STRENGTH_STRIDE), "{k:?}");
        }
    }
}
