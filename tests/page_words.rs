//! The page names what the core names: each status the core can report needs its words in every language, and
//! the models a link may name are the core's.

use salto::api::MODEL_NAMES;
use salto::optimize::run::status_name;
use salto::optimize::sqp::Status;

fn page_module(name: &str) -> String {
    std::fs::read_to_string(format!("{}/www/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// The page's words, English then Chinese (one key a line, indented once).
fn page_words() -> String {
    page_module("words_en.js") + &page_module("words_zh.js")
}

#[test]
fn every_status_the_core_reports_has_words_in_each_language() {
    let text = page_words();
    for s in Status::ALL {
        let key = format!("\n  status_{}: \"", status_name(s));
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
    let words = page_words();
    let page = std::fs::read_to_string(format!("{}/index.html", env!("CARGO_MANIFEST_DIR"))).unwrap();
    for m in MODEL_NAMES {
        assert_eq!(words.matches(&format!("\n  model_{m}: \"")).count(), 2, "model_{m} in English and Chinese");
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
        UnknownTechniqueJoint { name: s() },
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
        UnknownTechniqueJoint { .. } => true,
        JointNotFinite { .. } | JointTooLarge { .. } | TurnsTooFar { .. } | StepTooLarge { .. } | NoFit { .. } => true,
    };
    let times = [
        TimesProblem::TooFew { count: 0 },
        TimesProblem::NotFinite { keyframe: 1 },
        TimesProblem::NotIncreasing { keyframe: 2, time: 0.0, previous_time: 0.0 },
        TimesProblem::Mismatch { times: 0, rotations: 0 },
    ];
    let words = page_words();
    for p in problems.iter().filter(|p| listed(p) && !matches!(p, Times { .. })) {
        assert_worded(&words, "move_", p);
    }
    for p in &times {
        assert_worded(&words, "times_", p);
    }
}

#[test]
fn every_capture_and_bvh_problem_the_core_gives_has_words_in_each_language() {
    use salto::bvh::{BvhProblem as B, Item};
    use salto::capture::CaptureProblem::{self, *};
    let (s, v) = (String::new, Vec::new);
    let captures = [
        FileTooLarge { mb: 0, max_mb: 0 },
        Params { detail: s() },
        UnknownSegment { segment: s(), segments: v() },
        NoSuchJoint { joint: s(), segment: s(), joints: v() },
        Unmapped { segments: v(), joints: v() },
        SharedJoint { joint: s(), first: s(), second: s() },
        HeadAtPelvis,
        NoLegs,
        TooFewFrames { frames: 0 },
        FrameRange { first: 0, last: 0, max: 0 },
        FlightTooShort { frames: 0, min: 0.0 },
        FlightTooLong { first: 0, last: 0, seconds: 0.0, max: 0.0 },
        TooFewKeyframes { count: 0 },
        KeyframesOutOfOrder { before: 0, after: 0 },
        KeyframesTooClose { first: 0, second: 0, gap: 0.0, min: 0.0 },
    ];
    // Naming every variant makes a new one fail to compile until it is listed; `Bvh` and `Move` are worded by
    // their own problems (below, and the move's test above).
    let listed = |p: &CaptureProblem| match p {
        FileTooLarge { .. } | Params { .. } | UnknownSegment { .. } | NoSuchJoint { .. } | Unmapped { .. } => true,
        SharedJoint { .. } | HeadAtPelvis | NoLegs | TooFewFrames { .. } | FrameRange { .. } => true,
        FlightTooShort { .. } => true,
        FlightTooLong { .. } | TooFewKeyframes { .. } | KeyframesOutOfOrder { .. } | KeyframesTooClose { .. } => true,
        Bvh { .. } | Move { .. } => false,
    };
    let item = || Item::FrameTime;
    let bvh = [
        B::Truncated { expected: item() },
        B::Unexpected { expected: s(), found: s() },
        B::NotANumber { item: item(), text: s() },
        B::TooLarge { item: item(), text: s(), max: 0.0 },
        B::TooDeep { max: 0 },
        B::TooManyJoints { max: 0 },
        B::RepeatedJoint { joint: s() },
        B::ChannelCount { text: s() },
        B::ChannelsListed { joint: s(), declared: 0, listed: 0 },
        B::UnknownChannel { channel: s() },
        B::RepeatedChannel { joint: s(), channel: s() },
        B::TwoEndSites { joint: s() },
        B::NotInJoint { joint: s(), found: s() },
        B::UnnamedJoint,
        B::BadJointName { name: s() },
        B::SecondRoot,
        B::NoMotion { found: s() },
        B::FrameCountRange { count: 0, max: 0 },
        B::FrameCountNotWhole { text: s() },
        B::TooManyValues { frames: 0, channels: 0, max: 0 },
        B::FrameTime { value: 0.0, max: 0.0 },
        B::TooFewFrames { read: 0, declared: 0 },
        B::ExtraValues { frame: 0, channels: 0 },
        B::MissingValues { frame: 0, got: 0, channels: 0 },
        B::ExtraFrames { declared: 0 },
    ];
    let bvh_listed = |p: &B| match p {
        B::Truncated { .. } | B::Unexpected { .. } | B::NotANumber { .. } | B::TooLarge { .. } => true,
        B::TooDeep { .. } | B::TooManyJoints { .. } | B::RepeatedJoint { .. } | B::ChannelCount { .. } => true,
        B::ChannelsListed { .. } | B::UnknownChannel { .. } | B::RepeatedChannel { .. } => true,
        B::TwoEndSites { .. } | B::NotInJoint { .. } | B::UnnamedJoint | B::BadJointName { .. } => true,
        B::SecondRoot | B::NoMotion { .. } | B::FrameCountRange { .. } | B::FrameCountNotWhole { .. } => true,
        B::TooManyValues { .. } | B::FrameTime { .. } | B::TooFewFrames { .. } | B::ExtraValues { .. } => true,
        B::MissingValues { .. } | B::ExtraFrames { .. } => true,
    };
    let items = [
        Item::Word { word: s() },
        Item::ChannelCount,
        Item::FrameCount,
        Item::FrameTime,
        Item::Offset { axis: s() },
        Item::FrameValue { frame: 0 },
        Item::Closing { joint: s() },
    ];
    let item_listed = |i: &Item| match i {
        Item::Word { .. } | Item::ChannelCount | Item::FrameCount | Item::FrameTime | Item::Offset { .. } => true,
        Item::FrameValue { .. } | Item::Closing { .. } => true,
    };
    let words = page_words();
    for p in captures.iter().filter(|p| listed(p)) {
        assert_worded(&words, "capture_problem_", p);
    }
    for p in bvh.iter().filter(|p| bvh_listed(p)) {
        assert_worded(&words, "bvh_", p);
    }
    for i in items.iter().filter(|i| item_listed(i)) {
        assert_worded(&words, "bvh_item_", i);
    }
}

/// The page's key `{prefix}{kind}` for a problem (its `kind` as the core sends it) is in the dictionary once in
/// English and once in Chinese.
fn assert_worded(words: &str, prefix: &str, problem: &impl serde::Serialize) {
    let kind = serde_json::to_value(problem).unwrap()["kind"].as_str().unwrap().to_owned();
    let key = format!("{prefix}{kind}");
    let n =
        [": \"", ": '", ":\n"].iter().map(|after| words.matches(&format!("\n  {key}{after}")).count()).sum::<usize>();
    assert_eq!(n, 2, "{key} in English and Chinese");
}
