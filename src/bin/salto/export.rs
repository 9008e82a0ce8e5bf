//! `salto export`: the body and the sampled motion as JSON (salto-trajectory/1), or the motion as BVH.

use salto::api::DEFAULT_SAMPLES;
use salto::capture::to_bvh::{motion_to_bvh, DEFAULT_BVH_FPS};
use salto::io::export_trajectory;
use salto::limits::MAX_SAMPLES;
use salto::optimize::run::optimize_move;

use crate::common::{
    fail, print_json, print_progress, setup, usage, whole_number, Failure, IterArg, ParamsArg, MOVE_HELP,
};

#[derive(clap::Args)]
pub struct Args {
    #[arg(value_name = "MOVE", help = MOVE_HELP)]
    move_name: String,
    /// Export the optimised motion (under --model, the paper's by default) instead of the keyframe interpolation
    #[arg(long)]
    optimized: bool,
    /// Export the motion optimised under this model (paper, classic or physical)
    #[arg(long, value_name = "MODEL", value_parser = salto::api::MODEL_NAMES)]
    model: Option<String>,
    /// Samples over the flight, both ends included (JSON)
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SAMPLES, value_parser = whole_number(2, MAX_SAMPLES))]
    samples: usize,
    /// Write salto-trajectory/1 JSON (the default)
    #[arg(long)]
    json: bool,
    /// Write BVH instead (our skeleton, cm), for Blender and other animation tools
    #[arg(long, conflicts_with_all = ["json", "samples"])]
    bvh: bool,
    /// Frames per second of the BVH
    #[arg(long, value_name = "F", requires = "bvh")]
    fps: Option<f64>,
    #[command(flatten)]
    params: ParamsArg,
    #[command(flatten)]
    iterations: IterArg,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let params = a.params.load()?;
    let (m, body, mut motion) = setup(&params, &a.move_name)?;
    if a.optimized || a.model.is_some() {
        let choice = salto::api::model_choice(a.model.as_deref(), None).or_else(|e| usage(format!("--model: {e}")))?;
        motion = optimize_move(&m, &body, choice, &a.iterations.options(), &mut print_progress).or_else(fail)?.after;
    }
    if a.bvh {
        let fps = a.fps.unwrap_or(DEFAULT_BVH_FPS);
        print!("{}", motion_to_bvh(&params, &body, &motion, fps).or_else(usage)?);
    } else {
        print_json(&export_trajectory(&m.spec.id, &body, &motion, a.samples));
    }
    Ok(())
}
