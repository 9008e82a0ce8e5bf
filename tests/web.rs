//! The wasm build of the core in a headless browser (run by scripts/test-wasm.sh): the same numbers as the native
//! build, and errors (not panics) for bad input.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// The native build's `salto eval` reports, passed in by the script at compile time: `{"M1": {...}, "M7": {...}}`.
fn native_objective(id: &str) -> f64 {
    let text = option_env!("SALTO_NATIVE_REFERENCE").expect("run through scripts/test-wasm.sh");
    let v: serde_json::Value = serde_json::from_str(text).expect("reference is JSON");
    v[id]["objective"].as_f64().expect("objective")
}

#[wasm_bindgen_test]
fn the_wasm_core_gives_the_native_objectives() {
    for id in ["M1", "M7"] {
        let out = salto::web::evaluate(&format!("{{\"move\": \"{id}\", \"samples\": 3}}")).unwrap();
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let wasm = v["report"]["objective"].as_f64().unwrap();
        let native = native_objective(id);
        assert!(((wasm - native) / native).abs() < 1e-9, "{id}: wasm {wasm} vs native {native}");
    }
}

#[wasm_bindgen_test]
fn bad_requests_are_errors_not_panics() {
    for bad in [
        "{",
        r#"{"move": "M9"}"#,
        r#"{"move": "M1", "samples": 0}"#,
        r#"{"move": "M1", "params": {"format": "salto-params/1", "gravity": [0, -9.81, 0]}}"#,
    ] {
        assert!(salto::web::evaluate(bad).is_err(), "{bad}");
    }
    let no_op = js_sys::Function::new_no_args("");
    assert!(salto::web::optimize(r#"{"move": "M1", "model": "magic"}"#, &no_op).is_err());
    assert!(salto::web::moves().is_ok());
}
