//! Force analysis: a joint's force and moment over a motion, and the comparison of two bodies doing the same move
//! (the paper's section 6.1).

use serde::Serialize;

use crate::dynamics::{rnea, Workspace};
use crate::model::capacity::mass_scale;
use crate::model::{joint_index, segment_index, Body, JOINT_NAMES, SEGMENT_NAMES};
use crate::motion::grip::{joint_loads, shared_wrenches};
use crate::motion::Motion;

/// A segment by its name or by the name of the joint that moves it (e.g. "thigh_r" or "hip_r"), not the root.
pub fn joint_by_name(name: &str) -> Result<usize, String> {
    segment_index(name).or_else(|| joint_index(name)).filter(|&i| i != 0).ok_or_else(|| {
        format!(
            "unknown joint '{name}'; expected a segment ({}) or a joint ({})",
            SEGMENT_NAMES[1..].join(", "),
            JOINT_NAMES[1..].join(", ")
        )
    })
}

/// |force| (N) and |moment| (N m) transmitted to segment `joint` from its parent at `samples` evenly spaced times,
/// the hands' grip shared where they hold the shins (as the physics check judges the joints).
pub fn joint_load(body: &Body, motion: &Motion<f64>, joint: usize, samples: usize) -> Vec<(f64, f64, f64)> {
    let mut ws = Workspace::default();
    let (t0, t1) = (motion.times[0], motion.flight_time());
    (0..samples)
        .map(|k| {
            let t = t0 + (t1 - t0) * k as f64 / (samples - 1) as f64;
            let s = motion.sample(body, t, &mut ws);
            rnea(body, &s, &mut ws);
            let w = shared_wrenches(body, &ws, &joint_loads(body, &ws, mass_scale(body.total_mass)))[joint];
            (t, w.force.norm(), w.moment.norm())
        })
        .collect()
}

#[derive(Clone, Debug, Serialize)]
pub struct LoadSample {
    pub t: f64,
    pub force_a: f64,
    pub moment_a: f64,
    pub force_b: f64,
    pub moment_b: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct LoadSummary {
    pub mean_force_a: f64,
    pub peak_force_a: f64,
    pub mean_moment_a: f64,
    pub peak_moment_a: f64,
    pub mean_force_b: f64,
    pub peak_force_b: f64,
    pub mean_moment_b: f64,
    pub peak_moment_b: f64,
    /// B / A of the means.
    pub ratio_mean_force: f64,
    pub ratio_mean_moment: f64,
}

/// Side-by-side loads of one joint for two bodies (sampled at the same times).
pub fn compare_loads(a: &[(f64, f64, f64)], b: &[(f64, f64, f64)]) -> (Vec<LoadSample>, LoadSummary) {
    let samples: Vec<LoadSample> = a
        .iter()
        .zip(b)
        .map(|(x, y)| LoadSample { t: x.0, force_a: x.1, moment_a: x.2, force_b: y.1, moment_b: y.2 })
        .collect();
    let mean = |f: fn(&LoadSample) -> f64| samples.iter().map(f).sum::<f64>() / samples.len() as f64;
    let peak = |f: fn(&LoadSample) -> f64| samples.iter().map(f).fold(0.0, f64::max);
    let summary = LoadSummary {
        mean_force_a: mean(|s| s.force_a),
        peak_force_a: peak(|s| s.force_a),
        mean_moment_a: mean(|s| s.moment_a),
        peak_moment_a: peak(|s| s.moment_a),
        mean_force_b: mean(|s| s.force_b),
        peak_force_b: peak(|s| s.force_b),
        mean_moment_b: mean(|s| s.moment_b),
        peak_moment_b: peak(|s| s.moment_b),
        ratio_mean_force: mean(|s| s.force_b) / mean(|s| s.force_a),
        ratio_mean_moment: mean(|s| s.moment_b) / mean(|s| s.moment_a),
    };
    (samples, summary)
}
