//! wasm-bindgen entry points for the browser's web worker: the same requests as the command line (see `api`), as
//! JSON strings in and out. Errors come back as JavaScript exceptions with the message, never as panics.
//!
//! Cancel in the browser is the worker's termination (a single-threaded worker cannot read a message while it
//! computes, and SharedArrayBuffer would need COOP/COEP headers); the solver's clock is the browser's.

use std::sync::Arc;

use wasm_bindgen::prelude::*;

use crate::api;
use crate::optimize::run::DEFAULT_MAX_ITERATIONS;
use crate::optimize::sqp::Options;

fn to_js<T: serde::Serialize>(value: Result<T, String>) -> Result<String, JsError> {
    let v = value.map_err(|e| JsError::new(&e))?;
    serde_json::to_string(&v).map_err(|e| JsError::new(&e.to_string()))
}

/// The seven moves: `[{"id", "name", "keyframes"}]`.
#[wasm_bindgen]
pub fn moves() -> Result<String, JsError> {
    to_js(api::list_moves())
}

/// `{"report", "trajectory"}` of the keyframe interpolation for a request `{"move", "params"?, "samples"?}`.
#[wasm_bindgen]
pub fn evaluate(request: &str) -> Result<String, JsError> {
    to_js(api::evaluate_request(request))
}

/// Optimises a request `{"move", "params"?, "samples"?, "model"?, "epsilon"?}`; calls `on_progress` with a JSON
/// string `{"iteration", "objective", "max_violation", "elapsed"}` after every iteration and returns
/// `{"report", "trajectory"}`.
#[wasm_bindgen]
pub fn optimize(request: &str, on_progress: &js_sys::Function) -> Result<String, JsError> {
    let options = Options {
        max_iterations: DEFAULT_MAX_ITERATIONS,
        time_budget: f64::INFINITY,
        clock: Arc::new(|| js_sys::Date::now() / 1000.0),
        cancel: Arc::new(|| false),
    };
    let mut progress = |p: &crate::optimize::sqp::Progress<crate::optimize::MotionState>| {
        let line = format!(
            "{{\"iteration\":{},\"objective\":{},\"max_violation\":{},\"elapsed\":{}}}",
            p.iteration, p.objective, p.max_violation, p.elapsed
        );
        // A throwing callback must not stop the optimisation.
        let _ = on_progress.call1(&JsValue::NULL, &JsValue::from_str(&line));
    };
    to_js(api::optimize_request(request, &options, &mut progress))
}
