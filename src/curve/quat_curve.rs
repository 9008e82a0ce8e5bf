//! Cubic B-spline unit-quaternion curves in the cumulative form of Kim, Kim and Shin (SIGGRAPH 1995):
//!
//!   q(t) = c_0 * prod_{i=1}^{N-1} exp(r_i beta_i(t)),   r_i = log(c_{i-1}^{-1} c_i),
//!
//! with exp/log the rotation-vector maps and beta_i the cumulative basis of [`Knots`]. Inside span j only
//! beta_{j-2}, beta_{j-1}, beta_j lie strictly between 0 and 1, so q(t) = c_{j-3} E_{j-2} E_{j-1} E_j with
//! E_i = exp(r_i beta_i(t)): unit length by construction, C2, and each control point acts on four pieces only.
//!
//! Derivatives are exact: E_i has body angular velocity r_i beta_i'(t), and the body angular velocity of a
//! product A E is R(E)^T omega_A + omega_E, whose derivative is R(E)^T omega_A' + (R(E)^T omega_A) x omega_E +
//! omega_E'.

use super::knots::{CumulativeBasis, Knots};
use crate::dynamics::JointState;
use crate::math::{exp_rv, log_rv, rotation_matrix, Quat, Real, Vec3};

/// A quaternion curve given by its first control point and its increments (the knots are shared by all curves of
/// a motion). The increments are the curve's own parameters (Kim-Kim-Shin's omega_i, as rotation vectors): they may
/// exceed half a turn, which control points alone could not say.
#[derive(Clone, Debug)]
pub struct QuatCurve<T: Real> {
    /// c_0 .. c_{N-1}, derived: c_i = c_{i-1} exp(r_i).
    controls: Vec<Quat<T>>,
    /// increments[i] = r_i for i >= 1; increments[0] is unused (zero).
    increments: Vec<Vec3<T>>,
}

impl<T: Real> QuatCurve<T> {
    /// A curve from its first control point and the increments r_1 .. r_{N-1}.
    pub fn from_increments(first: Quat<T>, increments: &[Vec3<T>]) -> Self {
        let mut controls = Vec::with_capacity(increments.len() + 1);
        controls.push(first.normalize());
        let mut all = Vec::with_capacity(increments.len() + 1);
        all.push(Vec3::zeros());
        for r in increments {
            let next = controls[controls.len() - 1] * exp_rv(r);
            controls.push(next);
            all.push(*r);
        }
        Self { controls, increments: all }
    }

    /// A curve from control points and the increments r_1 .. r_{N-1} between them, both given: the caller keeps
    /// them consistent (c_i = c_{i-1} exp(r_i)), e.g. with increments longer than half a turn.
    pub fn from_parts(controls: Vec<Quat<T>>, increments: &[Vec3<T>]) -> Self {
        assert_eq!(controls.len(), increments.len() + 1, "one increment between each pair of controls");
        let mut all = Vec::with_capacity(controls.len());
        all.push(Vec3::zeros());
        all.extend_from_slice(increments);
        Self { controls, increments: all }
    }

    /// A curve through unit control quaternions, each increment the shorter rotation between neighbours.
    pub fn from_controls(controls: &[Quat<T>]) -> Self {
        let increments: Vec<Vec3<T>> = controls.windows(2).map(|w| log_rv(&(w[0].conjugate() * w[1]))).collect();
        Self::from_increments(controls[0], &increments)
    }

    pub fn controls(&self) -> &[Quat<T>] {
        &self.controls
    }

    /// r_1 .. r_{N-1}.
    pub fn increments(&self) -> &[Vec3<T>] {
        &self.increments[1..]
    }

    /// Rotation, angular velocity and angular acceleration (body frame of the curve's rotation) at the instant
    /// whose cumulative basis is `b`. The basis must come from knots with `controls().len()` control points.
    pub fn eval(&self, b: &CumulativeBasis<T>) -> JointState<T> {
        let j = b.span;
        let mut q = self.controls[j - 3];
        let mut omega = Vec3::zeros();
        let mut omega_dot = Vec3::zeros();
        for k in 0..3 {
            let r = &self.increments[j - 2 + k];
            let e = exp_rv(&(r * b.beta[k]));
            let rt = rotation_matrix(&e).transpose();
            let w = r * b.d_beta[k];
            let carried = rt * omega;
            omega_dot = rt * omega_dot + carried.cross(&w) + r * b.dd_beta[k];
            omega = carried + w;
            q *= e;
        }
        JointState { q, omega, omega_dot }
    }

    /// Convenience: evaluate at time t on the given knots.
    pub fn eval_at(&self, knots: &Knots<T>, t: T) -> JointState<T> {
        self.eval(&knots.cumulative(t))
    }
}
