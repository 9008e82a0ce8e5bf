//! What the page's renderer draws, computed here so the browser repeats none of the kinematics: every segment's
//! world pose per sample, the centre-of-mass path, the design's keyframe poses (ghosts), and a solid per segment
//! sized from the body model. Single precision: it is for drawing only.

use serde::Serialize;

use crate::capture::Capture;
use crate::dynamics::kinematics::centre_of_mass;
use crate::dynamics::{forward_pass, rnea, Gravity, JointState, Kinematics, MotionSample, Workspace};
use crate::math::Quat;
use crate::math::Vec3;
use crate::model::capacity::mass_scale;
use crate::model::{Body, NSEG, PARENT};
use crate::motion::angles::{joint_angles, root_angles};
use crate::motion::contact::{surfaces, PLATFORM_TOP};
use crate::motion::grip::{joint_loads, shared_wrenches};
use crate::motion::trajectory::complete_sample;
use crate::motion::{ComPath, Motion, Move};

pub use salto_layout::{POSE_FLOATS, SHAPE_FLOATS};

/// Floats per joint load in the view data: force, then moment.
pub const LOAD_FLOATS: usize = 6;

#[derive(Clone, Debug, Serialize)]
pub struct ViewData {
    /// Sample times (s), evenly spaced from take-off to landing.
    pub times: Vec<f64>,
    /// samples x segments x [`POSE_FLOATS`].
    pub poses: Vec<f32>,
    /// samples x 3: the body's centre of mass (world).
    pub com: Vec<f32>,
    /// samples x 3: the root's [somersault, tilt, twist] (degrees), followed continuously from the first sample, so
    /// the difference from the first sample counts the turns done so far.
    pub root_angles: Vec<f32>,
    /// samples x segments x 3: each joint's [flexion, abduction, rotation] (degrees, the move format's angles,
    /// followed continuously); the root's entry repeats its root angles.
    pub joint_angles: Vec<f32>,
    /// samples x segments x [`LOAD_FLOATS`], force (N) then moment (N m): each joint's wrench from parent to
    /// child with the hands' grip shared where they hold the shins, as the physics check judges it (the
    /// trajectory export's `joint_wrenches`); the root's entry is its residual wrench (the export's `root_wrench`,
    /// zero where Newton's laws hold). Empty for a capture: its frames carry no dynamics.
    pub loads: Vec<f32>,
    /// segments x [`SHAPE_FLOATS`].
    pub shapes: Vec<f32>,
    pub keyframe_times: Vec<f64>,
    /// keyframes x segments x [`POSE_FLOATS`]: the design's keyframes as written (joints and root orientation),
    /// each with its centre of mass where the motion's is at that keyframe's time, so that what the motion changes
    /// (an orientation missed, a pose steered) shows as the athlete passes its ghost.
    pub keyframe_poses: Vec<f32>,
    /// The surroundings to draw: "dive" where the take-off leaves the platform, else "trampoline".
    pub scene: &'static str,
}

/// The surroundings of a flight whose centre of mass takes off at `height` (m), by the contact's rule.
fn scene(height: f64) -> &'static str {
    if surfaces(height).0.level == PLATFORM_TOP {
        "dive"
    } else {
        "trampoline"
    }
}

fn shapes(body: &Body) -> Vec<f32> {
    let mut out = Vec::with_capacity(NSEG * SHAPE_FLOATS);
    for (i, axes) in body.solids.iter().enumerate() {
        out.extend(body.com[i].iter().chain(axes.iter()).map(|&v| v as f32));
    }
    out
}

/// Appends the segment poses of one sample.
fn push_poses(body: &Body, s: &MotionSample<f64>, k: &mut Kinematics<f64>, out: &mut Vec<f32>) {
    forward_pass(body, s, Gravity::Excluded, k);
    write_poses(s, k, out);
}

/// Appends the segment poses of one sample whose forward pass `k` holds (gravity moves no position).
fn write_poses(s: &MotionSample<f64>, k: &Kinematics<f64>, out: &mut Vec<f32>) {
    let mut q_world = [s.joints[0].q; NSEG];
    for i in 1..NSEG {
        q_world[i] = q_world[PARENT[i].expect("non-root segments have parents")] * s.joints[i].q;
    }
    for i in 0..NSEG {
        let q = q_world[i].normalize();
        let p = &k.pos_world[i];
        out.extend([p.x, p.y, p.z, q.w, q.i, q.j, q.k].map(|v| v as f32));
    }
}

/// Appends the root's residual wrench and every joint's wrench of one sample; its forward pass stays in `ws.kin`.
fn push_loads(body: &Body, s: &MotionSample<f64>, ws: &mut Workspace<f64>, out: &mut Vec<f32>) {
    let root = rnea(body, s, ws);
    out.extend(root.to_array().map(|v| v as f32));
    let shared = shared_wrenches(body, ws, &joint_loads(body, ws, mass_scale(body.total_mass)));
    for w in &shared[1..] {
        out.extend(w.to_array().map(|v| v as f32));
    }
}

/// Appends the root's angles of one sample, followed from `near` (the previous sample's), and returns them.
fn push_root_angles(q: &Quat<f64>, near: [f64; 3], out: &mut Vec<f32>) -> [f64; 3] {
    let angles = root_angles(q, near);
    out.extend(angles.map(|v| v as f32));
    angles
}

/// Appends every joint's angles of one sample (the root's from `root`), each followed from `near`.
fn push_joint_angles(qs: &[Quat<f64>; NSEG], root: [f64; 3], near: &mut [[f64; 3]; NSEG], out: &mut Vec<f32>) {
    near[0] = root;
    for i in 1..NSEG {
        near[i] = joint_angles(i, &qs[i], near[i]);
    }
    out.extend(near.iter().flatten().map(|&v| v as f32));
}

/// The design's keyframe poses (move `m`'s keyframes as written), each placed with its centre of mass where
/// `motion`'s is at the motion's time of that keyframe.
fn design_ghosts(body: &Body, m: &Move, motion: &Motion<f64>, ws: &mut Workspace<f64>) -> Vec<f32> {
    let mut k = Kinematics::default();
    let mut out = Vec::with_capacity(m.keys.len() * NSEG * POSE_FLOATS);
    for (keys, &t) in m.keys.iter().zip(&motion.times) {
        let flown = motion.sample(body, t, ws);
        forward_pass(body, &flown, Gravity::Excluded, &mut k);
        let here = ComPath { s0: centre_of_mass(body, &k)[0], v0: Vec3::zeros(), acceleration: Vec3::zeros() };
        let joints = keys.map(|q| JointState { q, omega: Vec3::zeros(), omega_dot: Vec3::zeros() });
        push_poses(body, &complete_sample(body, joints, &here, t, ws), &mut k, &mut out);
    }
    out
}

/// The view of `motion`, a motion of move `m` (its design), sampled at `samples` (>= 2) evenly spaced times.
pub fn view_data(body: &Body, m: &Move, motion: &Motion<f64>, samples: usize) -> ViewData {
    let samples = samples.max(2);
    let (t0, t1) = (motion.times[0], motion.flight_time());
    let times: Vec<f64> = (0..samples).map(|k| t0 + (t1 - t0) * k as f64 / (samples - 1) as f64).collect();
    let mut ws = Workspace::default();
    let mut poses = Vec::with_capacity(samples * NSEG * POSE_FLOATS);
    let mut com = Vec::with_capacity(samples * 3);
    let mut angles = Vec::with_capacity(samples * 3);
    let mut joint_angle_values = Vec::with_capacity(samples * NSEG * 3);
    let mut loads = Vec::with_capacity(samples * NSEG * LOAD_FLOATS);
    let (mut near, mut near_joints) = ([0.0; 3], [[0.0; 3]; NSEG]);
    for &t in &times {
        let s = motion.sample(body, t, &mut ws);
        // One forward pass a sample: inverse dynamics' gives the poses and the centre of mass too.
        push_loads(body, &s, &mut ws, &mut loads);
        write_poses(&s, &ws.kin, &mut poses);
        let c = centre_of_mass(body, &ws.kin)[0];
        com.extend([c.x, c.y, c.z].map(|v| v as f32));
        near = push_root_angles(&s.joints[0].q, near, &mut angles);
        push_joint_angles(&s.joints.map(|j| j.q), near, &mut near_joints, &mut joint_angle_values);
    }
    let keyframe_poses = design_ghosts(body, m, motion, &mut ws);
    ViewData {
        times,
        poses,
        com,
        root_angles: angles,
        joint_angles: joint_angle_values,
        loads,
        shapes: shapes(body),
        keyframe_times: motion.times.clone(),
        keyframe_poses,
        scene: scene(motion.com_path.s0.y),
    }
}

/// The view of a capture on our body: its frames (thinned evenly to at most `max_frames`, both ends kept), with the
/// chosen keyframe frames as ghosts. Times count from the first keyframe.
pub fn capture_view(body: &Body, c: &Capture, keyframes: &[usize], max_frames: usize) -> ViewData {
    let n = c.frame_count();
    let first = keyframes.first().copied().unwrap_or(0).min(n - 1);
    let last = keyframes.last().copied().unwrap_or(n - 1).min(n - 1);
    let span = last - first;
    let count = (span + 1).min(max_frames.max(2));
    let frames: Vec<usize> = (0..count).map(|k| first + (k * span + (count - 1) / 2) / (count - 1).max(1)).collect();
    let mut k = Kinematics::default();
    let time = |f: usize| (f - first) as f64 * c.frame_time;
    let pose = |f: usize| {
        let mut s = MotionSample::rest();
        s.root_position = c.root_position[f];
        for i in 0..NSEG {
            s.joints[i].q = c.poses[f][i];
        }
        s
    };
    let mut poses = Vec::with_capacity(frames.len() * NSEG * POSE_FLOATS);
    let mut com = Vec::with_capacity(frames.len() * 3);
    let mut angles = Vec::with_capacity(frames.len() * 3);
    let mut joint_angle_values = Vec::with_capacity(frames.len() * NSEG * 3);
    let (mut near, mut near_joints) = ([0.0; 3], [[0.0; 3]; NSEG]);
    for &f in &frames {
        push_poses(body, &pose(f), &mut k, &mut poses);
        com.extend([c.com[f].x, c.com[f].y, c.com[f].z].map(|v| v as f32));
        near = push_root_angles(&c.poses[f][0], near, &mut angles);
        push_joint_angles(&c.poses[f], near, &mut near_joints, &mut joint_angle_values);
    }
    let shown: Vec<usize> = keyframes.iter().copied().filter(|&f| f >= first && f < n).collect();
    let mut keyframe_poses = Vec::with_capacity(shown.len() * NSEG * POSE_FLOATS);
    for &f in &shown {
        push_poses(body, &pose(f), &mut k, &mut keyframe_poses);
    }
    ViewData {
        times: frames.iter().map(|&f| time(f)).collect(),
        poses,
        com,
        root_angles: angles,
        joint_angles: joint_angle_values,
        loads: Vec::new(),
        shapes: shapes(body),
        keyframe_times: shown.iter().map(|&f| time(f)).collect(),
        keyframe_poses,
        scene: scene(c.com[first].y),
    }
}
