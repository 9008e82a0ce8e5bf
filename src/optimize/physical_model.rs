//! The physical model: the paper's idea of keyframe times as variables, with Newton's laws exact by construction
//! instead of an objective. The joints follow their keyframe curves, steered by a technique where they must be
//! ([`Technique`]); the root flies freely under its conserved angular momentum ([`super::free_flight`]).
//! Variables: the take-off angular momentum, the interior keyframe times and, in a second pass where the first
//! does not meet the keyframes, the technique's coefficients. Objective: the keyframes' root orientations missed,
//! squared (the landing weighted), with the technique's size, its accelerations and the joints' moments past their
//! strength ([`super::strength_terms`]); constraints: the keyframes' order and gaps, their poses within the
//! technique's bound and the landing pose's height ([`super::physical_problem`], solved by the SQP). Last,
//! Newton's method on the momentum lands the flight in the last keyframe's orientation where that is near enough;
//! the second pass's motion is kept where the physics check finds it better. The take-off is raised or lowered
//! until the take-off pose stands on its surface (the bed, or the platform), and the flight lasts until the landing
//! pose reaches its surface (the keyframe times scaled to fit), unless the move keeps its flight time.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::flight_derivatives::{flight_tangents, inertia_partials, root_angle_derivative};
use super::free_flight::{
    design_angles, flight_misses, flight_times_at, fly_on, free_motion, land, mean_momentum, twisting_start,
    weighted_misses, JointGrid, FIT_STEPS_PER_SECOND, LANDING_WEIGHT, STEPS_PER_SECOND,
};
use super::least_squares::{central_difference, Fit, FitEnd};
use super::physical_problem::{self, coefficients_of, times_of, Held, PhysicalProblem};
use super::sqp::{Options, Progress, Status};
use super::state::MotionState;
use super::strength_terms::{instant_residuals, strength_samples, Instant};
use crate::check::{check_motion, PhysicsCheck};
use crate::dynamics::{centre_of_mass, forward_pass, Gravity, Workspace};
use crate::limits::FLIGHT_TIME_RANGE;
use crate::math::{Quat, Vec3};
use crate::model::capacity::joint_capacity;
use crate::model::{Body, NSEG};
use crate::motion::angles::{joint_angles, range_reading, root_angles};
use crate::motion::contact::{lowest_point, surfaces};
use crate::motion::technique::Technique;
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

/// Difference step of a keyframe time (s): below the fit's margin on every gap
/// ([`physical_problem::GAP_MARGIN`]).
const TIME_STEP: f64 = 1e-5;
/// The technique's size in the fit: each axis's correction (rad) at this many instants a second, each weighted
/// by the root of its share of the flight (so that the squares sum to the integral of the squared correction over
/// the flight, rad^2 s) ...
const TECHNIQUE_SAMPLES_PER_SECOND: f64 = 20.0;
/// ... and by this against a keyframe's orientation missed (rad): small, so that the fit meets the keyframes first
/// and takes the smallest technique that does.
const TECHNIQUE_WEIGHT: f64 = 0.05;
/// The weight of each correction's acceleration (rad/s^2) at the same instants, against a keyframe's orientation
/// missed: the joint moments a technique asks for grow with how fast it moves the limbs, but the strength rows
/// hold those moments themselves, and at 0.03 the fit's keyframe misses on M4 and M7 (3.8 and 7.9 degrees) were
/// this term's price, not the poses' bound's (0.6 and 1.6 degrees at 0.003, every joint within its strength).
const ACCELERATION_WEIGHT: f64 = 0.003;
/// How far the technique may move a keyframe's pose, per axis (degrees): the keyframes stay the design, the
/// technique acts between them. A constraint of the fit ([`physical_problem`]).
pub const POSE_BOUND_DEG: f64 = 5.0;
/// A correction at a keyframe the move locks counts as none within this (degrees): the fit's own constraint
/// tolerance is a thousandth of that.
const LOCKED_TOLERANCE_DEG: f64 = 1e-3;
/// Runge-Kutta steps per second of the technique fit's flights: their keyframe misses differ from those at
/// [`STEPS_PER_SECOND`] by far less than the keyframes' tolerance, and the landing is flown at the full rate.
const TECHNIQUE_STEPS_PER_SECOND: f64 = 50.0;
/// A fit ends where a step lowers its squared residual by less than this share while every keyframe is already
/// met within half its tolerance (elsewhere at the SQP's own relative decrease, [`super::sqp::F_TOL`]) ...
const MET_DECREASE_TOLERANCE: f64 = 1e-2;
/// ... or where its squared residual is below this (rad^2): a technique whose size term is this small corrects by
/// about a degree's root mean square over the flight ([`TECHNIQUE_WEIGHT`]), and shrinking it further changes
/// nothing one sees.
const MET_RESIDUAL: f64 = 1e-6;
/// ... and without a technique where it is below this (rad^2): every keyframe met within 6e-5 degrees.
const EXACT_RESIDUAL: f64 = 1e-12;
/// A keyframe's root orientation counts as met within this (degrees) ...
pub const KEYFRAME_TOLERANCE_DEG: f64 = 3.0;
/// ... and the landing's within this.
pub const LANDING_TOLERANCE_DEG: f64 = 1.0;

/// The joints' curves at some keyframe times (stops on) and their range excursions.
type Retimed = Rc<(Motion<f64>, Vec<f64>)>;
/// The curves with a technique, on the fit's flight grid.
type Steered = Rc<(Motion<f64>, JointGrid)>;
/// The keyframe times last asked for and their curves (`None`: times not allowed).
type CurvesMemo = Option<(Vec<f64>, Option<Retimed>)>;
/// The keyframe times and technique coefficients last asked for and their steered motion.
type SteeredMemo = Option<(Vec<f64>, Vec<f64>, Option<Steered>)>;

/// A tolerance of the physical model a motion does not meet, with the amounts (degrees; keyframes counted from 1).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Unmet {
    /// An interior keyframe's root orientation is missed by `degrees` ([somersault, tilt, twist] apart), with the
    /// constraints at their bounds where the fit ended (none: no bound holds it, the flight these variables reach
    /// passes no nearer).
    Keyframe { keyframe: usize, degrees: f64, somersault: f64, tilt: f64, twist: f64, tolerance: f64, held: Vec<Held> },
    /// The landing's orientation is missed by `degrees`.
    Landing { degrees: f64, tolerance: f64 },
    /// The technique moves a keyframe's pose by `degrees` on one axis, more than `bound`.
    Pose { degrees: f64, bound: f64 },
    /// The flight asks `joint` for `share` of its strength (its axes combined) at `time` s, more than all of it.
    Strength { joint: &'static str, share: f64, time: f64 },
    /// The flight takes `joint`'s `axis` `degrees` past its range.
    Range { joint: &'static str, axis: &'static str, degrees: f64 },
}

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
    /// The technique the flight needs on top of the design; `None` where the design meets its keyframes as it is.
    pub technique: Option<Technique>,
    /// The tolerances the motion does not meet (none where it converged).
    pub unmet: Vec<Unmet>,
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

/// The technique on `axes` with these coefficients over a flight of `flight_time`.
fn technique_of(axes: &[(usize, usize)], flight_time: f64, coefficients: Vec<f64>) -> Technique {
    Technique { coefficients, ..Technique::zero(axes, flight_time) }
}

/// `curves` with `technique` added; as they are where the technique has no axes.
fn steered(mut curves: Motion<f64>, technique: &Technique) -> Motion<f64> {
    if !technique.axes.is_empty() {
        curves.technique = Some(Arc::new(technique.clone()));
    }
    curves
}

/// The instants at which the technique's size is taken, with each one's weight (the root of its share of the
/// flight, s^1/2, times [`TECHNIQUE_WEIGHT`]).
fn size_samples(flight_time: f64) -> Vec<(f64, f64)> {
    let n = (flight_time * TECHNIQUE_SAMPLES_PER_SECOND).ceil() as usize;
    let dt = flight_time / n as f64;
    (1..=n).map(|k| (dt * (k as f64 - 0.5), TECHNIQUE_WEIGHT * dt.sqrt())).collect()
}

/// The technique's residuals: its size and its accelerations ([`size_samples`]).
fn technique_residuals(technique: &Technique) -> Vec<f64> {
    let mut out = Vec::new();
    let accel = ACCELERATION_WEIGHT / TECHNIQUE_WEIGHT;
    for (t, w) in size_samples(technique.flight_time) {
        let c = technique.corrections(t);
        out.extend(c.iter().map(|x| w * x[0]));
        out.extend(c.iter().map(|x| accel * w * x[2]));
    }
    out
}

/// The technique's largest correction at a keyframe after take-off (rad).
fn pose_change(technique: &Technique, times: &[f64]) -> f64 {
    times[1..].iter().map(|&t| technique.largest(t)).fold(0.0, f64::max)
}

/// The technique's largest correction at a keyframe the move locks (rad; 0 where it locks none).
fn locked_change(technique: &Technique, times: &[f64], m: &Move) -> f64 {
    let locked = times.iter().zip(&m.spec.keyframes).filter(|(_, k)| k.locked);
    locked.map(|(&t, _)| technique.largest(t)).fold(0.0, f64::max)
}

/// The Jacobian of [`technique_residuals`] by the coefficients (linear in them).
fn technique_jacobian(technique: &Technique) -> Vec<Vec<(usize, f64)>> {
    let k = technique.intervals;
    let mut rows = Vec::new();
    let accel = ACCELERATION_WEIGHT / TECHNIQUE_WEIGHT;
    for (t, w) in size_samples(technique.flight_time) {
        let basis: Vec<_> = technique.basis(t).collect();
        rows.extend((0..technique.axes.len()).map(|a| basis.iter().map(|&(i, b)| (a * k + i, w * b[0])).collect()));
        rows.extend(
            (0..technique.axes.len()).map(|a| basis.iter().map(|&(i, b)| (a * k + i, accel * w * b[2])).collect()),
        );
    }
    rows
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
    /// The free flight of the joints' motion at the fitted times and technique, with `momentum`.
    motion: Motion<f64>,
    /// The weighted squared root-orientation misses (rad^2), the landing's and the largest (rad).
    objective: f64,
    landing_miss: f64,
    /// Every keyframe's orientation missed after take-off (rad, [somersault, tilt, twist]; the landing last).
    misses: Vec<Vec3<f64>>,
    technique: Option<Technique>,
    /// The technique's largest correction at a keyframe after take-off (rad).
    pose_change: f64,
    /// ... and at a keyframe the move locks (rad).
    locked_change: f64,
    /// The fit's constraints at their bounds where it ended.
    held: Vec<Held>,
}

impl Setup<'_> {
    /// Fits the momentum, the interior times and the technique on `axes` (none: the design's joints as they are),
    /// from `x0` (momentum, interior times, then the technique's coefficients, if any); then lands.
    fn stage(
        &self,
        x0: DVector<f64>,
        axes: &[(usize, usize)],
        options: &Options,
        deadline: f64,
        report: &mut dyn FnMut(usize, f64, &DVector<f64>),
    ) -> Stage {
        let (m, body, design, lift) = (self.m, self.body, &self.design, self.lift);
        let flight_time = m.flight_time();
        let n = m.times.len();
        // As many strength samples in every flight of the fit as in its first.
        let strength_count = flight_times_at(&times_of(&m.times, &x0), TECHNIQUE_STEPS_PER_SECOND).len();
        // The curves (and range excursions) of the last times asked for, and the steered motion and its grid of
        // the last times and technique: the momentum's columns and the trial steps that keep them reuse these
        // instead of refitting the curves and re-evaluating the joints (each as costly as a flight).
        let curves_memo: RefCell<CurvesMemo> = RefCell::new(None);
        let steered_memo: RefCell<SteeredMemo> = RefCell::new(None);
        let curves_at = |times: &[f64]| -> Option<Retimed> {
            let mut memo = curves_memo.borrow_mut();
            if memo.as_ref().is_none_or(|(t, _)| t != times) {
                let near = memo.as_ref().and_then(|(_, f)| f.as_ref()).map(|f| &f.0).unwrap_or(&self.joints0);
                // The technique's fit leaves the curves' overshoots to the stops: no range residuals there.
                let fitted = retimed_near(m, body, times, lift, Some(near)).map(|c| {
                    let range: Vec<f64> = if axes.is_empty() { range_excursions(&c).collect() } else { Vec::new() };
                    Rc::new((c, range))
                });
                *memo = Some((times.to_vec(), fitted));
            }
            memo.as_ref().and_then(|(_, f)| f.clone())
        };
        let steered_at = |times: &[f64], coefficients: &[f64]| -> Option<(Steered, Retimed)> {
            let retimed = curves_at(times)?;
            let mut memo = steered_memo.borrow_mut();
            if memo.as_ref().is_none_or(|(t, c, _)| t != times || c != coefficients) {
                let technique = technique_of(axes, flight_time, coefficients.to_vec());
                let motion = steered(retimed.0.clone(), &technique);
                let rate = if axes.is_empty() { FIT_STEPS_PER_SECOND } else { TECHNIQUE_STEPS_PER_SECOND };
                let grid = JointGrid::new(body, &motion, rate);
                *memo = Some((times.to_vec(), coefficients.to_vec(), Some(Rc::new((motion, grid)))));
            }
            memo.as_ref().and_then(|(.., f)| f.clone()).map(|s| (s, retimed))
        };
        let residual = |x: &DVector<f64>| {
            let (times, coefficients) = (times_of(&m.times, x), coefficients_of(&m.times, x));
            let (steered, retimed) = steered_at(&times, &coefficients)?;
            let ((motion, grid), range) = (&*steered, &retimed.1);
            let flight = fly_on(grid, grid.takeoff(), Vec3::new(x[0], x[1], x[2]));
            let misses = weighted_misses(&flight_misses(motion, design, &flight));
            let technique = technique_of(axes, flight_time, coefficients);
            let mut steering = Vec::new();
            if !axes.is_empty() {
                steering = technique_residuals(&technique);
                for g in strength_samples(grid.times.len(), strength_count) {
                    let (t, q) = (grid.times[g], flight.orientations[g]);
                    let i = Instant { t, motion, technique: &technique, q, h: flight.momentum };
                    steering.extend(instant_residuals(body, &i, false).0);
                }
            }
            let size = misses.len() + range.len() + steering.len();
            Some(DVector::from_iterator(size, misses.iter().chain(range).chain(&steering).copied()))
        };
        let jacobian = |x: &DVector<f64>, res: &DVector<f64>| {
            let (times, coefficients) = (times_of(&m.times, x), coefficients_of(&m.times, x));
            let (steered, retimed) = steered_at(&times, &coefficients)?;
            let ((motion, grid), range) = (&*steered, &retimed.1);
            let technique = technique_of(axes, flight_time, coefficients);
            let h = Vec3::new(x[0], x[1], x[2]);
            let mut jac = DMatrix::zeros(res.len(), x.len());
            // The keyframes' rows by the momentum and the technique: exact, through the flight's tangents.
            let at: Vec<usize> = motion.times[1..]
                .iter()
                .map(|t| grid.times.iter().position(|g| g == t).expect("every keyframe time is on the grid"))
                .collect();
            let samples: Vec<usize> =
                if axes.is_empty() { Vec::new() } else { strength_samples(grid.times.len(), strength_count).collect() };
            let mut wanted: Vec<usize> = at.iter().chain(&samples).copied().collect();
            wanted.sort_unstable();
            wanted.dedup();
            // No technique: no partials, and the tangents carry the momentum alone.
            let partials = if axes.is_empty() { Vec::new() } else { inertia_partials(body, motion, &technique, grid) };
            let all_tangents = flight_tangents(grid, &partials, &technique, grid.takeoff(), h, &wanted);
            let tangent_at = |g: usize| &all_tangents[wanted.binary_search(&g).expect("asked for")];
            let tangents: Vec<&Vec<Quat<f64>>> = at.iter().map(|&g| tangent_at(g)).collect();
            let flight = fly_on(grid, grid.takeoff(), h);
            let mut angles = root_angles(&flight.orientations[0], design[0]);
            let mut next = 0;
            for (k, q) in flight.orientations.iter().enumerate().skip(1) {
                angles = root_angles(q, angles);
                if next < at.len() && at[next] == k {
                    let weight = if next + 1 == at.len() { LANDING_WEIGHT } else { 1.0 };
                    for (v, dq) in tangents[next].iter().enumerate() {
                        let col = if v < 3 { v } else { n + 1 + (v - 3) };
                        let d = root_angle_derivative(q, dq, angles);
                        for i in 0..3 {
                            jac[(3 * next + i, col)] = weight * d[i];
                        }
                    }
                    next += 1;
                }
            }
            // The technique's own rows (its size and accelerations) by its coefficients.
            let offset = 3 * at.len() + range.len();
            if !axes.is_empty() {
                let own = technique_jacobian(&technique);
                let strength_offset = offset + own.len();
                for (r, row) in own.into_iter().enumerate() {
                    for (v, d) in row {
                        jac[(offset + r, n + 1 + v)] = d;
                    }
                }
                // The strength rows: by the sample's root rotation (through the flight's tangent), the momentum
                // and the technique's tracks there (through the basis functions).
                let k = technique.intervals;
                for (s_i, &g) in samples.iter().enumerate() {
                    let q = flight.orientations[g];
                    let i = Instant { t: grid.times[g], motion, technique: &technique, q, h };
                    let Some(rows) = instant_residuals(body, &i, true).1 else { continue };
                    let tangent = tangent_at(g);
                    let basis: Vec<_> = technique.basis(i.t).collect();
                    for (j, row) in rows.iter().enumerate() {
                        if row.iter().all(|&d| d == 0.0) {
                            continue;
                        }
                        let r = strength_offset + s_i * (NSEG - 1) + j;
                        for (v, dq) in tangent.iter().enumerate() {
                            let turn = (q.conjugate() * dq).imag() * 2.0;
                            let mut d = row[0] * turn.x + row[1] * turn.y + row[2] * turn.z;
                            if v < 3 {
                                d += row[3 + v];
                            }
                            let col = if v < 3 { v } else { n + 1 + (v - 3) };
                            jac[(r, col)] += d;
                        }
                        for a in 0..axes.len() {
                            for &(bi, b) in &basis {
                                let d: f64 = (0..3).map(|kk| row[6 + 3 * a + kk] * b[kk]).sum();
                                jac[(r, n + 1 + a * k + bi)] += d;
                            }
                        }
                    }
                }
            }
            // The keyframe times move the curves' fits: central differences.
            for c in 3..n + 1 {
                // A time pinned between two least gaps (a move written so) cannot move: no column.
                if let Some(column) = central_difference(&residual, x, c, TIME_STEP) {
                    jac.set_column(c, &column);
                }
            }
            Some(jac)
        };
        // A technique's last steps shrink it by little once the keyframes are met: the fit ends sooner there.
        // Where every keyframe is met well within its tolerance, a step that gains little ends it too.
        let met = |r: &DVector<f64>| {
            let k = n - 1;
            let miss = |i: usize| Vec3::new(r[3 * i], r[3 * i + 1], r[3 * i + 2]).norm();
            (0..k - 1).all(|i| miss(i) <= 0.5 * KEYFRAME_TOLERANCE_DEG.to_radians())
                && miss(k - 1) <= 0.5 * LANDING_WEIGHT * LANDING_TOLERANCE_DEG.to_radians()
        };
        // The landing pose's centre of mass above its lowest point, with a technique against as designed.
        let standing = |motion: &Motion<f64>| {
            let (lowest, com) = heights(body, motion, flight_time);
            com - lowest
        };
        let designed = standing(&self.joints0);
        let landing_rise = |technique: &Technique| standing(&steered(self.joints0.clone(), technique)) - designed;
        // Once the keyframes are met, a fit that gains little ends; so does one whose misses are exact to rounding
        // (no technique) or whose technique is too small to see.
        let enough = |r: &DVector<f64>, gain: f64| {
            let floor = if axes.is_empty() { EXACT_RESIDUAL } else { MET_RESIDUAL };
            met(r) && (gain < MET_DECREASE_TOLERANCE || r.norm_squared() < floor)
        };
        let problem = PhysicalProblem {
            residual: &residual,
            jacobian: &jacobian,
            enough: &enough,
            times: &m.times,
            technique: technique_of(axes, flight_time, coefficients_of(&m.times, &x0)),
            pose_bound: POSE_BOUND_DEG.to_radians(),
            locked: m.spec.keyframes.iter().map(|k| k.locked).collect(),
            landing_rise: &landing_rise,
        };
        let budget = Options { time_budget: deadline - (options.clock)(), ..options.clone() };
        let fit = physical_problem::solve(&problem, x0, &budget, report);
        let held = problem.held(&fit.x);
        let times = times_of(&m.times, &fit.x);
        let curves = retimed(m, body, &times, lift).expect("the fit keeps its times allowed");
        let technique = technique_of(axes, flight_time, coefficients_of(&m.times, &fit.x));
        let joints = steered(curves, &technique);
        let h_fit = Vec3::new(fit.x[0], fit.x[1], fit.x[2]);
        let (momentum, landed, landing_iterations) = land(body, &joints, design, h_fit);
        // One grid of the landed motion for both its flight and its misses.
        let grid = JointGrid::new(body, &joints, STEPS_PER_SECOND);
        let flight = fly_on(&grid, grid.takeoff(), momentum);
        let misses = flight_misses(&joints, design, &flight);
        Stage {
            motion: free_motion(body, &joints, flight),
            objective: weighted_misses(&misses).norm_squared(),
            landing_miss: misses.last().expect("two keyframes or more").norm(),
            misses,
            fit,
            momentum,
            landed,
            landing_iterations,
            pose_change: pose_change(&technique, &joints.times),
            locked_change: locked_change(&technique, &joints.times, m),
            held,
            technique: (!axes.is_empty()).then_some(technique),
        }
    }

    /// Whether the fit with a technique is the better motion: it lands where the one without does, keeps the
    /// skill where that one does, asks no joint for more of its strength or range than that one (or than a human
    /// has), and misses the keyframes' orientations less.
    fn technique_helps(&self, plain: &Stage, steered: &Stage) -> bool {
        let judged = |s: &Stage| check_motion(self.body, self.m, &s.motion).map(|c| Judged::of(&c));
        let (Ok(before), Ok(after)) = (judged(plain), judged(steered)) else { return false };
        steered.fit.end != FitEnd::Stopped
            && steered.landed >= plain.landed
            && after.skill_kept >= before.skill_kept
            && after.strength <= before.strength.max(1.0)
            && after.range_excess <= before.range_excess.max(RANGE_SLACK_DEG)
            && steered.objective < plain.objective
    }

    /// Whether a fit meets every keyframe's orientation within [`KEYFRAME_TOLERANCE_DEG`], lands within
    /// [`LANDING_TOLERANCE_DEG`] and keeps every keyframe's pose within [`POSE_BOUND_DEG`].
    fn meets(s: &Stage) -> bool {
        s.landed && Self::unmet(s).is_empty()
    }

    /// The tolerances a fit does not meet: the worst interior keyframe, the landing, the poses.
    fn unmet(s: &Stage) -> Vec<Unmet> {
        let mut out = Vec::new();
        let n = s.misses.len();
        let worst = (0..n - 1).max_by(|&a, &b| s.misses[a].norm().total_cmp(&s.misses[b].norm()));
        if let Some(k) = worst.filter(|&k| s.misses[k].norm().to_degrees() > KEYFRAME_TOLERANCE_DEG) {
            let d = s.misses[k].map(f64::to_degrees);
            // misses[k] is keyframe k + 1 counted from 0, so k + 2 counted from 1.
            out.push(Unmet::Keyframe {
                keyframe: k + 2,
                degrees: d.norm(),
                somersault: d[0],
                tilt: d[1],
                twist: d[2],
                tolerance: KEYFRAME_TOLERANCE_DEG,
                held: s.held.clone(),
            });
        }
        if s.landing_miss.to_degrees() > LANDING_TOLERANCE_DEG {
            out.push(Unmet::Landing { degrees: s.landing_miss.to_degrees(), tolerance: LANDING_TOLERANCE_DEG });
        }
        if s.pose_change.to_degrees() > POSE_BOUND_DEG {
            out.push(Unmet::Pose { degrees: s.pose_change.to_degrees(), bound: POSE_BOUND_DEG });
        } else if s.locked_change.to_degrees() > LOCKED_TOLERANCE_DEG {
            out.push(Unmet::Pose { degrees: s.locked_change.to_degrees(), bound: 0.0 });
        }
        out
    }
}

/// What a flight asks of the body past what a human has, as the physics check judges it: the joint furthest past
/// its strength and the joint axis furthest past its range.
fn beyond_the_body(c: &PhysicsCheck) -> Vec<Unmet> {
    let mut out = Vec::new();
    let j = &c.hardest_joint;
    if j.ratio > 1.0 {
        out.push(Unmet::Strength { joint: j.joint, share: j.ratio, time: j.time });
    }
    let furthest = c.joint_ranges.iter().filter(|r| r.excess > 0.0).max_by(|a, b| a.excess.total_cmp(&b.excess));
    if let Some(r) = furthest {
        out.push(Unmet::Range { joint: r.joint, axis: r.axis, degrees: r.excess });
    }
    out
}

/// Excursion past a joint's range (degrees) a technique may have although the design has none: the check's own
/// allowance for reading an angle.
const RANGE_SLACK_DEG: f64 = 1.0;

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
    let deadline = started + options.time_budget;
    let done = std::cell::Cell::new(0);
    let mut report = |iteration: usize, objective: f64, x: &DVector<f64>| {
        let Some(curves) = retimed(m, body, &times_of(&m.times, x), lift) else { return };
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
    let plain = setup.stage(x0.clone(), &[], options, deadline, &mut report);
    let mut iterations = plain.fit.iterations + plain.landing_iterations;
    // Where the design's joints do not meet the keyframes, the athlete steers: the technique fit starts where this
    // one ended, with no correction.
    let chosen = if plain.fit.end != FitEnd::Stopped && !Setup::meets(&plain) {
        done.set(iterations);
        let mut x = plain.fit.x.as_slice().to_vec();
        x[..3].copy_from_slice(plain.momentum.as_slice());
        let axes = m.spec.technique_axes();
        x.resize(x.len() + Technique::zero(&axes, m.flight_time()).coefficients.len(), 0.0);
        let steered = setup.stage(DVector::from_vec(x), &axes, options, deadline, &mut report);
        iterations += steered.fit.iterations + steered.landing_iterations;
        if setup.technique_helps(&plain, &steered) {
            steered
        } else {
            plain
        }
    } else {
        plain
    };
    let mut unmet = Setup::unmet(&chosen);
    unmet.extend(beyond_the_body(&check_motion(body, m, &chosen.motion)?));
    let status = match chosen.fit.end {
        FitEnd::Stopped if (options.cancel)() => Status::Cancelled,
        FitEnd::Stopped => Status::TimeLimit,
        _ if chosen.landed && unmet.is_empty() => Status::Converged,
        FitEnd::IterationLimit => Status::IterationLimit,
        FitEnd::Stationary => Status::Infeasible,
    };
    Ok(PhysicalOutcome {
        variables: chosen.fit.x.len(),
        motion: chosen.motion,
        momentum: chosen.momentum,
        status,
        iterations,
        seconds: (options.clock)() - started,
        objective: chosen.objective,
        landing_miss: chosen.landing_miss,
        unmet,
        technique: chosen.technique,
        takeoff_height_before: start.com_path.s0.y,
        takeoff_height_after: start.com_path.s0.y + lift,
    })
}
