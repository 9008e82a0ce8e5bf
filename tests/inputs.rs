//! Every class of bad input gets an error that names the problem.

use salto::model::{Body, ParameterSet, SEGMENT_NAMES};
use salto::motion::{library_move, Move, MoveSpec, MIN_KEYFRAME_GAP};

fn with_segment(name: &str, edit: impl FnOnce(&mut salto::model::SegmentParams)) -> ParameterSet {
    let mut p = ParameterSet::default();
    edit(p.segments.iter_mut().find(|s| s.name == name).unwrap());
    p
}

fn error_of(p: &ParameterSet) -> String {
    p.validate().unwrap_err().to_string()
}

#[test]
fn the_default_body_is_valid_and_survives_a_json_round_trip() {
    let p = ParameterSet::default();
    p.validate().unwrap();
    assert_eq!(ParameterSet::from_json(&p.to_json()).unwrap(), p);
    // Total: the paper's Table 2 (65.5 kg) plus de Leva's head for 66 kg (6.94 %).
    assert!((p.total_mass() - (65.5 + 0.0694 * 66.0)).abs() < 1e-9);
    assert!((Body::new(&p).unwrap().total_mass - p.total_mass()).abs() < 1e-12);
}

#[test]
fn masses_must_be_positive_and_finite() {
    for bad in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        let e = error_of(&with_segment("thigh_r", |s| s.mass = bad));
        assert!(e.contains("thigh_r") && e.contains("mass"), "{e}");
    }
}

#[test]
fn sizes_past_any_body_are_refused_by_field_before_they_overflow_the_numbers() {
    use salto::limits::{GRAVITY_RANGE, MAX_SEGMENT_INERTIA, MAX_SEGMENT_LENGTH, MAX_SEGMENT_MASS};
    // 1e308 used to pass and turn the objective into a JSON null.
    for (field, edit) in [
        ("mass", Box::new(|s: &mut salto::model::SegmentParams| s.mass = 1e308) as Box<dyn Fn(&mut _)>),
        ("mass", Box::new(|s: &mut salto::model::SegmentParams| s.mass = MAX_SEGMENT_MASS * 1.001)),
        ("length", Box::new(|s: &mut salto::model::SegmentParams| s.length = MAX_SEGMENT_LENGTH * 1.001)),
        ("inertia[x]", Box::new(|s: &mut salto::model::SegmentParams| s.inertia = [1e308; 3])),
        ("inertia[x]", Box::new(|s: &mut salto::model::SegmentParams| s.inertia = [MAX_SEGMENT_INERTIA * 1.001; 3])),
    ] {
        let e = error_of(&with_segment("thorax", |s| edit(s)));
        assert!(e.contains("thorax") && e.contains(field) && e.contains("at most"), "{field}: {e}");
    }
    let p = ParameterSet { hip_width: 1e308, ..ParameterSet::default() };
    assert!(error_of(&p).contains("hip_width"));
    let (g_lo, g_hi) = GRAVITY_RANGE;
    // Too strong, too weak, none, up, sideways or slanted: each refused, naming the field.
    for g in [
        [0.0, -g_hi * 1.001, 0.0],
        [0.0, -g_lo * 0.999, 0.0],
        [0.0, 0.0, 0.0],
        [0.0, 9.81, 0.0],
        [9.81, 0.0, 0.0],
        [0.0, 0.0, -9.81],
        [0.5, -9.8, 0.0],
    ] {
        let e = error_of(&ParameterSet { gravity: g, ..ParameterSet::default() });
        assert!(e.contains("gravity") && (e.contains("down") || e.contains("magnitude")), "{g:?}: {e}");
    }
    let mut p = ParameterSet::default();
    for s in &mut p.segments {
        s.mass = 1e155;
    }
    assert!(error_of(&p).contains("mass"));
    // The limits themselves are allowed.
    let mut p = with_segment("thorax", |s| s.mass = MAX_SEGMENT_MASS);
    p.gravity = [0.0, -g_hi, 0.0];
    p.validate().unwrap();
    p.gravity = [0.0, -g_lo, 0.0];
    p.validate().unwrap();
}

#[test]
fn angles_and_take_offs_past_any_move_are_refused() {
    use salto::limits::{MAX_JOINT_ANGLE_DEG, MAX_ROOT_ANGLE_DEG, MAX_TAKEOFF_SPEED};
    let e = move_error(|s| {
        s.keyframes[1].joints.insert("knee_r".into(), [1e200, 0.0, 0.0]);
    });
    assert!(e.contains("knee_r") && e.contains(&MAX_JOINT_ANGLE_DEG.to_string()), "{e}");
    let e = move_error(|s| s.keyframes[1].root.twist = MAX_ROOT_ANGLE_DEG * 2.0);
    assert!(e.contains("root angle") && e.contains(&MAX_ROOT_ANGLE_DEG.to_string()), "{e}");
    let e = move_error(|s| s.takeoff.com_velocity = [0.0, MAX_TAKEOFF_SPEED * 1.01, 0.0]);
    assert!(e.contains("take-off") && e.contains("m/s"), "{e}");
}

#[test]
fn inertias_must_be_physically_possible() {
    let e = error_of(&with_segment("shank_l", |s| s.inertia = [0.05, 0.006, 0.039]));
    assert!(e.contains("shank_l") && e.contains("triangle inequality"), "{e}");
    let e = error_of(&with_segment("head", |s| s.inertia[1] = -0.01));
    assert!(e.contains("head") && e.contains("inertia[y]"), "{e}");
    // A flat lamina (Iz = Ix + Iy) is possible.
    assert!(with_segment("foot_l", |s| s.inertia = [0.003, 0.001, 0.004]).validate().is_ok());
}

#[test]
fn lengths_must_be_positive() {
    for bad in [0.0, -0.3] {
        let e = error_of(&with_segment("forearm_l", |s| s.length = bad));
        assert!(e.contains("forearm_l") && e.contains("length"), "{e}");
    }
    let p = ParameterSet { hip_width: 0.0, ..Default::default() };
    assert!(error_of(&p).contains("hip_width"));
}

#[test]
fn parameter_files_with_wrong_segments_or_syntax_are_refused() {
    let mut p = ParameterSet::default();
    p.segments[3].name = "tail".into();
    let e = ParameterSet::from_json(&p.to_json()).unwrap_err().to_string();
    assert!(e.contains("tail") && e.contains("unknown segment"), "{e}");
    let mut p = ParameterSet::default();
    p.segments.pop();
    let e = ParameterSet::from_json(&p.to_json()).unwrap_err().to_string();
    assert!(e.contains(SEGMENT_NAMES[13]) && e.contains("missing"), "{e}");
    let mut p = ParameterSet::default();
    p.segments[2] = p.segments[1].clone();
    assert!(ParameterSet::from_json(&p.to_json()).unwrap_err().to_string().contains("twice"));
    let e = ParameterSet::from_json("{\"format\": \"salto-params/1\", \"gravity\": [0, -9.81").unwrap_err();
    assert!(e.to_string().contains("line 1"), "{e}");
    let e = ParameterSet::from_json(&ParameterSet::default().to_json().replace("\"mass\"", "\"weight\""));
    assert!(e.unwrap_err().to_string().contains("weight"));
    // Segments may come in any order.
    let mut p = ParameterSet::default();
    p.segments.reverse();
    assert_eq!(ParameterSet::from_json(&p.to_json()).unwrap(), ParameterSet::default());
}

#[test]
fn scaling_the_body_reaches_the_asked_height_and_mass() {
    let p = ParameterSet::default();
    let q = p.scaled(1.85, 80.0).unwrap();
    assert!((q.total_mass() - 80.0).abs() < 1e-9);
    assert!((q.stature() - 1.85).abs() < 1e-12);
    assert!((p.stature() - 1.70).abs() < 1e-12);
    // Inertia scales with mass times length squared.
    let r = (80.0 / p.total_mass()) * (1.85f64 / 1.70).powi(2);
    assert!((q.segments[2].inertia[0] / p.segments[2].inertia[0] - r).abs() < 1e-12);
    assert!(p.scaled(-1.0, 70.0).unwrap_err().to_string().contains("height"));
}

fn m1_spec() -> MoveSpec {
    library_move("M1").unwrap().spec
}

fn move_error(edit: impl FnOnce(&mut MoveSpec)) -> String {
    let mut s = m1_spec();
    edit(&mut s);
    Move::from_spec(s).unwrap_err().to_string()
}

#[test]
fn move_files_with_bad_keyframes_are_refused() {
    let e = move_error(|s| s.keyframes.swap(1, 2));
    assert!(e.contains("must increase"), "{e}");
    let e = move_error(|s| s.keyframes[2].t = s.keyframes[1].t);
    assert!(e.contains("must increase"), "{e}");
    let e = move_error(|s| s.keyframes.truncate(1));
    assert!(e.contains("at least 2"), "{e}");
    let e = move_error(|s| s.keyframes[0].t = 0.1);
    assert!(e.contains("first keyframe"), "{e}");
    let e = move_error(|s| s.keyframes[4].t = 2.5);
    assert!(e.contains("last keyframe"), "{e}");
    let e = move_error(|s| {
        s.keyframes[1].joints.insert("wrist_l".into(), [0.0; 3]);
    });
    assert!(e.contains("wrist_l") && e.contains("unknown joint"), "{e}");
    let e = move_error(|s| s.flight_time = -2.0);
    assert!(e.contains("flight_time"), "{e}");
    let e = move_error(|s| s.takeoff.com_velocity[1] = f64::NAN);
    assert!(e.contains("take-off"), "{e}");
    assert!(Move::from_json("{\"format\": ").unwrap_err().to_string().contains("move file"));
}

#[test]
fn keyframes_closer_than_the_format_allows_are_refused_when_the_move_loads() {
    // M1 plus a keyframe 0.01 s after take-off: what the optimiser's timing constraint could never keep.
    let e = move_error(|s| {
        let mut k = s.keyframes[0].clone();
        k.t = 0.01;
        s.keyframes.insert(1, k);
    });
    assert!(e.contains("keyframes 1 and 2") && e.contains(&MIN_KEYFRAME_GAP.to_string()), "{e}");
    let mut s = m1_spec();
    s.keyframes[1].t = s.keyframes[0].t + MIN_KEYFRAME_GAP;
    assert!(Move::from_spec(s).is_ok(), "exactly the minimum gap is allowed");
}

#[test]
fn keyframes_at_the_minimum_gap_written_in_decimal_load() {
    // 0.12 - 0.08 is 0.03999999999999999 in binary: still the documented minimum.
    let mut s = m1_spec();
    (s.keyframes[1].t, s.keyframes[2].t) = (0.08, 0.12);
    Move::from_spec(s).unwrap();
    let e = move_error(|s| (s.keyframes[1].t, s.keyframes[2].t) = (0.08, 0.1199));
    assert!(e.contains("keyframes 2 and 3") && e.contains("at least 0.04"), "{e}");
}

#[test]
fn objects_and_triples_are_required_where_the_format_says_so() {
    let text = include_str!("../moves/m1.json");
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    use serde_json::json;
    let variants = [
        ("{somersault, tilt, twist}", "/keyframes/1/root", json!([0, 10, 0])),
        ("{com_position, com_velocity}", "/takeoff", json!([[0, 1, 0], [0, 10, 0]])),
        ("{t, root, joints, locked}", "/keyframes/1", json!([0.5, {}, {}])),
        ("4 numbers where three", "/keyframes/1/joints/lumbar", json!([1, 2, 3, 4])),
        ("2 numbers where three", "/takeoff/com_velocity", json!([0, 10])),
    ];
    for (said, at, value) in variants {
        let mut bad = v.clone();
        *bad.pointer_mut(at).unwrap() = value;
        let e = Move::from_json(&bad.to_string()).unwrap_err().to_string();
        assert!(e.contains(said) && e.contains("line 1"), "{said}: {e}");
    }
    // A whole move given as an array is no move either; the file itself still loads.
    v = serde_json::Value::Array(v.as_object().unwrap().values().cloned().collect());
    assert!(Move::from_json(&v.to_string()).unwrap_err().to_string().contains("expected an object"));
    Move::from_json(text).unwrap();
    let p = ParameterSet::default().to_json().replacen("\"gravity\": [", "\"gravity\": [0, ", 1);
    assert!(ParameterSet::from_json(&p).unwrap_err().to_string().contains("4 numbers where three"), "{p}");
}

#[test]
fn a_file_with_a_byte_order_mark_loads_as_without() {
    let text = include_str!("../moves/m1.json");
    Move::from_json(&format!("\u{feff}{text}")).unwrap();
    ParameterSet::from_json(&format!("\u{feff}{}", ParameterSet::default().to_json())).unwrap();
}

#[test]
fn huge_numbers_in_messages_are_written_short() {
    let e = move_error(|s| s.keyframes[1].root.twist = 1e300);
    assert!(e.contains("1e300") && e.len() < 120, "{e}");
    let e = error_of(&with_segment("thorax", |s| s.mass = 1e300));
    assert!(e.contains("1e300") && e.len() < 120, "{e}");
}

#[test]
fn flight_times_and_keyframe_counts_past_the_limits_are_refused() {
    use salto::limits::{FLIGHT_TIME_RANGE, MAX_KEYFRAMES};
    // The flight a move gives sizes every export: 1e9 s at one frame per second was a 24 GB allocation.
    // Take-off pose held to the end: two keyframes, so only the flight time is in question.
    let held = |t: f64| {
        let mut s = m1_spec();
        let mut last = s.keyframes[0].clone();
        last.t = t;
        s.keyframes = vec![s.keyframes[0].clone(), last];
        s.flight_time = t;
        s
    };
    for t in [FLIGHT_TIME_RANGE.0, FLIGHT_TIME_RANGE.1] {
        assert!(Move::from_spec(held(t)).is_ok(), "{t} s is within the range");
    }
    for t in [1e9, FLIGHT_TIME_RANGE.1 * 1.0001, FLIGHT_TIME_RANGE.0 * 0.9999, 1e-9] {
        let e = Move::from_spec(held(t)).unwrap_err().to_string();
        assert!(e.contains("flight_time") && e.contains(&FLIGHT_TIME_RANGE.1.to_string()), "{t}: {e}");
    }
    // MAX_KEYFRAMES + 1 keyframes, evenly spread over a long flight so no other rule is broken first.
    let many = |n: usize| {
        let mut s = held(FLIGHT_TIME_RANGE.1);
        let first = s.keyframes[0].clone();
        s.keyframes = (0..n)
            .map(|i| {
                let mut k = first.clone();
                k.t = FLIGHT_TIME_RANGE.1 * i as f64 / (n - 1) as f64;
                k
            })
            .collect();
        s
    };
    let e = Move::from_spec(many(MAX_KEYFRAMES + 1)).unwrap_err().to_string();
    assert!(e.contains(&format!("at most {MAX_KEYFRAMES}")), "{e}");
    assert!(Move::from_spec(many(MAX_KEYFRAMES)).is_ok(), "exactly the limit is allowed");
    let big = " ".repeat(salto::limits::MAX_MOVE_FILE_BYTES + 1);
    assert!(Move::from_json(&big).unwrap_err().to_string().contains("at most"));
}

#[test]
fn keyframes_too_far_apart_name_the_joint() {
    // 210 degrees of somersault in one step would be read as 150 degrees the other way.
    let e = move_error(|s| s.keyframes[2].root.somersault = -300.0);
    assert!(e.contains("keyframes 2 and 3") && e.contains("'root'") && e.contains("add a keyframe"), "{e}");
    // A step past the curve's 170 degrees is the file's problem, and the root is no joint.
    let e = move_error(|s| s.keyframes[2].root.somersault = s.keyframes[1].root.somersault - 175.0);
    assert!(e.starts_with("move 'M1': the root's orientation: keyframes 2 and 3 are 175.00 degrees"), "{e}");
    let e = move_error(|s| {
        s.keyframes[3].joints.insert("knee_r".into(), [200.0, 0.0, 0.0]);
    });
    assert!(e.contains("'knee_r'"), "{e}");
}

#[test]
fn worker_requests_give_the_numbers_of_the_core_or_a_named_error() {
    use salto::api::evaluate_request;
    let b = Body::new(&ParameterSet::default()).unwrap();
    let m = library_move("M2").unwrap();
    let direct = salto::objective::evaluate(&b, &salto::motion::Motion::interpolate(&m, &b).unwrap());
    let r = evaluate_request(r#"{"move": "M2", "samples": 5}"#).unwrap();
    assert_eq!(r.report.objective, direct.objective);
    assert_eq!(r.view.times.len(), 5);
    assert_eq!(r.view.loads.len(), 5 * salto::model::NSEG * salto::view::LOAD_FLOATS);
    // A move written out in full, and a body sent along, give the same as the library's.
    let spec = serde_json::to_value(&m.spec).unwrap();
    let params = serde_json::from_str::<serde_json::Value>(&ParameterSet::default().to_json()).unwrap();
    let req = serde_json::json!({"move": spec, "params": params}).to_string();
    assert_eq!(evaluate_request(&req).unwrap().report.objective, direct.objective);
    for (bad, says) in [
        ("{\"move\": ", "request"),
        (r#"{"move": "M9"}"#, "unknown move"),
        (r#"{"move": "M1", "samples": 1}"#, "samples"),
        (r#"{"move": "M1", "colour": "red"}"#, "colour"),
        (r#"{"move": "M1", "params": {"format": "salto-params/1"}}"#, "parameter file"),
    ] {
        let e = evaluate_request(bad).unwrap_err();
        assert!(e.contains(says), "{bad}: {e}");
    }
}
