//! Fitting a curve's control points to keyframe quaternions (paper section 5.2, Fig. 7).
//!
//! The paper minimises the distance of q(t_i) to the keyframes over the curve's increments. With n keyframes and
//! n + 2 control points we can do better than a best fit: we add the two natural end conditions (zero angular
//! acceleration at the first and last keyframe) and solve the square system of 3(n + 2) equations by Newton's
//! method over the curve's own parameters (a perturbation of c_0 and the increments r_i), so the curve passes
//! through the keyframes to ~1e-12 rad.

use super::knots::Knots;
use super::quat_curve::QuatCurve;
use crate::math::{exp_rv, log_rv, rotation_angle_between, Quat, Vec3};
use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Dyn, LU};

/// Largest rotation (rad) allowed between consecutive keyframes of one joint: the curve takes the shorter way
/// between them, so steps near half a turn are ambiguous.
pub const MAX_KEYFRAME_STEP: f64 = 170.0 * std::f64::consts::PI / 180.0;
/// Stop when every residual is below this (rad, or rad for the scaled end conditions).
pub const FIT_TOLERANCE: f64 = 1e-12;
const MAX_NEWTON_STEPS: usize = 30;
/// Most iterations of a fit, Newton steps and steps with an earlier Jacobian (the chord method) together.
const MAX_FIT_ITERATIONS: usize = 100;
/// A step with an earlier Jacobian is kept while it shrinks the residual at least this much; otherwise a fresh
/// Jacobian is computed.
const CHORD_CONTRACTION: f64 = 0.5;
const JACOBIAN_STEP: f64 = 1e-7;
const MIN_STEP_SCALE: f64 = 1e-4;

#[derive(Clone, Debug, PartialEq)]
pub enum FitError {
    /// Keyframes `index` and `index + 1` are further apart than [`MAX_KEYFRAME_STEP`].
    StepTooLarge { index: usize, degrees: f64 },
    /// The times are fewer than two, not finite or not strictly increasing, or do not match the keyframes.
    BadTimes(TimesProblem),
    /// Newton's method did not reach the tolerance (largest residual left, rad).
    NoConvergence(f64),
}

/// What is wrong with a list of keyframe times (keyframes counted from 1).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TimesProblem {
    TooFew { count: usize },
    NotFinite { keyframe: usize },
    NotIncreasing { keyframe: usize, time: f64, previous_time: f64 },
    Mismatch { times: usize, rotations: usize },
}

impl std::fmt::Display for TimesProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TimesProblem::TooFew { count } => write!(f, "need at least 2 keyframes, got {count}"),
            TimesProblem::NotFinite { keyframe } => {
                write!(f, "keyframe {keyframe} has a time that is not a finite number")
            }
            TimesProblem::NotIncreasing { keyframe, time, previous_time } => write!(
                f,
                "keyframe times must increase: keyframe {keyframe} at {time} s is not after keyframe {} at \
                 {previous_time} s",
                keyframe - 1
            ),
            TimesProblem::Mismatch { times, rotations } => {
                write!(f, "{times} keyframe times for {rotations} rotations")
            }
        }
    }
}

impl std::fmt::Display for FitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            // Rounded up to 0.01 degree, so a step just past the limit never reads as the limit itself.
            FitError::StepTooLarge { index, degrees } => write!(
                f,
                "keyframes {} and {} are {:.2} degrees apart (at most {:.0}): add a keyframe between them",
                index + 1,
                index + 2,
                (degrees * 100.0).ceil() / 100.0,
                MAX_KEYFRAME_STEP.to_degrees()
            ),
            FitError::BadTimes(p) => write!(f, "{p}"),
            FitError::NoConvergence(r) => write!(f, "curve fit did not converge (residual {r:.2e} rad)"),
        }
    }
}

/// Checks keyframe times: at least two, finite, strictly increasing.
pub fn check_times(times: &[f64]) -> Result<(), TimesProblem> {
    if times.len() < 2 {
        return Err(TimesProblem::TooFew { count: times.len() });
    }
    if let Some(i) = times.iter().position(|t| !t.is_finite()) {
        return Err(TimesProblem::NotFinite { keyframe: i + 1 });
    }
    if let Some(i) = times.windows(2).position(|w| w[1] <= w[0]) {
        return Err(TimesProblem::NotIncreasing { keyframe: i + 2, time: times[i + 1], previous_time: times[i] });
    }
    Ok(())
}

/// Keyframes flipped onto one hemisphere after another (q and -q are the same rotation; the curve needs the
/// representatives that are close).
pub fn align_signs(keys: &[Quat<f64>]) -> Vec<Quat<f64>> {
    let mut out: Vec<Quat<f64>> = Vec::with_capacity(keys.len());
    for k in keys {
        let k = k.normalize();
        match out.last() {
            Some(prev) if prev.coords.dot(&k.coords) < 0.0 => out.push(-k),
            _ => out.push(k),
        }
    }
    out
}

/// The LU factors of the Jacobian a fit last computed. Refitting the same keys at nearby times iterates with them
/// (the chord method) and computes a fresh Jacobian only where they stop shrinking the residual: the Jacobian, by
/// central differences over every control point, is most of a fit's cost.
#[derive(Clone, Debug)]
pub struct FitJacobian(Arc<LU<f64, Dyn, Dyn>>);

impl FitJacobian {
    /// Whether both are the same factors: a refit that needed no fresh Jacobian hands back the one it was given.
    pub fn is(&self, other: &FitJacobian) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Fits a curve through the keyframe quaternions `keys` at `times`.
pub fn fit_curve(times: &[f64], keys: &[Quat<f64>]) -> Result<QuatCurve<f64>, FitError> {
    fit_curve_near(times, keys, None, None).map(|(curve, _)| curve)
}

/// [`fit_curve`], starting from `near` (a curve through the same keys at nearby times) and iterating with its
/// fit's `jacobian` where they have the same number of control points: refitting after a small retiming then
/// takes a few cheap steps instead of fresh Jacobians. The curve found is the same to the fit's tolerance; it
/// comes with the Jacobian last used (none where the start already fitted), for the next refit.
pub fn fit_curve_near(
    times: &[f64],
    keys: &[Quat<f64>],
    near: Option<&QuatCurve<f64>>,
    jacobian: Option<&FitJacobian>,
) -> Result<(QuatCurve<f64>, Option<FitJacobian>), FitError> {
    check_times(times).map_err(FitError::BadTimes)?;
    if keys.len() != times.len() {
        return Err(FitError::BadTimes(TimesProblem::Mismatch { times: times.len(), rotations: keys.len() }));
    }
    let keys = align_signs(keys);
    for (index, w) in keys.windows(2).enumerate() {
        let step = rotation_angle_between(&w[0], &w[1]);
        if step > MAX_KEYFRAME_STEP {
            return Err(FitError::StepTooLarge { index, degrees: step.to_degrees() });
        }
    }
    let knots = Knots::from_times(times);
    let n = keys.len();
    // Start: one control point per keyframe, plus phantom points mirroring the first and last step.
    let mut base = Vec::with_capacity(n + 2);
    base.push(keys[0] * exp_rv(&-log_rv(&(keys[0].conjugate() * keys[1]))));
    base.extend_from_slice(&keys);
    base.push(keys[n - 1] * exp_rv(&log_rv(&(keys[n - 2].conjugate() * keys[n - 1]))));
    // Unknowns: a perturbation of c_0, then the increments r_1 .. r_{n+1} (free rotation vectors, so no step of
    // the solution wraps around at half a turn).
    let dim = 3 * (n + 2);
    let mut x = DVector::<f64>::zeros(dim);
    let near = near.filter(|c| c.controls().len() == n + 2);
    match near {
        Some(c) => {
            x.fixed_rows_mut::<3>(0).copy_from(&log_rv(&(base[0].conjugate() * c.controls()[0])));
            for i in 1..n + 2 {
                x.fixed_rows_mut::<3>(3 * i).copy_from(&c.increments()[i - 1]);
            }
        }
        None => {
            for (i, w) in base.windows(2).enumerate() {
                x.fixed_rows_mut::<3>(3 * (i + 1)).copy_from(&log_rv(&(w[0].conjugate() * w[1])));
            }
        }
    }
    let curve_of = |x: &DVector<f64>| {
        let first = base[0] * exp_rv(&x.fixed_rows::<3>(0).into_owned());
        let incs: Vec<Vec3<f64>> = (1..n + 2).map(|i| x.fixed_rows::<3>(3 * i).into_owned()).collect();
        QuatCurve::from_increments(first, &incs)
    };
    let residual = |x: &DVector<f64>| residuals(&knots, times, &keys, &curve_of(x));
    let mut r = residual(&x);
    let mut factors = jacobian.filter(|j| j.0.lu_internal().nrows() == dim && near.is_some()).map(|j| j.0.clone());
    let mut newton_steps = 0;
    for _ in 0..MAX_FIT_ITERATIONS {
        if r.amax() < FIT_TOLERANCE {
            break;
        }
        if let Some(f) = &factors {
            if let Some(trial) = f.solve(&-&r).map(|step| &x + step) {
                let r_trial = residual(&trial);
                if r_trial.norm() < CHORD_CONTRACTION * r.norm() {
                    (x, r) = (trial, r_trial);
                    continue;
                }
            }
        }
        if newton_steps == MAX_NEWTON_STEPS {
            break;
        }
        newton_steps += 1;
        let mut jac = DMatrix::<f64>::zeros(dim, dim);
        for col in 0..dim {
            let mut xp = x.clone();
            xp[col] += JACOBIAN_STEP;
            let mut xm = x.clone();
            xm[col] -= JACOBIAN_STEP;
            jac.set_column(col, &((residual(&xp) - residual(&xm)) / (2.0 * JACOBIAN_STEP)));
        }
        let lu = Arc::new(jac.lu());
        let step = lu.solve(&-&r).ok_or(FitError::NoConvergence(r.amax()))?;
        factors = Some(lu);
        // Backtracking on the residual norm: full Newton steps can overshoot when keyframes are far apart.
        let mut scale = 1.0;
        loop {
            let trial = &x + &step * scale;
            let r_trial = residual(&trial);
            if r_trial.norm() < r.norm() || scale < MIN_STEP_SCALE {
                x = trial;
                r = r_trial;
                break;
            }
            scale *= 0.5;
        }
    }
    let left = r.amax();
    if left.is_nan() || left >= FIT_TOLERANCE * 1e3 {
        return Err(FitError::NoConvergence(left));
    }
    Ok((curve_of(&x), factors.map(FitJacobian)))
}

/// Keyframe misfits (rotation vectors, rad) followed by the end accelerations scaled by the squared end
/// intervals (rad).
fn residuals(knots: &Knots<f64>, times: &[f64], keys: &[Quat<f64>], curve: &QuatCurve<f64>) -> DVector<f64> {
    let n = keys.len();
    let mut out = DVector::zeros(3 * (n + 2));
    for (k, (&t, key)) in times.iter().zip(keys).enumerate() {
        let q = curve.eval_at(knots, t).q;
        out.fixed_rows_mut::<3>(3 * k).copy_from(&log_rv(&(key.conjugate() * q)));
    }
    let h0 = times[1] - times[0];
    let h1 = times[n - 1] - times[n - 2];
    let a0 = curve.eval_at(knots, times[0]).omega_dot * (h0 * h0);
    let a1 = curve.eval_at(knots, times[n - 1]).omega_dot * (h1 * h1);
    out.fixed_rows_mut::<3>(3 * n).copy_from(&a0);
    out.fixed_rows_mut::<3>(3 * n + 3).copy_from(&a1);
    out
}
