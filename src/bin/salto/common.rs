//! What the commands share: failures and their exit codes, loading moves and bodies, solver options, output.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use salto::limits::{MAX_ITERATIONS, MAX_MOVE_FILE_BYTES, MAX_PARAMS_FILE_BYTES, SOLVE_TIME_BUDGET};
use salto::model::{Body, ParameterSet};
use salto::motion::{library_move, Motion, Move};
use salto::optimize::run::{optimize_move, DEFAULT_MAX_ITERATIONS};
use salto::optimize::sqp::{Options, Progress};
use salto::optimize::MotionState;
use serde::Serialize;

/// A command's failure: bad input (exit 1) or bad usage (exit 2, like the argument parser's own errors).
pub struct Failure {
    pub message: String,
    pub usage: bool,
}

pub fn fail<T>(message: impl Into<String>) -> Result<T, Failure> {
    Err(Failure { message: message.into(), usage: false })
}

pub fn usage<T>(message: impl Into<String>) -> Result<T, Failure> {
    Err(Failure { message: message.into(), usage: true })
}

/// `--params FILE`, for the commands that take a body.
#[derive(clap::Args)]
pub struct ParamsArg {
    /// Body parameter set (salto-params/1; `salto params` prints the default to start from)
    #[arg(long, value_name = "FILE")]
    pub params: Option<PathBuf>,
}

impl ParamsArg {
    pub fn load(&self) -> Result<ParameterSet, Failure> {
        self.params.as_deref().map_or_else(|| Ok(ParameterSet::default()), read_params)
    }
}

/// `--optimized` and `--model MODEL`, for the commands that take a motion: the keyframe interpolation, or the
/// motion a model makes of it.
#[derive(clap::Args)]
pub struct MotionArg {
    /// The optimised motion (under --model, the paper's by default) instead of the keyframe interpolation
    #[arg(long)]
    optimized: bool,
    /// The motion optimised under this model (paper, classic or physical)
    #[arg(long, value_name = "MODEL", value_parser = salto::api::MODEL_NAMES)]
    model: Option<String>,
    #[command(flatten)]
    iterations: IterArg,
}

impl MotionArg {
    /// The motion asked for of move `m` on `body`, from its keyframe interpolation `motion` (progress on stderr).
    pub fn motion(&self, m: &Move, body: &Body, motion: Motion<f64>) -> Result<Motion<f64>, Failure> {
        if !self.optimized && self.model.is_none() {
            return Ok(motion);
        }
        let choice =
            salto::api::model_choice(self.model.as_deref(), None).or_else(|e| usage(format!("--model: {e}")))?;
        Ok(optimize_move(m, body, choice, &self.iterations.options(), &mut print_progress).or_else(fail)?.after)
    }
}

/// `--max-iter N`, for the commands that optimise.
#[derive(clap::Args)]
pub struct IterArg {
    /// Most solver iterations
    #[arg(
        long = "max-iter",
        value_name = "N",
        default_value_t = DEFAULT_MAX_ITERATIONS,
        value_parser = whole_number(1, MAX_ITERATIONS),
        allow_hyphen_values = true
    )]
    pub max_iterations: usize,
}

impl IterArg {
    /// Solver options with the wall clock and no cancel (the command line stops on Ctrl-C).
    pub fn options(&self) -> Options {
        options_with(self.max_iterations)
    }
}

pub fn options_with(max_iterations: usize) -> Options {
    let start = Instant::now();
    Options {
        max_iterations,
        time_budget: SOLVE_TIME_BUDGET,
        clock: Arc::new(move || start.elapsed().as_secs_f64()),
        cancel: Arc::new(|| false),
    }
}

/// A parser of whole numbers in `lo..=hi`, for clap's `value_parser`.
pub fn whole_number(lo: usize, hi: usize) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync {
    move |v| match v.parse::<usize>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(format!("a whole number from {lo} to {hi}")),
    }
}

/// The text of a file of at most `max` bytes, read without trusting the size the file reports (a device or a
/// growing file reads as far as the limit and no further).
pub fn read_text(path: &Path, max: usize, what: &str) -> Result<String, Failure> {
    let cannot =
        |e: std::io::Error| Failure { message: format!("cannot read '{}': {e}", path.display()), usage: false };
    let file = std::fs::File::open(path).map_err(cannot)?;
    let mut bytes = Vec::new();
    file.take(max as u64 + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() > max {
        return fail(format!("'{}' is larger than {max} bytes, the most a {what} may have", path.display()));
    }
    String::from_utf8(bytes).or_else(|_| fail(format!("'{}' is not UTF-8 text", path.display())))
}

pub fn read_params(path: &Path) -> Result<ParameterSet, Failure> {
    ParameterSet::from_json(&read_text(path, MAX_PARAMS_FILE_BYTES, "parameter file")?)
        .or_else(|e| fail(format!("parameter file '{}': {e}", path.display())))
}

pub fn make_body(params: &ParameterSet) -> Result<Body, Failure> {
    Body::new(params).or_else(|e| fail(e.to_string()))
}

/// The MOVE argument that reads a move file from standard input.
const STDIN: &str = "-";

/// Whether a MOVE argument names a file (or standard input) rather than a library move.
fn is_file(name: &str) -> bool {
    name == STDIN || name.ends_with(".json") || name.contains('/')
}

/// "'FILE': " before a message about a move file; nothing for a library move.
pub fn file_prefix(name: &str) -> String {
    match name {
        STDIN => "standard input: ".into(),
        _ if is_file(name) => format!("'{name}': "),
        _ => String::new(),
    }
}

/// The text of standard input, at most `max` bytes.
fn read_stdin(max: usize, what: &str) -> Result<String, Failure> {
    let mut bytes = Vec::new();
    let cannot = |e: std::io::Error| Failure { message: format!("cannot read standard input: {e}"), usage: false };
    std::io::stdin().lock().take(max as u64 + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() > max {
        return fail(format!("standard input is larger than {max} bytes, the most a {what} may have"));
    }
    String::from_utf8(bytes).or_else(|_| fail("standard input is not UTF-8 text"))
}

/// A library move by id, a move file by path, or a move file on standard input (`-`).
pub fn load_move(name: &str) -> Result<Move, Failure> {
    let text = match name {
        STDIN => read_stdin(MAX_MOVE_FILE_BYTES, "move file")?,
        _ if is_file(name) => read_text(Path::new(name), MAX_MOVE_FILE_BYTES, "move file")?,
        _ => return library_move(name).or_else(fail),
    };
    Move::from_json(&text).or_else(|e| fail(format!("{}{e}", file_prefix(name))))
}

/// Body and keyframe-interpolated motion for a move.
pub fn setup(params: &ParameterSet, move_name: &str) -> Result<(Move, Body, Motion<f64>), Failure> {
    let body = make_body(params)?;
    let m = load_move(move_name)?;
    let motion = Motion::interpolate(&m, &body).or_else(|e| fail(format!("{}{e}", file_prefix(move_name))))?;
    Ok((m, body, motion))
}

pub fn print_json<T: Serialize>(value: &T) {
    println!("{}", serde_json::to_string_pretty(value).expect("outputs always serialise"));
}

/// One progress line per iteration, on stderr.
pub fn print_progress(p: &Progress<MotionState>) {
    eprintln!(
        "iter {:>3}  objective {:.6e}  max violation {:.2e}  damping {:.1e}  {:.2} s",
        p.iteration, p.objective, p.max_violation, p.mu, p.elapsed
    );
}

/// The help text of a MOVE argument.
pub const MOVE_HELP: &str =
    "A move id (M1..M7, dive5m), the path of a move file (salto-move/1), or - for a move file on standard input";
