//! The physical model's fit as one constrained problem for the Gauss-Newton SQP ([`super::sqp`]): its residuals
//! (the keyframes' orientations missed, the technique's size, the joints' range and strength) as least squares,
//! and as linear inequalities, exact in the variables: the keyframes kept in order at least
//! [`MIN_KEYFRAME_GAP`] apart, and the technique's correction at every keyframe after take-off within its pose
//! bound, and the landing pose standing as high above its lowest point as designed, within
//! [`LANDING_RISE_BOUND`]. As constraints these hold wherever the fit ends; as penalties (before) they traded against the keyframes,
//! and a time the least-squares fit pushed against its gap froze every step that moved it further.
//!
//! The point: the take-off momentum (3), the interior keyframe times, then the technique's coefficients.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::least_squares::{Fit, FitEnd};
use super::sqp::{self, LinearRow, Model, Options, Progress, Status, Subproblem};
use crate::motion::technique::Technique;
use crate::motion::MIN_KEYFRAME_GAP;

/// A step's scale (radius 1 of the SQP's box) of a momentum component (kg m^2/s) ...
const MOMENTUM_SCALE: f64 = 20.0;
/// ... of a keyframe time (s) ...
const TIME_SCALE: f64 = 0.2;
/// ... and of a technique coefficient (rad).
const COEFFICIENT_SCALE: f64 = 0.5;
/// How far the technique may raise or lower the landing pose's centre of mass above its lowest point (m): the
/// physics check allows the landing 0.03 m off its surface.
pub const LANDING_RISE_BOUND: f64 = 0.02;
/// Central-difference step of the landing's rise by a coefficient (rad).
const RISE_STEP: f64 = 1e-6;
/// How much wider than [`MIN_KEYFRAME_GAP`] the keyframes' order rows keep every gap (s): more than the keyframe
/// times' difference step, so that a time's column can always be differenced on both sides.
pub const GAP_MARGIN: f64 = 1e-4;

/// A constraint at its bound where a fit ends: what holds the fit from coming nearer the keyframes (keyframes
/// counted from 1).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Held {
    /// The technique's correction at `keyframe` is at its bound (none, where the move locks that pose).
    Pose { keyframe: usize, bound: f64 },
    /// `keyframe` and the next are the least gap apart.
    Gap { keyframe: usize, seconds: f64 },
    /// The landing pose's centre of mass is as far above or below its designed height as allowed (m).
    LandingRise { bound: f64 },
}

/// Share of a bound at which a constraint counts as holding the fit (the rows themselves keep 2 % inside it).
pub const HELD_SHARE: f64 = 0.95;

/// Residual of a point (`None`: not allowed).
pub type Residual<'a> = &'a dyn Fn(&DVector<f64>) -> Option<DVector<f64>>;
/// Jacobian of the residual at a point, given the residual there (`None`: none at that point).
pub type Jacobian<'a> = &'a dyn Fn(&DVector<f64>, &DVector<f64>) -> Option<DMatrix<f64>>;
/// How much higher the centre of mass stands above the body's lowest point at the landing with a technique than as
/// designed (m).
pub type LandingRise<'a> = &'a dyn Fn(&Technique) -> f64;
/// Whether a residual reached after a step that lowered its square by the share `gain` is good enough to stop.
pub type Enough<'a> = &'a dyn Fn(&DVector<f64>, f64) -> bool;

/// The keyframe times at point `x`: the move's `times` with the interior ones from `x` (after the momentum).
pub fn times_of(times: &[f64], x: &DVector<f64>) -> Vec<f64> {
    let n = times.len();
    let mut out = times.to_vec();
    out[1..n - 1].copy_from_slice(&x.as_slice()[3..n + 1]);
    out
}

/// The technique's coefficients at point `x` (after the momentum and the interior keyframe times).
pub fn coefficients_of(times: &[f64], x: &DVector<f64>) -> Vec<f64> {
    x.as_slice()[times.len() + 1..].to_vec()
}

pub struct PhysicalProblem<'a> {
    pub residual: Residual<'a>,
    pub jacobian: Jacobian<'a>,
    pub enough: Enough<'a>,
    /// The move's keyframe times: the first and the last stay, the interior ones are the point's.
    pub times: &'a [f64],
    /// The technique (its coefficients are the point's; no axes: none).
    pub technique: Technique,
    /// The largest correction of any axis at a keyframe after take-off (rad) ...
    pub pose_bound: f64,
    /// ... but none at the keyframes the move locks (by keyframe, take-off included).
    pub locked: Vec<bool>,
    /// The landing pose's rise: held within [`LANDING_RISE_BOUND`], for the flight lasts until the landing pose
    /// as designed reaches its surface.
    pub landing_rise: LandingRise<'a>,
}

impl PhysicalProblem<'_> {
    /// Index of the first technique coefficient in a point.
    fn offset(&self) -> usize {
        self.times.len() + 1
    }

    /// The keyframe times and the technique at point `x`.
    fn at(&self, x: &DVector<f64>) -> (Vec<f64>, Technique) {
        let technique = Technique { coefficients: coefficients_of(self.times, x), ..self.technique.clone() };
        (times_of(self.times, x), technique)
    }

    /// The bound of every correction at keyframe `k` (rad).
    fn bound(&self, k: usize) -> f64 {
        if self.locked[k] {
            0.0
        } else {
            self.pose_bound
        }
    }

    /// The largest correction at a keyframe past its bound and the landing's rise past its own, each as a share of
    /// its bound (the pose bound for a locked keyframe; 0 within).
    fn violation(&self, x: &DVector<f64>) -> f64 {
        let (times, technique) = self.at(x);
        let past = |(k, &t): (usize, &f64)| (technique.largest(t) - self.bound(k)).max(0.0);
        let pose = times.iter().enumerate().skip(1).map(past).fold(0.0, f64::max) / self.pose_bound;
        if technique.axes.is_empty() {
            return pose;
        }
        let rise = ((self.landing_rise)(&technique).abs() - LANDING_RISE_BOUND).max(0.0) / LANDING_RISE_BOUND;
        pose.max(rise)
    }

    /// The constraints at their bounds at point `x` ([`Held`]).
    pub fn held(&self, x: &DVector<f64>) -> Vec<Held> {
        let (times, technique) = self.at(x);
        let mut out = Vec::new();
        for (k, w) in times.windows(2).enumerate() {
            if w[1] - w[0] <= MIN_KEYFRAME_GAP + 2.0 * GAP_MARGIN {
                out.push(Held::Gap { keyframe: k + 1, seconds: MIN_KEYFRAME_GAP });
            }
        }
        if technique.axes.is_empty() {
            return out;
        }
        for (k, &t) in times.iter().enumerate().skip(1) {
            if self.locked[k] || technique.largest(t) >= HELD_SHARE * self.pose_bound {
                out.push(Held::Pose { keyframe: k + 1, bound: self.bound(k).to_degrees() });
            }
        }
        if (self.landing_rise)(&technique).abs() >= HELD_SHARE * LANDING_RISE_BOUND {
            out.push(Held::LandingRise { bound: LANDING_RISE_BOUND });
        }
        out
    }

    /// The landing's rise bound as two rows, by the coefficients whose basis functions reach the landing.
    fn rise_rows(&self, technique: &Technique) -> [LinearRow; 2] {
        let rise = (self.landing_rise)(technique);
        let (offset, intervals) = (self.offset(), technique.intervals);
        let last: Vec<usize> = technique.basis(technique.flight_time).map(|(i, _)| i).collect();
        let mut entries = Vec::new();
        for a in 0..technique.axes.len() {
            for &i in &last {
                let c = a * intervals + i;
                let moved = |d: f64| {
                    let mut t = technique.clone();
                    t.coefficients[c] += d;
                    (self.landing_rise)(&t)
                };
                entries.push((offset + c, (moved(RISE_STEP) - moved(-RISE_STEP)) / (2.0 * RISE_STEP)));
            }
        }
        let negated = entries.iter().map(|&(c, v)| (c, -v)).collect();
        let bound = sqp::tightened(LANDING_RISE_BOUND);
        [LinearRow { entries, bound: bound - rise }, LinearRow { entries: negated, bound: bound + rise }]
    }

    /// The linear rows at point `x`: the keyframes' order and gaps, then each axis's pose bound at each keyframe
    /// after take-off (by its coefficients through the basis functions, and by the keyframe's time through the
    /// correction's rate).
    fn rows(&self, x: &DVector<f64>) -> Vec<LinearRow> {
        let (times, technique) = self.at(x);
        let n = times.len();
        let time_column = |k: usize| (1..n - 1).contains(&k).then(|| 3 + k - 1);
        let mut rows = Vec::new();
        // t_k + d_k + gap <= t_{k+1} + d_{k+1}.
        for k in 0..n - 1 {
            let entries = [(time_column(k), 1.0), (time_column(k + 1), -1.0)]
                .into_iter()
                .filter_map(|(c, v)| c.map(|c| (c, v)))
                .collect();
            let room = times[k + 1] - times[k] - MIN_KEYFRAME_GAP - GAP_MARGIN;
            rows.push(LinearRow { entries, bound: room.max(0.0) });
        }
        let (offset, intervals) = (self.offset(), technique.intervals);
        for (k, &t) in times.iter().enumerate().skip(1) {
            let basis: Vec<_> = technique.basis(t).collect();
            for (a, track) in technique.corrections(t).iter().enumerate() {
                let mut entries: Vec<(usize, f64)> =
                    basis.iter().map(|&(i, b)| (offset + a * intervals + i, b[0])).collect();
                entries.extend(time_column(k).map(|c| (c, track[1])));
                let negated = entries.iter().map(|&(c, v)| (c, -v)).collect();
                let bound = sqp::tightened(self.bound(k));
                rows.push(LinearRow { entries, bound: bound - track[0] });
                rows.push(LinearRow { entries: negated, bound: bound + track[0] });
            }
        }
        if !technique.axes.is_empty() {
            rows.extend(self.rise_rows(&technique));
        }
        rows
    }
}

impl Model for PhysicalProblem<'_> {
    type State = DVector<f64>;

    fn dimension(&self) -> usize {
        self.offset() + self.technique.coefficients.len()
    }

    fn evaluate(&self, x: &DVector<f64>) -> (f64, f64) {
        match (self.residual)(x) {
            Some(r) => (r.norm_squared(), self.violation(x)),
            None => (f64::INFINITY, f64::INFINITY),
        }
    }

    fn linearize(&self, x: &DVector<f64>, interrupt: &mut dyn FnMut() -> bool) -> Option<Subproblem> {
        let r = (self.residual)(x)?;
        let j = (self.jacobian)(x, &r)?;
        if interrupt() {
            return None;
        }
        let (hessian, gradient) = normal_equations(&j, &r);
        Some(Subproblem { hessian, gradient, linear: self.rows(x), cones: Vec::new() })
    }

    fn retract(&self, x: &DVector<f64>, d: &[f64]) -> DVector<f64> {
        x + DVector::from_column_slice(d)
    }

    fn step_scale(&self) -> Vec<f64> {
        let n = self.times.len();
        let mut scale = vec![MOMENTUM_SCALE; 3];
        scale.resize(n + 1, TIME_SCALE);
        scale.resize(self.dimension(), COEFFICIENT_SCALE);
        scale
    }

    fn good_enough(&self, x: &DVector<f64>, decrease: f64) -> bool {
        (self.residual)(x).is_some_and(|r| (self.enough)(&r, decrease))
    }
}

/// J^T J and J^T r, row by row over each row's nonzero entries: most rows are the technique's size (four basis
/// functions each) or strength rows of joints far from their strength (all zero), and the dense product spent
/// most of its time on zeros.
fn normal_equations(j: &DMatrix<f64>, r: &DVector<f64>) -> (DMatrix<f64>, DVector<f64>) {
    let n = j.ncols();
    let (mut jtj, mut jtr) = (DMatrix::zeros(n, n), DVector::zeros(n));
    let mut entries = Vec::with_capacity(n);
    for i in 0..j.nrows() {
        entries.clear();
        entries.extend((0..n).filter_map(|c| Some((c, j[(i, c)])).filter(|e| e.1 != 0.0)));
        for (a, &(ca, va)) in entries.iter().enumerate() {
            jtr[ca] += va * r[i];
            for &(cb, vb) in &entries[a..] {
                jtj[(ca, cb)] += va * vb;
            }
        }
    }
    // The upper triangle was summed; mirror it.
    for c in 0..n {
        for d in c + 1..n {
            jtj[(d, c)] = jtj[(c, d)];
        }
    }
    (jtj, jtr)
}

/// Solves `problem` from `x0` (allowed, within every row); `report` hears of every step (iteration, squared
/// residual, point).
pub fn solve(
    problem: &PhysicalProblem,
    x0: DVector<f64>,
    options: &Options,
    report: &mut dyn FnMut(usize, f64, &DVector<f64>),
) -> Fit {
    let out =
        sqp::solve(problem, x0, options, &mut |p: &Progress<DVector<f64>>| report(p.iteration, p.objective, p.state));
    let residual = (problem.residual)(&out.state).expect("the solver keeps to allowed points");
    let end = match out.status {
        Status::IterationLimit => FitEnd::IterationLimit,
        Status::TimeLimit | Status::Cancelled => FitEnd::Stopped,
        _ => FitEnd::Stationary,
    };
    Fit { x: out.state, residual, iterations: out.iterations, end }
}
