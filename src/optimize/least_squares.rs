//! Levenberg-Marquardt for small nonlinear least-squares problems whose residual is a black box (a simulated
//! flight): its Jacobian exact or by central differences, diagonal damping (Marquardt's scaling), trial points outside the
//! feasible set refused by the residual itself.

use nalgebra::{DMatrix, DVector};

/// A step that lowers the squared residual by less than this share ends the fit (on M7's flight the last seven
/// steps at a tighter 1e-10 gained 1e-6 together and moved no keyframe by a visible amount) ...
pub const DECREASE_TOLERANCE: f64 = 1e-7;
/// ... as does a step shorter than this share of the variables' norm.
pub const STEP_TOLERANCE: f64 = 1e-10;
/// Damping past which no step is tried any more: the fit is stationary.
const MAX_DAMPING: f64 = 1e12;

/// How a fit ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitEnd {
    /// A step met [`DECREASE_TOLERANCE`] or [`STEP_TOLERANCE`], or no damped step lowers the residual.
    Stationary,
    IterationLimit,
    /// `stop` asked to end (a deadline or a cancel).
    Stopped,
}

#[derive(Clone, Debug)]
pub struct Fit {
    pub x: DVector<f64>,
    pub residual: DVector<f64>,
    pub iterations: usize,
    pub end: FitEnd,
}

/// Minimises |r(x)|^2 from `x0` with a central-difference Jacobian. `r` returns `None` where x is not allowed
/// (such trial steps are refused); `x0` must be allowed. `steps[i]` is the difference step of variable i.
/// `after_step` hears of every accepted step (iteration, squared residual, x); `stop` is asked before each
/// iteration.
pub fn levenberg_marquardt(
    x0: DVector<f64>,
    steps: &[f64],
    r: impl Fn(&DVector<f64>) -> Option<DVector<f64>>,
    max_iterations: usize,
    stop: &dyn Fn() -> bool,
    after_step: &mut dyn FnMut(usize, f64, &DVector<f64>),
) -> Fit {
    let jac = |x: &DVector<f64>, res: &DVector<f64>| {
        let mut jac = DMatrix::zeros(res.len(), x.len());
        for c in 0..x.len() {
            jac.set_column(c, &central_difference(&r, x, c, steps[c])?);
        }
        Some(jac)
    };
    levenberg_marquardt_with(x0, &r, jac, &|_, gain| gain < DECREASE_TOLERANCE, max_iterations, stop, after_step)
}

/// The derivative of `r` by variable `c` at `x`, by central differences of step `step`; one-sided (backward or
/// forward) against a bound, where `r` refuses one side; `None` where it refuses both.
pub fn central_difference(
    r: &impl Fn(&DVector<f64>) -> Option<DVector<f64>>,
    x: &DVector<f64>,
    c: usize,
    step: f64,
) -> Option<DVector<f64>> {
    let at = |d: f64| {
        let mut xp = x.clone();
        xp[c] += d;
        r(&xp)
    };
    match (at(step), at(-step)) {
        (Some(p), Some(m)) => Some((p - m) / (2.0 * step)),
        (Some(p), None) => Some((p - r(x)?) / step),
        (None, Some(m)) => Some((r(x)? - m) / step),
        (None, None) => None,
    }
}

/// [`levenberg_marquardt`] with the Jacobian from `jac(x, r(x))` (`None`: none at x, the fit ends stationary),
/// ending where `enough(r, gain)` says so after a step to a point of residual `r` that lowered the squared
/// residual by the share `gain`.
pub fn levenberg_marquardt_with(
    x0: DVector<f64>,
    r: &impl Fn(&DVector<f64>) -> Option<DVector<f64>>,
    jac: impl Fn(&DVector<f64>, &DVector<f64>) -> Option<DMatrix<f64>>,
    enough: &dyn Fn(&DVector<f64>, f64) -> bool,
    max_iterations: usize,
    stop: &dyn Fn() -> bool,
    after_step: &mut dyn FnMut(usize, f64, &DVector<f64>),
) -> Fit {
    let mut x = x0;
    let mut res = r(&x).expect("the starting point is allowed");
    let mut lambda = 1e-3;
    let n = x.len();
    for it in 0..max_iterations {
        if stop() {
            return Fit { x, residual: res, iterations: it, end: FitEnd::Stopped };
        }
        let Some(jac) = jac(&x, &res) else { return Fit { x, residual: res, iterations: it, end: FitEnd::Stationary } };
        let jtj = jac.tr_mul(&jac);
        let g = jac.tr_mul(&res);
        loop {
            let mut a = jtj.clone();
            for d in 0..n {
                a[(d, d)] += lambda * jtj[(d, d)].max(1e-12);
            }
            let step = a.lu().solve(&-&g);
            let trial = step.as_ref().map(|s| &x + s);
            match trial.as_ref().and_then(|t| r(t).map(|rt| (t, rt))) {
                Some((t, rt)) if rt.norm_squared() < res.norm_squared() => {
                    let gain = 1.0 - rt.norm_squared() / res.norm_squared();
                    let step_norm = (t - &x).norm();
                    x = t.clone();
                    res = rt;
                    after_step(it + 1, res.norm_squared(), &x);
                    lambda = (lambda / 3.0).max(1e-12);
                    if enough(&res, gain) || step_norm < STEP_TOLERANCE * (1.0 + x.norm()) {
                        return Fit { x, residual: res, iterations: it + 1, end: FitEnd::Stationary };
                    }
                    break;
                }
                _ => {
                    lambda *= 4.0;
                    if lambda > MAX_DAMPING {
                        return Fit { x, residual: res, iterations: it + 1, end: FitEnd::Stationary };
                    }
                }
            }
        }
    }
    Fit { x, residual: res, iterations: max_iterations, end: FitEnd::IterationLimit }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rosenbrock_is_fitted_and_a_bound_is_respected() {
        // Rosenbrock as least squares, r = (10 (y - x^2), 1 - x): minimum (1, 1).
        let r = |v: &DVector<f64>| Some(DVector::from_vec(vec![10.0 * (v[1] - v[0] * v[0]), 1.0 - v[0]]));
        let fit = levenberg_marquardt(
            DVector::from_vec(vec![-1.2, 1.0]),
            &[1e-7, 1e-7],
            r,
            200,
            &|| false,
            &mut |_, _, _| {},
        );
        assert_eq!(fit.end, FitEnd::Stationary);
        assert!((fit.x[0] - 1.0).abs() < 1e-6 && (fit.x[1] - 1.0).abs() < 1e-6, "{}", fit.x);
        // With x <= 0.5 allowed only, the fit stops on the bound's side of the valley.
        let bounded = |v: &DVector<f64>| if v[0] <= 0.5 { r(v) } else { None };
        let fit = levenberg_marquardt(
            DVector::from_vec(vec![-1.2, 1.0]),
            &[1e-7, 1e-7],
            bounded,
            200,
            &|| false,
            &mut |_, _, _| {},
        );
        assert!(fit.x[0] <= 0.5 && fit.x[0] > 0.3, "{}", fit.x);
    }
}
