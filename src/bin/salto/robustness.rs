//! `salto robustness`: both models under random mass and keyframe-timing errors.

use salto::optimize::robustness::{robustness, RobustnessRow};
use serde::Serialize;

use crate::common::{fail, options_with, print_json, whole_number, Failure, IterArg};
use salto::limits::MAX_TRIALS;

/// Trials per move and model by default (7 moves x 3 models: a few minutes).
const DEFAULT_TRIALS: usize = 2;
const DEFAULT_SEED: u64 = 2008;

#[derive(clap::Args)]
pub struct Args {
    /// Trials per move and model
    #[arg(long, value_name = "N", default_value_t = DEFAULT_TRIALS, value_parser = whole_number(1, MAX_TRIALS))]
    trials: usize,
    /// Seed of the random errors
    #[arg(long, value_name = "S", default_value_t = DEFAULT_SEED)]
    seed: u64,
    #[command(flatten)]
    iterations: IterArg,
    /// Print JSON instead of a Markdown table
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Report {
    trials: usize,
    seed: u64,
    rows: Vec<RobustnessRow>,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let iterations = a.iterations.max_iterations;
    let options = || options_with(iterations);
    let mut report = |id: &str, model: &str, k: usize, ok: bool| {
        eprintln!("{id} {model:<7} trial {k}: {}", if ok { "solved" } else { "failed" });
    };
    let rows = robustness(a.trials, a.seed, &options, &mut report).or_else(fail)?;
    if a.json {
        print_json(&Report { trials: a.trials, seed: a.seed, rows });
        return Ok(());
    }
    println!(
        "Robustness: {} trials per move and model, seed {} (masses x U[0.7, 1.3] per segment, interior",
        a.trials, a.seed
    );
    println!("keyframe times +-20% of the smaller gap). Success: converged or stalled with every constraint met.");
    println!("| move | model | epsilon | success | median objective after | median seconds |");
    println!("|---|---|---|---|---|---|");
    for r in &rows {
        let eps = r.epsilon.map_or("-".to_string(), |e| format!("{e}"));
        println!(
            "| {} | {} | {} | {:.0}% | {:.3e} | {:.1} |",
            r.move_id,
            r.model,
            eps,
            100.0 * r.success_rate,
            r.median_objective,
            r.median_seconds
        );
    }
    Ok(())
}
