//! A joint's end stops: its flexion held inside its range of motion, as ligaments and bone stop a real joint.
//!
//! Keyframe curves are C2 cubics through the keyframes and overshoot between them: a knee or elbow that is straight
//! at two keyframes and bends sharply after them swings past straight in between (M5's elbows by 9 degrees). With
//! the stops on, the flexion angle a (the first of the joint's Euler angles, `motion::angles`) is eased into its
//! range within [`STOP_MARGIN_DEG`] of either limit,
//!
//!   a' = lo + d (1 - tanh((lo + d - a) / d))   where a < lo + d   (and mirrored at the upper limit),
//!
//! which is the identity further inside, joins it with the same first and second derivative, and never reaches the
//! limit (taken a hundredth of a degree inside the range). The correction is a rotation about the parent's x axis applied before the joint's own, R' = Rx(a' - a) R,
//! so abduction and rotation are untouched, and its rate and acceleration follow exactly from the joint's, so a
//! motion with stops is as smooth (C2) as its curves and Newton's laws hold for it as for any other.
//!
//! A shoulder's flexion reaches overhead (180 degrees): its angle is read within half a turn of the range's middle.
//! Where a joint is abducted towards 90 degrees (a shoulder's arm raised sideways) its flexion becomes ill-defined:
//! from [`FADE_ABDUCTION_DEG`] to [`MAX_ABDUCTION_DEG`] the correction fades out smoothly (C2, so the motion stays
//! as smooth as its curves), and past that the stop leaves the joint as it is.

use crate::dynamics::JointState;
use crate::math::{c, rotation_matrix, Quat, Real, Vec3};
use crate::model::capacity::joint_capacity;
use crate::motion::angles::signs;

/// Width (degrees) of the band inside each flexion limit where the stop eases the joint in; keyframes further
/// inside are met exactly.
pub const STOP_MARGIN_DEG: f64 = 2.0;
/// How far inside each limit (degrees) the stop holds the joint, so that rounding never puts it past.
const STOP_CLEARANCE_DEG: f64 = 0.01;
/// From this abduction (degrees) the stop's correction fades out ...
const FADE_ABDUCTION_DEG: f64 = 70.0;
/// ... until this one, beyond which the flexion rate is ill-defined (gimbal lock) and the joint is left as it is.
const MAX_ABDUCTION_DEG: f64 = 80.0;

/// The range the joint's stop holds its raw flexion in (rad, the angle of Rx in R = Rx(a) Rz(b) Ry(c)), or `None` where it has no stop.
fn raw_range(joint: usize) -> Option<[f64; 2]> {
    let [lo, hi] = joint_capacity(joint)?.range[0];
    if hi - lo <= 2.0 * STOP_MARGIN_DEG {
        return None;
    }
    let (lo, hi) = (lo + STOP_CLEARANCE_DEG, hi - STOP_CLEARANCE_DEG);
    let raw = if signs(joint)[0] > 0.0 { [lo, hi] } else { [-hi, -lo] };
    Some(raw.map(f64::to_radians))
}

/// An angle (rad) moved by whole turns into (-half a turn, half a turn].
fn wrapped<T: Real>(x: T) -> T {
    let turn = T::two_pi();
    x - turn * ((x + T::pi()) / turn).ceil() + turn
}

/// The eased angle and its first and second derivative with respect to the angle `a` (rad).
fn ease<T: Real>(a: T, [lo, hi]: [f64; 2]) -> (T, T, T) {
    let d = STOP_MARGIN_DEG.to_radians();
    let (lo, hi, dd) = (c::<T>(lo), c::<T>(hi), c::<T>(d));
    let two_over_d = c::<T>(2.0 / d);
    if a < lo + dd {
        let u = (lo + dd - a) / dd;
        let (th, sech2) = (u.tanh(), T::one() - u.tanh() * u.tanh());
        (lo + dd * (T::one() - th), sech2, two_over_d * sech2 * th)
    } else if a > hi - dd {
        let u = (a - hi + dd) / dd;
        let (th, sech2) = (u.tanh(), T::one() - u.tanh() * u.tanh());
        (hi - dd * (T::one() - th), sech2, -two_over_d * sech2 * th)
    } else {
        (a, T::one(), T::zero())
    }
}

/// The share of the stop's correction at abduction `b` (rad), 1 up to [`FADE_ABDUCTION_DEG`] and 0 from
/// [`MAX_ABDUCTION_DEG`] on, a quintic smoothstep between, and its first and second derivative with respect to `b`.
fn fade<T: Real>(b: T) -> (T, T, T) {
    let (b0, b1) = (c::<T>(FADE_ABDUCTION_DEG.to_radians()), c::<T>(MAX_ABDUCTION_DEG.to_radians()));
    let k = T::one() / (b1 - b0);
    let s = (b.abs() - b0) * k;
    if s <= T::zero() {
        return (T::one(), T::zero(), T::zero());
    }
    if s >= T::one() {
        return (T::zero(), T::zero(), T::zero());
    }
    let sign = if b < T::zero() { -T::one() } else { T::one() };
    // f = 6 s^5 - 15 s^4 + 10 s^3: f' = 30 s^2 (s - 1)^2, f'' = 60 s (s - 1) (2 s - 1), both zero at the ends.
    let s1 = s - T::one();
    let f = s * s * s * (c::<T>(10.0) + s * (c::<T>(-15.0) + c::<T>(6.0) * s));
    let f1 = c::<T>(30.0) * s * s * s1 * s1;
    let f2 = c::<T>(60.0) * s * s1 * (c::<T>(2.0) * s - T::one());
    (T::one() - f, -sign * k * f1, -k * k * f2)
}

/// The joint's state with its flexion held inside its range (unchanged where it is inside, or the joint has no
/// stop).
pub fn held_by_stops<T: Real>(joint: usize, s: &JointState<T>) -> JointState<T> {
    let Some(range) = raw_range(joint) else { return *s };
    let r = rotation_matrix(&s.q);
    // R = Rx(a) Rz(b) Ry(c).
    let b = (-r[(0, 1)]).clamp(-T::one(), T::one()).asin();
    let (share, share_b, share_bb) = fade(b);
    if share == T::zero() {
        return *s;
    }
    // The flexion angle within half a turn of the range's middle: a shoulder's range reaches 180 degrees.
    let middle = c::<T>(0.5 * (range[0] + range[1]));
    let a = middle + wrapped(r[(2, 1)].atan2(r[(1, 1)]) - middle);
    let (eased, slope, curvature) = ease(a, range);
    if slope == T::one() && curvature == T::zero() {
        return *s;
    }
    // u = Rx(a)^T R omega = (a' - sin b c', cos b c', b'); w likewise from omega_dot; hence a' and a''.
    let (ca, sa) = (a.cos(), a.sin());
    let unflex = |v: Vec3<T>| Vec3::new(v.x, ca * v.y + sa * v.z, -sa * v.y + ca * v.z);
    let u = unflex(r * s.omega);
    let w = unflex(r * s.omega_dot);
    let (tb, cb) = (b.tan(), b.cos());
    let a_rate = u.x + tb * u.y;
    let a_acc = w.x + u.z * u.y / (cb * cb) + tb * (w.y + a_rate * u.z);
    // The correction phi = share(b) (a_eased - a): b' = u.z and, from d/dt (Rx(a)^T R omega) = w - a' x cross u,
    // b'' = w.z - a' u.y.
    let (b_rate, b_acc) = (u.z, w.z - a_rate * u.y);
    let full = eased - a;
    let full_rate = (slope - T::one()) * a_rate;
    let full_acc = curvature * a_rate * a_rate + (slope - T::one()) * a_acc;
    let share_rate = share_b * b_rate;
    let phi = share * full;
    let phi_rate = share_rate * full + share * full_rate;
    let phi_acc =
        (share_bb * b_rate * b_rate + share_b * b_acc) * full + c::<T>(2.0) * share_rate * full_rate + share * full_acc;
    // R' = Rx(phi) R: body rate R^T x phi' + omega, and its derivative (the product rule of `curve::quat_curve`).
    let half = phi * c(0.5);
    let q = Quat::new(half.cos(), half.sin(), T::zero(), T::zero()) * s.q;
    let x_in_child = Vec3::new(r[(0, 0)], r[(0, 1)], r[(0, 2)]);
    let carried = x_in_child * phi_rate;
    JointState { q, omega: carried + s.omega, omega_dot: x_in_child * phi_acc + carried.cross(&s.omega) + s.omega_dot }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{exp_rv, log_rv};
    use crate::model::segments::seg;
    use crate::motion::angles::{joint_angles, joint_quaternion};

    /// An elbow swinging from 20 degrees of flexion through straight to 40 degrees of hyperextension and back,
    /// with abduction and pronation changing too, as a closed-form state: q(t) = Rx(a(t)) Rz(b) Ry(c(t)) in raw angles.
    fn swing(t: f64) -> JointState<f64> {
        let j = seg::FOREARM_R;
        let state_of = |t: f64| {
            let flex = 20.0 - 60.0 * (1.3 * t).sin();
            joint_quaternion(j, [flex, 10.0 + 15.0 * (2.0 * t).sin(), 30.0 + 20.0 * t])
        };
        let h = 1e-4;
        let (qm, q0, qp) = (state_of(t - h), state_of(t), state_of(t + h));
        let rate = |a: &Quat<f64>, b: &Quat<f64>| log_rv(&(a.conjugate() * b)) / h;
        // Central differences of the closed form: accurate to ~1e-8, enough to compare the stop's exact rates to.
        let omega = (rate(&qm, &q0) + rate(&q0, &qp)) * 0.5;
        let omega_dot = rate(&q0, &qp) / h - rate(&qm, &q0) / h;
        JointState { q: q0, omega, omega_dot }
    }

    #[test]
    fn a_joint_inside_its_range_is_untouched() {
        let s = JointState { q: joint_quaternion(seg::SHANK_L, [60.0, 1.0, 2.0]), ..swing(0.0) };
        let held = held_by_stops(seg::SHANK_L, &s);
        assert_eq!(held.q, s.q);
        assert_eq!(held.omega, s.omega);
    }

    #[test]
    fn an_overshooting_elbow_stays_inside_its_range_with_abduction_and_rotation_kept() {
        let j = seg::FOREARM_R;
        let [lo, _] = joint_capacity(j).unwrap().range[0];
        let mut least = f64::INFINITY;
        let mut before = [20.0, 10.0, 30.0];
        for k in 0..=200 {
            let s = swing(k as f64 * 0.02);
            before = joint_angles(j, &s.q, before);
            let after = joint_angles(j, &held_by_stops(j, &s).q, before);
            least = least.min(after[0]);
            assert!(after[0] > lo, "flexion {} past the stop {lo}", after[0]);
            assert!((after[1] - before[1]).abs() < 1e-9 && (after[2] - before[2]).abs() < 1e-9);
            if before[0] > lo + STOP_MARGIN_DEG {
                assert!((after[0] - before[0]).abs() < 1e-12, "inside the band the flexion is the curve's");
            }
        }
        assert!(least < lo + 0.1, "the swing reaches the stop ({least})");
    }

    #[test]
    fn an_arm_swung_overhead_past_its_reach_stops_short_of_it() {
        // Shoulder flexion's range ends at 180 degrees, where the raw angle wraps: read against the range's middle.
        let j = seg::UPPER_ARM_L;
        let [_, hi] = joint_capacity(j).unwrap().range[0];
        let mut before = [150.0, 5.0, 0.0];
        let mut greatest = f64::NEG_INFINITY;
        for k in 0..=100 {
            let flex = 150.0 + 50.0 * (k as f64 * 0.0314).sin();
            let s = JointState { q: joint_quaternion(j, [flex, 5.0, 0.0]), ..JointState::rest() };
            before = joint_angles(j, &s.q, before);
            let after = joint_angles(j, &held_by_stops(j, &s).q, before);
            assert!(after[0] < hi, "flexion {} past {hi} (asked {flex})", after[0]);
            greatest = greatest.max(after[0]);
        }
        assert!(greatest > hi - 0.1, "the arm reaches the stop ({greatest})");
    }

    /// An elbow past straight whose abduction sweeps through the stop's fade, 65 to 85 degrees, as a closed form.
    fn abducting(t: f64) -> JointState<f64> {
        let j = seg::FOREARM_R;
        let state_of = |t: f64| joint_quaternion(j, [-20.0 + 5.0 * t, 65.0 + 20.0 * t, 10.0 * t]);
        let h = 1e-4;
        let (qm, q0, qp) = (state_of(t - h), state_of(t), state_of(t + h));
        let rate = |a: &Quat<f64>, b: &Quat<f64>| log_rv(&(a.conjugate() * b)) / h;
        let omega = (rate(&qm, &q0) + rate(&q0, &qp)) * 0.5;
        let omega_dot = rate(&q0, &qp) / h - rate(&qm, &q0) / h;
        JointState { q: q0, omega, omega_dot }
    }

    #[test]
    fn the_stop_fades_out_without_a_jump_where_flexion_becomes_ill_defined() {
        let j = seg::FOREARM_R;
        // Below the fade the stop holds the elbow fully; past it the joint is its curve's; between, no step.
        let held_flexion = |t: f64| joint_angles(j, &held_by_stops(j, &abducting(t)).q, [-20.0, 65.0, 0.0])[0];
        let [lo, _] = joint_capacity(j).unwrap().range[0];
        assert!(held_flexion(0.0) > lo, "at 65 degrees of abduction the stop holds");
        assert!((held_flexion(1.0) - (-20.0 + 5.0)).abs() < 1e-9, "at 85 degrees the curve's own flexion");
        let steps: Vec<f64> =
            (0..1000).map(|k| held_flexion((k + 1) as f64 / 1000.0) - held_flexion(k as f64 / 1000.0)).collect();
        let largest = steps.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        assert!(largest < 0.1, "a step of {largest} degrees in 0.02 degrees of abduction");
    }

    #[test]
    fn the_held_rates_are_the_derivatives_of_the_held_rotation() {
        let j = seg::FOREARM_R;
        let h = 1e-5;
        // The swing's stop at [0.31, 0.33, 0.55, 0.9, 2.0]; the abduction's fade at 10 + [0.35, 0.5, 0.65] (72, 75 and
        // 78 degrees).
        for t in [0.31, 0.33, 0.55, 0.9, 2.0, 10.35, 10.5, 10.65] {
            let at = |t: f64| if t < 10.0 - 1.0 { swing(t) } else { abducting(t - 10.0) };
            let held = |t: f64| held_by_stops(j, &at(t));
            let (m, s, p) = (held(t - h), held(t), held(t + h));
            let omega_fd = log_rv(&(m.q.conjugate() * p.q)) / (2.0 * h);
            let omega_dot_fd = (p.omega - m.omega) / (2.0 * h);
            assert!((omega_fd - s.omega).norm() < 1e-5, "t {t}: rate {} vs {}", s.omega, omega_fd);
            assert!((omega_dot_fd - s.omega_dot).norm() < 1e-3 * (1.0 + s.omega_dot.norm()), "t {t}: acceleration");
            assert!((s.q * exp_rv(&(s.omega * h)) * p.q.conjugate()).vector().norm() < 1e-8);
        }
    }
}
