//! The physics check of a motion: does it obey Newton's laws in flight, and could a human do it?
//!
//! Newton: in flight gravity is the only external force, so the root must need no wrench from the surroundings and
//! the angular momentum about the centre of mass must stay constant. Humanly possible: every joint inside its range
//! of motion and within its strength ([`crate::model::capacity`]), the take-off pose standing on its surface and
//! the landing pose touching its surface. Every number is sampled evenly over the flight ([`CHECK_SAMPLES`]); the
//! residual's RMS is the objective's quadrature. Tolerances and the report's fields: docs/physics-check.md.

use serde::Serialize;

use crate::dynamics::{centre_of_mass, centroidal_momentum, rnea, Workspace};
use crate::finite::ensure_finite;
use crate::math::{rotation_angle_between, Quat, Vec3};
#[cfg(doc)]
use crate::model::capacity::JointCapacity;
use crate::model::capacity::{grip_limit, joint_capacity, mass_scale, AXES};
use crate::model::{Body, JOINT_NAMES, NSEG};
use crate::motion::angles::{joint_angles, range_reading, root_angles};
use crate::motion::contact::{lowest_point, surfaces};
use crate::motion::grip::{joint_loads, JointLoads};
use crate::motion::{Motion, Move};
use crate::objective::evaluate;

/// Evenly spaced samples from take-off to landing.
pub const CHECK_SAMPLES: usize = 201;
/// Newton holds when the root wrench's RMS over the flight is at most this share of body weight ...
pub const RESIDUAL_TOLERANCE: f64 = 1e-3;
/// ... and the angular momentum about the centre of mass changes by at most this share of its take-off value.
pub const MOMENTUM_TOLERANCE: f64 = 1e-3;
/// Angular momentum is measured against at least this (kg m^2/s), so a motion without spin is not divided by zero.
pub const MOMENTUM_FLOOR: f64 = 1.0;
/// The skill is kept when the somersault and the twist turned from take-off to landing are within these of the
/// design's (degrees) ...
pub const SOMERSAULT_TOLERANCE_DEG: f64 = 20.0;
pub const TWIST_TOLERANCE_DEG: f64 = 30.0;
/// ... and the landing orientation within this of the last keyframe's (degrees).
pub const LANDING_ORIENTATION_TOLERANCE_DEG: f64 = 20.0;
/// Steps per second in which the root's angles are followed through the flight (turns and keyframe misses).
pub const ANGLE_STEPS_PER_SECOND: f64 = 100.0;
/// The take-off pose stands on its surface, and the landing pose touches its surface, within this (m).
pub const CONTACT_TOLERANCE: f64 = 0.03;
/// The fastest take-off of the centre of mass a human gives (m/s): the highest trampoline flights last about 2.2 s,
/// a vertical speed of g T / 2 = 10.8 m/s, and no take-off of a jump is faster than a sprinter's top speed (about
/// 12 m/s). docs/physics-check.md.
pub const MAX_HUMAN_TAKEOFF_SPEED: f64 = 11.0;
#[derive(Clone, Debug, Serialize)]
pub struct PhysicsCheck {
    pub flight_time: f64,
    pub body_mass: f64,
    /// N.
    pub body_weight: f64,
    pub samples: usize,
    pub takeoff: TakeoffSpeed,
    pub residual: Residual,
    pub angular_momentum: AngularMomentum,
    pub contact: Contact,
    /// One entry per joint, the root excluded: the joints' share of the load where the hands hold the shins.
    pub joint_moments: Vec<JointMoment>,
    /// The entry of `joint_moments` nearest its strength (the first of equals).
    pub hardest_joint: JointMoment,
    /// Each hand's hold on its shin: left, right.
    pub grips: Vec<GripHold>,
    /// One entry per joint and axis.
    pub joint_ranges: Vec<JointRange>,
    pub keyframes: Vec<KeyframeError>,
    pub turns: Turns,
    pub verdict: Verdict,
}

/// The check in brief, as `salto optimize --json` gives it beside its report: the verdict and the numbers that
/// decide it most often.
#[derive(Clone, Debug, Serialize)]
pub struct CheckSummary {
    pub newton: bool,
    pub humanly_possible: bool,
    pub skill_kept: bool,
    pub residual_over_weight: f64,
    pub momentum_change_percent: f64,
    /// The joint nearest its strength (as in `joint_moments`).
    pub hardest_joint: Option<JointMoment>,
    /// The landing orientation's distance from the last keyframe's (degrees).
    pub landing_degrees: f64,
    /// The interior keyframe whose root orientation is missed most, and by how much (degrees).
    pub worst_keyframe: Option<usize>,
    pub worst_keyframe_degrees: f64,
    pub reasons: Vec<String>,
}

/// The joint nearest its strength: the first of equals, as a reader scanning the list would pick it.
fn hardest(moments: &[JointMoment]) -> Option<&JointMoment> {
    moments.iter().reduce(|a, b| if b.ratio > a.ratio { b } else { a })
}

impl PhysicsCheck {
    pub fn summary(&self) -> CheckSummary {
        let interior = &self.keyframes[1..self.keyframes.len().saturating_sub(1).max(1)];
        let worst = interior.iter().max_by(|a, b| a.root_degrees.total_cmp(&b.root_degrees));
        CheckSummary {
            newton: self.verdict.newton,
            humanly_possible: self.verdict.humanly_possible,
            skill_kept: self.verdict.skill_kept,
            residual_over_weight: self.residual.wrench_rms_over_weight,
            momentum_change_percent: self.angular_momentum.change_percent,
            hardest_joint: Some(self.hardest_joint.clone()),
            landing_degrees: self.keyframes.last().map_or(0.0, |k| k.root_degrees),
            worst_keyframe: worst.map(|k| k.keyframe),
            worst_keyframe_degrees: worst.map_or(0.0, |k| k.root_degrees),
            reasons: self.verdict.reasons.clone(),
        }
    }
}

/// The somersault and twist turned from take-off to landing (degrees, followed continuously through the flight),
/// beside the design's (the move's first and last keyframes).
#[derive(Clone, Debug, Serialize)]
pub struct Turns {
    pub somersault: f64,
    pub twist: f64,
    pub design_somersault: f64,
    pub design_twist: f64,
}

/// The centre of mass's take-off against the fastest a human gives.
#[derive(Clone, Debug, Serialize)]
pub struct TakeoffSpeed {
    /// m/s, in all and upward.
    pub speed: f64,
    pub vertical_speed: f64,
    /// How high the centre of mass rises above its take-off height (m; 0 for a take-off downward).
    pub rise: f64,
    pub limit: f64,
}

/// The wrench the surroundings would have to apply at the root.
#[derive(Clone, Debug, Serialize)]
pub struct Residual {
    /// sqrt(objective / flight time): the RMS of the 6-D root wrench (N and N m together, as the paper's objective).
    pub wrench_rms: f64,
    pub wrench_rms_over_weight: f64,
    /// N.
    pub force_rms: f64,
    pub force_peak: f64,
    /// Moment about the centre of mass, N m.
    pub moment_rms: f64,
    pub moment_peak: f64,
    /// When the 6-D wrench peaks (s).
    pub peak_time: f64,
}

/// Angular momentum about the centre of mass, world axes, kg m^2/s.
#[derive(Clone, Debug, Serialize)]
pub struct AngularMomentum {
    pub takeoff: [f64; 3],
    pub landing: [f64; 3],
    /// |H(T) - H(0)| / max(|H(0)|, floor), percent.
    pub change_percent: f64,
    /// The largest |H(t) - H(0)| over the flight on the same scale, percent.
    pub max_drift_percent: f64,
}

/// The body's lowest point (of the segments' solids) against the surfaces it leaves and reaches.
#[derive(Clone, Debug, Serialize)]
pub struct Contact {
    /// "bed" or "platform" at take-off, "bed" or "water" at landing.
    pub takeoff_surface: &'static str,
    pub landing_surface: &'static str,
    /// Lowest point minus surface height (m): positive above it, negative below.
    pub takeoff_clearance: f64,
    pub landing_clearance: f64,
}

/// A joint's largest moment against its strength, judged on the whole moment: its axes' shares combined
/// ([`JointCapacity::combined_share`]).
#[derive(Clone, Debug, Serialize)]
pub struct JointMoment {
    pub joint: &'static str,
    /// Largest |moment| over the flight (N m).
    pub peak: f64,
    /// The largest combined share of strength over the flight (above 1 past it) and when.
    pub ratio: f64,
    pub time: f64,
    /// Each axis's share at that instant ([flexion, abduction, rotation]).
    pub shares: [f64; 3],
    /// The axis with the largest share at that instant, the direction it drives, its moment towards that direction
    /// (N m) and that direction's strength for this body's mass.
    pub axis: &'static str,
    pub direction: &'static str,
    pub moment: f64,
    pub limit: f64,
}

/// A hand's hold on its shin in a tuck ([`crate::motion::grip`]): how long the hand holds it, and the largest force
/// between them against the grip's strength for this body's mass.
#[derive(Clone, Debug, Serialize)]
pub struct GripHold {
    /// "left" or "right".
    pub hand: &'static str,
    /// Seconds of the flight with the hand on the shin and pulling (0: never).
    pub held_seconds: f64,
    /// N.
    pub peak_force: f64,
    pub limit: f64,
    pub ratio: f64,
    pub time: f64,
}

/// A joint's angle about one anatomical axis over the flight against its range.
#[derive(Clone, Debug, Serialize)]
pub struct JointRange {
    pub joint: &'static str,
    pub axis: &'static str,
    /// Degrees.
    pub least: f64,
    pub greatest: f64,
    pub range: [f64; 2],
    /// Degrees outside the range at the worst instant (0 when inside).
    pub excess: f64,
    /// Samples at which the angle was read: all of them but, for flexion and rotation, those within
    /// [`crate::motion::angles::LOCK_ABDUCTION_DEG`] of 90 degrees of abduction, where the two are not defined apart.
    pub samples_read: usize,
}

/// How far the motion passes from one keyframe's pose.
#[derive(Clone, Debug, Serialize)]
pub struct KeyframeError {
    pub keyframe: usize,
    pub time: f64,
    /// Rotation angle between the motion's and the keyframe's root orientation (degrees).
    pub root_degrees: f64,
    /// [somersault, tilt, twist] of the motion minus the keyframe's (degrees), the motion's angles followed from
    /// take-off: a whole turn missed reads as 360 here while `root_degrees` reads 0.
    pub root_misses: [f64; 3],
    /// The joint (not the root) furthest from its keyframe rotation, and by how much (degrees).
    pub worst_joint: &'static str,
    pub worst_joint_degrees: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Verdict {
    pub newton: bool,
    pub humanly_possible: bool,
    /// The designed skill: its somersault and twist, and its landing orientation (see the tolerances above).
    pub skill_kept: bool,
    /// Each failed criterion, naming the joint or quantity and its numbers, in English ...
    pub reasons: Vec<String>,
    /// ... and the same as data, for a reader that words them in its own language (the page).
    pub findings: Vec<Finding>,
}

/// One failed criterion of the check, with the numbers that decided it.
#[derive(Clone, Debug, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Finding {
    /// The root wrench's RMS (N and N m mixed) and its share of body weight against the limit; the peak force (N)
    /// and its share of body weight, the peak moment (N m), and when the wrench peaks (s).
    Residual {
        rms: f64,
        over_weight: f64,
        limit: f64,
        force_peak: f64,
        force_over_weight: f64,
        moment_peak: f64,
        time: f64,
    },
    /// The angular momentum's change from take-off to landing against the limit (%).
    Momentum { change_percent: f64, limit_percent: f64 },
    /// A joint moment (N m, its direction in anatomical words) past the strength envelope's limit (N m).
    JointMoment { joint: &'static str, direction: &'static str, moment: f64, time: f64, ratio: f64, limit: f64 },
    /// A hand's pull on its shin (N) past the grip's strength (N).
    Grip { hand: &'static str, force: f64, time: f64, ratio: f64, limit: f64 },
    /// A joint axis's angles (degrees) past its range of motion by `excess`.
    JointRange { joint: &'static str, axis: &'static str, least: f64, greatest: f64, excess: f64, range: [f64; 2] },
    /// The take-off speed of the centre of mass (m/s) past a human's fastest.
    TakeoffSpeed { speed: f64, rise: f64, limit: f64 },
    /// The lowest point's clearance above (positive) or below the surface at take-off or landing (m).
    Contact { when: &'static str, surface: &'static str, clearance: f64, limit: f64 },
    /// Somersault or twist done from take-off to landing against the design (degrees).
    Turns { what: &'static str, done: f64, design: f64, tolerance: f64 },
    /// The landing orientation's distance from the last keyframe's (degrees).
    LandingOrientation { degrees: f64, tolerance: f64 },
}

impl Finding {
    /// The finding in English words with its numbers.
    pub fn describe(&self) -> String {
        match *self {
            Finding::Residual { rms, over_weight, limit, force_peak, moment_peak, time, .. } => format!(
                "residual root wrench: RMS {rms:.3} ({over_weight:.2e} of body weight, at most {limit:.0e}), peak force \
                 {force_peak:.1} N, peak moment {moment_peak:.1} N m at {time:.2} s"
            ),
            Finding::Momentum { change_percent, limit_percent } => format!(
                "angular momentum about the centre of mass changes by {change_percent:.2} % from take-off to landing \
                 (at most {limit_percent:.1} %)"
            ),
            Finding::JointMoment { joint, direction, moment, time, ratio, limit } => format!(
                "{joint}: {ratio:.2} times its strength at {time:.2} s, its axes combined (mostly {direction}: {:.0} N m, \
                 strength {limit:.0} N m)",
                moment.abs()
            ),
            Finding::Grip { hand, force, time, ratio, limit } => format!(
                "{hand} hand on its shin: pulls {force:.0} N at {time:.2} s, {ratio:.1} times a firm grip ({limit:.0} N)"
            ),
            Finding::JointRange { joint, axis, least, greatest, excess, range } => format!(
                "{joint} {axis}: {least:.1} to {greatest:.1} degrees, {excess:.1} degrees outside its range {:.0} to {:.0}",
                range[0], range[1]
            ),
            Finding::TakeoffSpeed { speed, rise, limit } => format!(
                "take-off: the centre of mass leaves at {speed:.1} m/s and rises {rise:.1} m, faster than a human \
                 takes off (at most {limit} m/s)"
            ),
            Finding::Contact { when, surface, clearance, limit } => {
                let side = if clearance > 0.0 { "above" } else { "below" };
                format!("{when}: the body's lowest point is {:.2} m {side} the {surface} (within {limit} m)", clearance.abs())
            }
            Finding::Turns { what, done, design, tolerance } => format!(
                "{what}: {:.2} turns from take-off to landing, the design {:.2} (within {tolerance:.0} degrees)",
                done / 360.0,
                design / 360.0
            ),
            Finding::LandingOrientation { degrees, tolerance } => format!(
                "landing: the body's orientation is {degrees:.0} degrees from the last keyframe's (within {tolerance:.0})"
            ),
        }
    }
}

/// One instant of the flight, as every pass of the check reads it: one forward and inverse dynamics pass each.
struct Instant {
    t: f64,
    /// Each joint's rotation (the root's: its orientation).
    rotations: [Quat<f64>; NSEG],
    /// The root's residual wrench, its moment taken about the centre of mass.
    force: Vec3<f64>,
    moment: Vec3<f64>,
    /// The 6-D wrench's norm at the root's origin (the objective's measure).
    wrench: f64,
    /// The angular momentum about the centre of mass (world).
    momentum: Vec3<f64>,
    /// The height of the body's lowest point (m).
    lowest: f64,
    /// The joints' moments and the hands' grips where they hold the shins.
    loads: JointLoads,
}

/// The motion at [`CHECK_SAMPLES`] evenly spaced instants from take-off to landing.
fn instants(body: &Body, motion: &Motion<f64>, mass_scale: f64) -> Vec<Instant> {
    let (t0, t1) = (motion.times[0], motion.flight_time());
    let mut ws = Workspace::default();
    (0..CHECK_SAMPLES)
        .map(|n| {
            let t = t0 + (t1 - t0) * n as f64 / (CHECK_SAMPLES - 1) as f64;
            let s = motion.sample(body, t, &mut ws);
            let w = rnea(body, &s, &mut ws);
            let [c, _, _] = centre_of_mass(body, &ws.kin);
            Instant {
                t,
                rotations: s.joints.map(|j| j.q),
                force: w.force,
                // The root wrench's moment about the centre of mass instead of the root's origin.
                moment: w.moment + (s.root_position - c).cross(&w.force),
                wrench: w.norm_squared().sqrt(),
                momentum: centroidal_momentum(body, &ws.kin, &c).angular,
                lowest: lowest_point(body, &ws.kin),
                loads: joint_loads(body, &ws, mass_scale),
            }
        })
        .collect()
}

/// The root's residual wrench over the flight: its RMS by the objective's quadrature, the samples' RMS and peaks.
fn residual(body: &Body, motion: &Motion<f64>, at: &[Instant], weight: f64) -> Residual {
    let duration = motion.flight_time() - motion.times[0];
    let wrench_rms = (evaluate(body, motion).objective / duration).sqrt();
    let rms = |x: &dyn Fn(&Instant) -> f64| (at.iter().map(|i| x(i).powi(2)).sum::<f64>() / at.len() as f64).sqrt();
    let peak = |x: &dyn Fn(&Instant) -> f64| at.iter().map(x).fold(0.0, f64::max);
    let worst = at.iter().reduce(|a, b| if b.wrench > a.wrench { b } else { a });
    Residual {
        wrench_rms,
        wrench_rms_over_weight: wrench_rms / weight,
        force_rms: rms(&|i| i.force.norm()),
        force_peak: peak(&|i| i.force.norm()),
        moment_rms: rms(&|i| i.moment.norm()),
        moment_peak: peak(&|i| i.moment.norm()),
        peak_time: worst.map_or(motion.times[0], |i| i.t),
    }
}

/// The angular momentum's change from take-off to landing and its largest drift.
fn angular_momentum(at: &[Instant]) -> AngularMomentum {
    let (h0, h1) = (at[0].momentum, at[at.len() - 1].momentum);
    let drift = at.iter().map(|i| (i.momentum - h0).norm()).fold(0.0, f64::max);
    let scale = h0.norm().max(MOMENTUM_FLOOR);
    AngularMomentum {
        takeoff: h0.into(),
        landing: h1.into(),
        change_percent: 100.0 * (h1 - h0).norm() / scale,
        max_drift_percent: 100.0 * drift / scale,
    }
}

/// The body's lowest point against the surface it leaves and the one it reaches.
fn contact(m: &Move, at: &[Instant]) -> Contact {
    let (takeoff, landing) = surfaces(m.takeoff_position().y);
    Contact {
        takeoff_surface: takeoff.name,
        landing_surface: landing.name,
        takeoff_clearance: at[0].lowest - takeoff.level,
        landing_clearance: at[at.len() - 1].lowest - landing.level,
    }
}

/// Each joint's largest combined share of strength for a body of `mass_scale`, and the axis that asks most then.
fn joint_moments(at: &[Instant], mass_scale: f64) -> Vec<JointMoment> {
    (1..NSEG)
        .map(|j| {
            let cap = joint_capacity(j).expect("every joint has an envelope");
            // Components about the flexion (x), abduction (z) and rotation (y) axes, signed as the angles.
            let along = |i: &Instant| i.loads.moments[j];
            let peak = at.iter().map(|i| Vec3::from(along(i)).norm()).fold(0.0, f64::max);
            let worst = at
                .iter()
                .map(|i| (i, cap.combined_share(along(i), mass_scale)))
                .fold((&at[0], -1.0), |best, x| if x.1 > best.1 { x } else { best });
            let (i, ratio) = worst;
            let m = along(i);
            let shares: [f64; 3] = std::array::from_fn(|a| cap.share(a, m[a], mass_scale));
            let a = (0..3).fold(0, |b, a| if shares[a] > shares[b] { a } else { b });
            JointMoment {
                joint: JOINT_NAMES[j],
                peak,
                ratio,
                time: i.t,
                shares,
                axis: AXES[a],
                direction: direction_word(j, a, usize::from(m[a] > 0.0)),
                moment: m[a],
                limit: cap.limit(a, m[a], mass_scale),
            }
        })
        .collect()
}

/// Each hand's hold on its shin over a flight of `duration` (s): how long it pulls, and its strongest pull against
/// the grip of `mass_scale`.
fn grips(at: &[Instant], duration: f64, mass_scale: f64) -> Vec<GripHold> {
    let step = duration / (at.len() - 1) as f64;
    ["left", "right"]
        .into_iter()
        .enumerate()
        .map(|(k, hand)| {
            let limit = grip_limit(mass_scale);
            let mut hold = GripHold { hand, held_seconds: 0.0, peak_force: 0.0, limit, ratio: 0.0, time: at[0].t };
            for i in at {
                let f = i.loads.grips[k].norm();
                if f > 0.0 {
                    hold.held_seconds += step;
                }
                if f > hold.peak_force {
                    (hold.peak_force, hold.ratio, hold.time) = (f, f / limit, i.t);
                }
            }
            hold
        })
        .collect()
}

/// Each joint axis's angles over the flight against its range, read where they are defined ([`range_reading`]).
fn joint_ranges(at: &[Instant]) -> Vec<JointRange> {
    let mut out = Vec::with_capacity(3 * (NSEG - 1));
    for j in 1..NSEG {
        let cap = joint_capacity(j).expect("every joint has an envelope");
        let mut near = [0.0; 3];
        let mut read: [Vec<f64>; 3] = Default::default();
        for i in at {
            near = joint_angles(j, &i.rotations[j], near);
            for (values, x) in read.iter_mut().zip(range_reading(near, cap)) {
                values.extend(x);
            }
        }
        for (a, values) in read.iter().enumerate() {
            // An angle never read (flexion or rotation at a gimbal lock all flight) reports 0, inside every range.
            let least = values.iter().copied().reduce(f64::min).unwrap_or(0.0);
            let greatest = values.iter().copied().reduce(f64::max).unwrap_or(0.0);
            out.push(JointRange {
                joint: JOINT_NAMES[j],
                axis: AXES[a],
                least,
                greatest,
                range: cap.range[a],
                excess: cap.excess(a, least, greatest),
                samples_read: values.len(),
            });
        }
    }
    out
}

/// The centre of mass's take-off against the fastest a human gives.
fn takeoff_speed(body: &Body, motion: &Motion<f64>) -> TakeoffSpeed {
    let v0 = motion.com_path.v0;
    TakeoffSpeed {
        speed: v0.norm(),
        vertical_speed: v0.y,
        rise: v0.y.max(0.0).powi(2) / (2.0 * body.gravity.norm()),
        limit: MAX_HUMAN_TAKEOFF_SPEED,
    }
}

/// Checks `motion` (the motion of move `m` on `body`): short passes over the same sampled instants, then the
/// verdict on what they found.
pub fn check_motion(body: &Body, m: &Move, motion: &Motion<f64>) -> Result<PhysicsCheck, String> {
    let weight = body.total_mass * body.gravity.norm();
    let mass_scale = mass_scale(body.total_mass);
    let at = instants(body, motion, mass_scale);
    let residual = residual(body, motion, &at, weight);
    let angular_momentum = angular_momentum(&at);
    let contact = contact(m, &at);
    let moments = joint_moments(&at, mass_scale);
    let duration = motion.flight_time() - motion.times[0];
    let holds = grips(&at, duration, mass_scale);
    let ranges = joint_ranges(&at);
    let takeoff = takeoff_speed(body, motion);
    let followed = followed_root_angles(m, motion);
    let keyframes = keyframe_errors(m, motion, &followed);
    let turns = turns(m, &followed);
    let mut verdict = verdict(&residual, &angular_momentum, &takeoff, &contact, &moments, &holds, &ranges, weight);
    skill_verdict(&turns, keyframes.last().expect("a move has keyframes"), &mut verdict);
    let report = PhysicsCheck {
        flight_time: duration,
        body_mass: body.total_mass,
        body_weight: weight,
        samples: CHECK_SAMPLES,
        takeoff,
        residual,
        angular_momentum,
        contact,
        hardest_joint: hardest(&moments).expect("a body has joints").clone(),
        joint_moments: moments,
        grips: holds,
        joint_ranges: ranges,
        keyframes,
        turns,
        verdict,
    };
    ensure_finite("physics check", &report)?;
    Ok(report)
}

/// The anatomical word for driving axis `a` of joint `j` towards its negative (side 0) or positive (side 1) angles.
fn direction_word(j: usize, a: usize, side: usize) -> &'static str {
    use crate::model::segments::seg::*;
    match (j, a) {
        (SHANK_L | SHANK_R, 0) => ["extension", "flexion"][side],
        (FOOT_L | FOOT_R, 0) => ["dorsiflexion", "plantarflexion"][side],
        (_, 0) => ["extension", "flexion"][side],
        (PELVIS | THORAX | HEAD, 1) => ["side bend right", "side bend left"][side],
        (_, 1) => ["adduction", "abduction"][side],
        (PELVIS | THORAX | HEAD, _) => ["turn right", "turn left"][side],
        (FOREARM_L | FOREARM_R, _) => ["supination", "pronation"][side],
        _ => ["external rotation", "internal rotation"][side],
    }
}

fn keyframe_errors(m: &Move, motion: &Motion<f64>, followed: &[[f64; 3]]) -> Vec<KeyframeError> {
    m.keys
        .iter()
        .zip(&motion.times)
        .zip(&m.spec.keyframes)
        .zip(followed)
        .enumerate()
        .map(|(k, (((key, &t), spec), angles))| {
            let joints = motion.joint_states(t);
            let err = |i: usize| rotation_angle_between(&joints[i].q, &key[i]).to_degrees();
            let worst = (1..NSEG).max_by(|&a, &b| err(a).total_cmp(&err(b))).expect("joints exist");
            let design = [spec.root.somersault, spec.root.tilt, spec.root.twist];
            KeyframeError {
                keyframe: k + 1,
                time: t,
                root_degrees: err(0),
                root_misses: std::array::from_fn(|a| angles[a] - design[a]),
                worst_joint: JOINT_NAMES[worst],
                worst_joint_degrees: err(worst),
            }
        })
        .collect()
}

/// The root's [somersault, tilt, twist] (degrees) at each keyframe time of `motion`, followed continuously from the
/// first keyframe's design angles in steps of at most 1 / [`ANGLE_STEPS_PER_SECOND`] s, so whole turns count.
fn followed_root_angles(m: &Move, motion: &Motion<f64>) -> Vec<[f64; 3]> {
    let first = &m.spec.keyframes[0].root;
    let mut angles =
        root_angles(&motion.joint_states(motion.times[0])[0].q, [first.somersault, first.tilt, first.twist]);
    let mut out = vec![angles];
    for w in motion.times.windows(2) {
        let n = ((w[1] - w[0]) * ANGLE_STEPS_PER_SECOND).ceil().max(1.0) as usize;
        for k in 1..=n {
            let t = w[0] + (w[1] - w[0]) * k as f64 / n as f64;
            angles = root_angles(&motion.joint_states(t)[0].q, angles);
        }
        out.push(angles);
    }
    out
}

/// The turns of `motion` from its followed root angles, beside the design's.
fn turns(m: &Move, followed: &[[f64; 3]]) -> Turns {
    let first = &m.spec.keyframes[0].root;
    let last = &m.spec.keyframes[m.spec.keyframes.len() - 1].root;
    let (start, end) = (followed[0], followed[followed.len() - 1]);
    Turns {
        somersault: end[0] - start[0],
        twist: end[2] - start[2],
        design_somersault: last.somersault - first.somersault,
        design_twist: last.twist - first.twist,
    }
}

/// Adds the skill's verdict and its reasons.
fn skill_verdict(turns: &Turns, landing: &KeyframeError, v: &mut Verdict) {
    let mut found = vec![];
    for (what, done, design, tolerance) in [
        ("somersault", turns.somersault, turns.design_somersault, SOMERSAULT_TOLERANCE_DEG),
        ("twist", turns.twist, turns.design_twist, TWIST_TOLERANCE_DEG),
    ] {
        if (done - design).abs() > tolerance {
            found.push(Finding::Turns { what, done, design, tolerance });
        }
    }
    if landing.root_degrees > LANDING_ORIENTATION_TOLERANCE_DEG {
        found.push(Finding::LandingOrientation {
            degrees: landing.root_degrees,
            tolerance: LANDING_ORIENTATION_TOLERANCE_DEG,
        });
    }
    v.skill_kept = found.is_empty();
    v.reasons.extend(found.iter().map(Finding::describe));
    v.findings.extend(found);
}

#[allow(clippy::too_many_arguments)]
fn verdict(
    residual: &Residual,
    momentum: &AngularMomentum,
    takeoff: &TakeoffSpeed,
    contact: &Contact,
    moments: &[JointMoment],
    grips: &[GripHold],
    ranges: &[JointRange],
    weight: f64,
) -> Verdict {
    let mut newton_findings = vec![];
    if residual.wrench_rms_over_weight > RESIDUAL_TOLERANCE {
        newton_findings.push(Finding::Residual {
            rms: residual.wrench_rms,
            over_weight: residual.wrench_rms_over_weight,
            limit: RESIDUAL_TOLERANCE,
            force_peak: residual.force_peak,
            force_over_weight: residual.force_peak / weight,
            moment_peak: residual.moment_peak,
            time: residual.peak_time,
        });
    }
    if momentum.change_percent > 100.0 * MOMENTUM_TOLERANCE {
        newton_findings.push(Finding::Momentum {
            change_percent: momentum.change_percent,
            limit_percent: 100.0 * MOMENTUM_TOLERANCE,
        });
    }
    let mut human_findings = vec![];
    if takeoff.speed > takeoff.limit {
        human_findings.push(Finding::TakeoffSpeed { speed: takeoff.speed, rise: takeoff.rise, limit: takeoff.limit });
    }
    for j in moments.iter().filter(|j| j.ratio > 1.0) {
        human_findings.push(Finding::JointMoment {
            joint: j.joint,
            direction: j.direction,
            moment: j.moment,
            time: j.time,
            ratio: j.ratio,
            limit: j.limit,
        });
    }
    for g in grips.iter().filter(|g| g.ratio > 1.0) {
        human_findings.push(Finding::Grip {
            hand: g.hand,
            force: g.peak_force,
            time: g.time,
            ratio: g.ratio,
            limit: g.limit,
        });
    }
    for r in ranges.iter().filter(|r| r.excess > 0.0) {
        human_findings.push(Finding::JointRange {
            joint: r.joint,
            axis: r.axis,
            least: r.least,
            greatest: r.greatest,
            excess: r.excess,
            range: r.range,
        });
    }
    for (when, surface, clearance) in [
        ("take-off", contact.takeoff_surface, contact.takeoff_clearance),
        ("landing", contact.landing_surface, contact.landing_clearance),
    ] {
        if clearance.abs() > CONTACT_TOLERANCE {
            human_findings.push(Finding::Contact { when, surface, clearance, limit: CONTACT_TOLERANCE });
        }
    }
    let (newton, humanly_possible) = (newton_findings.is_empty(), human_findings.is_empty());
    let findings: Vec<Finding> = newton_findings.into_iter().chain(human_findings).collect();
    Verdict {
        newton,
        humanly_possible,
        skill_kept: true,
        reasons: findings.iter().map(Finding::describe).collect(),
        findings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hardest_joint_is_the_first_nearest_its_strength() {
        let joint = |joint, ratio| JointMoment {
            joint,
            peak: 0.0,
            ratio,
            time: 0.0,
            shares: [ratio, 0.0, 0.0],
            axis: AXES[0],
            direction: "",
            moment: 0.0,
            limit: 1.0,
        };
        let moments = [joint("lumbar", 0.2), joint("neck", 0.7), joint("hip_l", 0.7), joint("knee_l", 0.1)];
        assert_eq!(hardest(&moments).unwrap().joint, "neck");
        assert!(hardest(&[]).is_none());
    }

    #[test]
    fn a_joint_within_strength_on_every_axis_can_be_past_it_in_all() {
        let mut loads = JointLoads { moments: [[0.0; 3]; NSEG], grips: [Vec3::zeros(); 2] };
        // The lumbar joint: 0.9 of its 150 N m flexion and 0.75 of its 80 N m rotation, 1.17 in all.
        let lumbar = crate::model::segments::seg::PELVIS;
        loads.moments[lumbar] = [135.0, 0.0, -60.0];
        let instant = |t| Instant {
            t,
            rotations: [Quat::identity(); NSEG],
            force: Vec3::zeros(),
            moment: Vec3::zeros(),
            wrench: 0.0,
            momentum: Vec3::zeros(),
            lowest: 0.0,
            loads,
        };
        let moments = joint_moments(&[instant(0.0), instant(0.5)], 1.0);
        let j = &moments[lumbar - 1];
        assert!((j.ratio - 0.9f64.hypot(0.75)).abs() < 1e-12 && j.shares[0] < 1.0 && j.shares[2] < 1.0, "{j:?}");
        assert_eq!((j.axis, j.moment, j.limit, j.time), ("flexion", 135.0, 150.0, 0.0));
        assert!(moments.iter().enumerate().all(|(k, m)| k == lumbar - 1 || m.ratio == 0.0));
    }

    #[test]
    fn a_hand_pulling_past_its_grip_makes_a_motion_not_humanly_possible() {
        let residual = Residual {
            wrench_rms: 0.0,
            wrench_rms_over_weight: 0.0,
            force_rms: 0.0,
            force_peak: 0.0,
            moment_rms: 0.0,
            moment_peak: 0.0,
            peak_time: 0.0,
        };
        let momentum =
            AngularMomentum { takeoff: [0.0; 3], landing: [0.0; 3], change_percent: 0.0, max_drift_percent: 0.0 };
        let contact =
            Contact { takeoff_surface: "bed", landing_surface: "bed", takeoff_clearance: 0.0, landing_clearance: 0.0 };
        let hold = |ratio: f64| GripHold {
            hand: "right",
            held_seconds: 0.2,
            peak_force: 400.0 * ratio,
            limit: 400.0,
            ratio,
            time: 0.4,
        };
        let takeoff = TakeoffSpeed { speed: 10.0, vertical_speed: 10.0, rise: 5.1, limit: MAX_HUMAN_TAKEOFF_SPEED };
        let within = verdict(&residual, &momentum, &takeoff, &contact, &[], &[hold(0.9)], &[], 686.0);
        assert!(within.humanly_possible && within.findings.is_empty());
        let past = verdict(&residual, &momentum, &takeoff, &contact, &[], &[hold(1.3)], &[], 686.0);
        assert!(past.newton && !past.humanly_possible);
        assert_eq!(past.reasons, ["right hand on its shin: pulls 520 N at 0.40 s, 1.3 times a firm grip (400 N)"]);
    }
}
