//! `salto bench`: times inverse dynamics, a motion sample, the objective, the keyframe fit and a Jacobian; with
//! `--bvh`, BVH import from 1k to 100k frames.

use std::time::Instant;

use salto::api::{import_bvh, ImportOptions};
use salto::capture::to_bvh::motion_to_bvh;
use salto::dynamics::adjoint::root_wrench_gradients;
use salto::dynamics::{rnea, Workspace};
use salto::model::ParameterSet;
use salto::motion::technique::{Technique, DEFAULT_AXES};
use salto::motion::{library_move, Motion};
use salto::objective::{evaluate, quadrature_nodes};
use salto::optimize::flight_derivatives::{flight_tangents, inertia_partials, variable_count};
use salto::optimize::free_flight::{design_angles, flight_times, keyframe_misses, mean_momentum, JointGrid};
use salto::optimize::{MotionState, PaperModel};

use crate::common::{fail, make_body, whole_number, Failure};

#[derive(clap::Args)]
pub struct Args {
    /// Timed runs of each measurement (the median is printed)
    #[arg(long, value_name = "N", default_value_t = 15, value_parser = whole_number(2, 10_000))]
    repeat: usize,
    /// Time BVH import instead: M3 at 500 frames per second, each frame repeated to 1k ... 100k frames
    #[arg(long)]
    bvh: bool,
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

/// M3's keyframe motion as BVH at 500 frames per second with every frame written `times` over (and the frame
/// time divided as much): the same flight in ever more frames.
fn dense_m3_bvh(times: usize) -> Result<String, Failure> {
    let params = ParameterSet::default();
    let body = make_body(&params)?;
    let motion = Motion::interpolate(&library_move("M3").or_else(fail)?, &body).or_else(fail)?;
    let text = motion_to_bvh(&params, &body, &motion, 500.0).or_else(fail)?;
    let (head, rest) = text.split_once("Frames:").expect("BVH has a frame count");
    let mut lines = rest.lines().skip(1);
    let frame_time: f64 =
        lines.next().and_then(|l| l.split(':').nth(1)).and_then(|v| v.trim().parse().ok()).unwrap_or(0.002);
    let frames: Vec<&str> = lines.filter(|l| !l.trim().is_empty()).collect();
    let all: Vec<&str> = frames.iter().flat_map(|f| std::iter::repeat_n(*f, times)).collect();
    Ok(format!("{head}Frames: {}\nFrame Time: {:.12}\n{}\n", all.len(), frame_time / times as f64, all.join("\n")))
}

fn bench_bvh(repeat: usize) -> Result<(), Failure> {
    println!("salto bench --bvh (median of {} runs, one thread): BVH import, suggested keyframes", repeat.min(3));
    println!("  {:>8} {:>10} {:>12} {:>10}", "frames", "seconds", "us / frame", "keyframes");
    for times in [1, 4, 16, 98] {
        let text = dense_m3_bvh(times)?;
        let mut keyframes = 0;
        let seconds = time_per_call(repeat.min(3), 1, || {
            let r = import_bvh(std::hint::black_box(&text), &ImportOptions::default());
            keyframes = r.map_or(0, |r| r.report.keyframe_frames.len());
        });
        let frames = text.lines().filter(|l| l.starts_with(|c: char| c.is_ascii_digit() || c == '-')).count();
        println!("  {frames:>8} {seconds:>10.3} {:>12.2} {keyframes:>10}", seconds / frames as f64 * 1e6);
    }
    Ok(())
}

pub fn run(a: &Args) -> Result<(), Failure> {
    if a.bvh {
        return bench_bvh(a.repeat);
    }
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
    let h = mean_momentum(&body, &motion);
    let steps = flight_times(&motion.times).len() - 1;
    let flight = time_per_call(repeat.min(5), 3, || {
        std::hint::black_box(keyframe_misses(&body, &motion, &design_angles(&m), std::hint::black_box(&h)));
    });
    // One steered flight and its exact derivatives by the momentum and every technique coefficient, as the
    // physical model's technique fit flies it.
    let technique = Technique::zero(&DEFAULT_AXES, m.flight_time());
    let steered = Motion { stops: true, technique: Some(std::sync::Arc::new(technique.clone())), ..motion.clone() };
    let variables = variable_count(&technique);
    let rate = 50.0;
    let derivatives = time_per_call(repeat.min(5), 1, || {
        let grid = JointGrid::new(&body, &steered, rate);
        let partials = inertia_partials(&body, &steered, &technique, &grid);
        let last = grid.times.len() - 1;
        std::hint::black_box(flight_tangents(&grid, &partials, &technique, grid.takeoff(), h, &[last]));
    });
    println!("salto bench (median of {repeat} runs, one thread, f64)");
    println!("  inverse dynamics (RNEA, 14 segments), one call     {:>10.3} us", id * 1e6);
    println!("  root wrench and its 6 gradients (reverse mode)     {:>10.3} us", gradients * 1e6);
    println!("  motion sample (14 curves + centre-of-mass pass)    {:>10.3} us", sample_time * 1e6);
    println!("  objective of M7 ({nodes} quadrature nodes)          {:>10.3} us", objective * 1e6);
    println!("  keyframe fit of M7 (14 curves, 13 keyframes)       {:>10.3} ms", fit * 1e3);
    println!("  paper model of M7: exact Jacobian and Gauss-Newton  {:>10.3} ms", linearize * 1e3);
    let label = format!("physical model of M7: one flight, {steps} RK4 steps");
    println!("  {label:<51}{:>10.3} ms", flight * 1e3);
    let label = format!("M7 steered at {rate} steps/s, {variables} exact derivatives");
    println!("  {label:<51}{:>10.3} ms", derivatives * 1e3);
    Ok(())
}
