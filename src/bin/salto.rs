//! The `salto` command line: list, evaluate, export and benchmark moves. Run `salto help` for the commands.

use std::process::ExitCode;
use std::time::Instant;

use salto::api::{eval_report, import_bvh, list_moves, ImportOptions, DEFAULT_SAMPLES, MAX_BVH_BYTES, MAX_SAMPLES};
use salto::dynamics::{rnea, Workspace};
use salto::io::bvh_motion::{motion_to_bvh, DEFAULT_BVH_FPS};
use salto::io::export_trajectory;
use salto::model::{Body, ParameterSet};
use salto::motion::{library_move, Motion, Move, PAPER_MOVES};
use salto::objective::{evaluate, quadrature_nodes};
use salto::optimize::paper_table::{paper_row, PaperRow};
use salto::optimize::run::{
    optimize_move, optimize_paper, ModelChoice, OptimizeReport, DEFAULT_MAX_ITERATIONS, DEFAULT_TIME_BUDGET,
};
use salto::optimize::sqp::{Options, Progress};
use salto::optimize::MotionState;
use serde::Serialize;
use std::sync::Arc;

const USAGE: &str = "usage:
  salto moves [--json]                                   list the moves (the seven of the paper, the dive)
  salto eval MOVE [--params FILE] [--json]               objective of the keyframe-interpolated motion
  salto export MOVE [--optimized] [--samples N] [--params FILE] --json
                                                         the body and the sampled motion (salto-trajectory/1)
  salto export MOVE --bvh [--fps F] [--optimized] [--params FILE]
                                                         the motion as BVH (our skeleton, cm), for Blender & co.
  salto import-bvh FILE [--map MAP.json] [--keyframes F,F,..] [--range A:B] [--id ID] [--params FILE]
                                                         a capture as a move (salto-move/1 on stdout); frames from 0
  salto optimize MOVE [--model paper|classic] [--epsilon E] [--max-iter N] [--params FILE] [--json]
                                                         optimise (classic: Newton's law as |root wrench| <= E)
  salto table1 [--max-iter N] [--json]                   all seven moves optimised, beside the paper's Table 1
  salto robustness [--trials N] [--seed S] [--max-iter N] [--json]
                                                         both models under random mass and timing errors
  salto compare MOVE [--params A] --params-b B --joint NAME [--optimized] [--samples N] [--json]
                                                         one joint's force and moment for two bodies
  salto params [--preset paper|thigh+50]                 print a parameter set (salto-params/1)
  salto bench [--repeat N]                               time inverse dynamics, the objective, a Jacobian
MOVE is a move id (M1..M7, dive5m) or the path of a move file (salto-move/1).";

/// A command-line failure: the message and whether it was a usage mistake.
struct Failure {
    message: String,
    usage: bool,
}

fn fail<T>(message: impl Into<String>) -> Result<T, Failure> {
    Err(Failure { message: message.into(), usage: false })
}

fn usage<T>(message: impl Into<String>) -> Result<T, Failure> {
    Err(Failure { message: message.into(), usage: true })
}

/// Parsed arguments: positionals, and flags with their values.
struct Args {
    positional: Vec<String>,
    flags: Vec<(String, Option<String>)>,
}

/// Flags that take a value.
const VALUE_FLAGS: [&str; 16] = [
    "--fps",
    "--map",
    "--keyframes",
    "--range",
    "--id",
    "--params",
    "--samples",
    "--repeat",
    "--max-iter",
    "--model",
    "--epsilon",
    "--trials",
    "--seed",
    "--params-b",
    "--joint",
    "--preset",
];
const SWITCH_FLAGS: [&str; 3] = ["--json", "--optimized", "--bvh"];

impl Args {
    fn parse(raw: &[String]) -> Result<Self, Failure> {
        let mut positional = Vec::new();
        let mut flags = Vec::new();
        let mut it = raw.iter();
        while let Some(a) = it.next() {
            if VALUE_FLAGS.contains(&a.as_str()) {
                let v = it.next().ok_or(Failure { message: format!("{a} needs a value"), usage: true })?;
                flags.push((a.clone(), Some(v.clone())));
            } else if SWITCH_FLAGS.contains(&a.as_str()) {
                flags.push((a.clone(), None));
            } else if a.starts_with("--") {
                return usage(format!("unknown option {a}"));
            } else {
                positional.push(a.clone());
            }
        }
        Ok(Self { positional, flags })
    }

    fn has(&self, flag: &str) -> bool {
        self.flags.iter().any(|(f, _)| f == flag)
    }

    fn value(&self, flag: &str) -> Option<&str> {
        self.flags.iter().rev().find(|(f, _)| f == flag).and_then(|(_, v)| v.as_deref())
    }

    /// Only these flags may appear for the command.
    fn allow(&self, allowed: &[&str]) -> Result<(), Failure> {
        match self.flags.iter().find(|(f, _)| !allowed.contains(&f.as_str())) {
            Some((f, _)) => usage(format!("option {f} does not apply to this command")),
            None => Ok(()),
        }
    }

    /// The single positional argument after the command.
    fn one_positional(&self, what: &str) -> Result<&str, Failure> {
        match self.positional.as_slice() {
            [x] => Ok(x),
            [] => usage(format!("missing {what}")),
            [_, extra, ..] => usage(format!("unexpected argument '{extra}'")),
        }
    }

    fn count(&self, flag: &str, default: usize, max: usize) -> Result<usize, Failure> {
        match self.value(flag) {
            None => Ok(default),
            Some(v) => match v.parse::<usize>() {
                Ok(n) if (2..=max).contains(&n) => Ok(n),
                _ => usage(format!("{flag} must be a whole number from 2 to {max}, got '{v}'")),
            },
        }
    }
}

fn load_params(args: &Args) -> Result<ParameterSet, Failure> {
    args.value("--params").map_or_else(|| Ok(ParameterSet::default()), read_params)
}

/// A library move by id, or a move file by path.
fn load_move(name: &str) -> Result<Move, Failure> {
    if name.ends_with(".json") || name.contains('/') {
        let text = std::fs::read_to_string(name).or_else(|e| fail(format!("cannot read '{name}': {e}")))?;
        Move::from_json(&text).or_else(|e| fail(format!("'{name}': {e}")))
    } else {
        library_move(name).or_else(fail)
    }
}

/// Body and keyframe-interpolated motion for a move.
fn setup(args: &Args, move_name: &str) -> Result<(Move, Body, Motion<f64>), Failure> {
    let params = load_params(args)?;
    let body = Body::new(&params).or_else(|e| fail(e.to_string()))?;
    let m = load_move(move_name)?;
    let motion = Motion::interpolate(&m, &body).or_else(fail)?;
    Ok((m, body, motion))
}

fn print_json<T: Serialize>(value: &T) {
    println!("{}", serde_json::to_string_pretty(value).expect("outputs always serialise"));
}

fn cmd_moves(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json"])?;
    if !args.positional.is_empty() {
        return usage("moves takes no arguments");
    }
    let list = list_moves().or_else(fail)?;
    if args.has("--json") {
        print_json(&list);
    } else {
        for e in &list {
            println!("{:<4} {:<48} {:>2} keyframes", e.id, e.name, e.keyframes);
        }
    }
    Ok(())
}

fn cmd_eval(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json", "--params"])?;
    let (m, body, motion) = setup(args, args.one_positional("MOVE")?)?;
    let r = eval_report(&m, &body, &motion);
    if args.has("--json") {
        print_json(&r);
    } else {
        println!("{} ({}), keyframe interpolation", m.spec.name, r.move_id);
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

fn cmd_export(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json", "--params", "--samples", "--optimized", "--max-iter", "--bvh", "--fps"])?;
    let bvh = args.has("--bvh");
    if bvh && (args.has("--json") || args.has("--samples")) {
        return usage("--bvh writes BVH: it takes --fps, not --json or --samples");
    }
    if !bvh && args.has("--fps") {
        return usage("--fps applies to --bvh");
    }
    let samples = args.count("--samples", DEFAULT_SAMPLES, MAX_SAMPLES)?;
    let (m, body, mut motion) = setup(args, args.one_positional("MOVE")?)?;
    if args.has("--optimized") {
        motion = optimize_paper(&m, &body, &solver_options(args)?, &mut print_progress).or_else(fail)?.after;
    }
    if bvh {
        let fps = match args.value("--fps") {
            None => DEFAULT_BVH_FPS,
            Some(v) => v.parse().or_else(|_| usage(format!("--fps must be a number, got '{v}'")))?,
        };
        print!("{}", motion_to_bvh(&load_params(args)?, &body, &motion, fps).or_else(usage)?);
    } else {
        print_json(&export_trajectory(&m.spec.id, &body, &motion, samples));
    }
    Ok(())
}

/// "3,10,24" as frame numbers.
fn frame_list(v: &str) -> Result<Vec<usize>, Failure> {
    v.split(',')
        .map(|f| {
            f.trim().parse().or_else(|_| usage(format!("--keyframes takes frame numbers like 0,12,30; got '{f}'")))
        })
        .collect()
}

fn cmd_import_bvh(args: &Args) -> Result<(), Failure> {
    args.allow(&["--map", "--keyframes", "--range", "--id", "--params"])?;
    let path = args.one_positional("FILE")?;
    let size = std::fs::metadata(path).or_else(|e| fail(format!("cannot read '{path}': {e}")))?.len();
    if size > MAX_BVH_BYTES as u64 {
        return fail(format!("'{path}' is {} MB; at most {} MB are read", size >> 20, MAX_BVH_BYTES >> 20));
    }
    let text = std::fs::read_to_string(path).or_else(|e| fail(format!("cannot read '{path}': {e}")))?;
    let map = match args.value("--map") {
        None => Default::default(),
        Some(f) => {
            let t = std::fs::read_to_string(f).or_else(|e| fail(format!("cannot read '{f}': {e}")))?;
            serde_json::from_str(&t)
                .or_else(|e| fail(format!("'{f}': a joint map is {{\"segment\": \"joint\"}}: {e}")))?
        }
    };
    let range = match args.value("--range") {
        None => None,
        Some(v) => match v.split_once(':').map(|(a, b)| (a.trim().parse(), b.trim().parse())) {
            Some((Ok(a), Ok(b))) => Some([a, b]),
            _ => return usage(format!("--range takes FIRST:LAST frame numbers, got '{v}'")),
        },
    };
    let stem = std::path::Path::new(path).file_stem().and_then(|s| s.to_str()).unwrap_or("capture");
    let params = match args.value("--params") {
        None => None,
        Some(_) => Some(serde_json::from_str(&load_params(args)?.to_json()).or_else(|e| fail(e.to_string()))?),
    };
    let options = ImportOptions {
        map,
        keyframes: args.value("--keyframes").map(frame_list).transpose()?,
        range,
        params,
        id: Some(args.value("--id").unwrap_or(stem).to_owned()),
        name: Some(format!("Imported: {stem}")),
    };
    let r = import_bvh(&text, &options).or_else(|e| fail(format!("'{path}': {e}")))?;
    let rep = &r.report;
    eprintln!("{} frames at {:.4} s, {:.5} m per unit, up {}", rep.frames, rep.frame_time, rep.scale, rep.up_axis);
    let pairs: Vec<String> = rep.mapping.iter().map(|(s, j)| format!("{s}={j}")).collect();
    eprintln!("mapping: {}", pairs.join(" "));
    eprintln!(
        "{} keyframes at frames {:?}; worst joint deviation from the capture {:.2} degrees",
        rep.keyframe_frames.len(),
        rep.keyframe_frames,
        rep.max_fit_error_deg
    );
    eprintln!("centre of mass: {:.4} m RMS from its ballistic arc", rep.ballistic_rms);
    for w in &rep.warnings {
        eprintln!("warning: {w}");
    }
    print_json(&r.spec);
    Ok(())
}

fn max_iterations(args: &Args) -> Result<usize, Failure> {
    match args.value("--max-iter") {
        None => Ok(DEFAULT_MAX_ITERATIONS),
        Some(v) => v.parse().or_else(|_| usage(format!("--max-iter must be a whole number, got '{v}'"))),
    }
}

/// Solver options with the wall clock and no cancel (the command line stops on Ctrl-C).
fn options_with(max_iterations: usize) -> Options {
    let start = Instant::now();
    Options {
        max_iterations,
        time_budget: DEFAULT_TIME_BUDGET,
        clock: Arc::new(move || start.elapsed().as_secs_f64()),
        cancel: Arc::new(|| false),
    }
}

fn solver_options(args: &Args) -> Result<Options, Failure> {
    Ok(options_with(max_iterations(args)?))
}

/// One progress line per iteration, on stderr.
fn print_progress(p: &Progress<MotionState>) {
    eprintln!(
        "iter {:>3}  objective {:.6e}  max violation {:.2e}  damping {:.1e}  {:.2} s",
        p.iteration, p.objective, p.max_violation, p.mu, p.elapsed
    );
}

#[derive(Serialize)]
struct Table1Row {
    #[serde(flatten)]
    ours: OptimizeReport,
    paper: Option<PaperRow>,
}

#[derive(Serialize)]
struct Table1 {
    moves: Vec<Table1Row>,
}

fn cmd_table1(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json", "--max-iter"])?;
    if !args.positional.is_empty() {
        return usage("table1 takes no arguments");
    }
    let body = Body::new(&ParameterSet::default()).or_else(|e| fail(e.to_string()))?;
    let mut rows = vec![];
    for id in PAPER_MOVES {
        let m = library_move(id).or_else(fail)?;
        eprintln!("{id}: {}", m.spec.name);
        let r = optimize_paper(&m, &body, &solver_options(args)?, &mut print_progress).or_else(fail)?.report;
        rows.push(Table1Row { paper: paper_row(id), ours: r });
    }
    if args.has("--json") {
        print_json(&Table1 { moves: rows });
        return Ok(());
    }
    println!(
        "Paper model on the seven moves (ours / the paper's Table 1). Mean root wrench: ours is the 6-D wrench, the"
    );
    println!("paper's column is its \"average force acting on the root\".");
    println!(
        "| move | keyframes | variables | constraints | objective before | objective after | mean root wrench before | mean root wrench after | iterations | seconds | max violation |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for row in &rows {
        let (o, p) = (&row.ours, row.paper);
        let pick = |f: fn(&PaperRow) -> f64| p.map_or("-".to_string(), |p| format!("{:.3e}", f(&p)));
        let pick_n = |f: fn(&PaperRow) -> usize| p.map_or("-".to_string(), |p| f(&p).to_string());
        println!(
            "| {} | {} | {} / {} | {} / {} | {:.3e} / {} | {:.3e} / {} | {:.3} / {} | {:.3} / {} | {} | {:.1} | {:.1e} |",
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
            o.iterations,
            o.seconds,
            o.max_violation
        );
    }
    Ok(())
}

fn model_choice(args: &Args) -> Result<ModelChoice, Failure> {
    let epsilon = match args.value("--epsilon") {
        None => None,
        Some(v) => {
            Some(v.parse::<f64>().or_else(|_| usage(format!("--epsilon must be a positive number, got '{v}'")))?)
        }
    };
    salto::api::model_choice(args.value("--model"), epsilon).or_else(|e| usage(format!("--model/--epsilon: {e}")))
}

/// Default trials per move and model of `robustness` (7 moves x 3 models: a few minutes).
const DEFAULT_TRIALS: usize = 2;
const DEFAULT_SEED: u64 = 2008;

#[derive(Serialize)]
struct RobustnessReport {
    trials: usize,
    seed: u64,
    rows: Vec<salto::optimize::robustness::RobustnessRow>,
}

fn cmd_robustness(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json", "--trials", "--seed", "--max-iter"])?;
    let trials = match args.value("--trials") {
        None => DEFAULT_TRIALS,
        Some(v) => match v.parse::<usize>() {
            Ok(n) if (1..=1000).contains(&n) => n,
            _ => return usage(format!("--trials must be a whole number from 1 to 1000, got '{v}'")),
        },
    };
    let seed = match args.value("--seed") {
        None => DEFAULT_SEED,
        Some(v) => v.parse().or_else(|_| usage(format!("--seed must be a whole number, got '{v}'")))?,
    };
    let iterations = max_iterations(args)?;
    let options = || options_with(iterations);
    let mut report = |id: &str, model: &str, k: usize, ok: bool| {
        eprintln!("{id} {model:<7} trial {k}: {}", if ok { "converged" } else { "failed" });
    };
    let rows = salto::optimize::robustness::robustness(trials, seed, &options, &mut report).or_else(fail)?;
    if args.has("--json") {
        print_json(&RobustnessReport { trials, seed, rows });
        return Ok(());
    }
    println!("Robustness: {trials} trials per move and model, seed {seed} (masses x U[0.7, 1.3] per segment, interior");
    println!("keyframe times +-20% of the smaller gap). Success: converged with every constraint met.");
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

fn cmd_optimize(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json", "--params", "--max-iter", "--model", "--epsilon"])?;
    let options = solver_options(args)?;
    let choice = model_choice(args)?;
    let params = load_params(args)?;
    let body = Body::new(&params).or_else(|e| fail(e.to_string()))?;
    let m = load_move(args.one_positional("MOVE")?)?;
    let r = optimize_move(&m, &body, choice, &options, &mut print_progress).or_else(fail)?.report;
    if args.has("--json") {
        print_json(&r);
    } else {
        println!("{} ({}), {} model: {}", m.spec.name, r.move_id, r.model, r.status);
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
    }
    Ok(())
}

fn cmd_params(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json", "--preset"])?;
    let p = match args.value("--preset") {
        None | Some("paper") => ParameterSet::default(),
        Some("thigh+50") => ParameterSet::default().with_thighs_scaled(1.5).or_else(|e| fail(e.to_string()))?,
        Some(other) => return usage(format!("--preset must be paper or thigh+50, got '{other}'")),
    };
    println!("{}", p.to_json());
    Ok(())
}

fn read_params(path: &str) -> Result<ParameterSet, Failure> {
    let text = std::fs::read_to_string(path).or_else(|e| fail(format!("cannot read '{path}': {e}")))?;
    ParameterSet::from_json(&text).or_else(|e| fail(format!("parameter file '{path}': {e}")))
}

#[derive(Serialize)]
struct CompareReport {
    #[serde(rename = "move")]
    move_id: String,
    joint: String,
    optimized: bool,
    samples: Vec<salto::analysis::LoadSample>,
    summary: salto::analysis::LoadSummary,
}

fn cmd_compare(args: &Args) -> Result<(), Failure> {
    args.allow(&["--json", "--params", "--params-b", "--joint", "--optimized", "--samples", "--max-iter"])?;
    let m = load_move(args.one_positional("MOVE")?)?;
    let samples = args.count("--samples", DEFAULT_SAMPLES, MAX_SAMPLES)?;
    let joint_name = args.value("--joint").map_or_else(|| usage("missing --joint NAME"), Ok)?;
    let joint = salto::analysis::joint_by_name(joint_name).or_else(usage)?;
    let params_a = load_params(args)?;
    let params_b = read_params(args.value("--params-b").map_or_else(|| usage("missing --params-b FILE"), Ok)?)?;
    let mut loads = vec![];
    for p in [&params_a, &params_b] {
        let body = Body::new(p).or_else(|e| fail(e.to_string()))?;
        let motion = if args.has("--optimized") {
            optimize_paper(&m, &body, &solver_options(args)?, &mut print_progress).or_else(fail)?.after
        } else {
            Motion::interpolate(&m, &body).or_else(fail)?
        };
        loads.push(salto::analysis::joint_load(&body, &motion, joint, samples));
    }
    let (samples, summary) = salto::analysis::compare_loads(&loads[0], &loads[1]);
    let r = CompareReport {
        move_id: m.spec.id.clone(),
        joint: salto::model::SEGMENT_NAMES[joint].to_owned(),
        optimized: args.has("--optimized"),
        samples,
        summary,
    };
    if args.has("--json") {
        print_json(&r);
    } else {
        let s = &r.summary;
        println!(
            "{} ({}), joint {} ({} motion)",
            m.spec.name,
            r.move_id,
            r.joint,
            if r.optimized { "optimised" } else { "interpolated" }
        );
        println!(
            "  force  mean {:.1} -> {:.1} N (x{:.3}), peak {:.1} -> {:.1} N",
            s.mean_force_a, s.mean_force_b, s.ratio_mean_force, s.peak_force_a, s.peak_force_b
        );
        println!(
            "  moment mean {:.2} -> {:.2} N m (x{:.3}), peak {:.2} -> {:.2} N m",
            s.mean_moment_a, s.mean_moment_b, s.ratio_mean_moment, s.peak_moment_a, s.peak_moment_b
        );
    }
    Ok(())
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

fn cmd_bench(args: &Args) -> Result<(), Failure> {
    args.allow(&["--repeat"])?;
    let repeat = args.count("--repeat", 15, 10_000)?;
    let body = Body::new(&ParameterSet::default()).or_else(|e| fail(e.to_string()))?;
    let m = library_move("M7").or_else(fail)?;
    let motion = Motion::interpolate(&m, &body).or_else(fail)?;
    let mut ws = Workspace::default();
    let sample = motion.sample(&body, 1.0, &mut ws);
    let id = time_per_call(repeat, 20_000, || {
        std::hint::black_box(rnea(&body, std::hint::black_box(&sample), &mut ws));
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
    let model = salto::optimize::PaperModel::new(&m, &body, &motion);
    let state = MotionState::from_motion(&motion);
    let linearize = time_per_call(repeat.min(5), 1, || {
        std::hint::black_box(salto::optimize::sqp::Model::linearize(&model, &state, &mut || false));
    });
    println!("salto bench (median of {repeat} runs, one thread, f64)");
    println!("  inverse dynamics (RNEA, 14 segments), one call     {:>10.3} us", id * 1e6);
    println!("  motion sample (14 curves + centre-of-mass pass)    {:>10.3} us", sample_time * 1e6);
    println!("  objective of M7 ({nodes} quadrature nodes)          {:>10.3} us", objective * 1e6);
    println!("  keyframe fit of M7 (14 curves, 13 keyframes)       {:>10.3} ms", fit * 1e3);
    println!("  paper model of M7: exact Jacobian and Gauss-Newton  {:>10.3} ms", linearize * 1e3);
    Ok(())
}

fn run(raw: &[String]) -> Result<(), Failure> {
    let Some((cmd, rest)) = raw.split_first() else {
        return usage("missing command");
    };
    let args = Args::parse(rest)?;
    match cmd.as_str() {
        "moves" => cmd_moves(&args),
        "eval" => cmd_eval(&args),
        "export" => cmd_export(&args),
        "import-bvh" => cmd_import_bvh(&args),
        "params" => cmd_params(&args),
        "optimize" => cmd_optimize(&args),
        "table1" => cmd_table1(&args),
        "robustness" => cmd_robustness(&args),
        "compare" => cmd_compare(&args),
        "bench" => cmd_bench(&args),
        "help" | "--help" | "-h" => {
            println!("{USAGE}");
            Ok(())
        }
        other => usage(format!("unknown command '{other}'")),
    }
}

fn main() -> ExitCode {
    let raw: Vec<String> = std::env::args().skip(1).collect();
    match run(&raw) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            let hint = if f.usage { " (run 'salto help' for usage)" } else { "" };
            eprintln!("salto: error: {}{hint}", f.message);
            ExitCode::from(if f.usage { 2 } else { 1 })
        }
    }
}
