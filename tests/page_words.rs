//! The page names what the core names: each status the core can report needs its words in every language, and
//! the models a link may name are the core's.

use salto::api::MODEL_NAMES;
use salto::optimize::run::status_name;
use salto::optimize::sqp::Status;

fn page_module(name: &str) -> String {
    std::fs::read_to_string(format!("{}/www/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn every_status_the_core_reports_has_words_in_each_language() {
    let text = page_module("i18n.js");
    for s in Status::ALL {
        let key = format!("    status_{}: \"", status_name(s));
        assert_eq!(text.matches(&key).count(), 2, "{key} in English and Chinese");
    }
}

#[test]
fn the_models_a_link_may_name_are_the_cores_and_each_has_words() {
    let share = page_module("share.js");
    let start = share.find("export const MODELS = [").expect("share.js defines MODELS") + 23;
    let list = &share[start..start + share[start..].find(']').unwrap()];
    let models: Vec<&str> = list.split(',').map(|m| m.trim().trim_matches('"')).collect();
    assert_eq!(models, MODEL_NAMES);
    let words = page_module("i18n.js");
    let page = std::fs::read_to_string(format!("{}/index.html", env!("CARGO_MANIFEST_DIR"))).unwrap();
    for m in MODEL_NAMES {
        assert_eq!(words.matches(&format!("    model_{m}: \"")).count(), 2, "model_{m} in English and Chinese");
        assert!(page.contains(&format!("<option value=\"{m}\" data-i18n=\"model_{m}\">")), "{m} in the picker");
    }
}

#[test]
fn every_move_problem_the_core_gives_has_words_in_each_language() {
    use salto::curve::TimesProblem;
    use salto::motion::move_file::MoveProblem::{self, *};
    let (s, j) = (String::new, || "knee_l".to_owned());
    let problems = [
        FileTooLarge { bytes: 0, max: 0 },
        NotJson { detail: s() },
        Format { got: s() },
        FlightTime { got: 0.0, lo: 0.0, hi: 0.0 },
        TooManyKeyframes { count: 0, max: 0 },
        TakeoffNotFinite,
        TakeoffTooFar { distance: 0.0, speed: 0.0, max_distance: 0.0, max_speed: 0.0 },
        Times { problem: TimesProblem::TooFew { count: 0 } },
        TooClose { keyframe: 1, gap: 0.0, min: 0.0 },
        FirstNotAtTakeoff { time: 0.0 },
        LastNotAtEnd { time: 0.0, flight_time: 0.0 },
        RootNotFinite { keyframe: 1 },
        RootTooLarge { keyframe: 1, angle: 0.0, max: 0.0 },
        UnknownJoint { keyframe: 1, name: s() },
        JointNotFinite { keyframe: 1, joint: j() },
        JointTooLarge { keyframe: 1, joint: j(), angle: 0.0, max: 0.0 },
        TurnsTooFar { keyframe: 1, joint: j(), from: [0.0; 3], to: [0.0; 3] },
        StepTooLarge { keyframe: 1, joint: j(), degrees: 0.0, max: 0.0 },
        NoFit { joint: j(), residual: 0.0 },
    ];
    // Naming every variant here makes a new one fail to compile until it is listed above.
    let listed = |p: &MoveProblem| match p {
        FileTooLarge { .. } | NotJson { .. } | Format { .. } | FlightTime { .. } | TooManyKeyframes { .. } => true,
        TakeoffNotFinite | TakeoffTooFar { .. } | Times { .. } | TooClose { .. } | FirstNotAtTakeoff { .. } => true,
        LastNotAtEnd { .. } | RootNotFinite { .. } | RootTooLarge { .. } | UnknownJoint { .. } => true,
        JointNotFinite { .. } | JointTooLarge { .. } | TurnsTooFar { .. } | StepTooLarge { .. } | NoFit { .. } => true,
    };
    let times = [
        TimesProblem::TooFew { count: 0 },
        TimesProblem::NotFinite { keyframe: 1 },
        TimesProblem::NotIncreasing { keyframe: 2, time: 0.0, previous_time: 0.0 },
        TimesProblem::Mismatch { times: 0, rotations: 0 },
    ];
    let words = page_module("i18n.js");
    let has_words = |key: String| {
        let n = [": \"", ": '", ":\n"]
            .iter()
            .map(|after| words.matches(&format!("    {key}{after}")).count())
            .sum::<usize>();
        assert_eq!(n, 2, "{key} in English and Chinese");
    };
    for p in problems.iter().filter(|p| listed(p) && !matches!(p, Times { .. })) {
        has_words(format!("move_{}", serde_json::to_value(p).unwrap()["kind"].as_str().unwrap()));
    }
    for p in &times {
        has_words(format!("times_{}", serde_json::to_value(p).unwrap()["kind"].as_str().unwrap()));
    }
}
