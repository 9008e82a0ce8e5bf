//! Requests and reports as JSON-ready values: one layer shared by the command line and the browser's web worker,
//! so both give the same numbers for the same request.

use serde::{Deserialize, Serialize};

use crate::io::{export_trajectory, TrajectoryExport};
use crate::model::{Body, ParameterSet};
use crate::motion::{library_move, move_ids, Motion, Move, MoveSpec};
use crate::objective::evaluate;
use crate::optimize::paper_model_size;
use crate::optimize::run::{optimize_move, ModelChoice, OptimizeReport};
use crate::optimize::sqp::{Options, Progress};
use crate::optimize::MotionState;

/// Default number of trajectory samples in a response.
pub const DEFAULT_SAMPLES: usize = 101;
/// Largest sample count accepted (bounds the response size).
pub const MAX_SAMPLES: usize = 100_000;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MoveEntry {
    pub id: String,
    pub name: String,
    pub keyframes: usize,
}

/// The library's moves.
pub fn list_moves() -> Result<Vec<MoveEntry>, String> {
    move_ids()
        .map(|id| {
            let m = library_move(id)?;
            Ok(MoveEntry { id: m.spec.id.clone(), name: m.spec.name.clone(), keyframes: m.keyframe_count() })
        })
        .collect()
}

/// The keyframe-interpolated motion's numbers (the `eval` command's contract).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EvalReport {
    #[serde(rename = "move")]
    pub move_id: String,
    pub keyframes: usize,
    pub variables: usize,
    pub constraints: usize,
    pub objective: f64,
    pub mean_root_wrench: f64,
    pub mean_root_force: f64,
    pub mean_root_moment: f64,
    pub flight_time: f64,
    pub total_mass: f64,
}

pub fn eval_report(m: &Move, body: &Body, motion: &Motion<f64>) -> EvalReport {
    let e = evaluate(body, motion);
    let size = paper_model_size(m.keyframe_count());
    EvalReport {
        move_id: m.spec.id.clone(),
        keyframes: m.keyframe_count(),
        variables: size.variables,
        constraints: size.constraints,
        objective: e.objective,
        mean_root_wrench: e.mean_root_wrench,
        mean_root_force: e.mean_root_force,
        mean_root_moment: e.mean_root_moment,
        flight_time: m.flight_time(),
        total_mass: body.total_mass,
    }
}

/// A move by library id, or written out in full.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum MoveRef {
    Id(String),
    Spec(Box<MoveSpec>),
}

/// What the worker is asked: a move, optionally a body, how many samples to return, and for optimisation the
/// model.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    #[serde(rename = "move")]
    pub move_ref: MoveRef,
    #[serde(default)]
    pub params: Option<serde_json::Value>,
    #[serde(default)]
    pub samples: Option<usize>,
    /// "paper" (default) or "classic".
    #[serde(default)]
    pub model: Option<String>,
    #[serde(default)]
    pub epsilon: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct EvalResponse {
    pub report: EvalReport,
    pub trajectory: TrajectoryExport,
}

#[derive(Clone, Debug, Serialize)]
pub struct OptimizeResponse {
    pub report: OptimizeReport,
    pub trajectory: TrajectoryExport,
}

/// A parsed and checked request: the move, the body and the sample count.
pub struct Prepared {
    pub m: Move,
    pub body: Body,
    pub samples: usize,
    pub request: Request,
}

/// Parses a request, naming what is wrong with it.
pub fn prepare(request_json: &str) -> Result<Prepared, String> {
    let request: Request = serde_json::from_str(request_json).map_err(|e| format!("request: {e}"))?;
    let m = match &request.move_ref {
        MoveRef::Id(id) => library_move(id)?,
        MoveRef::Spec(spec) => Move::from_spec((**spec).clone())?,
    };
    let params = match &request.params {
        None => ParameterSet::default(),
        Some(v) => ParameterSet::from_json(&v.to_string()).map_err(|e| e.to_string())?,
    };
    let body = Body::new(&params).map_err(|e| e.to_string())?;
    let samples = request.samples.unwrap_or(DEFAULT_SAMPLES);
    if !(2..=MAX_SAMPLES).contains(&samples) {
        return Err(format!("samples must be from 2 to {MAX_SAMPLES}, got {samples}"));
    }
    Ok(Prepared { m, body, samples, request })
}

/// The keyframe interpolation of the requested move: its numbers and its sampled trajectory.
pub fn evaluate_request(request_json: &str) -> Result<EvalResponse, String> {
    let p = prepare(request_json)?;
    let motion = Motion::interpolate(&p.m, &p.body)?;
    Ok(EvalResponse {
        report: eval_report(&p.m, &p.body, &motion),
        trajectory: export_trajectory(&p.m.spec.id, &p.body, &motion, p.samples),
    })
}

/// The model a request asks for.
pub fn model_choice(model: Option<&str>, epsilon: Option<f64>) -> Result<ModelChoice, String> {
    match (model.unwrap_or("paper"), epsilon) {
        ("paper", None) => Ok(ModelChoice::Paper),
        ("paper", Some(_)) => Err("epsilon applies to the classic model only".into()),
        ("classic", e) => {
            let epsilon = e.unwrap_or(DEFAULT_EPSILON);
            if epsilon.is_finite() && epsilon > 0.0 {
                Ok(ModelChoice::Classic { epsilon })
            } else {
                Err(format!("epsilon must be a positive number, got {epsilon}"))
            }
        }
        (other, _) => Err(format!("model must be paper or classic, got '{other}'")),
    }
}

/// Default Newton bound of the classic model (N and N m together); the paper found 10 to 500 workable.
pub const DEFAULT_EPSILON: f64 = 100.0;

/// Optimises the requested move; `progress` hears of every iteration.
pub fn optimize_request(
    request_json: &str,
    options: &Options,
    progress: &mut dyn FnMut(&Progress<MotionState>),
) -> Result<OptimizeResponse, String> {
    let p = prepare(request_json)?;
    let choice = model_choice(p.request.model.as_deref(), p.request.epsilon)?;
    let r = optimize_move(&p.m, &p.body, choice, options, progress)?;
    Ok(OptimizeResponse { trajectory: export_trajectory(&p.m.spec.id, &p.body, &r.after, p.samples), report: r.report })
}
