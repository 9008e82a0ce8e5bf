//! `salto eval`: the objective of a move's keyframe-interpolated motion.

use salto::api::eval_report;
use salto::text::printable;

use crate::common::{fail, print_json, setup, Failure, ParamsArg, MOVE_HELP};

#[derive(clap::Args)]
pub struct Args {
    #[arg(value_name = "MOVE", help = MOVE_HELP)]
    move_name: String,
    #[command(flatten)]
    params: ParamsArg,
    /// Print JSON instead of text
    #[arg(long)]
    json: bool,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let (m, body, motion) = setup(&a.params.load()?, &a.move_name)?;
    let r = eval_report(&m, &body, &motion).or_else(fail)?;
    if a.json {
        print_json(&r);
    } else {
        println!("{} ({}), keyframe interpolation", printable(&m.spec.name), printable(&r.move_id));
        println!("  keyframes {}, variables {}, constraints {}", r.keyframes, r.variables, r.constraints);
        println!("  objective (integral of |root wrench|^2)  {:.4e}", r.objective);
        println!(
            "  mean root wrench {:.3}  (force {:.3e} N, moment {:.3} N m)",
            r.mean_root_wrench, r.mean_root_force, r.mean_root_moment
        );
        println!("  flight {:.3} s, body mass {:.2} kg", r.flight_time, r.total_mass);
    }
    Ok(())
}
