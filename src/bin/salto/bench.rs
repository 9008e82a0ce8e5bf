//! `salto bench`: times inverse dynamics, a motion sample, the objective, the keyframe fit and a Jacobian.

use std::time::Instant;

use salto::dynamics::adjoint::root_wrench_gradients;
use salto::dynamics::{rnea, Workspace};
use salto::model::ParameterSet;
use salto::motion::{library_move, Motion};
use salto::objective::{evaluate, quadrature_nodes};
use salto::optimize::{MotionState, PaperModel};

use crate::common::{fail, make_body, whole_number, Failure};

#[derive(clap::Args)]
pub struct Args {
    /// Timed runs of each measurement (the median is printed)
    #[arg(long, value_name = "N", default_value_t = 15, value_parser = whole_number(2, 10_000))]
    repeat: usize,
}

/// Median of repeated timings of `f`, in seconds per call.
fn time_per_call(repeat: usize, calls: usize, mut f: impl FnMut()) -> f64 {
    let mut runs: Vec<f64> = (0..repeat)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..calls {
                f();
            }
            start.elapsed().as_secs_f64() / calls as f64
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    runs[runs.len() / 2]
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let repeat = a.repeat;
    let body = make_body(&ParameterSet::default())?;
    let m = library_move("M7").or_else(fail)?;
    let motion = Motion::interpolate(&m, &body).or_else(fail)?;
    let mut ws = Workspace::default();
    let sample = motion.sample(&body, 1.0, &mut ws);
    let id = time_per_call(repeat, 20_000, || {
        std::hint::black_box(rnea(&body, std::hint::black_box(&sample), &mut ws));
    });
    let com_acceleration = body.gravity;
    let mut primal_ws = Workspace::default();
    let gradients = time_per_call(repeat, 5_000, || {
        let joints = std::hint::black_box(&sample.joints);
        std::hint::black_box(root_wrench_gradients(&body, joints, &com_acceleration, &mut primal_ws));
    });
    let sample_time = time_per_call(repeat, 20_000, || {
        std::hint::black_box(motion.sample(&body, std::hint::black_box(1.0), &mut ws));
    });
    let nodes = quadrature_nodes(&motion.times).len();
    let objective = time_per_call(repeat, 50, || {
        std::hint::black_box(evaluate(&body, std::hint::black_box(&motion)));
    });
    let fit = time_per_call(repeat.min(5), 3, || {
        std::hint::black_box(Motion::interpolate(&m, &body).ok());
    });
    let model = PaperModel::new(&m, &body, &motion);
    let state = MotionState::from_motion(&motion);
    let linearize = time_per_call(repeat.min(5), 1, || {
        std::hint::black_box(salto::optimize::sqp::Model::linearize(&model, &state, &mut || false));
    });
    println!("salto bench (median of {repeat} runs, one thread, f64)");
    println!("  inverse dynamics (RNEA, 14 segments), one call     {:>10.3} us", id * 1e6);
    println!("  root wrench and its 6 gradients (reverse mode)     {:>10.3} us", gradients * 1e6);
    println!("  motion sample (14 curves + centre-of-mass pass)    {:>10.3} us", sample_time * 1e6);
    println!("  objective of M7 ({nodes} quadrature nodes)          {:>10.3} us", objective * 1e6);
    println!("  keyframe fit of M7 (14 curves, 13 keyframes)       {:>10.3} ms", fit * 1e3);
    println!("  paper model of M7: exact Jacobian and Gauss-Newton  {:>10.3} ms", linearize * 1e3);
    Ok(())
}
