//! Skills by name: a notation's design turns as the notation says (judged by the physics check's own following of
//! the root's angles through the interpolated flight), twists in the somersault the notation puts each twist in,
//! and goes through the command line into the physical model.

use salto::check::check_motion;
use salto::model::{Body, ParameterSet};
use salto::motion::angles::root_angles;
use salto::motion::{Motion, Move};
use salto::skill::design::{design, Direction, DEFAULT_FLIGHT_TIME};
use salto::skill::Skill;
use std::io::Write;

mod common;
use std::process::{Command, Stdio};

fn body() -> Body {
    Body::new(&ParameterSet::default()).unwrap()
}

fn designed(notation: &str, direction: Option<Direction>) -> Move {
    let skill = Skill::parse(notation).unwrap();
    let direction = direction.unwrap_or_else(|| Direction::usual(&skill));
    Move::from_spec(design(&skill, direction, DEFAULT_FLIGHT_TIME, &body()).unwrap()).unwrap()
}

#[test]
fn a_designed_skill_turns_as_its_notation_says() {
    let body = body();
    for (notation, somersault, twist) in [
        ("4 - o", -360.0, 0.0),
        ("4 - <", -360.0, 0.0),
        ("4 1 /", 360.0, 180.0),
        ("4 2 /", -360.0, 360.0),
        ("4 3 /", 360.0, 540.0),
        ("4 4 /", -360.0, 720.0),
        ("8 0 0 o", -720.0, 0.0),
        ("8 1 1 <", -720.0, 360.0),
        ("8 2 1 /", 720.0, 540.0),
        ("12 0 0 1 o", 1080.0, 180.0),
        ("3 - <", -270.0, 0.0),
        ("5 1 o", 450.0, 180.0),
    ] {
        let m = designed(notation, None);
        let motion = Motion::interpolate(&m, &body).unwrap();
        let turns = check_motion(&body, &m, &motion).unwrap().turns;
        assert!((turns.somersault - somersault).abs() < 1.0, "{notation}: somersault {}", turns.somersault);
        assert!((turns.twist - twist).abs() < 1.0, "{notation}: twist {}", turns.twist);
        let skill = m.spec.skill.as_ref().unwrap();
        assert_eq!(skill.notation, Skill::parse(notation).unwrap().notation());
    }
}

#[test]
fn each_somersaults_twists_are_done_inside_it() {
    // A full in, half out: the full twist between the take-off and the end of the first somersault, the half
    // twist in the second, read through the interpolated flight.
    let body = body();
    let m = designed("8 2 1 <", Some(Direction::Back));
    let motion = Motion::interpolate(&m, &body).unwrap();
    let mut ws = salto::dynamics::Workspace::default();
    let (t0, t1) = (0.0, m.flight_time());
    let mut near = [0.0; 3];
    let mut at_first_turn = None;
    for k in 0..=400 {
        let t = t0 + (t1 - t0) * k as f64 / 400.0;
        near = root_angles(&motion.sample(&body, t, &mut ws).joints[0].q, near);
        if at_first_turn.is_none() && near[0] <= -360.0 {
            at_first_turn = Some(near[2]);
        }
    }
    let twist_then = at_first_turn.expect("a first somersault");
    assert!((twist_then - 360.0).abs() < 5.0, "a full twist in the first somersault: {twist_then}");
    assert!((near[2] - 540.0).abs() < 1.0 && (near[0] + 720.0).abs() < 1.0, "{near:?}");
}

#[test]
fn a_tuck_somersaults_faster_than_the_take_off_pose() {
    // The somersault advances at the rate each pose's inertia gives one momentum: in the tuck more than twice the
    // first step's, taken near the straight take-off pose; a layout about as fast as its take-off.
    let middle_over_first = |notation: &str| {
        let s: Vec<f64> = designed(notation, None).spec.keyframes.iter().map(|k| k.root.somersault).collect();
        let n = s.len() / 2;
        (s[n] - s[n - 1]) / (s[1] - s[0])
    };
    let (tuck, layout) = (middle_over_first("4 - o"), middle_over_first("4 - /"));
    assert!(tuck > 2.0 && layout < 1.3, "tuck {tuck}, layout {layout}");
}

#[test]
fn a_design_that_cannot_be_written_says_why() {
    let skill = Skill::parse("4 2 /").unwrap();
    let err = design(&skill, Direction::Back, 50.0, &body()).unwrap_err();
    assert!(err.contains("flight time") && err.contains("50"), "{err}");
    // Nine twists in half a second need keyframes closer than a move allows.
    let err = design(&Skill::parse("4 9 /").unwrap(), Direction::Front, 0.5, &body()).unwrap_err();
    assert!(err.contains("closer than"), "{err}");
}

fn salto(args: &[&str], stdin: Option<&[u8]>) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_salto"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("salto runs");
    let mut input = child.stdin.take().unwrap();
    input.write_all(stdin.unwrap_or_default()).unwrap();
    drop(input);
    child.wait_with_output().unwrap()
}

#[test]
fn a_skill_typed_on_the_command_line_is_optimised_from_standard_input() {
    let out = salto(&["skill", "40o"], None);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let spec: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(spec["skill"], serde_json::json!({"notation": "4 - o", "direction": "back", "tariff": 0.5}));
    let solved = salto(&["optimize", "-", "--model", "physical", "--json"], Some(&out.stdout));
    assert!(solved.status.success(), "{}", String::from_utf8_lossy(&solved.stderr));
    let r: serde_json::Value = serde_json::from_slice(&solved.stdout).unwrap();
    assert_eq!(r["check"]["newton"], true, "{r}");
    assert!(["converged", "infeasible"].contains(&r["status"].as_str().unwrap()), "{}", r["status"]);
    // A front take-off asked for turns the other way.
    let front = salto(&["skill", "4 - o", "--direction", "front", "--flight-time", "1.5"], None);
    let spec: serde_json::Value = serde_json::from_slice(&front.stdout).unwrap();
    let last = spec["keyframes"].as_array().unwrap().last().unwrap().clone();
    assert_eq!((last["t"].as_f64(), last["root"]["somersault"].as_f64()), (Some(1.5), Some(360.0)));
}

#[test]
fn bad_notation_or_input_exits_with_one_line_naming_it() {
    for (args, stdin, says, code) in [
        (vec!["skill", "4 2 x"], None, "x is not a shape: use o, < or /", 1),
        (vec!["skill", "8 1 /"], None, "need 2 twist figures", 1),
        (vec!["skill", "4 2 /", "--direction", "sideways"], None, "direction must be back or front", 2),
        (vec!["optimize", "-"], Some(&b"{not json"[..]), "standard input: ", 1),
    ] {
        let out = salto(&args, stdin);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(code), "{args:?}: {err}");
        assert!(err.contains(says) && err.trim_end().lines().count() == 1, "{args:?}: {err}");
    }
}

#[test]
fn a_flight_that_meets_its_keyframes_past_a_joints_strength_does_not_converge() {
    // A triple back piked in 1.8 s: the physical flight meets every keyframe, but holding the pike against its
    // spin takes more than the lumbar joint's strength, so the status says so instead of `converged`.
    use salto::optimize::physical_model::Unmet;
    use salto::optimize::run::{optimize_move, ModelChoice};
    let body = body();
    let m = designed("12 0 0 0 <", Some(Direction::Back));
    let r = optimize_move(&m, &body, ModelChoice::Physical, &common::solver_options(), &mut |_| {}).unwrap();
    let check = check_motion(&body, &m, &r.after).unwrap();
    let hardest = &check.hardest_joint;
    assert!(hardest.ratio > 1.0 && !check.verdict.humanly_possible, "{hardest:?}");
    assert_ne!(r.report.status, "converged");
    let strength = r.report.unmet.iter().find_map(|u| match u {
        Unmet::Strength { joint, share, .. } => Some((*joint, *share)),
        _ => None,
    });
    assert_eq!(strength, Some((hardest.joint, hardest.ratio)), "{:?}", r.report.unmet);
}

#[test]
fn the_library_the_page_lists_designs_each_skill_as_listed_and_names_it_in_chinese() {
    let listed = salto::api::list_skills().unwrap();
    assert_eq!(listed.len(), salto::skill::library::SKILLS.len());
    for s in &listed {
        let request = serde_json::json!({"notation": s.notation, "direction": s.direction}).to_string();
        let d = salto::api::skill_design(&request).unwrap();
        assert_eq!(d.tariff, Some(s.tariff), "{}", s.name);
        let skill = d.spec.unwrap().skill.unwrap();
        assert_eq!((skill.notation.as_str(), skill.direction.as_str()), (s.notation, s.direction), "{}", s.name);
        // The Chinese page shows no English: a skill's Chinese name has no Latin letters.
        assert!(!s.name_zh.is_empty() && !s.name_zh.chars().any(|c| c.is_ascii_alphabetic()), "{}", s.name_zh);
    }
}

#[test]
fn a_fit_that_draws_keyframes_to_their_least_gap_ends_by_its_own_tolerances() {
    // A back somersault piked: its fit draws keyframes together as close as a move allows. Each keyframe time's
    // column of the Jacobian is a central difference, which needs room on both sides; the fit keeps it, and ends
    // on its own tolerances, never as if a deadline had stopped it (the options have none).
    use salto::optimize::run::{optimize_move, ModelChoice};
    let body = body();
    let m = designed("4 - <", Some(Direction::Back));
    let r = optimize_move(&m, &body, ModelChoice::Physical, &common::solver_options(), &mut |_| {}).unwrap();
    let status = r.report.status.as_str();
    assert!(["converged", "infeasible", "iteration_limit"].contains(&status), "{status}");
    let times = &r.report.keyframe_times_after;
    let least = times.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
    assert!(least >= salto::motion::MIN_KEYFRAME_GAP, "{times:?}");
}
