//! Running a model on a move and reporting the result (the `optimize` command's contract).

use serde::Serialize;

use super::paper_model::PaperModel;
use super::sqp::{solve, Options, Progress, Status};
use super::state::MotionState;
use crate::model::Body;
use crate::motion::{Motion, Move};
use crate::objective::evaluate;
use crate::optimize::paper_model_size;

/// Default iteration budget (the paper stopped at 80 SQP iterations).
pub const DEFAULT_MAX_ITERATIONS: usize = 80;
/// Default time budget (s).
pub const DEFAULT_TIME_BUDGET: f64 = 120.0;

#[derive(Clone, Debug, Serialize)]
pub struct OptimizeReport {
    #[serde(rename = "move")]
    pub move_id: String,
    pub model: String,
    pub converged: bool,
    /// converged, iteration_limit, time_limit, cancelled or invalid_start.
    pub status: String,
    pub iterations: usize,
    pub seconds: f64,
    pub variables: usize,
    pub constraints: usize,
    pub objective_before: f64,
    pub objective_after: f64,
    pub mean_root_wrench_before: f64,
    pub mean_root_wrench_after: f64,
    pub max_violation: f64,
    pub keyframe_times_before: Vec<f64>,
    pub keyframe_times_after: Vec<f64>,
}

pub struct OptimizeResult {
    pub report: OptimizeReport,
    pub before: Motion<f64>,
    pub after: Motion<f64>,
}

fn status_name(s: Status) -> &'static str {
    match s {
        Status::Converged => "converged",
        Status::IterationLimit => "iteration_limit",
        Status::TimeLimit => "time_limit",
        Status::Cancelled => "cancelled",
        Status::InvalidStart => "invalid_start",
    }
}

/// Optimises a move with the paper's model from its keyframe interpolation.
pub fn optimize_paper(
    m: &Move,
    body: &Body<f64>,
    options: &Options,
    progress: &mut dyn FnMut(&Progress<MotionState>),
) -> Result<OptimizeResult, String> {
    let before = Motion::interpolate(m, body)?;
    let model = PaperModel::new(m, body, &before);
    let outcome = solve(&model, MotionState::from_motion(&before), options, progress);
    if outcome.status == Status::InvalidStart {
        return Err(format!(
            "move '{}': the starting motion's objective is not a finite number (check the parameter set)",
            m.id()
        ));
    }
    let after = outcome.state.motion();
    let (eb, ea) = (evaluate(body, &before), evaluate(body, &after));
    let size = paper_model_size(m.keyframe_count());
    let report = OptimizeReport {
        move_id: m.id().to_owned(),
        model: "paper".into(),
        converged: outcome.status == Status::Converged,
        status: status_name(outcome.status).into(),
        iterations: outcome.iterations,
        seconds: outcome.seconds,
        variables: size.variables,
        constraints: size.constraints,
        objective_before: eb.objective,
        objective_after: ea.objective,
        mean_root_wrench_before: eb.mean_root_wrench,
        mean_root_wrench_after: ea.mean_root_wrench,
        max_violation: outcome.max_violation,
        keyframe_times_before: before.times.clone(),
        keyframe_times_after: after.times.clone(),
    };
    Ok(OptimizeResult { report, before, after })
}
