//! The paper's and the physical model on every move inside a dedicated web worker in headless Chromium, printing
//! each move's time and result (scripts/bench-wasm.sh runs it beside the native `salto table1`). It asserts
//! nothing: a benchmark, so a bench target, run as a test by `cargo test --release --target
//! wasm32-unknown-unknown --bench wasm_worker` (the wasm test runner runs only `#[wasm_bindgen_bench]` functions
//! under `cargo bench`).
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_dedicated_worker);

#[wasm_bindgen_test]
fn optimise_every_move_in_a_worker() {
    let no_op = js_sys::Function::new_no_args("");
    for (model, id) in
        ["paper", "physical"].iter().flat_map(|m| ["M1", "M2", "M3", "M4", "M5", "M6", "M7"].map(|id| (m, id)))
    {
        let request = format!("{{\"move\": \"{id}\", \"samples\": 2, \"model\": \"{model}\"}}");
        let out = salto::web::optimize(&request, &no_op).unwrap();
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let r = &v["report"];
        console_log!(
            "wasm-worker {model} {id} status {} iterations {} seconds {:.2} objective_after {:.6e} max_violation {:.1e}",
            r["status"].as_str().unwrap_or("?"),
            r["iterations"],
            r["seconds"].as_f64().unwrap_or(f64::NAN),
            r["objective_after"].as_f64().unwrap_or(f64::NAN),
            r["max_violation"].as_f64().unwrap_or(f64::NAN)
        );
    }
}
