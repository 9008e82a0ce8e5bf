//! Moves as human-readable data: keyframe times and joint angles (format "salto-move/1", see docs/move-format.md).

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

use super::angles::{joint_quaternion, root_quaternion};
use crate::curve::fit::check_times;
use crate::limits::{
    FLIGHT_TIME_RANGE, MAX_JOINT_ANGLE_DEG, MAX_KEYFRAMES, MAX_MOVE_FILE_BYTES, MAX_ROOT_ANGLE_DEG,
    MAX_TAKEOFF_POSITION, MAX_TAKEOFF_SPEED,
};
use crate::math::{exp_rv, log_rv, rotation_angle_between, Quat, Vec3};
use crate::model::{joint_index, JOINT_NAMES, NSEG};

pub const MOVE_FORMAT: &str = "salto-move/1";
/// Smallest time between neighbouring keyframes (s): a rule of the format, which every loader and the optimiser's
/// timing constraint keep (closer keyframes ask for joint speeds no curve through them can have smoothly).
pub const MIN_KEYFRAME_GAP: f64 = 0.04;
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
    pub root: RootAngles,
    /// [flexion, abduction, rotation] in degrees by joint name; joints left out stay in the reference pose.
    #[serde(default)]
    pub joints: BTreeMap<String, [f64; 3]>,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Takeoff {
    /// Centre of mass at take-off, m (world, y up).
    pub com_position: [f64; 3],
    /// Centre-of-mass velocity at take-off, m/s.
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
    pub takeoff: Takeoff,
    pub keyframes: Vec<KeyframeSpec>,
}

/// Largest rotation between the path the angles describe and the shorter rotation the curve will take, at the
/// middle of a keyframe step, before the step counts as ambiguous (rad).
const MAX_PATH_DEVIATION: f64 = std::f64::consts::FRAC_PI_2;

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
fn check_paths(spec: &MoveSpec, keys: &[[Quat<f64>; NSEG]]) -> Result<(), String> {
    for k in 1..keys.len() {
        for j in 0..NSEG {
            let (a, b) = (angle_triple(&spec.keyframes[k - 1], j), angle_triple(&spec.keyframes[k], j));
            let mid_angles = quaternion_of(j, std::array::from_fn(|i| 0.5 * (a[i] + b[i])));
            let (qa, qb) = (keys[k - 1][j], keys[k][j]);
            let mid_short = qa * exp_rv(&(log_rv(&(qa.conjugate() * qb)) * 0.5));
            if rotation_angle_between(&mid_angles, &mid_short) > MAX_PATH_DEVIATION {
                return Err(format!(
                    "keyframes {k} and {}: '{}' turns too far for one step ({a:?} to {b:?} degrees); add a keyframe \
                     between them",
                    k + 1,
                    JOINT_NAMES[j]
                ));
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
    pub fn from_json(text: &str) -> Result<Self, String> {
        if text.len() > MAX_MOVE_FILE_BYTES {
            return Err(format!("move file: {} bytes; at most {MAX_MOVE_FILE_BYTES} are read", text.len()));
        }
        let spec: MoveSpec = serde_json::from_str(text).map_err(|e| format!("move file: {e}"))?;
        Self::from_spec(spec)
    }

    /// Checks a move and converts its angles.
    pub fn from_spec(spec: MoveSpec) -> Result<Self, String> {
        let ctx = |m: String| format!("move '{}': {m}", spec.id);
        if spec.format != MOVE_FORMAT {
            return Err(ctx(format!("format must be \"{MOVE_FORMAT}\", got \"{}\"", spec.format)));
        }
        let (lo, hi) = FLIGHT_TIME_RANGE;
        if !(spec.flight_time.is_finite() && (lo..=hi).contains(&spec.flight_time)) {
            return Err(ctx(format!("flight_time must be from {lo} to {hi} s, got {}", spec.flight_time)));
        }
        if spec.keyframes.len() > MAX_KEYFRAMES {
            return Err(ctx(format!("{} keyframes; a move has at most {MAX_KEYFRAMES}", spec.keyframes.len())));
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&spec.takeoff.com_position) || !finite(&spec.takeoff.com_velocity) {
            return Err(ctx("take-off position and velocity must be finite numbers".into()));
        }
        let norm = |v: &[f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let (p, v) = (norm(&spec.takeoff.com_position), norm(&spec.takeoff.com_velocity));
        if p > MAX_TAKEOFF_POSITION || v > MAX_TAKEOFF_SPEED {
            return Err(ctx(format!(
                "take-off centre of mass {p} m from the origin at {v} m/s; at most {MAX_TAKEOFF_POSITION} m and \
                 {MAX_TAKEOFF_SPEED} m/s"
            )));
        }
        let times: Vec<f64> = spec.keyframes.iter().map(|k| k.t).collect();
        check_times(&times).map_err(|e| ctx(e.to_string()))?;
        if let Some(k) = times.windows(2).position(|w| w[1] - w[0] < MIN_KEYFRAME_GAP) {
            return Err(ctx(format!(
                "keyframes {} and {} are {:.4} s apart; keyframes must be at least {MIN_KEYFRAME_GAP} s apart",
                k + 1,
                k + 2,
                times[k + 1] - times[k]
            )));
        }
        if times[0].abs() > TIME_SLACK {
            return Err(ctx(format!("the first keyframe must be at take-off (t = 0), got {} s", times[0])));
        }
        let last = times[times.len() - 1];
        if (last - spec.flight_time).abs() > TIME_SLACK {
            return Err(ctx(format!(
                "the last keyframe must be at the end of the flight ({} s), got {last} s",
                spec.flight_time
            )));
        }
        let mut keys: Vec<[Quat<f64>; NSEG]> = Vec::with_capacity(times.len());
        for (k, kf) in spec.keyframes.iter().enumerate() {
            let r = &kf.root;
            if !finite(&[r.somersault, r.tilt, r.twist]) {
                return Err(ctx(format!("keyframe {}: root angles must be finite", k + 1)));
            }
            if let Some(a) = [r.somersault, r.tilt, r.twist].into_iter().find(|a| a.abs() > MAX_ROOT_ANGLE_DEG) {
                return Err(ctx(format!("keyframe {}: root angle {a} degrees; at most {MAX_ROOT_ANGLE_DEG}", k + 1)));
            }
            let mut q = [Quat::identity(); NSEG];
            q[0] = root_quaternion(r.somersault, r.tilt, r.twist);
            for (name, angles) in &kf.joints {
                let i = joint_index(name).filter(|&i| i != 0).ok_or_else(|| {
                    ctx(format!(
                        "keyframe {}: unknown joint '{name}'; expected one of {}",
                        k + 1,
                        JOINT_NAMES[1..].join(", ")
                    ))
                })?;
                if !finite(angles) {
                    return Err(ctx(format!("keyframe {}: angles of '{name}' must be finite", k + 1)));
                }
                if let Some(a) = angles.iter().find(|a| a.abs() > MAX_JOINT_ANGLE_DEG) {
                    return Err(ctx(format!(
                        "keyframe {}: '{name}' angle {a} degrees; at most {MAX_JOINT_ANGLE_DEG}",
                        k + 1
                    )));
                }
                q[i] = joint_quaternion(i, *angles);
            }
            keys.push(q);
        }
        check_paths(&spec, &keys).map_err(ctx)?;
        Ok(Self { spec, times, keys })
    }
}
