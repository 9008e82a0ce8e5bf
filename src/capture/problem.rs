//! What keeps a capture from becoming a move, as data (frames counted from 0, as the import's options count them;
//! times in s; segments and capture joints by name), for a page that words it in its own language. `Display`
//! gives the command line's English.

use std::fmt;

use serde::Serialize;

use crate::bvh::{BvhError, BvhProblem};
use crate::motion::move_file::MoveProblem;

#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CaptureProblem {
    /// The file is `mb` MB; at most `max_mb` are read.
    FileTooLarge {
        mb: usize,
        max_mb: usize,
    },
    /// The file is not readable BVH: the problem and its line.
    Bvh {
        line: usize,
        problem: BvhProblem,
    },
    /// The parameter set sent with the import is refused (the parameters' own English).
    Params {
        detail: String,
    },
    /// The joint map names a segment we do not have.
    UnknownSegment {
        segment: String,
        segments: Vec<String>,
    },
    /// The joint map names a capture joint the file does not have.
    NoSuchJoint {
        joint: String,
        segment: String,
        joints: Vec<String>,
    },
    /// No capture joint found by name for these segments.
    Unmapped {
        segments: Vec<String>,
        joints: Vec<String>,
    },
    /// One capture joint would drive two segments.
    SharedJoint {
        joint: String,
        first: String,
        second: String,
    },
    HeadAtPelvis,
    NoLegs,
    /// The capture holds fewer than two frames: no flight to take.
    TooFewFrames {
        frames: usize,
    },
    /// Frames `first..=last` are not a range of at least two of the capture's frames `0..=max`.
    FrameRange {
        first: usize,
        last: usize,
        max: usize,
    },
    FlightTooShort {
        frames: usize,
        min: f64,
    },
    FlightTooLong {
        first: usize,
        last: usize,
        seconds: f64,
        max: f64,
    },
    TooFewKeyframes {
        count: usize,
    },
    KeyframesOutOfOrder {
        before: usize,
        after: usize,
    },
    KeyframesTooClose {
        first: usize,
        second: usize,
        gap: f64,
        min: f64,
    },
    /// The keyframes make a move the core refuses.
    Move {
        problem: MoveProblem,
    },
}

impl From<BvhError> for CaptureProblem {
    fn from(e: BvhError) -> Self {
        CaptureProblem::Bvh { line: e.line, problem: e.problem }
    }
}

impl fmt::Display for CaptureProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use CaptureProblem::*;
        match self {
            FileTooLarge { mb, max_mb } => write!(f, "the BVH file is {mb} MB; at most {max_mb} MB are read"),
            Bvh { line, problem } => write!(f, "{}", BvhError { line: *line, problem: problem.clone() }),
            Params { detail } => write!(f, "{detail}"),
            UnknownSegment { segment, segments } => {
                write!(f, "joint map: unknown segment '{segment}'; segments are {}", segments.join(", "))
            }
            NoSuchJoint { joint, segment, joints } => write!(
                f,
                "joint map: the capture has no joint '{joint}' (for '{segment}'); it has {}",
                joints.join(", ")
            ),
            Unmapped { segments, joints } => write!(
                f,
                "no capture joint found for {}; give a joint map (segment -> joint name). The capture's joints: {}",
                segments.join(", "),
                joints.join(", ")
            ),
            SharedJoint { joint, first, second } => {
                write!(f, "capture joint '{joint}' drives both '{first}' and '{second}'; give a joint map")
            }
            HeadAtPelvis => {
                write!(f, "the capture's head and pelvis coincide in its rest pose: check the joint map")
            }
            NoLegs => write!(f, "the capture's legs have zero length: check the joint map"),
            TooFewFrames { frames } => {
                write!(
                    f,
                    "the capture holds {frames} frame{}; a flight needs at least two",
                    if *frames == 1 { "" } else { "s" }
                )
            }
            FrameRange { first, last, max } => {
                write!(f, "frame range {first}..{last} must lie within 0..{max} and hold at least two frames")
            }
            FlightTooShort { frames, min } => {
                write!(f, "the capture's flight ({frames} frames) is shorter than {min} s")
            }
            FlightTooLong { first, last, seconds, max } => write!(
                f,
                "frames {first} to {last} last {seconds:.2} s, longer than a flight may be ({max} s): choose the \
                 airborne frames (the range option)"
            ),
            TooFewKeyframes { count } => write!(f, "need at least two keyframes, got {count}"),
            KeyframesOutOfOrder { before, after } => {
                write!(f, "keyframe frames must increase: {before} then {after}")
            }
            KeyframesTooClose { first, second, gap, min } => write!(
                f,
                "keyframes at frames {first} and {second} are {gap:.3} s apart; the optimiser keeps keyframes at \
                 least {min} s apart"
            ),
            Move { problem } => write!(f, "{problem}"),
        }
    }
}

impl From<CaptureProblem> for String {
    fn from(p: CaptureProblem) -> String {
        p.to_string()
    }
}
