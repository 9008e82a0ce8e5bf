//! `salto table1`: the seven moves optimised (under the paper's model unless `--model` says), beside the paper's
//! Table 1.

use salto::model::ParameterSet;
use salto::motion::{library_move, PAPER_MOVES};
use salto::optimize::paper_table::{paper_row, PaperRow};
use salto::optimize::run::{optimize_move, OptimizeReport};
use serde::Serialize;

use crate::common::{fail, make_body, print_json, print_progress, usage, Failure, IterArg};

#[derive(clap::Args)]
pub struct Args {
    /// The model to run (paper, classic or physical); the paper's Table 1 stays beside it
    #[arg(long, value_name = "MODEL", value_parser = salto::api::MODEL_NAMES)]
    model: Option<String>,
    #[command(flatten)]
    iterations: IterArg,
    /// Print JSON instead of a Markdown table
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Row {
    #[serde(flatten)]
    ours: OptimizeReport,
    paper: Option<PaperRow>,
}

#[derive(Serialize)]
struct Table1 {
    moves: Vec<Row>,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let choice = salto::api::model_choice(a.model.as_deref(), None).or_else(|e| usage(format!("--model: {e}")))?;
    let body = make_body(&ParameterSet::default())?;
    let mut rows = vec![];
    for id in PAPER_MOVES {
        let m = library_move(id).or_else(fail)?;
        eprintln!("{id}: {}", m.spec.name);
        let r = optimize_move(&m, &body, choice, &a.iterations.options(), &mut print_progress).or_else(fail)?.report;
        rows.push(Row { paper: paper_row(id), ours: r });
    }
    if a.json {
        print_json(&Table1 { moves: rows });
        return Ok(());
    }
    let model = rows.first().map_or("paper", |r| r.ours.model.as_str());
    println!(
        "{model} model on the seven moves (ours / the paper's Table 1). Mean root wrench: ours is the 6-D wrench, the"
    );
    println!("paper's column is its \"average force acting on the root\".");
    println!(
        "| move | keyframes | variables | constraints | objective before | objective after | mean root wrench before \
         | mean root wrench after | status | iterations | seconds | max violation |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for row in &rows {
        let (o, p) = (&row.ours, row.paper);
        let pick = |f: fn(&PaperRow) -> f64| p.map_or("-".to_string(), |p| format!("{:.3e}", f(&p)));
        let pick_n = |f: fn(&PaperRow) -> usize| p.map_or("-".to_string(), |p| f(&p).to_string());
        println!(
            "| {} | {} | {} / {} | {} / {} | {:.3e} / {} | {:.3e} / {} | {:.3} / {} | {:.3} / {} | {} | {} | {:.1} | {:.1e} |",
            o.move_id,
            o.keyframe_times_before.len(),
            o.variables,
            pick_n(|p| p.variables),
            o.constraints,
            pick_n(|p| p.constraints),
            o.objective_before,
            pick(|p| p.objective_before),
            o.objective_after,
            pick(|p| p.objective_after),
            o.mean_root_wrench_before,
            pick(|p| p.mean_root_force_before),
            o.mean_root_wrench_after,
            pick(|p| p.mean_root_force_after),
            o.status,
            o.iterations,
            o.seconds,
            o.max_violation
        );
    }
    Ok(())
}
