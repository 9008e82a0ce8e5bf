//! The interpolated motions of the seven moves: ballistic centre of mass, rotation totals, body shapes.

mod common;

use common::*;
use salto::dynamics::{MotionSample, Workspace};
use salto::math::{rotation_matrix, Mat3, Vec3};
use salto::model::{joint_index, Body, ParameterSet};
use salto::motion::{library_move, Motion, Move, PAPER_MOVES};
use salto::objective::{evaluate, evaluate_with, SUBINTERVALS};
use std::f64::consts::PI;

fn body() -> Body {
    Body::new(&ParameterSet::default()).unwrap()
}

fn sampled(id: &str, n: usize) -> (Move, Vec<MotionSample<f64>>) {
    let b = body();
    let m = library_move(id).unwrap();
    let motion = Motion::interpolate(&m, &b).unwrap();
    let mut ws = Workspace::default();
    let t_end = m.flight_time();
    let samples = (0..=n).map(|k| motion.sample(&b, t_end * k as f64 / n as f64, &mut ws)).collect();
    (m, samples)
}

/// Somersault, tilt and twist of a root orientation, R = Rx(somersault) Rz(-tilt) Ry(twist) (see motion::angles).
fn somersault_tilt_twist(r: &Mat3<f64>) -> (f64, f64, f64) {
    let long_axis = r * Vec3::y();
    let somersault = long_axis.z.atan2(long_axis.y);
    let tilt = long_axis.x.clamp(-1.0, 1.0).asin();
    let frame = rotation_matrix(&salto::math::axis_rotation(0, somersault))
        * rotation_matrix(&salto::math::axis_rotation(2, -tilt));
    let twist_m = frame.transpose() * r;
    (somersault, tilt, twist_m[(0, 2)].atan2(twist_m[(0, 0)]))
}

/// Change of an angle along a sampled path, unwrapped.
fn total_turn(angles: &[f64]) -> f64 {
    angles.windows(2).map(|w| (w[1] - w[0] + PI).rem_euclid(2.0 * PI) - PI).sum()
}

/// Somersaults (+ forward) and twists (+ to the left) in turns, from the interpolated root orientation.
fn rotation_totals(samples: &[MotionSample<f64>]) -> (f64, f64) {
    let angles: Vec<(f64, f64, f64)> =
        samples.iter().map(|s| somersault_tilt_twist(&rotation_matrix(&s.joints[0].q))).collect();
    let s: Vec<f64> = angles.iter().map(|a| a.0).collect();
    let w: Vec<f64> = angles.iter().map(|a| a.2).collect();
    (total_turn(&s) / (2.0 * PI), total_turn(&w) / (2.0 * PI))
}

#[test]
fn rotation_totals_match_the_move_names() {
    // DESIGN.md section 4; M6 read as a half twist into a front 1 3/4 (taking off backwards, landing on the back).
    let expected = [
        ("M1", -1.0, 0.0),
        ("M2", -1.0, 0.0),
        ("M3", -2.0, 0.0),
        ("M4", 1.0, 0.5),
        ("M5", 1.0, 1.5),
        ("M6", -1.75, 0.5),
        ("M7", 2.0, 1.5),
        // The dive faces -z (its take-off velocity), so its forward somersault turns negatively about x.
        ("dive5m", -1.5, 1.5),
    ];
    for (id, somersaults, twists) in expected {
        let (_, samples) = sampled(id, 2000);
        let (s, w) = rotation_totals(&samples);
        assert!((s - somersaults).abs() < 0.02, "{id}: {s} somersaults, expected {somersaults}");
        assert!((w - twists).abs() < 0.02, "{id}: {w} twists, expected {twists}");
    }
}

/// Largest flexion angle (degrees) of a joint over the samples: its rotation angle.
fn max_bend(samples: &[MotionSample<f64>], joint: &str) -> f64 {
    let i = joint_index(joint).unwrap();
    samples.iter().map(|s| salto::math::log_rv(&s.joints[i].q).norm().to_degrees()).fold(0.0, f64::max)
}

#[test]
fn tucked_moves_tuck_and_straight_moves_stay_straight() {
    for id in ["M2", "M3"] {
        let (_, s) = sampled(id, 400);
        assert!(max_bend(&s, "knee_l") > 110.0 && max_bend(&s, "knee_r") > 110.0, "{id} knees tuck");
        assert!(max_bend(&s, "hip_l") > 100.0 && max_bend(&s, "hip_r") > 100.0, "{id} hips tuck");
    }
    let (_, s) = sampled("M1", 400);
    for j in ["hip_l", "hip_r", "knee_l", "knee_r"] {
        assert!(max_bend(&s, j) < 20.0, "M1 is straight, but {j} bends {} degrees", max_bend(&s, j));
    }
}

#[test]
fn twists_happen_with_a_straight_body_and_arms_in() {
    // While the twist rate is high, hips and knees are nearly straight and the arms are close to the body.
    for id in ["M4", "M5", "M7"] {
        let (_, samples) = sampled(id, 800);
        for s in &samples {
            // Twist rate about the root's long axis above 0.8 turns per second.
            if s.joints[0].omega.y.abs() > 2.0 * PI * 0.8 {
                for j in ["hip_l", "knee_l", "hip_r", "knee_r"] {
                    let i = joint_index(j).unwrap();
                    let bend = salto::math::log_rv(&s.joints[i].q).norm().to_degrees();
                    assert!(bend < 35.0, "{id}: {j} bent {bend} degrees while twisting");
                }
            }
        }
    }
}

#[test]
fn take_off_and_landing_are_upright_except_m6_on_the_back() {
    for id in PAPER_MOVES {
        let (_, s) = sampled(id, 10);
        let tilt_from_vertical = |s: &MotionSample<f64>| {
            (rotation_matrix(&s.joints[0].q) * Vec3::y()).dot(&Vec3::y()).clamp(-1.0, 1.0).acos().to_degrees()
        };
        assert!(tilt_from_vertical(&s[0]) < 5.0, "{id} takes off upright");
        let last = s.last().unwrap();
        if id == "M6" {
            let face = rotation_matrix(&last.joints[0].q) * Vec3::z();
            assert!((tilt_from_vertical(last) - 90.0).abs() < 10.0, "M6 lands lying");
            assert!(face.y > 0.9, "M6 lands on the back, face up");
        } else {
            assert!(tilt_from_vertical(last) < 5.0, "{id} lands upright");
        }
    }
}

#[test]
fn the_centre_of_mass_follows_the_ballistic_path() {
    // Independent composition of the segment poses (tests/common) against s(t) = s0 + v t + g t^2/2.
    let b = body();
    for id in ["M1", "M5", "M7"] {
        let m = library_move(id).unwrap();
        let motion = Motion::interpolate(&m, &b).unwrap();
        let mut ws = Workspace::default();
        let (s0, v0) = (m.takeoff_position(), m.takeoff_velocity());
        for k in 0..=50 {
            let t = m.flight_time() * k as f64 / 50.0;
            let expected = s0 + v0 * t + b.gravity * (0.5 * t * t);
            let com = body_com(&b, &motion.sample(&b, t, &mut ws));
            assert!((com - expected).norm() < 1e-13 * (1.0 + expected.norm()), "{id} at {t}");
            let vel = Vec3::from(derivative(
                |t| arr(&body_com(&b, &motion.sample(&b, t, &mut Workspace::default()))),
                t,
                1e-4,
            ));
            assert!((vel - (v0 + b.gravity * t)).norm() < 1e-7, "{id} centre-of-mass velocity at {t}");
        }
    }
}

#[test]
fn the_moves_have_the_papers_keyframe_counts_and_take_off() {
    let counts: Vec<usize> = PAPER_MOVES.iter().map(|id| library_move(id).unwrap().keyframe_count()).collect();
    assert_eq!(counts, [5, 7, 8, 9, 11, 11, 13]);
    for id in PAPER_MOVES {
        let m = library_move(id).unwrap();
        assert_eq!(m.spec.takeoff.com_position, [0.0, 1.0, 0.0]);
        assert_eq!(m.spec.takeoff.com_velocity, [0.15, 10.0, 0.15]);
        assert_eq!(m.flight_time(), 2.04);
    }
}

#[test]
fn the_quadrature_has_converged() {
    // Refining the composite Gauss-Legendre rule fourfold changes the objective by under 1e-6 relative.
    let b = body();
    for id in ["M1", "M7"] {
        let motion = Motion::interpolate(&library_move(id).unwrap(), &b).unwrap();
        let coarse = evaluate(&b, &motion).objective;
        let fine = evaluate_with(&b, &motion, 4 * SUBINTERVALS).objective;
        assert!(((coarse - fine) / fine).abs() < 1e-6, "{id}: {coarse} vs {fine}");
    }
}

#[test]
fn objective_and_mean_wrench_agree_with_a_direct_sum() {
    // Independent estimate: trapezoidal rule on a fine uniform grid of the same root wrench.
    let b = body();
    let motion = Motion::interpolate(&library_move("M3").unwrap(), &b).unwrap();
    let e = evaluate(&b, &motion);
    let n = 20_000;
    let t_end = motion.flight_time();
    let mut ws = Workspace::default();
    let values: Vec<(f64, f64)> = (0..=n)
        .map(|k| {
            let t = t_end * k as f64 / n as f64;
            let f = salto::objective::root_wrench_at(&b, &motion, t, &mut ws);
            (f.norm_squared(), f.norm_squared().sqrt())
        })
        .collect();
    let h = t_end / n as f64;
    let trap = |g: &dyn Fn(&(f64, f64)) -> f64| {
        h * (values.iter().map(g).sum::<f64>() - 0.5 * (g(&values[0]) + g(&values[n])))
    };
    let objective = trap(&|v| v.0);
    let mean = trap(&|v| v.1) / t_end;
    assert!(((e.objective - objective) / objective).abs() < 1e-5, "{} vs {objective}", e.objective);
    // |F| has kinks where the residual changes sign (M3 turns in one plane), which the Gauss rule resolves to
    // ~1e-3 only; the smooth |F|^2 of the objective converges much faster.
    assert!(((e.mean_root_wrench - mean) / mean).abs() < 2e-3, "{} vs {mean}", e.mean_root_wrench);
    assert!(e.mean_root_force < 1e-9, "the ballistic root translation leaves no net force");
}

#[test]
fn the_dive_takes_off_from_the_platform_and_enters_the_water_head_first() {
    // DESIGN.md section 6: M5 with its last two keyframes edited into an entry, 10 keyframes, take-off (0, 6, 0) m
    // at (0, 4, -0.5) m/s.
    let (m, s) = sampled("dive5m", 60);
    assert_eq!(m.keyframe_count(), 10);
    assert_eq!((m.spec.takeoff.com_position, m.spec.takeoff.com_velocity), ([0.0, 6.0, 0.0], [0.0, 4.0, -0.5]));
    let long_axis = |s: &MotionSample<f64>| rotation_matrix(&s.joints[0].q) * Vec3::y();
    assert!(long_axis(&s[0]).y > 0.99, "upright on the platform");
    assert!(long_axis(s.last().unwrap()).y < -0.99, "vertical, head down at the entry");
    let before_entry = rotation_matrix(&library_move("dive5m").unwrap().keys[8][0]) * Vec3::y();
    assert!(before_entry.y.abs() < 0.2, "second-to-last keyframe nearly horizontal");
    // The centre of mass ends about a metre above the water, moving away from the platform (-z).
    let b = body();
    let motion = Motion::interpolate(&m, &b).unwrap();
    let end = body_com(&b, &motion.sample(&b, m.flight_time(), &mut Workspace::default()));
    assert!((end.y - 1.0).abs() < 0.1 && end.z < -0.5, "{end:?}");
}
