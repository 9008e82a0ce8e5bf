//! A capture turned into a move: keyframes picked from its frames (by hand, or suggested), the take-off from the
//! ballistic fit of its centre of mass, the flight time from its frame times.
//!
//! Suggested keyframes start from the capture's ends and the extremes of the root's three angles, then add, one at
//! a time, the frame where the keyframe interpolation strays furthest from the capture, until every joint stays
//! within [`FIT_TOLERANCE_DEG`] of it or [`MAX_KEYFRAMES`] are used.

use std::collections::BTreeMap;

use super::problem::CaptureProblem;
use super::retarget::Capture;
use crate::curve::{fit_curve, Knots};
use crate::limits::FLIGHT_TIME_RANGE;
use crate::math::{rotation_angle_between, vec_to_array, Quat, Vec3};
use crate::model::{JOINT_NAMES, NSEG};
use crate::motion::move_file::{
    too_close, KeyframeSpec, Move, MoveProblem, MoveSpec, RootAngles, Takeoff, MIN_KEYFRAME_GAP, MOVE_FORMAT,
};

/// Largest rotation (degrees) of any joint between the capture and the suggested keyframes' interpolation.
pub const FIT_TOLERANCE_DEG: f64 = 10.0;
/// Most keyframes a suggestion uses.
pub const MAX_KEYFRAMES: usize = 30;
/// Keyframes are at least this far apart (s): twice the optimiser's gap, so the start is well inside its bounds.
pub const MIN_SPACING: f64 = 2.0 * MIN_KEYFRAME_GAP;
/// A root angle's turn counts as an extreme when it reverses by at least this much (degrees).
const EXTREMUM_PROMINENCE_DEG: f64 = 15.0;
/// Most any angle turns between suggested keyframes (degrees).
const MAX_ANGLE_STEP_DEG: f64 = 90.0;
/// Angles in the move file are rounded to this many degrees (readable files; 1e-5 rad at most).
const ANGLE_STEP_DEG: f64 = 1e-3;
/// An RMS distance of the centre of mass from one ballistic arc above this (m) suggests contact with the ground.
pub const BALLISTIC_WARNING_M: f64 = 0.05;
/// The search for the worst-fitting frame looks at most at this many evenly spaced frames, so each round costs the
/// same for a long capture as for a short one; the reported fit error is measured on every frame.
const SEARCH_FRAMES: usize = 2000;

/// Frames where one of the root's angles turns back by at least the prominence.
fn root_extremes(c: &Capture, first: usize, last: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for axis in 0..3 {
        let a = |f: usize| c.angles[f][0][axis];
        // Track the running extreme in the current direction; a reversal by the prominence confirms it.
        let (mut ext, mut dir) = (first, 0.0_f64);
        for f in first + 1..=last {
            let d = a(f) - a(ext);
            if dir == 0.0 {
                if d.abs() >= EXTREMUM_PROMINENCE_DEG {
                    dir = d.signum();
                    ext = f;
                }
            } else if d * dir > 0.0 {
                ext = f;
            } else if -d * dir >= EXTREMUM_PROMINENCE_DEG {
                out.push(ext);
                dir = -dir;
                ext = f;
            }
        }
    }
    out
}

/// Worst rotation (degrees) between the capture and the interpolation through `keys`, over every joint, in each
/// frame `first..=last`.
fn fit_errors(c: &Capture, keys: &[usize]) -> Result<Vec<f64>, CaptureProblem> {
    let (first, last) = (keys[0], keys[keys.len() - 1]);
    fit_errors_at(c, keys, (first..=last).collect::<Vec<_>>().as_slice())
}

/// Worst rotation (degrees) between the capture and the interpolation through `keys` at each of `frames` (within
/// the keys' span).
fn fit_errors_at(c: &Capture, keys: &[usize], frames: &[usize]) -> Result<Vec<f64>, CaptureProblem> {
    let first = keys[0];
    let times: Vec<f64> = keys.iter().map(|&f| (f - first) as f64 * c.frame_time).collect();
    let knots = Knots::from_times(&times);
    let curves = (0..NSEG)
        .map(|j| {
            let q: Vec<Quat<f64>> = keys.iter().map(|&f| c.poses[f][j]).collect();
            fit_curve(&times, &q)
                .map_err(|e| CaptureProblem::Move { problem: MoveProblem::from_fit(JOINT_NAMES[j], e) })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(frames
        .iter()
        .map(|&f| {
            let t = (f - first) as f64 * c.frame_time;
            let basis = knots.cumulative(t);
            (0..NSEG)
                .map(|j| rotation_angle_between(&curves[j].eval(&basis).q, &c.poses[f][j]).to_degrees())
                .fold(0.0, f64::max)
        })
        .collect())
}

/// The capture's frame range `first..=last` is usable: in range and long enough for two keyframes.
fn check_range(c: &Capture, first: usize, last: usize) -> Result<(), CaptureProblem> {
    let n = c.frame_count();
    if n < 2 {
        return Err(CaptureProblem::TooFewFrames { frames: n });
    }
    if first >= last || last >= n {
        return Err(CaptureProblem::FrameRange { first, last, max: n - 1 });
    }
    let flight = (last - first) as f64 * c.frame_time;
    if flight < MIN_SPACING {
        return Err(CaptureProblem::FlightTooShort { frames: last - first + 1, min: MIN_SPACING });
    }
    let longest = FLIGHT_TIME_RANGE.1;
    if flight > longest {
        return Err(CaptureProblem::FlightTooLong { first, last, seconds: flight, max: longest });
    }
    Ok(())
}

/// Suggested keyframes (frame indices, increasing) for frames `first..=last`, and the worst fit error (degrees).
pub fn suggest_keyframes(c: &Capture, first: usize, last: usize) -> Result<(Vec<usize>, f64), CaptureProblem> {
    check_range(c, first, last)?;
    let spacing = (MIN_SPACING / c.frame_time).ceil() as usize;
    let mut keys = vec![first, last];
    let mut extremes = root_extremes(c, first, last);
    extremes.sort_unstable();
    // More extremes than keyframes (many turns): an evenly spread choice of them.
    let room = MAX_KEYFRAMES - keys.len();
    let picked: Vec<usize> = if extremes.len() > room {
        (0..room).map(|k| extremes[k * (extremes.len() - 1) / (room - 1).max(1)]).collect()
    } else {
        extremes
    };
    for f in picked {
        try_insert(&mut keys, f, spacing);
    }
    split_long_steps(c, &mut keys, spacing);
    let stride = (last - first).div_ceil(SEARCH_FRAMES).max(1);
    let searched: Vec<usize> = (first..=last).step_by(stride).collect();
    loop {
        let errors = fit_errors_at(c, &keys, &searched)?;
        let worst = errors.iter().copied().fold(0.0, f64::max);
        if worst <= FIT_TOLERANCE_DEG || keys.len() >= MAX_KEYFRAMES {
            break;
        }
        // The worst frame that keeps the spacing; none left means the tolerance cannot be met at this spacing.
        let mut order: Vec<usize> = (0..errors.len()).collect();
        order.sort_by(|&a, &b| errors[b].total_cmp(&errors[a]));
        let added = order
            .into_iter()
            .take_while(|&k| errors[k] > FIT_TOLERANCE_DEG)
            .any(|k| try_insert(&mut keys, searched[k], spacing));
        if !added {
            break;
        }
    }
    let worst = fit_errors(c, &keys)?.into_iter().fold(0.0, f64::max);
    Ok((keys, worst))
}

/// Halves every step between keyframes in which some angle turns more than [`MAX_ANGLE_STEP_DEG`] (a curve
/// between two keyframes takes the shorter way round, so a whole somersault needs keyframes along it).
fn split_long_steps(c: &Capture, keys: &mut Vec<usize>, spacing: usize) {
    let turn = |a: usize, b: usize| {
        let (pa, pb) = (&c.angles[a], &c.angles[b]);
        (0..NSEG).flat_map(|j| (0..3).map(move |k| (pb[j][k] - pa[j][k]).abs())).fold(0.0, f64::max)
    };
    let mut k = 1;
    while k < keys.len() && keys.len() < MAX_KEYFRAMES {
        let (a, b) = (keys[k - 1], keys[k]);
        if turn(a, b) > MAX_ANGLE_STEP_DEG && try_insert(keys, (a + b) / 2, spacing) {
            continue;
        }
        k += 1;
    }
}

/// Inserts frame f into the sorted keys if it is at least `spacing` frames from its neighbours.
fn try_insert(keys: &mut Vec<usize>, f: usize, spacing: usize) -> bool {
    let at = keys.partition_point(|&k| k < f);
    let clear = |k: Option<&usize>| k.is_none_or(|&k| k.abs_diff(f) >= spacing);
    if clear(at.checked_sub(1).and_then(|i| keys.get(i))) && clear(keys.get(at)) {
        keys.insert(at, f);
        true
    } else {
        false
    }
}

fn round_angle(x: f64) -> f64 {
    let r = (x / ANGLE_STEP_DEG).round() * ANGLE_STEP_DEG;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// What an import found, beside the move it made.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ImportReport {
    pub frames: usize,
    pub frame_time: f64,
    /// segment -> capture joint.
    pub mapping: BTreeMap<String, String>,
    /// Metres per capture unit.
    pub scale: f64,
    /// The file's up axis ("+y" or, for a z-up file, "+z").
    pub up_axis: String,
    /// Frames used as keyframes.
    pub keyframe_frames: Vec<usize>,
    /// Worst rotation (degrees) between the capture and the keyframes' interpolation.
    pub max_fit_error_deg: f64,
    /// RMS distance (m) of the captured centre of mass from its fitted ballistic arc.
    pub ballistic_rms: f64,
    pub warnings: Vec<CaptureWarning>,
}

/// Something about a capture worth a look, as data (the page words it; `Display` is the command line's words).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CaptureWarning {
    /// The captured centre of mass strays `rms` m (RMS) from one ballistic arc, past [`BALLISTIC_WARNING_M`].
    NotBallistic { rms: f64, limit: f64 },
}

impl std::fmt::Display for CaptureWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CaptureWarning::NotBallistic { rms, .. } => write!(
                f,
                "the captured centre of mass strays {rms:.3} m (RMS) from one ballistic arc: the capture may include \
                 contact with the ground or the trampoline; choose the airborne frames"
            ),
        }
    }
}

/// The move with keyframes at the given frames (increasing; the first is take-off, the last landing).
pub fn move_from_capture(
    c: &Capture,
    frames: &[usize],
    gravity: Vec3<f64>,
    id: &str,
    name: &str,
) -> Result<(Move, ImportReport), CaptureProblem> {
    if frames.len() < 2 {
        return Err(CaptureProblem::TooFewKeyframes { count: frames.len() });
    }
    if let Some(w) = frames.windows(2).find(|w| w[0] >= w[1]) {
        return Err(CaptureProblem::KeyframesOutOfOrder { before: w[0], after: w[1] });
    }
    let (first, last) = (frames[0], frames[frames.len() - 1]);
    check_range(c, first, last)?;
    if let Some(w) = frames.windows(2).find(|w| too_close((w[1] - w[0]) as f64 * c.frame_time)) {
        let gap = (w[1] - w[0]) as f64 * c.frame_time;
        return Err(CaptureProblem::KeyframesTooClose { first: w[0], second: w[1], gap, min: MIN_KEYFRAME_GAP });
    }
    // Whole nanoseconds: 0.3 s reads as 0.3, not 0.30000000000000004, in the move file.
    let time = |f: usize| ((f - first) as f64 * c.frame_time * 1e9).round() / 1e9;
    let (p, v, rms) = c.ballistic_fit(first, last, gravity);
    let keyframes = frames
        .iter()
        .map(|&f| {
            let a = c.angles[f].map(|t| t.map(round_angle));
            KeyframeSpec {
                t: time(f),
                root: RootAngles { somersault: a[0][0], tilt: a[0][1], twist: a[0][2] },
                joints: (1..NSEG).map(|j| (JOINT_NAMES[j].to_owned(), a[j])).collect(),
                locked: false,
            }
        })
        .collect();
    let spec = MoveSpec {
        format: MOVE_FORMAT.into(),
        id: id.into(),
        name: name.into(),
        name_zh: String::new(),
        description: format!("imported from a motion capture, frames {first} to {last}"),
        flight_time: time(last),
        keep_flight_time: false,
        takeoff: Takeoff { com_position: vec_to_array(&p), com_velocity: vec_to_array(&v) },
        keyframes,
        technique: Default::default(),
        skill: None,
    };
    let m = Move::from_spec(spec).map_err(|e| CaptureProblem::Move { problem: e.problem })?;
    let errors = fit_errors(c, frames)?;
    let mut warnings = Vec::new();
    if rms > BALLISTIC_WARNING_M {
        warnings.push(CaptureWarning::NotBallistic { rms, limit: BALLISTIC_WARNING_M });
    }
    let report = ImportReport {
        frames: c.frame_count(),
        frame_time: c.frame_time,
        mapping: (0..NSEG).map(|i| (crate::model::SEGMENT_NAMES[i].to_owned(), c.mapping[i].clone())).collect(),
        scale: c.scale,
        up_axis: c.up_axis.clone(),
        keyframe_frames: frames.to_vec(),
        max_fit_error_deg: errors.iter().copied().fold(0.0, f64::max),
        ballistic_rms: rms,
        warnings,
    };
    Ok((m, report))
}
