//! Seeded fuzzing of the JSON decoders: move files, parameter sets and the worker's requests. Every mutated input
//! gives a value or an error that names something, never a panic, and an accepted worker request gives only finite
//! numbers. `SALTO_FUZZ_CASES` sets the cases per decoder (README: the longer run and its outcome).

use salto::api::{evaluate_request, params_request};
use salto::model::ParameterSet;
use salto::motion::Move;
use serde_json::Value;

/// Cases per decoder: the quick default of the test command, or `SALTO_FUZZ_CASES`.
fn cases() -> usize {
    std::env::var("SALTO_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(2000)
}

struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n.max(1) as u64) as usize
    }
}

/// Replacements a hostile or careless writer might put where a value was.
const VALUES: [&str; 14] = [
    "1e308",
    "-1e308",
    "-1",
    "0",
    "1e-320",
    "\"NaN\"",
    "\"x\"",
    "null",
    "[]",
    "{}",
    "true",
    "99999999999",
    "-0",
    "1e300",
];

/// One to four edits of `text`: every fourth case edits the text as bytes (see [`mutate_times`]), the others
/// edit its JSON tree (see [`mutate_tree`]).
fn mutate(text: &str, rng: &mut Lcg) -> String {
    let edits = 1 + rng.below(4);
    if rng.below(4) == 0 {
        return mutate_times(text, rng, edits);
    }
    let mut v: Value = serde_json::from_str(text).expect("the base is JSON");
    for _ in 0..edits {
        mutate_tree(&mut v, rng);
    }
    v.to_string()
}

/// Counts the nodes of a JSON tree.
fn nodes(v: &Value) -> usize {
    1 + match v {
        Value::Array(a) => a.iter().map(nodes).sum(),
        Value::Object(o) => o.values().map(nodes).sum(),
        _ => 0,
    }
}

/// Picks a node uniformly and replaces it with a hostile value, drops it from its parent, or repeats it there.
fn mutate_tree(v: &mut Value, rng: &mut Lcg) {
    let mut k = rng.below(nodes(v));
    let action = rng.below(4);
    let replacement: Value = serde_json::from_str(VALUES[rng.below(VALUES.len())]).unwrap_or(Value::Null);
    edit_node(v, &mut k, action, &replacement);
}

/// Walks to the `k`-th node (pre-order) and edits it; returns true when done.
fn edit_node(v: &mut Value, k: &mut usize, action: usize, replacement: &Value) -> bool {
    if *k == 0 {
        *v = replacement.clone();
        return true;
    }
    *k -= 1;
    match v {
        Value::Array(a) => {
            for i in 0..a.len() {
                if *k == 0 && action >= 2 && !a.is_empty() {
                    if action == 2 {
                        a.remove(i);
                    } else {
                        let copy = a[i].clone();
                        a.insert(i, copy);
                    }
                    return true;
                }
                if edit_node(&mut a[i], k, action, replacement) {
                    return true;
                }
            }
            false
        }
        Value::Object(o) => {
            let keys: Vec<String> = o.keys().cloned().collect();
            for key in keys {
                if *k == 0 && action == 2 {
                    o.remove(&key);
                    return true;
                }
                if edit_node(o.get_mut(&key).expect("key exists"), k, action, replacement) {
                    return true;
                }
            }
            false
        }
        _ => false,
    }
}

fn mutate_times(text: &str, rng: &mut Lcg, edits: usize) -> String {
    let mut s = text.to_owned();
    for _ in 0..edits {
        if s.is_empty() {
            break;
        }
        let at = rng.below(s.len());
        let at = (0..=at).rev().find(|&i| s.is_char_boundary(i)).unwrap_or(0);
        match rng.below(5) {
            0 => {
                // The number starting at or after `at`.
                let start = s[at..].find(|c: char| c.is_ascii_digit() || c == '-').map(|k| at + k);
                if let Some(start) = start {
                    let len = s[start..].find(|c: char| !"0123456789.-+eE".contains(c)).unwrap_or(s.len() - start);
                    s.replace_range(start..start + len, VALUES[rng.below(VALUES.len())]);
                }
            }
            1 => {
                let end = (at + 1 + rng.below(40)).min(s.len());
                if s.is_char_boundary(end) {
                    s.replace_range(at..end, "");
                }
            }
            2 => {
                let end = (at + 1 + rng.below(80)).min(s.len());
                if s.is_char_boundary(end) {
                    let span = s[at..end].to_owned();
                    s.insert_str(end, &span);
                }
            }
            3 => s.insert(at, b"{}[],:\"0-e9 "[rng.below(12)] as char),
            _ => s.truncate(at),
        }
    }
    s
}

fn assert_finite(v: &Value, what: &str) {
    match v {
        Value::Null => panic!("{what}: a null where a number belongs"),
        Value::Array(a) => a.iter().for_each(|x| assert_finite(x, what)),
        Value::Object(o) => o.values().for_each(|x| assert_finite(x, what)),
        _ => {}
    }
}

#[test]
fn mutated_move_files_load_or_name_their_problem() {
    let base = include_str!("../moves/m5.json");
    let mut rng = Lcg(11);
    let mut loaded = 0;
    for _ in 0..cases() {
        match Move::from_json(&mutate(base, &mut rng)) {
            Ok(_) => loaded += 1,
            Err(e) => assert!(!e.to_string().trim().is_empty()),
        }
    }
    assert!(loaded > 0, "some mutations leave a loadable move");
}

#[test]
fn mutated_parameter_sets_load_or_name_their_problem() {
    let base = serde_json::to_string_pretty(&ParameterSet::default()).unwrap();
    let mut rng = Lcg(12);
    let mut loaded = 0;
    for _ in 0..cases() {
        let text = mutate(&base, &mut rng);
        match ParameterSet::from_json(&text) {
            Ok(p) => {
                loaded += 1;
                // A set that loads is valid or says why; never a panic on the way to a body.
                let _ = salto::model::Body::new(&p);
            }
            Err(e) => assert!(!e.to_string().trim().is_empty()),
        }
        let request = format!("{{\"params\": {text}}}");
        if let Ok(r) = params_request(&request) {
            assert!(r.total_mass.is_none_or(f64::is_finite) && r.stature.is_none_or(f64::is_finite));
            assert!(r.params.is_some() != r.problem.is_some(), "a set or its problem");
        }
    }
    assert!(loaded > 0, "some mutations leave a loadable set");
}

#[test]
fn mutated_worker_requests_give_finite_numbers_or_a_named_error() {
    let spec: Value = serde_json::from_str(include_str!("../moves/m1.json")).unwrap();
    let params = serde_json::to_value(ParameterSet::default()).unwrap();
    let base = serde_json::json!({"move": spec, "params": params, "samples": 5}).to_string();
    let mut rng = Lcg(13);
    let mut answered = 0;
    // Each accepted request evaluates a motion: a third of the cases, one edit each, keep the run short.
    for _ in 0..cases().div_ceil(3) {
        match evaluate_request(&mutate_times(&base, &mut rng, 1)) {
            Ok(r) => {
                answered += 1;
                assert_finite(&serde_json::to_value(&r.report).unwrap(), "evaluate report");
                assert_finite(&serde_json::to_value(&r.check).unwrap(), "evaluate check");
            }
            Err(e) => assert!(!e.trim().is_empty()),
        }
    }
    assert!(answered > 0, "some mutations leave an answerable request");
}

/// Whether a joint's state is finite and its rates within what any designed motion has: keyframes 0.04 s apart
/// and 170 degrees apart ask about 75 rad/s and 1e4 rad/s^2; a rate divided by cos(90 degrees) is 1e16.
fn held(s: &salto::dynamics::JointState<f64>) -> bool {
    let finite = s.q.coords.iter().chain(&s.omega).chain(&s.omega_dot).all(|x| x.is_finite());
    finite && s.omega.norm() < 1e4 && s.omega_dot.norm() < 1e8
}

/// Abductions at and around the gimbal lock (degrees): where flexion's and rotation's rates divide by cos(90).
const NEAR_LOCK: [f64; 9] = [90.0, -90.0, 89.99, -89.99, 90.01, -90.01, 90.0 + 1e-9, 85.0, 80.0];

#[test]
fn moves_near_a_gimbal_lock_at_the_gap_bound_under_any_gravity_fly_with_bounded_rates() {
    use salto::dynamics::{root_acceleration_for_free_flight, root_rate_for_momentum, Workspace};
    use salto::limits::GRAVITY_RANGE;
    use salto::model::{Body, JOINT_NAMES, NSEG};
    use salto::motion::{Motion, MoveSpec, MIN_KEYFRAME_GAP};
    let base: MoveSpec = serde_json::from_str(include_str!("../moves/m1.json")).unwrap();
    let mut rng = Lcg(14);
    let angle = |rng: &mut Lcg| rng.below(361) as f64 - 180.0;
    let (mut flown, mut bodies) = (0, 0);
    // Each case samples a whole motion's free-flight rates: a tenth of the cases keeps the run short.
    for _ in 0..cases().div_ceil(10) {
        // Gravity of any direction: only straight down, within its range, makes a body.
        let dir = [angle(&mut rng), angle(&mut rng), angle(&mut rng)].map(|x| if rng.below(3) == 0 { 0.0 } else { x });
        let norm = dir.iter().map(|x| x * x).sum::<f64>().sqrt();
        let size = [GRAVITY_RANGE.0, 9.81, GRAVITY_RANGE.1, 0.0][rng.below(4)];
        let gravity = match rng.below(2) {
            0 => [0.0, -[GRAVITY_RANGE.0, 9.81, GRAVITY_RANGE.1][rng.below(3)], 0.0],
            _ if norm > 0.0 => dir.map(|x| x * size / norm),
            _ => dir,
        };
        let params = ParameterSet { gravity, ..ParameterSet::default() };
        let down = gravity[0] == 0.0 && gravity[2] == 0.0 && gravity[1] < 0.0;
        let valid = down && (GRAVITY_RANGE.0..=GRAVITY_RANGE.1).contains(&-gravity[1]);
        let body = match Body::new(&params) {
            Ok(body) => body,
            Err(e) => {
                assert!(!valid && e.to_string().contains("gravity"), "{gravity:?}: {e}");
                continue;
            }
        };
        assert!(valid, "gravity {gravity:?} accepted");
        bodies += 1;
        // One joint at or around 90 degrees of abduction at a run of keyframes, the rest of its angles anything.
        let mut spec = base.clone();
        let j = 1 + rng.below(NSEG - 1);
        let b = NEAR_LOCK[rng.below(NEAR_LOCK.len())];
        let first = 1 + rng.below(spec.keyframes.len() - 2);
        for k in first..=first + rng.below(spec.keyframes.len() - 1 - first) {
            let a = [angle(&mut rng) / 4.0, b, angle(&mut rng) / 4.0];
            spec.keyframes[k].joints.insert(JOINT_NAMES[j].into(), a);
        }
        // Keyframe times at the gap bound, written as decimals are.
        if rng.below(2) == 0 {
            let k = 1 + rng.below(spec.keyframes.len() - 2);
            let t = (spec.keyframes[k - 1].t * 100.0).round() / 100.0 + 0.04;
            if spec.keyframes[k + 1].t - t >= MIN_KEYFRAME_GAP {
                spec.keyframes[k].t = (t * 100.0).round() / 100.0;
            }
        }
        let m = match Move::from_spec(spec) {
            Ok(m) => m,
            Err(e) => {
                assert!(!e.to_string().contains("apart; keyframes must be"), "the gap bound refused: {e}");
                continue;
            }
        };
        let Ok(mut motion) = Motion::interpolate(&m, &body) else { continue };
        motion.stops = true;
        let mut ws = Workspace::default();
        let h = salto::math::Vec3::new(40.0, 5.0, -3.0);
        let times = m.times.iter().copied().chain(m.times.windows(2).map(|w| 0.5 * (w[0] + w[1])));
        for t in times {
            let mut joints = motion.joint_states(t);
            for (i, s) in joints.iter().enumerate() {
                assert!(held(s), "joint {i} at t {t}, {} abducted {b}: {s:?}", JOINT_NAMES[j]);
            }
            joints[0].omega = root_rate_for_momentum(&body, joints, &h, &mut ws);
            joints[0].omega_dot = root_acceleration_for_free_flight(&body, joints, &mut ws);
            assert!(held(&joints[0]), "the root's rates at t {t}, {} abducted {b}: {:?}", JOINT_NAMES[j], joints[0]);
        }
        flown += 1;
    }
    assert!(flown > 0 && bodies > 0, "some cases fly ({flown}) and some gravities make a body ({bodies})");
}
