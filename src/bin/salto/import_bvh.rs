//! `salto import-bvh`: a motion capture as a move file (salto-move/1 on stdout), the import's report on stderr.

use salto::text::printable;
use std::path::PathBuf;

use salto::api::{import_bvh, ImportOptions};
use salto::limits::{MAX_BVH_BYTES, MAX_MAP_FILE_BYTES};

use crate::common::{fail, print_json, read_text, Failure, ParamsArg};

#[derive(clap::Args)]
pub struct Args {
    /// The BVH file
    #[arg(value_name = "FILE")]
    file: PathBuf,
    /// Joint map, {"segment": "capture joint"}, for names Salto does not know
    #[arg(long, value_name = "MAP.json")]
    map: Option<PathBuf>,
    /// Keyframes at these frames (counted from 0) instead of the suggested ones
    #[arg(long, value_name = "F,F,..", value_delimiter = ',', value_parser = frame_number)]
    keyframes: Option<Vec<usize>>,
    /// Import only frames FIRST to LAST
    #[arg(long, value_name = "FIRST:LAST", value_parser = frame_range)]
    range: Option<[usize; 2]>,
    /// Id of the new move (default: the file's name)
    #[arg(long, value_name = "ID")]
    id: Option<String>,
    #[command(flatten)]
    params: ParamsArg,
}

fn frame_number(v: &str) -> Result<usize, String> {
    v.trim().parse().map_err(|_| "frame numbers like 0,12,30".to_owned())
}

fn frame_range(v: &str) -> Result<[usize; 2], String> {
    match v.split_once(':').map(|(a, b)| (a.trim().parse(), b.trim().parse())) {
        Some((Ok(a), Ok(b))) => Ok([a, b]),
        _ => Err("FIRST:LAST frame numbers, like 10:250".to_owned()),
    }
}

pub fn run(a: &Args) -> Result<(), Failure> {
    let path = a.file.display();
    let text = read_text(&a.file, MAX_BVH_BYTES, "BVH file")?;
    let map = match &a.map {
        None => Default::default(),
        Some(f) => serde_json::from_str(&read_text(f, MAX_MAP_FILE_BYTES, "joint map")?)
            .or_else(|e| fail(format!("'{}': a joint map is {{\"segment\": \"joint\"}}: {e}", f.display())))?,
    };
    let stem = a.file.file_stem().and_then(|s| s.to_str()).unwrap_or("capture");
    let params = match a.params.params {
        None => None,
        Some(_) => Some(serde_json::to_value(a.params.load()?).or_else(|e| fail(e.to_string()))?),
    };
    let options = ImportOptions {
        map,
        keyframes: a.keyframes.clone(),
        range: a.range,
        params,
        id: Some(a.id.as_deref().unwrap_or(stem).to_owned()),
        name: Some(format!("Imported: {stem}")),
    };
    let r = import_bvh(&text, &options).or_else(|e| fail(format!("'{path}': {e}")))?;
    let rep = &r.report;
    eprintln!("{} frames at {:.6} s, {:.5} m per unit, up {}", rep.frames, rep.frame_time, rep.scale, rep.up_axis);
    let pairs: Vec<String> = rep.mapping.iter().map(|(s, j)| format!("{s}={}", printable(j))).collect();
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
