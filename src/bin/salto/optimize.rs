//! `salto optimize`: one move optimised under the paper's, the classic or the physical model; progress lines on
//! stderr.

use salto::check::{check_motion, CheckSummary};
use salto::optimize::physical_model::Unmet;
use salto::optimize::physical_problem::Held;
use salto::optimize::run::{optimize_move, OptimizeReport};
use salto::text::printable;
use serde::Serialize;

use crate::common::{
    fail, load_move, make_body, print_json, print_progress, usage, Failure, IterArg, ParamsArg, MOVE_HELP,
};

#[derive(clap::Args)]
pub struct Args {
    #[arg(value_name = "MOVE", help = MOVE_HELP)]
    move_name: String,
    /// paper: Newton's law as the objective, keyframe times free; classic: |root wrench| <= E, times fixed;
    /// physical: Newton's laws exact (the root in free flight), take-off spin and keyframe times fitted
    #[arg(long, value_name = "MODEL", value_parser = salto::api::MODEL_NAMES)]
    model: Option<String>,
    /// The classic model's bound on the root wrench
    #[arg(long, value_name = "E", allow_hyphen_values = true)]
    epsilon: Option<f64>,
    #[command(flatten)]
    iterations: IterArg,
    #[command(flatten)]
    params: ParamsArg,
    /// Print JSON instead of text
    #[arg(long)]
    json: bool,
}

/// The report with the physics check of the optimised motion in brief beside it.
#[derive(Serialize)]
struct Report<'a> {
    #[serde(flatten)]
    report: &'a OptimizeReport,
    check: &'a CheckSummary,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let choice = salto::api::model_choice(a.model.as_deref(), a.epsilon)
        .or_else(|e| usage(format!("--model/--epsilon: {e}")))?;
    let body = make_body(&a.params.load()?)?;
    let m = load_move(&a.move_name)?;
    let out = optimize_move(&m, &body, choice, &a.iterations.options(), &mut print_progress).or_else(fail)?;
    let check = check_motion(&body, &m, &out.after).or_else(fail)?.summary();
    let r = out.report;
    if a.json {
        print_json(&Report { report: &r, check: &check });
        return Ok(());
    }
    println!("{} ({}), {} model: {}", printable(&m.spec.name), printable(&r.move_id), r.model, r.status);
    println!(
        "  iterations {}, {:.2} s, variables {}, constraints {}",
        r.iterations, r.seconds, r.variables, r.constraints
    );
    println!("  objective        {:.4e} -> {:.4e}", r.objective_before, r.objective_after);
    println!("  mean root wrench {:.3} -> {:.3}", r.mean_root_wrench_before, r.mean_root_wrench_after);
    println!("  max violation    {:.2e}", r.max_violation);
    let times = |t: &[f64]| t.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(" ");
    println!("  keyframe times   {} s", times(&r.keyframe_times_before));
    println!("              ->   {} s", times(&r.keyframe_times_after));
    if let (Some(before), Some(after)) = (r.takeoff_height_before, r.takeoff_height_after) {
        println!("  take-off height  {before:.3} -> {after:.3} m (the take-off pose standing on its surface)");
    }
    if let Some([x, y, z]) = r.takeoff_momentum {
        println!("  take-off spin    [{x:.2}, {y:.2}, {z:.2}] kg m^2/s (angular momentum about the centre of mass)");
    }
    for u in &r.unmet {
        println!("  not met          {}", unmet_words(u));
    }
    if let Some(changes) = &r.technique {
        println!("  technique        the largest changes from the design:");
        for c in changes {
            let (more, amount) = if c.degrees >= 0.0 { ("more", c.degrees) } else { ("less", -c.degrees) };
            println!("                   {}: {amount:.0} degrees {more} {} at {:.2} s", c.joint, c.axis, c.time);
        }
    }
    let yes = |b: bool| if b { "yes" } else { "no" };
    println!(
        "  check            obeys Newton's laws: {}; humanly possible: {}; the designed skill kept: {}",
        yes(check.newton),
        yes(check.humanly_possible),
        yes(check.skill_kept)
    );
    if let Some(j) = &check.hardest_joint {
        println!(
            "                   hardest joint {} at {:.2} of its strength, axes combined (mostly {})",
            j.joint, j.ratio, j.direction
        );
    }
    println!(
        "                   landing {:.1} degrees from the last keyframe's orientation, worst interior keyframe {:.1}",
        check.landing_degrees, check.worst_keyframe_degrees
    );
    for reason in &check.reasons {
        println!("                   - {reason}");
    }
    Ok(())
}

/// What holds a fit from the keyframes, in words: the constraints at their bounds, the keyframes whose poses are
/// held written as runs ("3-9").
fn held_words(held: &[Held]) -> String {
    if held.is_empty() {
        return "no bound holds it: no flight of these variables passes nearer".into();
    }
    let poses = |locked: bool| -> Vec<usize> {
        held.iter()
            .filter_map(|h| match h {
                Held::Pose { keyframe, bound } if (*bound == 0.0) == locked => Some(*keyframe),
                _ => None,
            })
            .collect()
    };
    let mut words = Vec::new();
    let bound = held.iter().find_map(|h| match h {
        Held::Pose { bound, .. } if *bound > 0.0 => Some(*bound),
        _ => None,
    });
    if let Some(bound) = bound {
        words.push(format!("the poses at keyframes {} at their {bound}-degree bound", runs(&poses(false))));
    }
    if !poses(true).is_empty() {
        words.push(format!("the poses at keyframes {}, locked", runs(&poses(true))));
    }
    for h in held {
        match h {
            Held::Gap { keyframe, seconds } => {
                words.push(format!("keyframes {keyframe} and {} at the {seconds} s least gap", keyframe + 1))
            }
            Held::LandingRise { bound } => words.push(format!("the landing pose's height at its {bound} m bound")),
            Held::Pose { .. } => {}
        }
    }
    format!("held by {}", words.join(", "))
}

/// Increasing numbers as runs: [3, 4, 5, 8] is "3-5, 8".
fn runs(numbers: &[usize]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < numbers.len() {
        let mut j = i;
        while j + 1 < numbers.len() && numbers[j + 1] == numbers[j] + 1 {
            j += 1;
        }
        out.push(if j > i { format!("{}-{}", numbers[i], numbers[j]) } else { numbers[i].to_string() });
        i = j + 1;
    }
    out.join(", ")
}

/// A tolerance the physical model did not meet, in words.
fn unmet_words(u: &Unmet) -> String {
    match u {
        Unmet::Keyframe { keyframe, degrees, somersault, tilt, twist, tolerance, held } => format!(
            "keyframe {keyframe}: the root's orientation missed by {degrees:.1} degrees (somersault {somersault:+.1}, \
             tilt {tilt:+.1}, twist {twist:+.1}; within {tolerance} asked); {}",
            held_words(held)
        ),
        Unmet::Landing { degrees, tolerance } => {
            format!("the landing's orientation missed by {degrees:.1} degrees (within {tolerance} asked)")
        }
        Unmet::Pose { degrees, bound } => format!(
            "the technique moves a keyframe's pose by {degrees:.1} degrees (at most {bound}): the keyframes cannot \
             be met without changing the design's poses"
        ),
        Unmet::Strength { joint, share, time } => {
            format!("{joint} needs {share:.2} times its strength at {time:.2} s (its axes combined)")
        }
        Unmet::Range { joint, axis, degrees } => format!("{joint} {axis} goes {degrees:.1} degrees past its range"),
    }
}
