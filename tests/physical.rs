//! The physical model: Newton's laws exact, measured by the physics check (full inverse dynamics and momentum,
//! which know nothing of how the motion was made), the keyframes met where physics allows, the skill kept.

mod common;

use salto::check::check_motion;
use salto::model::{Body, ParameterSet};
use salto::motion::angles::root_angles;
use salto::motion::{library_move, MIN_KEYFRAME_GAP};
use salto::optimize::run::{optimize_move, ModelChoice};
use salto::optimize::sqp::Options;

fn options() -> Options {
    common::solver_options()
}

#[test]
fn a_layout_somersault_meets_every_keyframe_with_newton_exact() {
    let params = ParameterSet::default();
    let body = Body::new(&params).unwrap();
    let m = library_move("M1").unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    assert_eq!(r.report.status, "converged");
    let check = check_motion(&body, &m, &r.after).unwrap();
    assert!(check.residual.wrench_rms_over_weight < 1e-9, "{:?}", check.residual);
    assert!(check.angular_momentum.change_percent < 1e-6);
    for k in &check.keyframes {
        assert!(k.root_degrees < 1e-3 && k.worst_joint_degrees < 1e-3, "{k:?}");
    }
    // The keyframe interpolation it started from does not obey Newton's laws.
    let before = check_motion(&body, &m, &r.before).unwrap();
    assert!(before.residual.wrench_rms_over_weight > 1e-3);
    let times = &r.report.keyframe_times_after;
    assert!(times.windows(2).all(|w| w[1] - w[0] >= MIN_KEYFRAME_GAP), "{times:?}");
    // The keyframe motion's take-off pose reaches below the bed; the physical flight starts standing on it, as
    // high as that takes, and lasts until the landing pose stands on it.
    assert!(before.contact.takeoff_clearance < -0.03, "{:?}", before.contact);
    assert!(
        check.contact.takeoff_clearance.abs() < 1e-9 && check.contact.landing_clearance.abs() < 1e-6,
        "{:?}",
        check.contact
    );
    let lift = r.report.takeoff_height_after.unwrap() - r.report.takeoff_height_before.unwrap();
    assert!((lift + before.contact.takeoff_clearance).abs() < 1e-9, "lift {lift}");
    assert!(r.after.flight_time() > r.before.flight_time(), "a higher take-off flies longer to the same bed");
}

#[test]
fn a_twisting_somersault_lands_with_its_somersault_and_twist() {
    // Landing in the last keyframe's orientation does not say how many turns were made on the way: follow the
    // somersault and twist angles continuously through the flight and compare with the design (M5: one front
    // somersault, one and a half twists; its arms move alike, so the twist must come from the take-off momentum
    // and the athlete's steering).
    let params = ParameterSet::default();
    let body = Body::new(&params).unwrap();
    let m = library_move("M5").unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let landing_unmet =
        r.report.unmet.iter().any(|u| matches!(u, salto::optimize::physical_model::Unmet::Landing { .. }));
    assert!(!landing_unmet, "{:?}", r.report.unmet);
    let t_end = r.after.flight_time();
    let mut angles = root_angles(&r.after.joint_states(0.0)[0].q, [0.0; 3]);
    for k in 1..=800 {
        angles = root_angles(&r.after.joint_states(t_end * k as f64 / 800.0)[0].q, angles);
    }
    let [somersault, tilt, twist] = angles;
    assert!((somersault - 360.0).abs() < 1.0 && tilt.abs() < 1.0 && (twist - 540.0).abs() < 1.0, "{angles:?}");
    let check = check_motion(&body, &m, &r.after).unwrap();
    assert!(check.residual.wrench_rms_over_weight < 1e-9 && check.angular_momentum.change_percent < 1e-6);
    // M5's keyframe curves alone bend the elbows 9 degrees past straight (straight at two keyframes, then 110
    // degrees): the joints' stops hold them in range, and nothing else stands in the way of a human doing it.
    let outside: Vec<_> = check.joint_ranges.iter().filter(|j| j.excess > 0.0).collect();
    assert!(outside.is_empty(), "{outside:?}");
    assert!(check.verdict.humanly_possible, "{:?}", check.verdict.reasons);
    // A contact twist alone twists from take-off and misses an interior keyframe's orientation by 120 degrees;
    // the technique (the arms, hips and trunk steering, as an athlete tilts into a twist) brings the twist near
    // where the keyframes have it.
    let changes = r.report.technique.as_ref().expect("M5 is steered");
    assert!(changes.iter().any(|c| c.degrees.abs() > 5.0), "{changes:?}");
    let n = check.keyframes.len();
    let worst = check.keyframes[1..n - 1].iter().map(|k| k.root_degrees).fold(0.0, f64::max);
    assert!(worst < 30.0, "the worst interior keyframe is missed by {worst} degrees");
    if r.report.status != "converged" {
        assert!(!r.report.unmet.is_empty(), "an unconverged fit says which tolerance it misses");
    }
}

#[test]
fn a_double_somersault_with_a_rudolph_keeps_its_skill() {
    // M7's keyframes twist with no tilt to twist from, and the mean momentum of its keyframe motion lies in the
    // basin of a flight that twists the wrong way. The twist the skill needs must come from the take-off momentum
    // (a contact twist); where the landing cannot be met exactly the status says so, but the turns stay the design's.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let m = library_move("M7").unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let check = check_motion(&body, &m, &r.after).unwrap();
    assert!(check.verdict.newton && check.verdict.skill_kept, "{:?} {:?}", check.turns, check.verdict.reasons);
    // The tuck's spin pulls the legs out; the hands on the shins share holding them with the hip and trunk
    // flexors, which alone would need more than their strength.
    assert!(check.verdict.humanly_possible, "{:?}", check.verdict.reasons);
    assert!(check.grips.iter().any(|g| g.held_seconds > 0.1), "{:?}", check.grips);
    assert!(check.grips.iter().all(|g| g.ratio < 1.0), "{:?}", check.grips);
    if r.report.status != "converged" {
        assert_eq!(r.report.status, "infeasible", "stationary but not landed");
    }
    // M7 never keyframes the lumbar joint: its retimed curve stays at rest through the whole flight (no wiggle for
    // a coach to read as technique), and the lumbar joint moves only where the technique steers with it, which
    // the report then says.
    let still = |j: usize| m.keys.iter().all(|k| salto::math::rotation_angle_between(&k[j], &m.keys[0][j]) < 1e-12);
    let unkeyed: Vec<usize> = (1..salto::model::NSEG).filter(|&j| still(j)).collect();
    assert_eq!(unkeyed, [1], "the lumbar joint alone is never keyframed");
    let design = salto::motion::Motion { technique: None, root_rule: None, ..r.after.clone() };
    let steered_lumbar = r.report.technique.iter().flatten().any(|c| c.joint == "lumbar");
    let t_end = r.after.flight_time();
    let mut moved_most: f64 = 0.0;
    for k in 0..=200 {
        let t = t_end * k as f64 / 200.0;
        let lumbar = design.joint_states(t)[1];
        let moved = salto::math::rotation_angle_between(&lumbar.q, &m.keys[0][1]);
        assert!(moved < 1e-9 && lumbar.omega.norm() < 1e-9, "the lumbar curve moves {moved} rad at sample {k}");
        moved_most = moved_most.max(salto::math::rotation_angle_between(&r.after.joint_states(t)[1].q, &m.keys[0][1]));
    }
    assert_eq!(moved_most > 1e-3, steered_lumbar, "the lumbar joint moves {moved_most} rad");
}

#[test]
fn retimed_keyframes_keep_the_joints_in_their_ranges() {
    // Moving M4's keyframe times to fit its twist lets the curves between them swing the knees past straight
    // unless the fit holds every joint to its range of motion.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let m = library_move("M4").unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    assert!(["converged", "infeasible"].contains(&r.report.status.as_str()), "{}", r.report.status);
    let check = check_motion(&body, &m, &r.after).unwrap();
    let outside: Vec<_> = check.joint_ranges.iter().filter(|j| j.excess > 0.0).collect();
    assert!(outside.is_empty(), "{outside:?}");
    assert!(check.verdict.humanly_possible && check.verdict.skill_kept, "{:?}", check.verdict.reasons);
}

#[test]
fn a_design_past_a_hinge_on_every_axis_flies_held_inside_its_range() {
    // A layout whose middle keyframe bends the right knee backwards, sideways and twists it, each past its range:
    // the keyframe motion shows it, the physical model's stops hold the knee inside on every axis.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let mut spec = library_move("M1").unwrap().spec;
    let middle = spec.keyframes.len() / 2;
    spec.keyframes[middle].joints.insert("knee_r".into(), [-12.0, 9.0, 16.0]);
    let m = salto::motion::Move::from_spec(spec).unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let knee = |check: &salto::check::PhysicsCheck| {
        check.joint_ranges.iter().filter(|j| j.joint == "knee_r").map(|j| j.excess).collect::<Vec<_>>()
    };
    let before = knee(&check_motion(&body, &m, &r.before).unwrap());
    assert!(before.iter().all(|&e| e > 3.0), "the design is past the knee's range on every axis: {before:?}");
    let check = check_motion(&body, &m, &r.after).unwrap();
    assert_eq!(knee(&check), [0.0; 3]);
    assert!(check.residual.wrench_rms_over_weight < 1e-9, "{:?}", check.residual);
}

/// Whether the only joints past their strength are those the dive's designed arm swing at take-off loads (arms
/// from overhead to the chest in 0.3 s): within strength on every axis, a little past it with the axes combined.
fn only_the_dives_arm_swing(check: &salto::check::PhysicsCheck) -> bool {
    use salto::check::Finding;
    check.verdict.findings.iter().all(|f| match f {
        Finding::JointMoment { joint, time, ratio, .. } => {
            let j = check.joint_moments.iter().find(|j| j.joint == *joint).expect("a finding names a joint");
            *time < 0.15 && *ratio < 1.1 && j.shares.iter().all(|&s| s <= 1.0)
        }
        Finding::Turns { .. } | Finding::LandingOrientation { .. } => true,
        _ => false,
    })
}

#[test]
fn the_dive_says_which_keyframe_and_landing_it_misses() {
    // The dive's keyframes move both arms alike: from its take-off's contact twist alone it twists a tenth of a
    // turn too far and lands 53 degrees from its last keyframe's orientation. The technique the fit finds within
    // the body's strength still misses a keyframe and the landing, and the report says which, by how much.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let m = library_move("dive5m").unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let check = check_motion(&body, &m, &r.after).unwrap();
    assert!(check.verdict.newton && only_the_dives_arm_swing(&check), "{:?}", check.verdict.reasons);
    if r.report.status != "converged" {
        use salto::optimize::physical_model::Unmet;
        assert_eq!(r.report.status, "infeasible");
        // The check measures the rotation between orientations, the report the three angles' misses combined:
        // near one another where both are a few tens of degrees.
        let n = check.keyframes.len();
        let near = |a: f64, b: f64| (a - b).abs() < 1.0 + 0.05 * b;
        for u in &r.report.unmet {
            match u {
                Unmet::Keyframe { keyframe, degrees, .. } => {
                    assert!(near(check.keyframes[keyframe - 1].root_degrees, *degrees), "{u:?}")
                }
                Unmet::Landing { degrees, .. } => assert!(near(check.keyframes[n - 1].root_degrees, *degrees), "{u:?}"),
                Unmet::Pose { .. } => {}
                Unmet::Strength { joint, share, .. } => {
                    assert!(*joint == check.hardest_joint.joint && (share - check.hardest_joint.ratio).abs() < 1e-12)
                }
                Unmet::Range { .. } => panic!("the dive stays in every joint's range: {u:?}"),
            }
        }
        assert!(!r.report.unmet.is_empty());
    }
}

#[test]
fn a_design_whose_fit_changes_its_flight_grid_is_fitted_to_the_end() {
    // M7 with its lower back rounded in the tuck: the arm fit moves its keyframe times far enough that its flights
    // take a different number of integration steps, while its strength term must keep one length.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let mut spec = library_move("M7").unwrap().spec;
    for k in spec.keyframes.iter_mut().filter(|k| (0.3..0.7).contains(&k.t)) {
        k.joints.insert("lumbar".into(), [20.0, 0.0, 0.0]);
    }
    let m = salto::motion::Move::from_spec(spec).unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    assert!(["converged", "infeasible"].contains(&r.report.status.as_str()), "{}", r.report.status);
    let check = check_motion(&body, &m, &r.after).unwrap();
    assert!(check.verdict.newton, "{:?}", check.verdict.reasons);
}

#[test]
fn a_move_that_keeps_its_flight_time_flies_it_and_lands_where_that_ends() {
    // M6 lands on its back: from a standing take-off that takes longer than its 2.04 s. By default the physical
    // model flies until the back reaches the bed; a move file that keeps its flight time flies 2.04 s and the
    // check says where that leaves the body.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let spec = library_move("M6").unwrap().spec;
    assert!(!spec.keep_flight_time && !serde_json::to_string(&spec).unwrap().contains("keep_flight_time"));
    let mut kept = spec.clone();
    kept.keep_flight_time = true;
    let text = serde_json::to_string(&kept).unwrap();
    assert_eq!(serde_json::from_str::<salto::motion::MoveSpec>(&text).unwrap(), kept);
    for (spec, keeps) in [(spec, false), (kept, true)] {
        let m = salto::motion::Move::from_spec(spec).unwrap();
        let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
        let check = check_motion(&body, &m, &r.after).unwrap();
        let landing = check.contact.landing_clearance;
        if keeps {
            assert!((r.after.flight_time() - m.flight_time()).abs() < 1e-12, "{}", r.after.flight_time());
            assert!(landing > 0.5 && !check.verdict.humanly_possible, "lands {landing} m above the bed");
        } else {
            assert!(r.after.flight_time() > m.flight_time() + 0.05, "{}", r.after.flight_time());
            assert!(landing.abs() < 0.03, "lands {landing} m from the bed");
        }
    }
}

#[test]
fn every_move_optimised_obeys_newton_and_a_human_could_do_it_with_its_skill() {
    // The physical model's promise on every shipped move, judged by the physics check's own inverse dynamics and
    // momentum: Newton's laws to rounding, every joint within its range and strength (the hands' grip included),
    // the take-off standing on its surface and the landing reaching its own, the designed somersaults and twists.
    let body = Body::new(&ParameterSet::default()).unwrap();
    for id in salto::motion::move_ids() {
        let m = library_move(id).unwrap();
        let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
        let status = r.report.status.as_str();
        assert!(["converged", "infeasible", "iteration_limit"].contains(&status), "{id}: {status}");
        assert_eq!(status == "converged", r.report.unmet.is_empty(), "{id}: {:?}", r.report.unmet);
        // The technique's bound on the keyframes' poses is a constraint of the fit: it holds however the fit ends.
        let pose = r.report.unmet.iter().find(|u| matches!(u, salto::optimize::physical_model::Unmet::Pose { .. }));
        assert!(pose.is_none(), "{id}: {pose:?}");
        let check = check_motion(&body, &m, &r.after).unwrap();
        assert!(check.residual.wrench_rms_over_weight < 1e-9, "{id}: {:?}", check.residual);
        assert!(check.angular_momentum.change_percent < 1e-6, "{id}: {:?}", check.angular_momentum);
        let v = &check.verdict;
        // The dive's steering would ask a joint for more than its strength: its flight keeps the design's joints
        // and misses its landing by more than the skill's tolerance (the report says so), and its designed arm
        // swing asks two joints for a little more than their strength at take-off.
        let dive = id == "dive5m" && only_the_dives_arm_swing(&check);
        assert!(v.newton && ((v.humanly_possible && v.skill_kept) || dive), "{id}: {:?}", v.reasons);
        let c = &check.contact;
        assert!(c.takeoff_clearance.abs() < 0.03 && c.landing_clearance.abs() < 0.03, "{id}: {c:?}");
    }
}

#[test]
fn a_joint_keyframed_at_a_gimbal_lock_flies_exact_and_is_judged_out_of_its_range() {
    // A hip at exactly 90 degrees of abduction (40 past its range): cos(90 degrees) in the stop's rates.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let mut spec = library_move("M1").unwrap().spec;
    for k in &mut spec.keyframes[1..4] {
        k.joints.insert("hip_l".into(), [0.0, 90.0, 0.0]);
    }
    let m = salto::motion::Move::from_spec(spec).unwrap();
    let r = optimize_move(&m, &body, ModelChoice::Physical, &options(), &mut |_| {}).unwrap();
    let check = check_motion(&body, &m, &r.after).unwrap();
    assert!(check.verdict.newton, "{:?}", check.verdict.reasons);
    let hip = check.joint_ranges.iter().find(|j| j.joint == "hip_l" && j.axis == "abduction").unwrap();
    assert!(hip.greatest > 89.0 && hip.excess > 39.0 && !check.verdict.humanly_possible, "{hip:?}");
}
