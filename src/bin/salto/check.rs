//! `salto check`: whether a motion obeys Newton's laws in flight and whether a human could do it.

use salto::check::{check_motion, PhysicsCheck};
use salto::text::printable;

use crate::common::{fail, print_json, setup, Failure, MotionArg, ParamsArg, MOVE_HELP};

#[derive(clap::Args)]
pub struct Args {
    #[arg(value_name = "MOVE", help = MOVE_HELP)]
    move_name: String,
    #[command(flatten)]
    motion: MotionArg,
    #[command(flatten)]
    params: ParamsArg,
    /// Print JSON instead of text
    #[arg(long)]
    json: bool,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let params = a.params.load()?;
    let (m, body, motion) = setup(&params, &a.move_name)?;
    let motion = a.motion.motion(&m, &body, motion)?;
    let r = check_motion(&body, &m, &motion).or_else(fail)?;
    if a.json {
        print_json(&r);
    } else {
        print_text(&printable(&m.spec.name), &r);
    }
    Ok(())
}

fn yes_no(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn print_text(name: &str, r: &PhysicsCheck) {
    let v = &r.verdict;
    println!(
        "{name}: obeys Newton's laws: {}; humanly possible: {}; the designed skill kept: {}",
        yes_no(v.newton),
        yes_no(v.humanly_possible),
        yes_no(v.skill_kept)
    );
    let res = &r.residual;
    println!(
        "  residual root wrench  RMS {:.3} ({:.2e} of body weight), peak force {:.2} N, peak moment {:.2} N m",
        res.wrench_rms, res.wrench_rms_over_weight, res.force_peak, res.moment_peak
    );
    let h = &r.angular_momentum;
    println!(
        "  angular momentum      change {:.3} % take-off to landing, largest drift {:.3} %",
        h.change_percent, h.max_drift_percent
    );
    let c = &r.contact;
    println!(
        "  lowest point          {:+.3} m from the {} at take-off, {:+.3} m from the {} at landing",
        c.takeoff_clearance, c.takeoff_surface, c.landing_clearance, c.landing_surface
    );
    let j = &r.hardest_joint;
    println!(
        "  hardest joint         {} at {:.2} of its strength, axes combined, at {:.2} s (mostly {}: {:.0} N m of \
         {:.0} N m)",
        j.joint,
        j.ratio,
        j.time,
        j.direction,
        j.moment.abs(),
        j.limit
    );
    for g in r.grips.iter().filter(|g| g.held_seconds > 0.0) {
        println!(
            "  grip                  {} hand on its shin for {:.2} s, up to {:.0} N of {:.0} N ({:.2}) at {:.2} s",
            g.hand, g.held_seconds, g.peak_force, g.limit, g.ratio, g.time
        );
    }
    let worst = r.keyframes.iter().max_by(|a, b| a.worst_joint_degrees.total_cmp(&b.worst_joint_degrees));
    if let Some(k) = worst {
        println!(
            "  keyframe poses        largest miss {:.1} degrees ({} at keyframe {}), root {:.1} degrees there",
            k.worst_joint_degrees, k.worst_joint, k.keyframe, k.root_degrees
        );
    }
    let miss = |k: &&salto::check::KeyframeError| k.root_misses.iter().map(|x| x * x).sum::<f64>();
    if let Some(k) = r.keyframes.iter().max_by(|a, b| miss(a).total_cmp(&miss(b))) {
        let [s, tilt, twist] = k.root_misses;
        println!(
            "  keyframe root         largest miss at keyframe {}: somersault {s:+.1}, tilt {tilt:+.1}, twist {twist:+.1} degrees",
            k.keyframe
        );
    }
    for reason in &v.reasons {
        println!("  - {reason}");
    }
}
