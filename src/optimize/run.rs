//! Running a model on a move and reporting the result (the `optimize` command's contract).

use serde::Serialize;

use super::classic_model::ClassicModel;
use super::paper_model::PaperModel;
use super::physical_model::{solve_physical, Unmet};
use super::sqp::{solve, Model, Options, Outcome, Progress, Status};
use super::state::MotionState;
use crate::finite::ensure_finite;
use crate::model::{Body, JOINT_NAMES};
use crate::motion::technique::Technique;
use crate::motion::{Motion, Move};
use crate::objective::{evaluate, node_indices, SUBINTERVALS};
use crate::optimize::paper_model_size;

/// Default iteration budget (the paper stopped at 80 SQP iterations).
pub const DEFAULT_MAX_ITERATIONS: usize = 80;

#[derive(Clone, Debug, Serialize)]
pub struct OptimizeReport {
    #[serde(rename = "move")]
    pub move_id: String,
    pub model: String,
    /// The stated tolerances were met (status `converged`).
    pub converged: bool,
    /// A usable result: every constraint met and the objective no longer worth lowering (`converged` or `stalled`).
    pub solved: bool,
    /// converged, stalled, infeasible, iteration_limit, time_limit or cancelled (see `sqp::Status`).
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
    /// Classic model only: its Newton bound and its effort objective (integral of squared joint moments).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub effort_before: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub effort_after: Option<f64>,
    /// Physical model only: the take-off centre of mass's height (m), the move's and the one where the take-off
    /// pose stands on its surface.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub takeoff_height_before: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub takeoff_height_after: Option<f64>,
    /// Physical model only: the angular momentum about the centre of mass the flight takes off with and keeps
    /// (kg m^2/s, world axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub takeoff_momentum: Option<[f64; 3]>,
    /// Physical model only, where the athlete must steer to meet the keyframes: per corrected joint axis its
    /// largest change from the design and when, largest first ([`TechniqueChange`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub technique: Option<Vec<TechniqueChange>>,
    /// Physical model only: the tolerances the motion does not meet, where it does not converge.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unmet: Vec<Unmet>,
}

/// One joint axis's largest change from the design in a technique: "left shoulder: 24 degrees more abduction at
/// 0.62 s".
#[derive(Clone, Debug, Serialize)]
pub struct TechniqueChange {
    pub joint: String,
    /// "flexion", "abduction" or "rotation".
    pub axis: String,
    /// Signed, degrees: positive is more of the axis's motion.
    pub degrees: f64,
    /// s into the flight.
    pub time: f64,
}

/// Changes smaller than this (degrees) are left out of a technique's words.
pub const TECHNIQUE_CHANGE_SHOWN_DEG: f64 = 0.5;
/// Instants a flight's technique is read at for its largest changes.
const TECHNIQUE_READINGS: usize = 200;

/// A technique's changes in words' terms, largest first, those under [`TECHNIQUE_CHANGE_SHOWN_DEG`] left out.
pub fn technique_changes(technique: &Technique) -> Vec<TechniqueChange> {
    const AXES: [&str; 3] = ["flexion", "abduction", "rotation"];
    let mut out: Vec<TechniqueChange> = technique
        .axes
        .iter()
        .zip(technique.peaks(TECHNIQUE_READINGS))
        .map(|(&(joint, axis), (x, t))| TechniqueChange {
            joint: JOINT_NAMES[joint].to_owned(),
            axis: AXES[axis].to_owned(),
            degrees: x.to_degrees(),
            time: t,
        })
        .filter(|c| c.degrees.abs() >= TECHNIQUE_CHANGE_SHOWN_DEG)
        .collect();
    out.sort_by(|a, b| b.degrees.abs().total_cmp(&a.degrees.abs()));
    out
}

/// Which model to run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ModelChoice {
    Paper,
    /// Newton's law as |root wrench| <= epsilon at every node.
    Classic {
        epsilon: f64,
    },
    /// Newton's laws exact by construction: the root in free flight, take-off momentum and keyframe times fitted
    /// to the keyframes' root orientations.
    Physical,
}

pub struct OptimizeResult {
    pub report: OptimizeReport,
    pub before: Motion<f64>,
    pub after: Motion<f64>,
}

/// The classic model's bound on the root wrench must be a positive finite number (the one place that says so).
pub fn check_epsilon(epsilon: f64) -> Result<f64, String> {
    if epsilon.is_finite() && epsilon > 0.0 {
        Ok(epsilon)
    } else {
        Err(format!("epsilon must be a positive number, got {epsilon}"))
    }
}

/// The name a report gives a status (the page words each: `status_<name>` in www/i18n.js).
pub fn status_name(s: Status) -> &'static str {
    match s {
        Status::Converged => "converged",
        Status::Stalled => "stalled",
        Status::Infeasible => "infeasible",
        Status::IterationLimit => "iteration_limit",
        Status::TimeLimit => "time_limit",
        Status::Cancelled => "cancelled",
        Status::InvalidStart => "invalid_start",
    }
}

/// Optimises a move with the chosen model from its keyframe interpolation. `objective_*` and
/// `mean_root_wrench_*` always measure Newton's law (the paper's eq. 1), so both models compare on one scale.
pub fn optimize_move(
    m: &Move,
    body: &Body<f64>,
    choice: ModelChoice,
    options: &Options,
    progress: &mut dyn FnMut(&Progress<MotionState>),
) -> Result<OptimizeResult, String> {
    let before = Motion::interpolate(m, body)?;
    if choice == ModelChoice::Physical {
        return optimize_physical(m, body, before, options, progress);
    }
    let start = MotionState::from_motion(&before);
    let (outcome, variables, constraints, name, epsilon, effort) = match choice {
        ModelChoice::Paper => {
            let model = PaperModel::new(m, body, &before);
            let size = paper_model_size(m.keyframe_count());
            (solve(&model, start, options, progress), size.variables, size.constraints, "paper", None, None)
        }
        ModelChoice::Classic { epsilon } => {
            check_epsilon(epsilon)?;
            let model = ClassicModel::new(m, body, &before, epsilon);
            let n = m.keyframe_count();
            let constraints = (crate::model::NSEG + 3) * n + node_indices(n, SUBINTERVALS).count();
            let outcome: Outcome<MotionState> = solve(&model, start, options, progress);
            let effort = |s: &MotionState| model.effort_and_newton_violation(&s.motion()).0;
            let efforts = (effort(&MotionState::from_motion(&before)), effort(&outcome.state));
            (outcome, model.dimension(), constraints, "classic", Some(epsilon), Some(efforts))
        }
        ModelChoice::Physical => unreachable!("handled above"),
    };
    if outcome.status == Status::InvalidStart {
        return Err(format!(
            "move '{}': the starting motion's objective is not a finite number (check the parameter set)",
            m.id()
        ));
    }
    let after = outcome.state.motion();
    let (eb, ea) = (evaluate(body, &before), evaluate(body, &after));
    let report = OptimizeReport {
        move_id: m.id().to_owned(),
        model: name.into(),
        converged: outcome.status == Status::Converged,
        solved: outcome.status.is_solution(),
        status: status_name(outcome.status).into(),
        iterations: outcome.iterations,
        seconds: outcome.seconds,
        variables,
        constraints,
        objective_before: eb.objective,
        objective_after: ea.objective,
        mean_root_wrench_before: eb.mean_root_wrench,
        mean_root_wrench_after: ea.mean_root_wrench,
        max_violation: outcome.max_violation,
        keyframe_times_before: before.times.clone(),
        keyframe_times_after: after.times.clone(),
        epsilon,
        effort_before: effort.map(|e| e.0),
        effort_after: effort.map(|e| e.1),
        takeoff_height_before: None,
        takeoff_height_after: None,
        takeoff_momentum: None,
        technique: None,
        unmet: Vec::new(),
    };
    ensure_finite("optimize", &report)?;
    Ok(OptimizeResult { report, before, after })
}

/// The physical model's run, in the same report: its objective fields still measure Newton's law (eq. 1), which
/// its motion meets to rounding; `max_violation` is the landing orientation missed (rad), its one constraint.
fn optimize_physical(
    m: &Move,
    body: &Body<f64>,
    before: Motion<f64>,
    options: &Options,
    progress: &mut dyn FnMut(&Progress<MotionState>),
) -> Result<OptimizeResult, String> {
    let out = solve_physical(m, body, options, progress)?;
    let (eb, ea) = (evaluate(body, &before), evaluate(body, &out.motion));
    let report = OptimizeReport {
        move_id: m.id().to_owned(),
        model: "physical".into(),
        converged: out.status == Status::Converged,
        solved: out.status == Status::Converged,
        status: status_name(out.status).into(),
        iterations: out.iterations,
        seconds: out.seconds,
        variables: out.variables,
        constraints: 1,
        objective_before: eb.objective,
        objective_after: ea.objective,
        mean_root_wrench_before: eb.mean_root_wrench,
        mean_root_wrench_after: ea.mean_root_wrench,
        max_violation: out.landing_miss,
        keyframe_times_before: before.times.clone(),
        keyframe_times_after: out.motion.times.clone(),
        epsilon: None,
        effort_before: None,
        effort_after: None,
        takeoff_height_before: Some(out.takeoff_height_before),
        takeoff_height_after: Some(out.takeoff_height_after),
        takeoff_momentum: Some(out.momentum.into()),
        technique: out.technique.as_ref().map(technique_changes),
        unmet: out.unmet,
    };
    ensure_finite("optimize", &report)?;
    Ok(OptimizeResult { report, before, after: out.motion })
}

/// Optimises a move with the paper's model.
pub fn optimize_paper(
    m: &Move,
    body: &Body<f64>,
    options: &Options,
    progress: &mut dyn FnMut(&Progress<MotionState>),
) -> Result<OptimizeResult, String> {
    optimize_move(m, body, ModelChoice::Paper, options, progress)
}
