//! `salto moves`: the move library.

use salto::api::list_moves;

use crate::common::{fail, print_json, Failure};

#[derive(clap::Args)]
pub struct Args {
    /// Print JSON instead of a table
    #[arg(long)]
    json: bool,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let list = list_moves().or_else(fail)?;
    if a.json {
        print_json(&list);
    } else {
        for e in &list {
            println!("{:<4} {:<48} {:>2} keyframes", e.id, e.name, e.keyframes);
        }
    }
    Ok(())
}
