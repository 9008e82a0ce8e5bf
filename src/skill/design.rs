//! A skill's keyframes from its notation, as a coach would sketch it: the take-off with the arms up, the shape
//! (tuck: hips and knees flexed, hands on the shins; pike: hips flexed, knees straight, arms to the legs;
//! straight: the body nearly straight, arms to the sides) held through the somersaults, the arms pulled in
//! while a somersault's half twists are done (at a steady rate through it, tilted a little as twisting athletes
//! are), an open-out to the landing. The somersault advances at the rate each pose's inertia gives one momentum, so that
//! a tuck turns faster than a layout; the physical model then makes the flight exact.

use std::collections::BTreeMap;

use super::notation::{Shape, Skill};
use super::tariff::tariff;
use crate::dynamics::{JointState, RootInertia, Workspace};
use crate::limits::{FLIGHT_TIME_RANGE, MAX_KEYFRAMES};
use crate::math::Vec3;
use crate::model::Body;
use crate::motion::move_file::MOVE_FORMAT;
use crate::motion::{KeyframeSpec, Move, MoveSpec, RootAngles, SkillSpec, Takeoff, MIN_KEYFRAME_GAP};

/// Which way the somersaults turn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    Back,
    Front,
}

impl Direction {
    pub const fn name(self) -> &'static str {
        match self {
            Direction::Back => "back",
            Direction::Front => "front",
        }
    }

    fn name_zh(self) -> &'static str {
        match self {
            Direction::Back => "后空翻",
            Direction::Front => "前空翻",
        }
    }

    pub fn parse(text: &str) -> Result<Self, String> {
        match text {
            "back" => Ok(Direction::Back),
            "front" => Ok(Direction::Front),
            other => Err(format!("direction must be back or front, got '{other}'")),
        }
    }

    /// The sign of the somersault angle: backward somersaults turn the root negatively about its x axis.
    fn sign(self) -> f64 {
        match self {
            Direction::Back => -1.0,
            Direction::Front => 1.0,
        }
    }

    /// A skill's usual direction: backward for an even number of half twists, forward for an odd one (a
    /// barani or a rudi lands facing where the forward take-off faced away).
    pub fn usual(skill: &Skill) -> Self {
        if skill.total_half_twists() % 2 == 1 {
            Direction::Front
        } else {
            Direction::Back
        }
    }
}

/// The flight time a skill is designed for when none is given (s): a competition-height bounce.
pub const DEFAULT_FLIGHT_TIME: f64 = 1.8;
/// Height of the centre of mass at take-off (m), as the shipped moves: the physical model lifts it to standing.
const TAKEOFF_HEIGHT: f64 = 1.0;
/// About this long between keyframes (s) ...
const KEYFRAME_STEP: f64 = 0.15;
/// ... and at most this much somersault or twist (degrees), so that every step's rotation reads one way.
const MAX_STEP_DEG: f64 = 100.0;
/// The share of the flight spent going from the take-off pose into the shape, and from it to the landing pose.
const SHAPE_IN: f64 = 0.2;
const OPEN_OUT: f64 = 0.2;
/// A somersault's half twists are done at a steady rate through it (a flight twists at the rate its momentum and
/// pose give, from the take-off on), and in the last somersault end this long (turns) before the landing, so that
/// the body opens untwisting.
const TWIST_LANDING_CLEARANCE: f64 = 0.2;
/// The arms come in over this much somersault (turns) before a twist, and go out over as much after it.
const ARMS_RAMP: f64 = 0.2;
/// The tilt a twisting somersault passes through at its twist's middle (degrees).
const TWIST_TILT_DEG: f64 = 10.0;

type Pose = &'static [(&'static str, [f64; 3])];

const TAKEOFF_POSE: Pose = &[
    ("shoulder_l", [170.0, 10.0, 0.0]),
    ("shoulder_r", [170.0, 10.0, 0.0]),
    ("ankle_l", [30.0, 0.0, 0.0]),
    ("ankle_r", [30.0, 0.0, 0.0]),
];
const TUCK: Pose = &[
    ("hip_l", [120.0, 0.0, 0.0]),
    ("hip_r", [120.0, 0.0, 0.0]),
    ("knee_l", [130.0, 0.0, 0.0]),
    ("knee_r", [130.0, 0.0, 0.0]),
    ("ankle_l", [30.0, 0.0, 0.0]),
    ("ankle_r", [30.0, 0.0, 0.0]),
    ("shoulder_l", [50.0, 10.0, 0.0]),
    ("shoulder_r", [50.0, 10.0, 0.0]),
    ("elbow_l", [70.0, 0.0, 0.0]),
    ("elbow_r", [70.0, 0.0, 0.0]),
    ("spine", [20.0, 0.0, 0.0]),
    ("neck", [15.0, 0.0, 0.0]),
];
const PIKE: Pose = &[
    ("hip_l", [115.0, 0.0, 0.0]),
    ("hip_r", [115.0, 0.0, 0.0]),
    ("ankle_l", [40.0, 0.0, 0.0]),
    ("ankle_r", [40.0, 0.0, 0.0]),
    ("shoulder_l", [100.0, 10.0, 0.0]),
    ("shoulder_r", [100.0, 10.0, 0.0]),
    ("spine", [15.0, 0.0, 0.0]),
    ("neck", [10.0, 0.0, 0.0]),
];
const LAYOUT: Pose = &[
    ("shoulder_l", [30.0, 70.0, 0.0]),
    ("shoulder_r", [30.0, 70.0, 0.0]),
    ("spine", [-8.0, 0.0, 0.0]),
    ("lumbar", [-5.0, 0.0, 0.0]),
    ("ankle_l", [40.0, 0.0, 0.0]),
    ("ankle_r", [40.0, 0.0, 0.0]),
];
const TWISTING: Pose = &[
    ("shoulder_l", [20.0, 5.0, 0.0]),
    ("shoulder_r", [20.0, 5.0, 0.0]),
    ("elbow_l", [120.0, 0.0, 0.0]),
    ("elbow_r", [120.0, 0.0, 0.0]),
    ("ankle_l", [30.0, 0.0, 0.0]),
    ("ankle_r", [30.0, 0.0, 0.0]),
];
const LANDING_POSE: Pose = &[
    ("shoulder_l", [80.0, 20.0, 0.0]),
    ("shoulder_r", [80.0, 20.0, 0.0]),
    ("hip_l", [10.0, 0.0, 0.0]),
    ("hip_r", [10.0, 0.0, 0.0]),
    ("knee_l", [10.0, 0.0, 0.0]),
    ("knee_r", [10.0, 0.0, 0.0]),
    ("ankle_l", [10.0, 0.0, 0.0]),
    ("ankle_r", [10.0, 0.0, 0.0]),
];

fn shape_pose(shape: Shape) -> Pose {
    match shape {
        Shape::Tuck => TUCK,
        Shape::Pike => PIKE,
        Shape::Straight => LAYOUT,
    }
}

/// `a` turned into `b` by `w` (0: `a`, 1: `b`), joint by joint; a joint one of them leaves out is at 0 there.
fn blend(a: &BTreeMap<String, [f64; 3]>, b: &BTreeMap<String, [f64; 3]>, w: f64) -> BTreeMap<String, [f64; 3]> {
    let names: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    names
        .into_iter()
        .map(|n| {
            let (x, y) = (a.get(n).copied().unwrap_or([0.0; 3]), b.get(n).copied().unwrap_or([0.0; 3]));
            (n.clone(), std::array::from_fn(|i| x[i] + w * (y[i] - x[i])))
        })
        .collect()
}

fn pose(p: Pose) -> BTreeMap<String, [f64; 3]> {
    p.iter().map(|(n, a)| ((*n).to_owned(), *a)).collect()
}

/// The turns (of somersault progress) over which somersault `i`'s half twists are done.
fn twist_window(skill: &Skill, i: usize) -> (f64, f64) {
    let start = i as f64;
    let end = (start + 1.0).min(skill.turns() - TWIST_LANDING_CLEARANCE);
    (start, end.max(start + 0.05))
}

/// How far (0 to 1) progress `p` is through `window`.
fn through(window: (f64, f64), p: f64) -> f64 {
    ((p - window.0) / (window.1 - window.0)).clamp(0.0, 1.0)
}

/// [`through`], eased in and out.
fn eased(window: (f64, f64), p: f64) -> f64 {
    let x = through(window, p);
    x * x * (3.0 - 2.0 * x)
}

/// The twist (degrees) and the tilt done at somersault progress `p`, and how far the arms are in (0 to 1).
fn twist_at(skill: &Skill, p: f64) -> (f64, f64, f64) {
    let (mut twist, mut tilt, mut arms_in) = (0.0, 0.0, 0.0f64);
    for (i, &h) in skill.half_twists.iter().enumerate().filter(|(_, &h)| h > 0) {
        let w = twist_window(skill, i);
        let done = through(w, p);
        twist += 180.0 * f64::from(h) * done;
        tilt += TWIST_TILT_DEG * (std::f64::consts::PI * done).sin();
        let outside = (w.0 - p).max(p - w.1).max(0.0);
        arms_in = arms_in.max(1.0 - eased((0.0, ARMS_RAMP), outside));
    }
    (twist, tilt, arms_in)
}

/// The joints at time `t` of a flight of `flight_time` with somersault progress `p`.
fn joints_at(skill: &Skill, t: f64, flight_time: f64, p: f64) -> BTreeMap<String, [f64; 3]> {
    let held = blend(&pose(shape_pose(skill.shape)), &pose(TWISTING), twist_at(skill, p).2);
    let into = t / (SHAPE_IN * flight_time);
    let out = (t - (1.0 - OPEN_OUT) * flight_time) / (OPEN_OUT * flight_time);
    if into < 1.0 {
        blend(&pose(TAKEOFF_POSE), &held, into)
    } else if out > 0.0 {
        blend(&held, &pose(LANDING_POSE), out.min(1.0))
    } else {
        held
    }
}

/// The somersault rate each keyframe pose gives one unit of momentum about the root's somersault axis (rad/s per
/// kg m^2/s): the inverse composite inertia's entry on that axis.
fn somersault_rates(body: &Body, spec: &MoveSpec) -> Result<Vec<f64>, String> {
    let m = Move::from_spec(spec.clone()).map_err(|e| e.to_string())?;
    let mut ws = Workspace::default();
    Ok(m.keys
        .iter()
        .map(|keys| {
            let joints = keys.map(|q| JointState { q, omega: Vec3::zeros(), omega_dot: Vec3::zeros() });
            RootInertia::of(body, joints, &mut ws).a[(0, 0)]
        })
        .collect())
}

/// Somersault progress (turns) at each of `times`, from the rates there (trapezoids), scaled to the skill's turns.
fn progress(times: &[f64], rates: &[f64], turns: f64) -> Vec<f64> {
    let mut out = vec![0.0];
    for k in 1..times.len() {
        out.push(out[k - 1] + 0.5 * (rates[k] + rates[k - 1]) * (times[k] - times[k - 1]));
    }
    let total = out[out.len() - 1];
    out.iter().map(|x| turns * x / total).collect()
}

/// The move of `skill` done `direction` in a flight of `flight_time` (s) by `body`.
pub fn design(skill: &Skill, direction: Direction, flight_time: f64, body: &Body) -> Result<MoveSpec, String> {
    let (lo, hi) = FLIGHT_TIME_RANGE;
    if !(flight_time.is_finite() && (lo..=hi).contains(&flight_time)) {
        return Err(format!("the flight time must be from {lo} to {hi} s, got {flight_time}"));
    }
    let notation = skill.notation();
    let mut spec = MoveSpec {
        format: MOVE_FORMAT.into(),
        id: format!("skill {notation}"),
        name: format!("{} {notation}", direction.name()),
        name_zh: format!("{} {notation}", direction.name_zh()),
        description: format!(
            "Designed from the FIG notation {notation} ({} somersaults {}, {} half twists), tariff {:.1}",
            skill.turns(),
            direction.name(),
            skill.total_half_twists(),
            tariff(skill)
        ),
        flight_time,
        keep_flight_time: false,
        takeoff: Takeoff {
            com_position: [0.0, TAKEOFF_HEIGHT, 0.0],
            com_velocity: [0.0, body.gravity.norm() * flight_time / 2.0, 0.0],
        },
        keyframes: Vec::new(),
        technique: Default::default(),
        skill: Some(SkillSpec { notation, direction: direction.name().into(), tariff: tariff(skill) }),
    };
    // Keyframes every [`KEYFRAME_STEP`], closer where a step would turn more than [`MAX_STEP_DEG`].
    let mut steps = ((flight_time / KEYFRAME_STEP).round() as usize).max(4);
    loop {
        let times: Vec<f64> = (0..=steps).map(|k| flight_time * k as f64 / steps as f64).collect();
        // Poses from a somersault at an even rate, the rate from those poses, the poses again from that rate.
        let mut p: Vec<f64> = times.iter().map(|t| skill.turns() * t / flight_time).collect();
        let mut fine = true;
        for pass in 0..3 {
            spec.keyframes = keyframes(skill, direction, &times, &p, flight_time);
            fine = largest_step(&spec.keyframes) <= MAX_STEP_DEG;
            if !fine || pass == 2 {
                break;
            }
            p = progress(&times, &somersault_rates(body, &spec)?, skill.turns());
        }
        if fine {
            break;
        }
        steps = steps * 5 / 4 + 1;
        if steps >= MAX_KEYFRAMES || flight_time / steps as f64 <= MIN_KEYFRAME_GAP {
            return Err(format!(
                "{} turns too fast for a flight of {flight_time} s: its keyframes would be closer than {MIN_KEYFRAME_GAP} s",
                skill.notation()
            ));
        }
    }
    Move::from_spec(spec.clone()).map_err(|e| e.to_string())?;
    Ok(spec)
}

/// The largest somersault or twist (degrees) from one keyframe to the next.
fn largest_step(keyframes: &[KeyframeSpec]) -> f64 {
    keyframes
        .windows(2)
        .flat_map(|w| [w[1].root.somersault - w[0].root.somersault, w[1].root.twist - w[0].root.twist])
        .fold(0.0, |m: f64, d| m.max(d.abs()))
}

/// A designed number as the move file keeps it: to `digits` decimals, without a negative zero.
fn rounded(x: f64, digits: i32) -> f64 {
    let scale = 10f64.powi(digits);
    (x * scale).round() / scale + 0.0
}

/// The keyframes at `times` with somersault progress `p` (turns) there; times to 0.1 ms, angles to 0.01 degree.
fn keyframes(skill: &Skill, direction: Direction, times: &[f64], p: &[f64], flight_time: f64) -> Vec<KeyframeSpec> {
    let deg = |x: f64| rounded(x, 2);
    times
        .iter()
        .zip(p)
        .map(|(&t, &p)| {
            let (twist, tilt, _) = twist_at(skill, p);
            KeyframeSpec {
                t: if t == flight_time { t } else { rounded(t, 4) },
                root: RootAngles { somersault: deg(direction.sign() * 360.0 * p), tilt: deg(tilt), twist: deg(twist) },
                joints: joints_at(skill, t, flight_time, p).into_iter().map(|(n, a)| (n, a.map(deg))).collect(),
                locked: false,
            }
        })
        .collect()
}
