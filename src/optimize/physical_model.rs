//! The physical model: the paper's idea of keyframe times as variables, with Newton's laws exact by construction
//! instead of an objective. The joints follow their keyframe curves; the root flies freely under its conserved
//! angular momentum ([`super::free_flight`]). Variables: the take-off angular momentum and the interior keyframe
//! times. Objective: the keyframes' root orientations missed, squared (the landing weighted). Last, Newton's
//! method on the momentum lands the flight in the last keyframe's orientation where that is near enough.

use nalgebra::DVector;

use super::free_flight::{
    design_angles, fly, free_motion, keyframe_misses, land, mean_momentum, weighted_misses, JACOBIAN_STEP,
};
use super::least_squares::{levenberg_marquardt, FitEnd};
use super::sqp::{Options, Progress, Status};
use super::state::MotionState;
use crate::math::Vec3;
use crate::model::Body;
use crate::motion::{Motion, Move, MIN_KEYFRAME_GAP};

/// Difference step of a keyframe time (s).
const TIME_STEP: f64 = 1e-5;

#[derive(Clone, Debug)]
pub struct PhysicalOutcome {
    /// The free flight at the fitted times.
    pub motion: Motion<f64>,
    /// The take-off angular momentum about the centre of mass (world, kg m^2/s).
    pub momentum: Vec3<f64>,
    /// `Converged`: the landing orientation met; `Infeasible`: stationary, the landing not met; or a limit.
    pub status: Status,
    pub iterations: usize,
    pub seconds: f64,
    /// The fit's objective: the weighted squared root-orientation misses (rad^2).
    pub objective: f64,
    /// The landing orientation missed (rad).
    pub landing_miss: f64,
    pub variables: usize,
}

/// The move with its keyframes at `times`, its joints' curves refitted; `None` where the times break the move's
/// rules (order, the minimum gap) or a curve cannot be fitted.
fn retimed(m: &Move, body: &Body<f64>, times: &[f64]) -> Option<Motion<f64>> {
    if times.windows(2).any(|w| w[1] - w[0] < MIN_KEYFRAME_GAP) {
        return None;
    }
    let mut moved = m.clone();
    moved.times = times.to_vec();
    Motion::interpolate(&moved, body).ok()
}

/// Keyframe times with the interior ones from `x` (after the three momentum components).
fn times_of(m: &Move, x: &DVector<f64>) -> Vec<f64> {
    let n = m.times.len();
    let mut t = m.times.clone();
    t[1..n - 1].copy_from_slice(&x.as_slice()[3..]);
    t
}

/// Runs the physical model on a move from its keyframe interpolation.
pub fn solve_physical(
    m: &Move,
    body: &Body<f64>,
    options: &Options,
    progress: &mut dyn FnMut(&Progress<MotionState>),
) -> Result<PhysicalOutcome, String> {
    let started = (options.clock)();
    let design = design_angles(m);
    let start = Motion::interpolate(m, body)?;
    let h0 = mean_momentum(body, &start);
    let n = m.times.len();
    let mut x0 = DVector::zeros(3 + n - 2);
    x0.as_mut_slice()[..3].copy_from_slice(h0.as_slice());
    x0.as_mut_slice()[3..].copy_from_slice(&m.times[1..n - 1]);
    let mut steps = vec![JACOBIAN_STEP; 3];
    steps.resize(x0.len(), TIME_STEP);
    let residual = |x: &DVector<f64>| {
        let motion = retimed(m, body, &times_of(m, x))?;
        Some(weighted_misses(&keyframe_misses(body, &motion, &design, &Vec3::new(x[0], x[1], x[2]))))
    };
    let deadline = started + options.time_budget;
    let (clock, cancel) = (options.clock.clone(), options.cancel.clone());
    let stop = move || cancel() || clock() > deadline;
    let mut report = |iteration: usize, objective: f64, x: &DVector<f64>| {
        if let Some(motion) = retimed(m, body, &times_of(m, x)) {
            let state = MotionState::from_motion(&motion);
            let elapsed = (options.clock)() - started;
            progress(&Progress {
                iteration,
                objective,
                max_violation: 0.0,
                elapsed,
                radius: 0.0,
                mu: 0.0,
                state: &state,
            });
        }
    };
    let fit = levenberg_marquardt(x0, &steps, residual, options.max_iterations, &stop, &mut report);
    let times = times_of(m, &fit.x);
    let joints = retimed(m, body, &times).expect("the fit keeps its times allowed");
    let h_fit = Vec3::new(fit.x[0], fit.x[1], fit.x[2]);
    let (h, landed, landing_iterations) = land(body, &joints, &design, h_fit);
    let status = match fit.end {
        FitEnd::Stopped if (options.cancel)() => Status::Cancelled,
        FitEnd::Stopped => Status::TimeLimit,
        FitEnd::IterationLimit => Status::IterationLimit,
        FitEnd::Stationary if landed => Status::Converged,
        FitEnd::Stationary => Status::Infeasible,
    };
    let misses = keyframe_misses(body, &joints, &design, &h);
    let flight = fly(body, &joints, joints.joint_states(0.0)[0].q, h);
    Ok(PhysicalOutcome {
        motion: free_motion(body, &joints, flight),
        momentum: h,
        status,
        iterations: fit.iterations + landing_iterations,
        seconds: (options.clock)() - started,
        objective: weighted_misses(&misses).norm_squared(),
        landing_miss: misses.last().expect("two keyframes or more").norm(),
        variables: 3 + n - 2,
    })
}
