//! `salto compare`: one joint's force and moment over a move for two bodies.

use salto::text::printable;
use std::path::PathBuf;

use salto::analysis::{compare_loads, joint_by_name, joint_load, LoadSample, LoadSummary};
use salto::api::DEFAULT_SAMPLES;
use salto::limits::MAX_SAMPLES;
use salto::model::SEGMENT_NAMES;
use salto::motion::Motion;
use salto::optimize::run::optimize_paper;
use serde::Serialize;

use crate::common::{
    fail, load_move, make_body, print_json, print_progress, read_params, usage, whole_number, Failure, IterArg,
    ParamsArg, MOVE_HELP,
};

#[derive(clap::Args)]
pub struct Args {
    #[arg(value_name = "MOVE", help = MOVE_HELP)]
    move_name: String,
    /// Body A (default: the paper's table)
    #[command(flatten)]
    params: ParamsArg,
    /// Body B's parameter set
    #[arg(long = "params-b", value_name = "FILE")]
    params_b: PathBuf,
    /// The joint, by its name (hip_r, knee_l, lumbar, ...) or its child segment's (thigh_r, ...)
    #[arg(long, value_name = "NAME")]
    joint: String,
    /// Compare each body's optimised motion (paper model) instead of the keyframe interpolation
    #[arg(long)]
    optimized: bool,
    /// Samples over the flight, both ends included
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SAMPLES, value_parser = whole_number(2, MAX_SAMPLES))]
    samples: usize,
    #[command(flatten)]
    iterations: IterArg,
    /// Print JSON instead of text
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Report {
    #[serde(rename = "move")]
    move_id: String,
    joint: String,
    optimized: bool,
    samples: Vec<LoadSample>,
    summary: LoadSummary,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let m = load_move(&a.move_name)?;
    let joint = joint_by_name(&a.joint).or_else(usage)?;
    let (params_a, params_b) = (a.params.load()?, read_params(&a.params_b)?);
    let mut loads = vec![];
    for p in [&params_a, &params_b] {
        let body = make_body(p)?;
        let motion = if a.optimized {
            optimize_paper(&m, &body, &a.iterations.options(), &mut print_progress).or_else(fail)?.after
        } else {
            Motion::interpolate(&m, &body).or_else(fail)?
        };
        loads.push(joint_load(&body, &motion, joint, a.samples));
    }
    let (samples, summary) = compare_loads(&loads[0], &loads[1]);
    let r = Report {
        move_id: m.spec.id.clone(),
        joint: SEGMENT_NAMES[joint].to_owned(),
        optimized: a.optimized,
        samples,
        summary,
    };
    if a.json {
        print_json(&r);
        return Ok(());
    }
    let s = &r.summary;
    let kind = if r.optimized { "optimised" } else { "interpolated" };
    println!("{} ({}), joint {} ({kind} motion)", printable(&m.spec.name), printable(&r.move_id), r.joint);
    println!(
        "  force  mean {:.1} -> {:.1} N (x{:.3}), peak {:.1} -> {:.1} N",
        s.mean_force_a, s.mean_force_b, s.ratio_mean_force, s.peak_force_a, s.peak_force_b
    );
    println!(
        "  moment mean {:.2} -> {:.2} N m (x{:.3}), peak {:.2} -> {:.2} N m",
        s.mean_moment_a, s.mean_moment_b, s.ratio_mean_moment, s.peak_moment_a, s.peak_moment_b
    );
    Ok(())
}
