//! The request layer the page uses for parameter sets and move specs.

use salto::api::{move_spec, params_request};
use salto::model::ParameterSet;

#[test]
fn presets_and_scaling_give_valid_bodies_with_their_totals() {
    let paper = params_request(r#"{"preset": "paper"}"#).unwrap();
    let p = paper.params.unwrap();
    assert!((paper.total_mass.unwrap() - p.segments.iter().map(|s| s.mass).sum::<f64>()).abs() < 1e-12);
    let thigh = params_request(r#"{"preset": "thigh+50"}"#).unwrap().params.unwrap();
    let thigh_l = |q: &ParameterSet| q.segments.iter().find(|s| s.name == "thigh_l").unwrap().mass;
    assert!((thigh_l(&thigh) / thigh_l(&p) - 1.5).abs() < 1e-12);
    let scaled = params_request(r#"{"preset": "paper", "height": 1.55, "mass": 50}"#).unwrap();
    assert!((scaled.total_mass.unwrap() - 50.0).abs() < 1e-9);
    assert!((scaled.stature.unwrap() - 1.55).abs() < 1e-9);
}

#[test]
fn an_impossible_body_comes_back_as_a_problem_naming_segment_and_field() {
    let mut p: serde_json::Value = serde_json::from_str(&ParameterSet::default().to_json()).unwrap();
    p["segments"][3]["mass"] = serde_json::json!(-2.0);
    let name = p["segments"][3]["name"].as_str().unwrap().to_owned();
    let r = params_request(&serde_json::json!({ "params": p }).to_string()).unwrap();
    assert!(r.params.is_none());
    let problem = r.problem.unwrap();
    assert_eq!(problem.segment.as_deref(), Some(name.as_str()));
    assert_eq!(problem.field, "mass");
    assert!(problem.message.contains("positive"));
    // The same problem as data, for the page to word in its language.
    assert_eq!(
        serde_json::to_value(&problem.reason).unwrap(),
        serde_json::json!({"kind": "not_positive", "value": -2.0})
    );
    p["segments"][3]["mass"] = serde_json::json!(1e9);
    let r = params_request(&serde_json::json!({ "params": p }).to_string()).unwrap();
    let reason = serde_json::to_value(&r.problem.unwrap().reason).unwrap();
    assert_eq!((reason["kind"].as_str(), reason["unit"].as_str()), (Some("too_large"), Some("kg")));
}

#[test]
fn malformed_requests_are_errors() {
    for bad in
        [r#"{"preset": "giant"}"#, r#"{"height": 1.8}"#, r#"{"preset": "paper", "params": {}}"#, "[", r#"{"x": 1}"#]
    {
        assert!(params_request(bad).is_err(), "{bad}");
    }
    assert!(move_spec("M9").is_err());
    assert_eq!(move_spec("M3").unwrap().id, "M3");
}

#[test]
fn a_refused_move_comes_back_as_its_problem_in_data() {
    use salto::api::move_check;
    let spec = || serde_json::to_value(salto::api::move_spec("M2").unwrap()).unwrap();
    let check = |v: &serde_json::Value| serde_json::to_value(move_check(&v.to_string())).unwrap();
    assert_eq!(check(&spec()), serde_json::json!({"problem": null, "message": null}));
    // Times out of order: the keyframe named and both times.
    let mut v = spec();
    v["keyframes"][3]["t"] = serde_json::json!(0.05);
    let c = check(&v);
    assert_eq!(c["problem"]["kind"], "times");
    assert_eq!(c["problem"]["problem"]["kind"], "not_increasing");
    assert_eq!(c["problem"]["problem"]["keyframe"], 4);
    assert!(c["message"].as_str().unwrap().contains("must increase"));
    // A shoulder swung further in one step than a curve may turn: found by the curve fit, joint and degrees named.
    let mut v = spec();
    let first = v["keyframes"][0]["joints"]["shoulder_l"].clone();
    v["keyframes"][1]["joints"]["shoulder_l"] = first.clone();
    v["keyframes"][2]["joints"]["shoulder_l"] = serde_json::json!([first[0], first[1], 175.0]);
    let p = check(&v)["problem"].clone();
    assert_eq!(
        (p["kind"].as_str(), p["joint"].as_str(), p["keyframe"].as_u64()),
        (Some("step_too_large"), Some("shoulder_l"), Some(2))
    );
    assert!((p["degrees"].as_f64().unwrap() - 175.0).abs() < 1e-6 && p["max"] == 170.0, "{p}");
    // Not a move at all.
    assert_eq!(serde_json::to_value(move_check("{")).unwrap()["problem"]["kind"], "not_json");
}

#[test]
fn a_refused_capture_comes_back_as_its_problem_in_data() {
    use salto::api::{import_bvh, ImportOptions, ImportRefusal};
    let refused = |text: &str, options: &ImportOptions| {
        let problem = import_bvh(text, options).expect_err("refused");
        serde_json::to_value(ImportRefusal::from(problem)).unwrap()
    };
    // Not readable: the line, what was being read and the file's own word.
    let r = refused("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n", &ImportOptions::default());
    assert_eq!(
        r["problem"],
        serde_json::json!({"kind": "bvh", "line": 4, "problem":
            {"kind": "not_a_number", "item": {"kind": "offset", "axis": "z"}, "text": "zero"}})
    );
    assert_eq!(r["message"], "BVH line 4: OFFSET z: 'zero' is not a number");
    // Readable, but the keyframes asked for run backwards: the frames named.
    let text = include_str!("fixtures/cmu_names.bvh");
    let options = ImportOptions { keyframes: Some(vec![0, 3, 2]), ..ImportOptions::default() };
    assert_eq!(
        refused(text, &options)["problem"],
        serde_json::json!({"kind": "keyframes_out_of_order", "before": 3, "after": 2})
    );
}
