//! The physics check against physics computed another way, and against motions built to break one rule each.

mod common;

use salto::check::{check_motion, Finding, PhysicsCheck, CONTACT_TOLERANCE};
use salto::dynamics::{rest_pass, root_wrench, Workspace};
use salto::math::Vec3;
use salto::model::solids::segment_semi_axes;
use salto::model::{Body, ParameterSet, NSEG};
use salto::motion::move_file::{KeyframeSpec, RootAngles};
use salto::motion::{library_move, Motion, Move, MoveSpec};
use salto::objective::quadrature_nodes;

fn check(spec: MoveSpec) -> (PhysicsCheck, Move, Motion<f64>) {
    let params = ParameterSet::default();
    let body = Body::new(&params).unwrap();
    let m = Move::from_spec(spec).unwrap();
    let motion = Motion::interpolate(&m, &body).unwrap();
    (check_motion(&body, &m, &motion).unwrap(), m, motion)
}

fn spec(id: &str) -> MoveSpec {
    library_move(id).unwrap().spec
}

#[test]
fn the_change_of_angular_momentum_is_the_integral_of_the_residual_moment() {
    // M7's keyframe interpolation breaks conservation badly. H(T) - H(0) from the check's momentum must equal the
    // integral of the root wrench's moment about the centre of mass, computed here by the one-pass wrench.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let (r, _, motion) = check(spec("M7"));
    let mut ws = Workspace::default();
    let mut integral = Vec3::zeros();
    for (t, w) in quadrature_nodes(&motion.times) {
        let (_, [c, _, _]) = rest_pass(&body, motion.joint_states(t), &mut ws);
        let f = root_wrench(&body, motion.joint_states(t), motion.com_path.acceleration, &mut ws);
        integral += (f.moment - c.cross(&f.force)) * w;
    }
    let change = Vec3::from(r.angular_momentum.landing) - Vec3::from(r.angular_momentum.takeoff);
    assert!(integral.norm() > 1.0, "the test needs a motion that breaks conservation: {integral}");
    assert!((change - integral).norm() < 1e-3 * integral.norm(), "{change} vs {integral}");
    assert!(!r.verdict.newton);
    assert!(r.verdict.reasons.iter().any(|s| s.starts_with("angular momentum")));
}

#[test]
fn a_body_spinning_stiffly_about_a_principal_axis_obeys_newton() {
    // Every joint in the reference pose (left-right symmetric, so the lateral axis is principal) and the
    // somersault at a constant rate: torque-free rotation, no residual, constant momentum.
    let mut s = spec("M1");
    let n = s.keyframes.len();
    s.keyframes = (0..n)
        .map(|k| {
            let f = k as f64 / (n - 1) as f64;
            let root = RootAngles { somersault: -360.0 * f, ..RootAngles::default() };
            KeyframeSpec { t: s.flight_time * f, root, joints: Default::default(), locked: false }
        })
        .collect();
    let (r, _, _) = check(s);
    assert!(r.verdict.newton, "{:?}", r.verdict.reasons);
    assert!(r.residual.wrench_rms_over_weight < 1e-6, "{}", r.residual.wrench_rms_over_weight);
    assert!(r.angular_momentum.max_drift_percent < 1e-4, "{}", r.angular_momentum.max_drift_percent);
}

#[test]
fn a_hyperextended_knee_is_flagged_by_name() {
    let mut s = spec("M1");
    for k in &mut s.keyframes[1..3] {
        k.joints.insert("knee_l".into(), [-20.0, 0.0, 0.0]);
    }
    let (r, _, _) = check(s);
    let knee = r.joint_ranges.iter().find(|e| e.joint == "knee_l" && e.axis == "flexion").unwrap();
    assert!(knee.least <= -19.9 && knee.excess >= 14.9, "{knee:?}");
    assert!(r.verdict.reasons.iter().any(|s| s.starts_with("knee_l flexion")), "{:?}", r.verdict.reasons);
    assert!(!r.verdict.humanly_possible);
    // The same as data for the page to word: the joint, the axis and the excess.
    let found =
        r.verdict.findings.iter().any(
            |f| matches!(f, Finding::JointRange { joint: "knee_l", axis: "flexion", excess, .. } if *excess >= 14.9),
        );
    assert!(found && r.verdict.findings.len() == r.verdict.reasons.len(), "{:?}", r.verdict.findings);
    let other = r.joint_ranges.iter().find(|e| e.joint == "knee_r" && e.axis == "flexion").unwrap();
    assert_eq!(other.excess, 0.0, "{other:?}");
}

#[test]
fn a_hip_swung_faster_than_its_muscles_allow_is_flagged_by_name() {
    // Five swings of 60 degrees in 0.1 s each: about 1000 rad/s^2 on a leg of about 1 kg m^2 about the hip.
    let mut s = spec("M1");
    let first = s.keyframes[0].clone();
    let mut swings: Vec<KeyframeSpec> = (1..5)
        .map(|k| {
            let mut key = first.clone();
            key.t = 0.1 * k as f64;
            key.root.somersault = -90.0 * key.t / s.keyframes[1].t;
            key.joints.insert("hip_l".into(), [if k % 2 == 1 { 60.0 } else { 0.0 }, 0.0, 0.0]);
            key
        })
        .collect();
    let rest = s.keyframes.split_off(1);
    s.keyframes.append(&mut swings);
    s.keyframes.extend(rest);
    let (r, _, _) = check(s);
    let hip = r.joint_moments.iter().find(|j| j.joint == "hip_l").unwrap();
    assert!(hip.peak > 500.0 && hip.ratio > 1.0, "{hip:?}");
    assert!(r.verdict.reasons.iter().any(|s| s.starts_with("hip_l:")), "{:?}", r.verdict.reasons);
    assert!(!r.verdict.humanly_possible);
}

#[test]
fn the_lowest_point_is_that_of_the_solids_on_independent_kinematics() {
    let params = ParameterSet::default();
    let body = Body::new(&params).unwrap();
    let (r, _, motion) = check(spec("M1"));
    let axes = segment_semi_axes(&params);
    let mut ws = Workspace::default();
    let lowest = |t: f64, ws: &mut Workspace<f64>| {
        let poses = common::world_poses(&body, &motion.sample(&body, t, ws));
        (0..NSEG)
            .map(|i| {
                let (rot, origin) = poses[i];
                // The lowest point of an ellipsoid x = c + R diag(a) u, |u| = 1: c_y - |diag(a) R^T e_y|.
                let down = rot.transpose() * Vec3::y();
                let reach = Vec3::new(axes[i][0] * down.x, axes[i][1] * down.y, axes[i][2] * down.z).norm();
                (origin + rot * body.com[i]).y - reach
            })
            .fold(f64::INFINITY, f64::min)
    };
    assert!((r.contact.takeoff_clearance - lowest(0.0, &mut ws)).abs() < 1e-9);
    assert!((r.contact.landing_clearance - lowest(motion.flight_time(), &mut ws)).abs() < 1e-9);
    // Raising the take-off raises the body by as much.
    let mut higher = spec("M1");
    higher.takeoff.com_position[1] += 0.5;
    let (h, _, _) = check(higher);
    assert!((h.contact.takeoff_clearance - r.contact.takeoff_clearance - 0.5).abs() < 1e-9);
    assert!(h.verdict.reasons.iter().any(|s| s.starts_with("take-off") && s.contains("above the bed")));
    assert!(h.contact.takeoff_clearance > CONTACT_TOLERANCE);
}

#[test]
fn a_dive_leaves_from_the_platform_and_enters_the_water() {
    let (r, _, _) = check(spec("dive5m"));
    assert_eq!((r.contact.takeoff_surface, r.contact.landing_surface), ("platform", "water"));
    let (t, _, _) = check(spec("M2"));
    assert_eq!((t.contact.takeoff_surface, t.contact.landing_surface), ("bed", "bed"));
}

#[test]
fn a_twist_short_by_a_whole_turn_is_not_the_designed_skill() {
    // M4's keyframe motion (half a twist) checked against a design asking for 1 1/2 twists: the landing
    // orientation is the same, so only following the twist through the flight tells them apart.
    let params = ParameterSet::default();
    let body = Body::new(&params).unwrap();
    let (own, m, motion) = check(spec("M4"));
    assert!(own.verdict.skill_kept, "{:?}", own.verdict.reasons);
    assert!((own.turns.twist - 180.0).abs() < 1.0 && (own.turns.somersault - 360.0).abs() < 1.0, "{:?}", own.turns);
    let mut more = m.clone();
    more.spec.keyframes.last_mut().unwrap().root.twist += 360.0;
    let r = check_motion(&body, &more, &motion).unwrap();
    let landing = r.keyframes.last().unwrap();
    assert!(landing.root_degrees < 1e-6, "the orientation alone matches");
    let [s, tilt, twist] = landing.root_misses;
    assert!(s.abs() < 1e-6 && tilt.abs() < 1e-6 && (twist + 360.0).abs() < 1e-6, "{:?}", landing.root_misses);
    assert!(own.keyframes.iter().all(|k| k.root_misses.iter().all(|x| x.abs() < 1e-6)), "keyframe curves meet them");
    assert!(!r.verdict.skill_kept);
    assert!(r.verdict.reasons.iter().any(|s| s.starts_with("twist: 0.50 turns") && s.contains("design 1.50")));
}

#[test]
fn a_take_off_faster_than_a_humans_is_not_humanly_possible() {
    use salto::check::MAX_HUMAN_TAKEOFF_SPEED;
    // The take-off pose held through a flight of 5.1 s (25 m/s upward, a rise of 32 m): Newton holds, a human
    // cannot take off so.
    let still = |speed: f64| {
        let mut s = spec("M1");
        let flight = 2.0 * speed / 9.81;
        let mut last = s.keyframes[0].clone();
        last.t = flight;
        s.keyframes = vec![s.keyframes[0].clone(), last];
        s.flight_time = flight;
        s.takeoff.com_velocity = [0.0, speed, 0.0];
        s
    };
    let (fast, ..) = check(still(25.0));
    assert!((fast.takeoff.rise - 25.0 * 25.0 / (2.0 * 9.81)).abs() < 1e-9, "{:?}", fast.takeoff);
    assert!(!fast.verdict.humanly_possible);
    assert!(fast.verdict.findings.iter().any(|f| matches!(f, Finding::TakeoffSpeed { speed, .. } if *speed == 25.0)));
    let (just_past, ..) = check(still(MAX_HUMAN_TAKEOFF_SPEED * 1.02));
    assert!(just_past.verdict.findings.iter().any(|f| matches!(f, Finding::TakeoffSpeed { .. })));
    // M1's take-off, 10 m/s (a 2.04 s flight), is within it.
    let (m1, ..) = check(spec("M1"));
    assert!(m1.takeoff.speed < MAX_HUMAN_TAKEOFF_SPEED);
    assert!(!m1.verdict.findings.iter().any(|f| matches!(f, Finding::TakeoffSpeed { .. })));
}
