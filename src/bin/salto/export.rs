//! `salto export`: the body and the sampled motion as JSON (salto-trajectory/1), or the motion as BVH.

use salto::api::DEFAULT_SAMPLES;
use salto::capture::to_bvh::{motion_to_bvh, DEFAULT_BVH_FPS};
use salto::io::export_trajectory;
use salto::limits::MAX_SAMPLES;

use crate::common::{print_json, setup, usage, whole_number, Failure, MotionArg, ParamsArg, MOVE_HELP};

#[derive(clap::Args)]
pub struct Args {
    #[arg(value_name = "MOVE", help = MOVE_HELP)]
    move_name: String,
    #[command(flatten)]
    motion: MotionArg,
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
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let params = a.params.load()?;
    let (m, body, motion) = setup(&params, &a.move_name)?;
    let motion = a.motion.motion(&m, &body, motion)?;
    if a.bvh {
        let fps = a.fps.unwrap_or(DEFAULT_BVH_FPS);
        print!("{}", motion_to_bvh(&params, &body, &motion, fps).or_else(usage)?);
    } else {
        print_json(&export_trajectory(&m.spec.id, &body, &motion, a.samples));
    }
    Ok(())
}
