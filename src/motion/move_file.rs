//! Moves as human-readable data: keyframe times and joint angles (format "salto-move/1", see docs/move-format.md).

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;

use super::angles::{joint_quaternion, root_quaternion};
use crate::curve::fit::{check_times, MAX_KEYFRAME_STEP};
use crate::curve::{FitError, TimesProblem};
use crate::json;
use crate::limits::{
    FLIGHT_TIME_RANGE, MAX_JOINT_ANGLE_DEG, MAX_KEYFRAMES, MAX_MOVE_FILE_BYTES, MAX_ROOT_ANGLE_DEG,
    MAX_TAKEOFF_POSITION, MAX_TAKEOFF_SPEED,
};
use crate::math::{exp_rv, log_rv, rotation_angle_between, Quat, Vec3};
use crate::model::{joint_index, JOINT_NAMES, NSEG};
use crate::text::{short, without_bom};

pub const MOVE_FORMAT: &str = "salto-move/1";
/// Smallest time between neighbouring keyframes (s): a rule of the format, which every loader and the optimiser's
/// timing constraint keep (closer keyframes ask for joint speeds no curve through them can have smoothly).
pub const MIN_KEYFRAME_GAP: f64 = 0.04;
/// How far below [`MIN_KEYFRAME_GAP`] a gap may be and still count as that gap (s): the difference of two times
/// written in decimal (0.12 - 0.08 = 0.03999999999999999) or left at the bound by an optimiser, far below any
/// time a move file gives.
const GAP_SLACK: f64 = 1e-9;

/// Whether neighbouring keyframes `gap` (s) apart are closer than the format allows.
pub fn too_close(gap: f64) -> bool {
    gap < MIN_KEYFRAME_GAP - GAP_SLACK
}
/// Keyframe times within this of the flight's ends count as on them (s).
const TIME_SLACK: f64 = 1e-9;

/// Root orientation of a keyframe, degrees (see `angles`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RootAngles {
    pub somersault: f64,
    pub tilt: f64,
    pub twist: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KeyframeSpec {
    /// s from take-off.
    pub t: f64,
    #[serde(deserialize_with = "json::object")]
    pub root: RootAngles,
    /// [flexion, abduction, rotation] in degrees by joint name; joints left out stay in the reference pose.
    #[serde(default, deserialize_with = "json::three_by_name")]
    pub joints: BTreeMap<String, [f64; 3]>,
    /// Whether the physical model's technique must leave this pose exactly as written (by default it may move each
    /// axis by a few degrees, its pose bound).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub locked: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Takeoff {
    /// Centre of mass at take-off, m (world, y up).
    #[serde(deserialize_with = "json::three")]
    pub com_position: [f64; 3],
    /// Centre-of-mass velocity at take-off, m/s.
    #[serde(deserialize_with = "json::three")]
    pub com_velocity: [f64; 3],
}

/// A move as written in its data file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoveSpec {
    pub format: String,
    pub id: String,
    pub name: String,
    #[serde(default)]
    pub name_zh: String,
    #[serde(default)]
    pub description: String,
    /// s; the first keyframe is at 0 and the last at the flight time.
    pub flight_time: f64,
    /// Whether the physical model keeps `flight_time` (true), or flies until the landing pose reaches its surface,
    /// the keyframe times scaled to that flight (false, the default).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub keep_flight_time: bool,
    #[serde(deserialize_with = "json::object")]
    pub takeoff: Takeoff,
    #[serde(deserialize_with = "json::objects")]
    pub keyframes: Vec<KeyframeSpec>,
    /// Which joints the physical model may steer with beyond its defaults, and which it must leave as designed.
    #[serde(default, skip_serializing_if = "TechniqueSpec::is_default")]
    pub technique: TechniqueSpec,
    /// The skill the move was designed from, where it was (`salto skill`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skill: Option<SkillSpec>,
}

/// The skill a move was designed from: its FIG notation (written out), direction and tariff.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkillSpec {
    pub notation: String,
    /// "back" or "front".
    pub direction: String,
    pub tariff: f64,
}

/// The joints a move lets the physical model steer with ([`crate::motion::technique`]), by joint name: `steer`
/// adds every axis of a joint to the defaults, `lock` leaves a joint exactly as its keyframes have it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TechniqueSpec {
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub steer: Vec<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lock: Vec<String>,
}

impl TechniqueSpec {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

impl MoveSpec {
    /// The (joint, axis) pairs the physical model may steer with ([`crate::motion::technique`]): the defaults and
    /// every axis of the joints the move adds, less the joints it locks. Names were checked when the move loaded.
    pub fn technique_axes(&self) -> Vec<(usize, usize)> {
        let named = |names: &[String]| -> Vec<usize> { names.iter().filter_map(|n| joint_index(n)).collect() };
        let (steer, lock) = (named(&self.technique.steer), named(&self.technique.lock));
        let mut axes = crate::motion::technique::DEFAULT_AXES.to_vec();
        for j in steer {
            axes.extend((0..3).map(|a| (j, a)).filter(|p| !axes.contains(p)).collect::<Vec<_>>());
        }
        axes.retain(|(j, _)| !lock.contains(j));
        axes
    }
}

/// Largest rotation between the path the angles describe and the shorter rotation the curve will take, at the
/// middle of a keyframe step, before the step counts as ambiguous (rad).
const MAX_PATH_DEVIATION: f64 = std::f64::consts::FRAC_PI_2;

/// What is wrong with a move, as data (keyframes counted from 1; angles in degrees, times in s, joints by name),
/// for a page that words it in its own language. `Display` gives the English words the command line prints.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MoveProblem {
    FileTooLarge {
        bytes: usize,
        max: usize,
    },
    /// The file is not a move's JSON (`detail`: the parser's English words).
    NotJson {
        detail: String,
    },
    Format {
        got: String,
    },
    FlightTime {
        got: f64,
        lo: f64,
        hi: f64,
    },
    TooManyKeyframes {
        count: usize,
        max: usize,
    },
    TakeoffNotFinite,
    TakeoffTooFar {
        distance: f64,
        speed: f64,
        max_distance: f64,
        max_speed: f64,
    },
    Times {
        problem: TimesProblem,
    },
    /// Keyframes `keyframe` and `keyframe + 1` are `gap` apart, less than `min`.
    TooClose {
        keyframe: usize,
        gap: f64,
        min: f64,
    },
    FirstNotAtTakeoff {
        time: f64,
    },
    LastNotAtEnd {
        time: f64,
        flight_time: f64,
    },
    RootNotFinite {
        keyframe: usize,
    },
    RootTooLarge {
        keyframe: usize,
        angle: f64,
        max: f64,
    },
    UnknownJoint {
        keyframe: usize,
        name: String,
    },
    /// The move's technique names a joint there is not.
    UnknownTechniqueJoint {
        name: String,
    },
    JointNotFinite {
        keyframe: usize,
        joint: String,
    },
    JointTooLarge {
        keyframe: usize,
        joint: String,
        angle: f64,
        max: f64,
    },
    /// From keyframe `keyframe` to the next the angles of `joint` say a turn the curve cannot follow.
    TurnsTooFar {
        keyframe: usize,
        joint: String,
        from: [f64; 3],
        to: [f64; 3],
    },
    /// From keyframe `keyframe` to the next `joint` turns `degrees`, more than one curve step may (`max`).
    StepTooLarge {
        keyframe: usize,
        joint: String,
        degrees: f64,
        max: f64,
    },
    /// The curve of `joint` could not be fitted through its keyframes (`residual` rad left).
    NoFit {
        joint: String,
        residual: f64,
    },
}

impl MoveProblem {
    /// The curve fit's failure for one joint's keyframes, as the move's problem.
    pub fn from_fit(joint: &str, e: FitError) -> Self {
        let joint = joint.to_owned();
        match e {
            FitError::StepTooLarge { index, degrees } => {
                MoveProblem::StepTooLarge { keyframe: index + 1, joint, degrees, max: MAX_KEYFRAME_STEP.to_degrees() }
            }
            FitError::BadTimes(problem) => MoveProblem::Times { problem },
            FitError::NoConvergence(residual) => MoveProblem::NoFit { joint, residual },
        }
    }
}

impl fmt::Display for MoveProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use MoveProblem::*;
        match self {
            FileTooLarge { bytes, max } => write!(f, "move file: {bytes} bytes; at most {max} are read"),
            NotJson { detail } => write!(f, "move file: {detail}"),
            Format { got } => write!(f, "format must be \"{MOVE_FORMAT}\", got \"{got}\""),
            FlightTime { got, lo, hi } => write!(f, "flight_time must be from {lo} to {hi} s, got {}", short(*got)),
            TooManyKeyframes { count, max } => write!(f, "{count} keyframes; a move has at most {max}"),
            TakeoffNotFinite => write!(f, "take-off position and velocity must be finite numbers"),
            TakeoffTooFar { distance, speed, max_distance, max_speed } => write!(
                f,
                "take-off centre of mass {} m from the origin at {} m/s; at most {max_distance} m and {max_speed} m/s",
                short(*distance),
                short(*speed)
            ),
            Times { problem } => write!(f, "{problem}"),
            TooClose { keyframe, gap, min } => write!(
                f,
                "keyframes {keyframe} and {} are {gap:.4} s apart; keyframes must be at least {min} s apart",
                keyframe + 1
            ),
            FirstNotAtTakeoff { time } => {
                write!(f, "the first keyframe must be at take-off (t = 0), got {} s", short(*time))
            }
            LastNotAtEnd { time, flight_time } => {
                write!(
                    f,
                    "the last keyframe must be at the end of the flight ({flight_time} s), got {} s",
                    short(*time)
                )
            }
            RootNotFinite { keyframe } => write!(f, "keyframe {keyframe}: root angles must be finite"),
            RootTooLarge { keyframe, angle, max } => {
                write!(f, "keyframe {keyframe}: root angle {} degrees; at most {max}", short(*angle))
            }
            UnknownJoint { keyframe, name } => write!(
                f,
                "keyframe {keyframe}: unknown joint '{name}'; expected one of {}",
                JOINT_NAMES[1..].join(", ")
            ),
            UnknownTechniqueJoint { name } => {
                write!(f, "technique: unknown joint '{name}'; expected one of {}", JOINT_NAMES[1..].join(", "))
            }
            JointNotFinite { keyframe, joint } => write!(f, "keyframe {keyframe}: angles of '{joint}' must be finite"),
            JointTooLarge { keyframe, joint, angle, max } => {
                write!(f, "keyframe {keyframe}: '{joint}' angle {} degrees; at most {max}", short(*angle))
            }
            TurnsTooFar { keyframe, joint, from, to } => write!(
                f,
                "keyframes {keyframe} and {}: '{joint}' turns too far for one step ({from:?} to {to:?} degrees); add \
                 a keyframe between them",
                keyframe + 1
            ),
            // The curve fit's own words for the fit's problems.
            StepTooLarge { keyframe, joint, degrees, .. } => {
                let step = FitError::StepTooLarge { index: keyframe - 1, degrees: *degrees };
                if joint == JOINT_NAMES[0] {
                    write!(f, "the root's orientation: {step}")
                } else {
                    write!(f, "joint '{joint}': {step}")
                }
            }
            NoFit { joint, residual } => write!(f, "joint '{joint}': {}", FitError::NoConvergence(*residual)),
        }
    }
}

/// A move's problem with the move's id.
#[derive(Clone, Debug, PartialEq)]
pub struct MoveError {
    pub id: String,
    pub problem: MoveProblem,
}

impl fmt::Display for MoveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.id.is_empty() {
            write!(f, "{}", self.problem)
        } else {
            write!(f, "move '{}': {}", self.id, self.problem)
        }
    }
}

impl std::error::Error for MoveError {}

impl From<MoveError> for String {
    fn from(e: MoveError) -> String {
        e.to_string()
    }
}

/// The angles of a joint (or the root) in a keyframe, as [a, b, c] in the order its quaternion function takes.
fn angle_triple(kf: &KeyframeSpec, joint: usize) -> [f64; 3] {
    if joint == 0 {
        [kf.root.somersault, kf.root.tilt, kf.root.twist]
    } else {
        kf.joints.get(JOINT_NAMES[joint]).copied().unwrap_or([0.0; 3])
    }
}

fn quaternion_of(joint: usize, a: [f64; 3]) -> Quat<f64> {
    if joint == 0 {
        root_quaternion(a[0], a[1], a[2])
    } else {
        joint_quaternion(joint, a)
    }
}

/// Between keyframes the curve takes the shorter rotation, while the angles may say the longer way round (a
/// somersault step of 210 degrees reads as 150 degrees backwards). Refuse steps where the two disagree.
fn check_paths(spec: &MoveSpec, keys: &[[Quat<f64>; NSEG]]) -> Result<(), MoveProblem> {
    for k in 1..keys.len() {
        for j in 0..NSEG {
            let (a, b) = (angle_triple(&spec.keyframes[k - 1], j), angle_triple(&spec.keyframes[k], j));
            let mid_angles = quaternion_of(j, std::array::from_fn(|i| 0.5 * (a[i] + b[i])));
            let (qa, qb) = (keys[k - 1][j], keys[k][j]);
            let mid_short = qa * exp_rv(&(log_rv(&(qa.conjugate() * qb)) * 0.5));
            if rotation_angle_between(&mid_angles, &mid_short) > MAX_PATH_DEVIATION {
                return Err(MoveProblem::TurnsTooFar { keyframe: k, joint: JOINT_NAMES[j].into(), from: a, to: b });
            }
        }
    }
    Ok(())
}

/// A curve step turns each joint (and the root) by at most [`MAX_KEYFRAME_STEP`] between neighbouring keyframes, as
/// the curve fit requires: checked here so that a file's steps are refused as the file's problem, before any fit.
fn check_steps(keys: &[[Quat<f64>; NSEG]]) -> Result<(), MoveProblem> {
    for (k, w) in keys.windows(2).enumerate() {
        for j in 0..NSEG {
            let step = rotation_angle_between(&w[0][j], &w[1][j]);
            if step > MAX_KEYFRAME_STEP {
                let (joint, degrees) = (JOINT_NAMES[j].into(), step.to_degrees());
                return Err(MoveProblem::StepTooLarge {
                    keyframe: k + 1,
                    joint,
                    degrees,
                    max: MAX_KEYFRAME_STEP.to_degrees(),
                });
            }
        }
    }
    Ok(())
}

/// A checked move with its keyframes converted to quaternions.
#[derive(Clone, Debug)]
pub struct Move {
    pub spec: MoveSpec,
    pub times: Vec<f64>,
    /// keys[k][i]: keyframe k's quaternion for joint i (root: world orientation).
    pub keys: Vec<[Quat<f64>; NSEG]>,
}

impl Move {
    pub fn id(&self) -> &str {
        &self.spec.id
    }

    pub fn keyframe_count(&self) -> usize {
        self.times.len()
    }

    pub fn flight_time(&self) -> f64 {
        self.spec.flight_time
    }

    pub fn takeoff_position(&self) -> Vec3<f64> {
        Vec3::from(self.spec.takeoff.com_position)
    }

    pub fn takeoff_velocity(&self) -> Vec3<f64> {
        Vec3::from(self.spec.takeoff.com_velocity)
    }

    /// Parses and checks a move file.
    pub fn from_json(text: &str) -> Result<Self, MoveError> {
        let file = |problem| MoveError { id: String::new(), problem };
        if text.len() > MAX_MOVE_FILE_BYTES {
            return Err(file(MoveProblem::FileTooLarge { bytes: text.len(), max: MAX_MOVE_FILE_BYTES }));
        }
        let not_json = |e: serde_json::Error| file(MoveProblem::NotJson { detail: e.to_string() });
        let mut reader = serde_json::Deserializer::from_str(without_bom(text));
        let spec: MoveSpec = json::object(&mut reader).map_err(not_json)?;
        reader.end().map_err(not_json)?;
        Self::from_spec(spec)
    }

    /// Checks a move and converts its angles.
    pub fn from_spec(spec: MoveSpec) -> Result<Self, MoveError> {
        Self::checked(&spec)
            .map(|(times, keys)| Self { spec: spec.clone(), times, keys })
            .map_err(|problem| MoveError { id: spec.id.clone(), problem })
    }

    /// The keyframe times and quaternions of a move, or its first problem.
    #[allow(clippy::type_complexity)]
    fn checked(spec: &MoveSpec) -> Result<(Vec<f64>, Vec<[Quat<f64>; NSEG]>), MoveProblem> {
        use MoveProblem::*;
        if spec.format != MOVE_FORMAT {
            return Err(Format { got: spec.format.clone() });
        }
        let (lo, hi) = FLIGHT_TIME_RANGE;
        if !(spec.flight_time.is_finite() && (lo..=hi).contains(&spec.flight_time)) {
            return Err(FlightTime { got: spec.flight_time, lo, hi });
        }
        if spec.keyframes.len() > MAX_KEYFRAMES {
            return Err(TooManyKeyframes { count: spec.keyframes.len(), max: MAX_KEYFRAMES });
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&spec.takeoff.com_position) || !finite(&spec.takeoff.com_velocity) {
            return Err(TakeoffNotFinite);
        }
        let norm = |v: &[f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let (p, v) = (norm(&spec.takeoff.com_position), norm(&spec.takeoff.com_velocity));
        if p > MAX_TAKEOFF_POSITION || v > MAX_TAKEOFF_SPEED {
            return Err(TakeoffTooFar {
                distance: p,
                speed: v,
                max_distance: MAX_TAKEOFF_POSITION,
                max_speed: MAX_TAKEOFF_SPEED,
            });
        }
        let technique = spec.technique.steer.iter().chain(&spec.technique.lock);
        if let Some(name) = technique.into_iter().find(|n| joint_index(n).is_none_or(|i| i == 0)) {
            return Err(UnknownTechniqueJoint { name: name.clone() });
        }
        let times: Vec<f64> = spec.keyframes.iter().map(|k| k.t).collect();
        check_times(&times).map_err(|problem| Times { problem })?;
        if let Some(k) = times.windows(2).position(|w| too_close(w[1] - w[0])) {
            return Err(TooClose { keyframe: k + 1, gap: times[k + 1] - times[k], min: MIN_KEYFRAME_GAP });
        }
        if times[0].abs() > TIME_SLACK {
            return Err(FirstNotAtTakeoff { time: times[0] });
        }
        let last = times[times.len() - 1];
        if (last - spec.flight_time).abs() > TIME_SLACK {
            return Err(LastNotAtEnd { time: last, flight_time: spec.flight_time });
        }
        let mut keys: Vec<[Quat<f64>; NSEG]> = Vec::with_capacity(times.len());
        for (k, kf) in spec.keyframes.iter().enumerate() {
            let keyframe = k + 1;
            let r = &kf.root;
            if !finite(&[r.somersault, r.tilt, r.twist]) {
                return Err(RootNotFinite { keyframe });
            }
            if let Some(a) = [r.somersault, r.tilt, r.twist].into_iter().find(|a| a.abs() > MAX_ROOT_ANGLE_DEG) {
                return Err(RootTooLarge { keyframe, angle: a, max: MAX_ROOT_ANGLE_DEG });
            }
            let mut q = [Quat::identity(); NSEG];
            q[0] = root_quaternion(r.somersault, r.tilt, r.twist);
            for (name, angles) in &kf.joints {
                let i = joint_index(name)
                    .filter(|&i| i != 0)
                    .ok_or_else(|| UnknownJoint { keyframe, name: name.clone() })?;
                if !finite(angles) {
                    return Err(JointNotFinite { keyframe, joint: name.clone() });
                }
                if let Some(a) = angles.iter().find(|a| a.abs() > MAX_JOINT_ANGLE_DEG) {
                    return Err(JointTooLarge { keyframe, joint: name.clone(), angle: *a, max: MAX_JOINT_ANGLE_DEG });
                }
                q[i] = joint_quaternion(i, *angles);
            }
            keys.push(q);
        }
        check_paths(spec, &keys)?;
        check_steps(&keys)?;
        Ok((times, keys))
    }
}
