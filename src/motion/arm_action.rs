//! An arm action: both arms swung sideways in the trunk's frontal plane, one up as the other comes down, on top of
//! their keyframe curves. It is how an athlete tilts the body in the air to start or stop a twist; the keyframes
//! of a symmetric design leave the arms no such action.
//!
//! The angle phi(t) turns both upper arms about the thorax's forward axis (z) at the shoulders: the left arm
//! abducts by phi while the right one adducts by phi. It is a sum of smooth bumps (1 - s^2)^3, |s| < 1, centred at
//! evenly spaced instants of the flight and each as wide as two spacings, so that phi and its first two
//! derivatives vanish at take-off and landing: the take-off and landing poses stay the design's.

use crate::dynamics::JointState;
use crate::math::{c, rotation_matrix, Quat, Real, Vec3};
use crate::model::segments::seg;
use crate::model::NSEG;

#[derive(Clone, Debug, PartialEq)]
pub struct ArmAction {
    /// Each bump's height (rad), in order over the flight.
    pub amplitudes: Vec<f64>,
    /// The flight's length (s): the bumps span [0, flight_time].
    pub flight_time: f64,
}

impl ArmAction {
    /// phi, phi' and phi'' at time t (rad, rad/s, rad/s^2).
    pub fn angle(&self, t: f64) -> [f64; 3] {
        let k = self.amplitudes.len();
        let spacing = self.flight_time / (k + 1) as f64;
        let mut out = [0.0; 3];
        for (i, &a) in self.amplitudes.iter().enumerate() {
            let s = (t - spacing * (i + 1) as f64) / spacing;
            if s.abs() >= 1.0 {
                continue;
            }
            // b = (1 - s^2)^3, db/ds = -6 s (1 - s^2)^2, d2b/ds2 = -6 (1 - s^2)^2 + 24 s^2 (1 - s^2).
            let u = 1.0 - s * s;
            let b = [u * u * u, -6.0 * s * u * u / spacing, (-6.0 * u * u + 24.0 * s * s * u) / (spacing * spacing)];
            for (o, bi) in out.iter_mut().zip(b) {
                *o += a * bi;
            }
        }
        out
    }

    /// The arms' states at time t with the action added to their curves' states.
    pub fn apply<T: Real>(&self, t: T, states: &mut [JointState<T>; NSEG]) {
        let [phi, rate, accel] = self.angle(t.to_subset().unwrap_or(0.0));
        // One turn about the trunk's forward axis abducts the left arm and adducts the right one.
        for arm in [seg::UPPER_ARM_L, seg::UPPER_ARM_R] {
            states[arm] = swung(&states[arm], phi, rate, accel);
        }
    }
}

/// A joint's state turned further by `phi` about its parent's z axis: R = Rz(phi) R_c. In the child's axes the
/// angular velocity is w_c + R_c^T z phi' and its rate w_c' + R_c^T z phi'' - w_c x (R_c^T z phi').
fn swung<T: Real>(s: &JointState<T>, phi: f64, rate: f64, accel: f64) -> JointState<T> {
    let half: f64 = phi / 2.0;
    let turn = Quat::new(c(half.cos()), c(0.0), c(0.0), c(half.sin()));
    let z_child = rotation_matrix(&s.q).transpose() * Vec3::new(c(0.0), c(0.0), c(1.0));
    let spin = z_child * c::<T>(rate);
    JointState {
        q: turn * s.q,
        omega: s.omega + spin,
        omega_dot: s.omega_dot + z_child * c::<T>(accel) - s.omega.cross(&spin),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::log_rv;

    fn action() -> ArmAction {
        ArmAction { amplitudes: vec![0.4, -0.7, 0.3], flight_time: 1.6 }
    }

    #[test]
    fn the_action_vanishes_with_its_rates_at_take_off_and_landing() {
        for t in [0.0, 1.6] {
            assert!(action().angle(t).iter().all(|x| x.abs() < 1e-12), "{:?}", action().angle(t));
        }
    }

    #[test]
    fn the_rates_are_the_angles_derivatives() {
        let a = action();
        let h = 1e-5;
        // Away from the bumps' ends (0.4, 0.8, 1.2 s), where the third derivative jumps.
        for t in [0.13, 0.47, 0.55, 0.83, 1.21] {
            let [_, rate, accel] = a.angle(t);
            let (before, after) = (a.angle(t - h), a.angle(t + h));
            assert!(
                (rate - (after[0] - before[0]) / (2.0 * h)).abs() < 1e-6,
                "t {t}: {rate} vs {}",
                (after[0] - before[0]) / (2.0 * h)
            );
            assert!(
                (accel - (after[1] - before[1]) / (2.0 * h)).abs() < 1e-5,
                "t {t}: {accel} vs {}",
                (after[1] - before[1]) / (2.0 * h)
            );
        }
    }

    /// The swung state's angular velocity and acceleration against finite differences of its orientation.
    #[test]
    fn a_swung_arm_turns_at_the_rates_of_its_orientation() {
        let a = action();
        let curve = |t: f64| {
            let q = crate::math::exp_rv(&Vec3::new(0.3 * t, -0.5 + t * t, 0.2 * t * t * t));
            JointState { q, omega: Vec3::zeros(), omega_dot: Vec3::zeros() }
        };
        let h = 1e-5;
        // The curve's own rates, by finite differences, so that only the swing is under test.
        let rates = |t: f64| {
            let w = |t: f64| log_rv(&(curve(t).q.conjugate() * curve(t + h).q)) / h;
            (w(t), (w(t + h) - w(t - h)) / (2.0 * h))
        };
        let state = |t: f64| {
            let (omega, omega_dot) = rates(t);
            let mut states = [JointState::rest(); NSEG];
            states[seg::UPPER_ARM_L] = JointState { omega, omega_dot, ..curve(t) };
            a.apply(t, &mut states);
            states[seg::UPPER_ARM_L]
        };
        for t in [0.3, 0.7, 1.1] {
            let s = state(t);
            let w = |t: f64| log_rv(&(state(t).q.conjugate() * state(t + h).q)) / h;
            assert!((s.omega - w(t)).norm() < 1e-3, "t {t}: {} vs {}", s.omega, w(t));
            let w_dot = (state(t + h).omega - state(t - h).omega) / (2.0 * h);
            assert!((s.omega_dot - w_dot).norm() < 1e-3, "t {t}: {} vs {}", s.omega_dot, w_dot);
        }
    }
}
