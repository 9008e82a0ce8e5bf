//! The optimiser's state of a motion and the layout of its step variables.
//!
//! Steps are local: a joint's control point moves as c_i <- c_i exp(delta_i) (3 variables, rad), and the increments
//! next to it follow on the branch nearest their old value, so a step acts on four curve pieces only (the locality
//! that makes the Jacobian sparse). The first control point of each curve stays put (Kim-Kim-Shin's q_0, as the
//! paper counts). The centre-of-mass path takes additive offsets of its take-off position, velocity and
//! acceleration (9 variables), and the interior keyframe times additive offsets (s).

use crate::curve::QuatCurve;
use crate::math::{exp_rv, log_rv_near, Quat, Vec3};
use crate::model::NSEG;
use crate::motion::{ComPath, Motion};

/// A motion as the optimiser holds it: every curve's control points and increments, the path, the times.
#[derive(Clone, Debug)]
pub struct MotionState {
    pub controls: [Vec<Quat<f64>>; NSEG],
    /// r_1 .. r_{N-1} of each curve.
    pub increments: [Vec<Vec3<f64>>; NSEG],
    pub path: ComPath<f64>,
    pub times: Vec<f64>,
}

impl MotionState {
    pub fn from_motion(m: &Motion<f64>) -> Self {
        Self {
            controls: std::array::from_fn(|j| m.curves[j].controls().to_vec()),
            increments: std::array::from_fn(|j| m.curves[j].increments().to_vec()),
            path: m.com_path,
            times: m.times.clone(),
        }
    }

    pub fn motion(&self) -> Motion<f64> {
        let curves = std::array::from_fn(|j| QuatCurve::from_parts(self.controls[j].clone(), &self.increments[j]));
        Motion::new(self.times.clone(), curves, self.path)
    }
}

/// Where each step variable lives in the step vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub keyframes: usize,
    /// Whether the interior keyframe times are variables (the paper's model) or fixed (the classic model).
    pub free_times: bool,
}

impl Layout {
    /// Control points per curve that move: c_1 .. c_{n+1}.
    fn moving_controls(&self) -> usize {
        self.keyframes + 1
    }

    /// First of the three variables of control point `i` of `joint`; `None` for the fixed first control point.
    pub fn control(&self, joint: usize, i: usize) -> Option<usize> {
        (i >= 1).then(|| 3 * (joint * self.moving_controls() + i - 1))
    }

    /// First of the nine centre-of-mass path variables (position, velocity, acceleration offsets).
    pub fn path(&self) -> usize {
        3 * NSEG * self.moving_controls()
    }

    /// The variable of keyframe time k, if it moves (interior keyframes of the paper's model).
    pub fn time(&self, k: usize) -> Option<usize> {
        (self.free_times && k >= 1 && k + 1 < self.keyframes).then(|| self.path() + 9 + k - 1)
    }

    pub fn len(&self) -> usize {
        self.path() + 9 + if self.free_times { self.keyframes - 2 } else { 0 }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Unit box step per variable: 1 rad for control points, 1 m, 1 m/s and 1 m/s^2 for the path offsets,
    /// 0.1 s for keyframe times.
    pub fn step_scale(&self) -> Vec<f64> {
        let mut s = vec![1.0; self.len()];
        for k in 0..self.keyframes {
            if let Some(i) = self.time(k) {
                s[i] = 0.1;
            }
        }
        s
    }

    /// The state reached from `s` by the step `d`.
    pub fn retract(&self, s: &MotionState, d: &[f64]) -> MotionState {
        let v3 = |k: usize| Vec3::new(d[k], d[k + 1], d[k + 2]);
        let mut out = s.clone();
        for j in 0..NSEG {
            let delta = |i: usize| self.control(j, i).map_or(Vec3::zeros(), v3);
            for (i, c) in out.controls[j].iter_mut().enumerate() {
                *c = (*c * exp_rv(&delta(i))).normalize();
            }
            for (k, r) in out.increments[j].iter_mut().enumerate() {
                // Increment r_{k+1} sits between control points k and k+1.
                let moved = exp_rv(&-delta(k)) * exp_rv(r) * exp_rv(&delta(k + 1));
                *r = log_rv_near(&moved, r);
            }
        }
        let p = self.path();
        out.path.s0 += v3(p);
        out.path.v0 += v3(p + 3);
        out.path.acceleration += v3(p + 6);
        for (k, t) in out.times.iter_mut().enumerate() {
            if let Some(i) = self.time(k) {
                *t += d[i];
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::paper_model_size;

    #[test]
    fn the_paper_layout_has_the_counted_variables() {
        for n in [5, 8, 13] {
            let l = Layout { keyframes: n, free_times: true };
            assert_eq!(l.len(), paper_model_size(n).variables);
            assert_eq!(l.time(n - 2), Some(l.len() - 1));
            assert_eq!(l.time(0), None);
        }
    }
}
