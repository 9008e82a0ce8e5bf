//! B-spline quaternion curves: unit length, continuity, exact derivatives, local support, fitting.

mod common;

use common::*;
use salto::curve::fit::MAX_KEYFRAME_STEP;
use salto::curve::{fit_curve, FitError, Knots, QuatCurve};
use salto::math::{exp_rv, rotation_angle_between, Quat, Vec3};

const TIMES: [f64; 7] = [0.0, 0.2, 0.55, 0.6, 1.2, 1.7, 2.04];

fn random_curve(seed: u64, scale: f64) -> QuatCurve<f64> {
    let mut rng = Rng(seed);
    let incs: Vec<Vec3<f64>> = (0..TIMES.len() + 1).map(|_| rng.vec3(scale)).collect();
    QuatCurve::from_increments(exp_rv(&rng.vec3(3.0)), &incs)
}

#[test]
fn curves_stay_unit_length() {
    let knots = Knots::from_times(&TIMES);
    for seed in 1..20 {
        let c = random_curve(seed, 2.5);
        for k in 0..=500 {
            let q = c.eval_at(&knots, 2.04 * k as f64 / 500.0).q;
            assert!((q.norm() - 1.0).abs() < 1e-13);
        }
    }
}

#[test]
fn rotation_rate_and_acceleration_are_continuous_across_knots() {
    let knots = Knots::from_times(&TIMES);
    let eps = 1e-9;
    for seed in [5, 6, 7] {
        let c = random_curve(seed, 1.5);
        for &t in &TIMES[1..TIMES.len() - 1] {
            let (a, b) = (c.eval_at(&knots, t - eps), c.eval_at(&knots, t + eps));
            assert!(rotation_angle_between(&a.q, &b.q) < 1e-7);
            assert!((a.omega - b.omega).norm() < 1e-6, "omega jumps at {t}");
            assert!((a.omega_dot - b.omega_dot).norm() < 1e-5, "omega_dot jumps at {t}");
        }
    }
}

#[test]
fn derivatives_equal_finite_differences() {
    let knots = Knots::from_times(&TIMES);
    let h = 1e-5;
    for seed in [8, 9, 10] {
        let c = random_curve(seed, 1.5);
        // Inside pieces, away from knots (the third derivative jumps there).
        for &t in &[0.1, 0.4, 0.9, 1.45, 1.9] {
            let s = c.eval_at(&knots, t);
            let w = body_angular_velocity(|t| c.eval_at(&knots, t).q, t, h);
            let wd = Vec3::from(derivative(|t| arr(&c.eval_at(&knots, t).omega), t, h));
            assert!((s.omega - w).norm() < 1e-7 * (1.0 + w.norm()), "omega at {t}: {} vs {w}", s.omega);
            assert!((s.omega_dot - wd).norm() < 1e-6 * (1.0 + wd.norm()), "omega_dot at {t}");
        }
    }
}

#[test]
fn a_control_point_acts_on_four_pieces_only() {
    let knots = Knots::from_times(&TIMES);
    let c = random_curve(12, 1.0);
    let k = 4; // control point c_4 spans knots u_4 .. u_8, i.e. keyframe times TIMES[1] .. TIMES[5]
    let mut moved = c.controls().to_vec();
    moved[k] *= exp_rv(&Vec3::new(0.3, -0.2, 0.5));
    let d = QuatCurve::from_controls(&moved);
    let same = QuatCurve::from_controls(c.controls());
    for i in 0..=400 {
        let t = 2.04 * i as f64 / 400.0;
        let gap = rotation_angle_between(&same.eval_at(&knots, t).q, &d.eval_at(&knots, t).q);
        if t <= TIMES[1] || t >= TIMES[5] {
            assert!(gap < 1e-12, "t = {t} lies outside the support but moved by {gap}");
        } else if t > TIMES[2] && t < TIMES[4] {
            assert!(gap > 1e-4, "t = {t} lies inside the support but did not move");
        }
    }
}

#[test]
fn fitted_curves_pass_through_keyframes_for_any_spacing() {
    let mut rng = Rng(99);
    for trial in 0..10 {
        let n = 2 + trial % 9;
        let mut times = vec![0.0];
        for _ in 1..n {
            times.push(times.last().unwrap() + rng.range(0.05, 0.6));
        }
        let mut keys = vec![exp_rv(&rng.vec3(3.0))];
        for _ in 1..n {
            // Steps of up to ~150 degrees.
            keys.push(keys.last().unwrap() * exp_rv(&rng.vec3(1.5)));
        }
        let c = fit_curve(&times, &keys).unwrap();
        let knots = Knots::from_times(&times);
        for (t, key) in times.iter().zip(&keys) {
            // The paper allows eps2 = 0.05; the exact fit does far better.
            let miss = rotation_angle_between(&c.eval_at(&knots, *t).q, key);
            assert!(miss < 1e-9, "trial {trial}: missed a keyframe by {miss} rad");
        }
    }
}

#[test]
fn fitting_treats_q_and_minus_q_alike() {
    let times = [0.0, 0.5, 1.0];
    let keys = [Quat::identity(), exp_rv(&Vec3::new(0.0, 1.0, 0.0)), exp_rv(&Vec3::new(0.0, 2.0, 0.0))];
    let flipped = [keys[0], -keys[1], keys[2]];
    let (a, b) = (fit_curve(&times, &keys).unwrap(), fit_curve(&times, &flipped).unwrap());
    let knots = Knots::from_times(&times);
    for k in 0..=20 {
        let t = k as f64 / 20.0;
        assert!(rotation_angle_between(&a.eval_at(&knots, t).q, &b.eval_at(&knots, t).q) < 1e-10);
    }
}

#[test]
fn bad_keyframes_are_refused_with_a_reason() {
    let q = Quat::identity();
    assert!(matches!(fit_curve(&[0.0], &[q]), Err(FitError::BadTimes(_))));
    let out_of_order = fit_curve(&[0.0, 0.5, 0.4], &[q, q, q]).unwrap_err();
    assert!(out_of_order.to_string().contains("must increase"), "{out_of_order}");
    assert!(matches!(fit_curve(&[0.0, f64::NAN], &[q, q]), Err(FitError::BadTimes(_))));
    let far = exp_rv(&Vec3::new(MAX_KEYFRAME_STEP + 0.05, 0.0, 0.0));
    let e = fit_curve(&[0.0, 1.0], &[q, far]).unwrap_err();
    assert!(matches!(e, FitError::StepTooLarge { index: 0, .. }), "{e}");
    // Just past the limit, the stated step is past the stated limit.
    let just = exp_rv(&Vec3::new(MAX_KEYFRAME_STEP + 1e-6, 0.0, 0.0));
    let e = fit_curve(&[0.0, 1.0], &[q, just]).unwrap_err().to_string();
    let number = |after: &str| -> f64 {
        let rest = &e[e.find(after).unwrap() + after.len()..];
        rest.split(|c: char| !(c.is_ascii_digit() || c == '.')).next().unwrap().parse().unwrap()
    };
    assert!(number("are ") > number("at most "), "{e}");
    assert!(fit_curve(&[0.0, 1.0], &[q, exp_rv(&Vec3::new(MAX_KEYFRAME_STEP - 1e-6, 0.0, 0.0))]).is_ok());
}

#[test]
fn a_fit_started_from_a_nearby_curve_is_the_same_curve() {
    use salto::curve::fit_curve_near;
    use salto::math::rotation_angle_between;
    // M7's right shoulder through its keyframes, then retimed a little: fitted from scratch and from the first
    // fit, the two curves pass through the keys and agree control point by control point.
    let m = salto::motion::library_move("M7").unwrap();
    let keys: Vec<_> = m.keys.iter().map(|k| k[12]).collect();
    let first = salto::curve::fit_curve(&m.times, &keys).unwrap();
    let mut times = m.times.clone();
    times[3] += 0.01;
    times[7] -= 0.02;
    let fresh = salto::curve::fit_curve(&times, &keys).unwrap();
    let (warm, _) = fit_curve_near(&times, &keys, Some(&first), None).unwrap();
    for (a, b) in fresh.controls().iter().zip(warm.controls()) {
        assert!(rotation_angle_between(a, b) < 1e-9, "{a:?} {b:?}");
    }
    // Iterating with the first fit's Jacobian (the chord method) finds the same curve; after a small retiming it
    // needs no fresh Jacobian at all.
    let (_, jacobian) = fit_curve_near(&m.times, &keys, None, None).unwrap();
    let jacobian = jacobian.expect("a fit from scratch computes a Jacobian");
    let (chord, used) = fit_curve_near(&times, &keys, Some(&first), Some(&jacobian)).unwrap();
    for (a, b) in fresh.controls().iter().zip(chord.controls()) {
        assert!(rotation_angle_between(a, b) < 1e-9, "{a:?} {b:?}");
    }
    let mut nudged = m.times.clone();
    nudged[5] += 1e-5;
    let (_, used_nudged) = fit_curve_near(&nudged, &keys, Some(&first), Some(&jacobian)).unwrap();
    assert!(used_nudged.is_some_and(|j| j.is(&jacobian)), "a nudge is refitted with the Jacobian it was given");
    assert!(used.is_some());
    // A start with another number of control points is not used.
    let short = salto::curve::fit_curve(&m.times[..4], &keys[..4]).unwrap();
    let (cold, _) = fit_curve_near(&times, &keys, Some(&short), None).unwrap();
    assert!(rotation_angle_between(&cold.controls()[5], &fresh.controls()[5]) < 1e-9);
}
