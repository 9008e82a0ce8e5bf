//! `salto params`: print a parameter set (salto-params/1) to edit and pass back with `--params`.

use salto::model::{ParameterSet, PRESETS};

use crate::common::{fail, Failure};

#[derive(clap::Args)]
pub struct Args {
    /// Which set: the paper's table or its thigh +50 % body
    #[arg(long, default_value = PRESETS[0], value_parser = clap::builder::PossibleValuesParser::new(PRESETS))]
    preset: String,
}

pub fn run(a: &Args) -> Result<(), Failure> {
    println!("{}", ParameterSet::preset(&a.preset).or_else(fail)?.to_json());
    Ok(())
}
