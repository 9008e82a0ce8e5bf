//! The `salto` command line. Each command is declared once, in its own file, as a clap `Args` struct: usage, help,
//! argument errors and the README's command table all follow from those declarations.

mod bench;
mod check;
mod common;
mod compare;
mod eval;
mod export;
mod import_bvh;
mod moves;
mod optimize;
mod params;
mod robustness;
mod skill;
mod table1;

use salto::text::printable;
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};

use common::Failure;

/// Physically valid airborne motion from keyframes: trampoline somersaults, twists and dives.
#[derive(Parser)]
#[command(name = "salto", version, arg_required_else_help = true, max_term_width = 100)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the moves (the seven of the paper, the dive)
    Moves(moves::Args),
    /// Objective and mean root wrench of a move's keyframe-interpolated motion
    Eval(eval::Args),
    /// The body and the sampled motion as JSON (salto-trajectory/1), or the motion as BVH
    Export(export::Args),
    /// A motion capture (BVH) as a move file (salto-move/1 on stdout)
    ImportBvh(import_bvh::Args),
    /// A skill in FIG notation ("4 2 /") as a move file (salto-move/1 on stdout), with its tariff
    Skill(skill::Args),
    /// Optimise a move (paper model: Newton's law as the objective; classic: as a constraint; physical: exact)
    Optimize(optimize::Args),
    /// All seven moves optimised, beside the paper's Table 1
    Table1(table1::Args),
    /// Both models under random mass and timing errors
    Robustness(robustness::Args),
    /// One joint's force and moment for two bodies
    Compare(compare::Args),
    /// Whether a motion obeys Newton's laws and a human could do it
    Check(check::Args),
    /// Print a parameter set (salto-params/1)
    Params(params::Args),
    /// Time inverse dynamics, the objective and a Jacobian
    Bench(bench::Args),
}

fn run(command: &Command) -> Result<(), Failure> {
    match command {
        Command::Moves(a) => moves::run(a),
        Command::Eval(a) => eval::run(a),
        Command::Export(a) => export::run(a),
        Command::ImportBvh(a) => import_bvh::run(a),
        Command::Skill(a) => skill::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Table1(a) => table1::run(a),
        Command::Robustness(a) => robustness::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Check(a) => check::run(a),
        Command::Params(a) => params::run(a),
        Command::Bench(a) => bench::run(a),
    }
}

/// clap's error as one line: its message and tips without the usage block, each paragraph's lines joined.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let text = text.trim().strip_prefix("error:").unwrap_or(&text);
    let paragraphs = text.split("\n\n").take_while(|p| !p.starts_with("Usage:") && !p.starts_with("For more"));
    paragraphs.map(|p| p.split_whitespace().collect::<Vec<_>>().join(" ")).collect::<Vec<_>>().join("; ")
}

/// Exit 1 for bad input, 2 for bad usage, with one line on stderr.
fn report(f: &Failure) -> ExitCode {
    let hint = if f.usage { " (see 'salto help COMMAND')" } else { "" };
    eprintln!("salto: error: {}{hint}", printable(&f.message));
    ExitCode::from(if f.usage { 2 } else { 1 })
}

/// A reader that stops reading (`salto export M1 | head`) ends the command quietly, as it ends `cat`: Rust starts
/// programs with SIGPIPE ignored, and its print macros then panic on the failed write.
#[cfg(unix)]
fn end_quietly_on_closed_pipe() {
    // SAFETY: sets the default action of one signal, before any other thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn end_quietly_on_closed_pipe() {}

fn main() -> ExitCode {
    end_quietly_on_closed_pipe();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    print!("{e}");
                    ExitCode::SUCCESS
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    eprint!("{e}");
                    ExitCode::from(2)
                }
                _ => report(&Failure { message: one_line(&e), usage: true }),
            };
        }
    };
    match run(&cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => report(&f),
    }
}
