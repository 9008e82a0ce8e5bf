//! The "salto-trajectory/1" export: the body and the sampled motion with its wrenches (docs/export-format.md).

use serde::{Deserialize, Serialize};

use crate::dynamics::{rnea, Workspace};
use crate::math::{quat_to_array, vec_to_array};
use crate::model::capacity::mass_scale;
use crate::model::{Body, NSEG, PARENT, SEGMENT_NAMES};
use crate::motion::grip::{grip_contacts, joint_loads, shared_wrenches};
use crate::motion::Motion;

pub const TRAJECTORY_FORMAT: &str = "salto-trajectory/1";

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SegmentExport {
    pub name: String,
    pub parent: Option<String>,
    pub mass: f64,
    pub com: [f64; 3],
    /// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of mass, segment axes.
    pub inertia: [f64; 6],
    pub joint_offset: [f64; 3],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct JointExport {
    pub q: [f64; 4],
    pub omega: [f64; 3],
    pub omega_dot: [f64; 3],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SampleExport {
    pub t: f64,
    pub root_position: [f64; 3],
    pub root_velocity: [f64; 3],
    pub root_acceleration: [f64; 3],
    pub joints: Vec<JointExport>,
    pub root_wrench: [f64; 6],
    /// Each joint's wrench from its parent, the hands' grip shared where they hold the shins (as the check judges).
    pub joint_wrenches: Vec<[f64; 6]>,
    /// Each hand's grip on its shin (left, right): the point it acts at (world, m) and the force the hand exerts on
    /// the shin (world, N); zeros where it does not hold it.
    pub hand_grips: Vec<[f64; 6]>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TrajectoryExport {
    pub format: String,
    #[serde(rename = "move")]
    pub move_id: String,
    pub gravity: [f64; 3],
    pub segments: Vec<SegmentExport>,
    pub samples: Vec<SampleExport>,
}

/// Samples the motion at `samples` (>= 2) evenly spaced times from take-off to landing, both included.
pub fn export_trajectory(move_id: &str, body: &Body<f64>, motion: &Motion<f64>, samples: usize) -> TrajectoryExport {
    let segments = (0..NSEG)
        .map(|i| {
            let m = &body.inertia_com[i];
            SegmentExport {
                name: SEGMENT_NAMES[i].to_owned(),
                parent: PARENT[i].map(|p| SEGMENT_NAMES[p].to_owned()),
                mass: body.mass[i],
                com: vec_to_array(&body.com[i]),
                inertia: [m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]],
                joint_offset: vec_to_array(&body.joint_offset[i]),
            }
        })
        .collect();
    let (t0, t1) = (motion.times[0], motion.flight_time());
    let mut ws = Workspace::default();
    let samples = (0..samples)
        .map(|k| {
            let t = t0 + (t1 - t0) * k as f64 / (samples - 1) as f64;
            let s = motion.sample(body, t, &mut ws);
            let root = rnea(body, &s, &mut ws);
            let loads = joint_loads(body, &ws, mass_scale(body.total_mass));
            let shared = shared_wrenches(body, &ws, &loads);
            let mut joint_wrenches = vec![[0.0; 6]; NSEG];
            for (i, w) in joint_wrenches.iter_mut().enumerate().skip(1) {
                *w = shared[i].to_array();
            }
            let hand_grips = grip_contacts(body, &ws, &loads)
                .map(|c| c.map_or([0.0; 6], |(p, f)| [p.x, p.y, p.z, f.x, f.y, f.z]))
                .to_vec();
            SampleExport {
                t,
                root_position: vec_to_array(&s.root_position),
                root_velocity: vec_to_array(&s.root_velocity),
                root_acceleration: vec_to_array(&s.root_acceleration),
                joints: s
                    .joints
                    .iter()
                    .map(|j| JointExport {
                        q: quat_to_array(&j.q),
                        omega: vec_to_array(&j.omega),
                        omega_dot: vec_to_array(&j.omega_dot),
                    })
                    .collect(),
                root_wrench: root.to_array(),
                joint_wrenches,
                hand_grips,
            }
        })
        .collect();
    TrajectoryExport {
        format: TRAJECTORY_FORMAT.to_owned(),
        move_id: move_id.to_owned(),
        gravity: vec_to_array(&body.gravity),
        segments,
        samples,
    }
}
