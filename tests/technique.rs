//! The physical model's technique: corrections of the designed joint curves that let the free flight meet the
//! keyframes, found by the solver and judged by the physics check, which knows nothing of how they were found.

mod common;

use std::sync::Arc;

use salto::check::check_motion;
use salto::model::{Body, ParameterSet, JOINT_NAMES};
use salto::motion::angles::root_angles;
use salto::motion::technique::Technique;
use salto::motion::{library_move, Motion, Move};
use salto::optimize::free_flight::fly;
use salto::optimize::physical_model::{solve_physical, KEYFRAME_TOLERANCE_DEG, LANDING_TOLERANCE_DEG};
use salto::optimize::run::{optimize_move, ModelChoice};
use salto::optimize::sqp::{Options, Status};

fn options() -> Options {
    common::solver_options()
}

fn body() -> Body<f64> {
    Body::new(&ParameterSet::default()).unwrap()
}

#[test]
fn a_design_that_flies_its_keyframes_gets_no_technique() {
    // M1's keyframes are met by the take-off momentum and the keyframe times alone: nothing to steer.
    let body = body();
    let m = library_move("M1").unwrap();
    let out = solve_physical(&m, &body, &options(), &mut |_| {}).unwrap();
    assert_eq!(out.status, Status::Converged);
    assert!(out.technique.is_none() && out.unmet.is_empty(), "{:?} {:?}", out.technique, out.unmet);
    assert!(out.motion.technique.is_none());
}

/// The root's [somersault, tilt, twist] (degrees) at each of `times` of `motion` flown from its take-off
/// orientation with momentum `h`, followed continuously from take-off.
fn flown_angles(body: &Body<f64>, motion: &Motion<f64>, h: salto::math::Vec3<f64>) -> Vec<[f64; 3]> {
    let q0 = motion.joint_states(0.0)[0].q;
    let flight = fly(body, motion, q0, h);
    let mut angles = root_angles(&q0, [0.0; 3]);
    let mut out = vec![angles];
    let mut next = 1;
    for (t, q) in flight.times.iter().zip(&flight.orientations).skip(1) {
        angles = root_angles(q, angles);
        if next < motion.times.len() && *t == motion.times[next] {
            out.push(angles);
            next += 1;
        }
    }
    out
}

#[test]
fn a_flight_steered_by_one_arm_is_found_again_from_a_design_with_both_arms_alike() {
    // Fly M1 (a layout somersault, arms alike) with the left arm swung out and back and the hips turned, and write
    // the orientations that flight passes through as the keyframes of a design whose joints are M1's own: the
    // joints alone no longer reach them, and the solver must find a technique that does.
    let body = body();
    let mut spec = library_move("M1").unwrap().spec;
    spec.keep_flight_time = true;
    let m = Move::from_spec(spec.clone()).unwrap();
    let plain = solve_physical(&m, &body, &options(), &mut |_| {}).unwrap();
    let mut motion = Motion::interpolate(&m, &body).unwrap();
    motion.stops = true;
    let axes = [(JOINT_NAMES.iter().position(|&n| n == "shoulder_l").unwrap(), 1), (1, 2)];
    let mut known = Technique::zero(&axes, m.flight_time());
    let k = known.intervals;
    for i in 0..k {
        let s = (std::f64::consts::PI * (i as f64 + 1.0) / (k as f64 + 1.0)).sin();
        known.coefficients[i] = 0.5 * s;
        known.coefficients[k + i] = -0.3 * s * s;
    }
    motion.technique = Some(Arc::new(known));
    let angles = flown_angles(&body, &motion, plain.momentum);
    for (kf, a) in spec.keyframes.iter_mut().zip(&angles) {
        (kf.root.somersault, kf.root.tilt, kf.root.twist) = (a[0], a[1], a[2]);
    }
    let target = Move::from_spec(spec).unwrap();
    // The design's joints alone miss the flown orientations by far more than the tolerance ...
    let interpolated = Motion { stops: true, ..Motion::interpolate(&target, &body).unwrap() };
    let untouched = flown_angles(&body, &interpolated, plain.momentum);
    let apart = angles.iter().zip(&untouched).map(|(a, b)| (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max));
    assert!(apart.fold(0.0, f64::max) > 3.0 * KEYFRAME_TOLERANCE_DEG);
    // ... and the technique the solver finds meets them.
    let out = solve_physical(&target, &body, &options(), &mut |_| {}).unwrap();
    assert!(out.technique.is_some(), "the solver steers");
    assert_eq!(out.status, Status::Converged, "{:?}", out.unmet);
    let check = check_motion(&body, &target, &out.motion).unwrap();
    let n = check.keyframes.len();
    for k in &check.keyframes[1..n - 1] {
        assert!(k.root_degrees <= KEYFRAME_TOLERANCE_DEG, "{k:?}");
    }
    assert!(check.keyframes[n - 1].root_degrees <= LANDING_TOLERANCE_DEG, "{:?}", check.keyframes[n - 1]);
    assert!(check.verdict.newton, "{:?}", check.verdict.reasons);
    // Its steering within every joint's strength (the kept flight time leaves the landing pose above the bed, which
    // the check notes).
    let hardest = check.joint_moments.iter().map(|j| j.ratio).fold(0.0, f64::max);
    assert!(hardest <= 1.0, "a joint at {hardest} of its strength");
}

#[test]
fn a_joint_the_move_locks_is_left_as_designed() {
    // M4's keyframes need a technique; with its spine and shoulders locked the solver steers with the rest, and
    // the locked joints move exactly as their keyframe curves say.
    let body = body();
    let mut spec = library_move("M4").unwrap().spec;
    let locked = ["spine", "shoulder_l", "shoulder_r"];
    spec.technique.lock = locked.iter().map(|s| s.to_string()).collect();
    let m = Move::from_spec(spec).unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let changes = r.report.technique.as_ref().expect("M4 is steered");
    assert!(!changes.is_empty() && changes.iter().all(|c| !locked.contains(&c.joint.as_str())), "{changes:?}");
    let design = Motion { technique: None, root_rule: None, ..r.after.clone() };
    let t_end = r.after.flight_time();
    for j in locked.map(|n| JOINT_NAMES.iter().position(|&x| x == n).unwrap()) {
        for k in 0..=100 {
            let t = t_end * k as f64 / 100.0;
            let (got, want) = (r.after.joint_states(t)[j], design.joint_states(t)[j]);
            assert!((got.q.coords - want.q.coords).norm() < 1e-12, "{} at {t}", JOINT_NAMES[j]);
            assert!((got.omega - want.omega).norm() < 1e-12, "{} at {t}", JOINT_NAMES[j]);
        }
    }
}

#[test]
fn a_technique_naming_no_joint_is_refused_naming_it() {
    let mut spec = library_move("M1").unwrap().spec;
    spec.technique.steer = vec!["tail".into()];
    let e = Move::from_spec(spec).unwrap_err();
    assert!(e.to_string().contains("'tail'"), "{e}");
}

#[test]
fn a_keyframe_the_move_locks_keeps_its_pose_exactly() {
    // M4's technique moves its keyframes' poses by up to the pose bound; with its keyframes 3 and 4 locked the
    // corrections vanish there (every joint's pose as written, to the fit's constraint tolerance) and steer
    // elsewhere.
    let body = body();
    let mut spec = library_move("M4").unwrap().spec;
    for k in [2, 3] {
        spec.keyframes[k].locked = true;
    }
    let m = Move::from_spec(spec).unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let technique = r.after.technique.as_ref().expect("M4 is steered");
    let times = &r.report.keyframe_times_after;
    let largest = |k: usize| technique.corrections(times[k]).iter().map(|c| c[0].abs()).fold(0.0, f64::max);
    for k in [2, 3] {
        assert!(largest(k).to_degrees() < 1e-3, "keyframe {}: {} degrees", k + 1, largest(k).to_degrees());
    }
    let elsewhere = (1..times.len()).filter(|k| ![2, 3].contains(k)).map(largest).fold(0.0, f64::max);
    assert!(elsewhere.to_degrees() > 0.5, "the technique moves no other keyframe: {elsewhere}");
    let unmet_pose = r.report.unmet.iter().any(|u| matches!(u, salto::optimize::physical_model::Unmet::Pose { .. }));
    assert!(!unmet_pose, "{:?}", r.report.unmet);
}

#[test]
fn a_keyframe_missed_names_the_bounds_that_hold_it_and_they_are_at_them() {
    // M5 misses a keyframe with its technique's corrections at their bound at other keyframes: the report names
    // those, and each named pose is at its bound in the motion itself; the poses not named are not.
    use salto::optimize::physical_model::{Unmet, POSE_BOUND_DEG};
    use salto::optimize::physical_problem::{Held, HELD_SHARE};
    let body = body();
    let m = library_move("M5").unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let held = r.report.unmet.iter().find_map(|u| match u {
        Unmet::Keyframe { held, .. } => Some(held.clone()),
        _ => None,
    });
    let held = held.expect("M5 misses a keyframe");
    let technique = r.after.technique.as_ref().expect("M5 is steered");
    let times = &r.report.keyframe_times_after;
    let largest = |k: usize| technique.corrections(times[k]).iter().map(|c| c[0].abs()).fold(0.0, f64::max);
    let named: Vec<usize> = held
        .iter()
        .filter_map(|h| match h {
            Held::Pose { keyframe, .. } => Some(keyframe - 1),
            _ => None,
        })
        .collect();
    assert!(!named.is_empty(), "{held:?}");
    for k in 1..times.len() {
        let degrees = largest(k).to_degrees();
        let at_bound = (HELD_SHARE * POSE_BOUND_DEG..=POSE_BOUND_DEG + 1e-6).contains(&degrees);
        assert_eq!(named.contains(&k), at_bound, "keyframe {}: {degrees} degrees, named {named:?}", k + 1);
    }
}
