//! The paper's objective (eq. 1): the time integral of the squared root wrench, and the mean root wrench.
//!
//! Quadrature: composite Gauss-Legendre. Each keyframe interval is split into `SUBINTERVALS` equal parts with a
//! `GAUSS_POINTS`-point rule on each. The wrench is smooth inside a keyframe interval but only continuous across
//! keyframes (the curves are C2, the wrench depends on second derivatives), so the pieces follow the keyframes;
//! the nodes move with the keyframe times, keeping the integral a smooth function of them.

use crate::dynamics::root_wrench;
use crate::dynamics::{Workspace, Wrench};
use crate::math::{c, Real};
use crate::model::Body;
use crate::motion::Motion;

/// Equal parts per keyframe interval.
pub const SUBINTERVALS: usize = 6;
/// Points of the Gauss-Legendre rule on each part.
pub const GAUSS_POINTS: usize = 3;

/// 3-point Gauss-Legendre nodes and weights on [-1, 1] (exact for polynomials of degree 5).
const GL_NODES: [f64; GAUSS_POINTS] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
const GL_WEIGHTS: [f64; GAUSS_POINTS] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];

/// Where a quadrature node sits: keyframe interval, part of it, and Gauss point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NodeIndex {
    pub interval: usize,
    pub part: usize,
    pub point: usize,
}

/// Time and weight of one node: a smooth function of the two keyframe times around it.
pub fn quadrature_node<T: Real>(times: &[T], parts: usize, n: NodeIndex) -> (T, T) {
    let (a, b) = (times[n.interval], times[n.interval + 1]);
    let h = (b - a) / c(parts as f64);
    let mid = a + h * c(n.part as f64 + 0.5);
    (mid + h * c(0.5 * GL_NODES[n.point]), h * c(0.5 * GL_WEIGHTS[n.point]))
}

/// All nodes for `keyframes` keyframes with `parts` parts per interval, in time order.
pub fn node_indices(keyframes: usize, parts: usize) -> impl Iterator<Item = NodeIndex> {
    (0..keyframes - 1).flat_map(move |interval| {
        (0..parts).flat_map(move |part| (0..GAUSS_POINTS).map(move |point| NodeIndex { interval, part, point }))
    })
}

/// Quadrature nodes (time, weight) over the flight for keyframe times `times`, with `parts` parts per interval.
pub fn quadrature_nodes_with<T: Real>(times: &[T], parts: usize) -> Vec<(T, T)> {
    node_indices(times.len(), parts).map(|n| quadrature_node(times, parts, n)).collect()
}

/// The nodes of the stated rule.
pub fn quadrature_nodes<T: Real>(times: &[T]) -> Vec<(T, T)> {
    quadrature_nodes_with(times, SUBINTERVALS)
}

/// The objective and the time averages of the root wrench's norms. The norms have kinks where the wrench changes
/// sign, so the same rule gives their averages to about 1e-3 relative (the objective to better than 1e-6).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// integral of |F|^2 dt over the flight (6-D wrench: N^2 s + (N m)^2 s, as the paper).
    pub objective: f64,
    /// (1/T) integral |F| dt of the 6-D wrench.
    pub mean_root_wrench: f64,
    /// (1/T) integral of the force's norm (N).
    pub mean_root_force: f64,
    /// (1/T) integral of the moment's norm (N m).
    pub mean_root_moment: f64,
}

/// Root wrench at time t of the motion.
pub fn root_wrench_at<T: Real>(body: &Body<T>, motion: &Motion<T>, t: T, ws: &mut Workspace<T>) -> Wrench<T> {
    root_wrench(body, motion.joint_states(t), motion.com_path.acceleration, ws)
}

/// Evaluates the objective with `parts` parts per keyframe interval.
pub fn evaluate_with(body: &Body<f64>, motion: &Motion<f64>, parts: usize) -> Evaluation {
    let mut ws = Workspace::default();
    let mut e = Evaluation { objective: 0.0, mean_root_wrench: 0.0, mean_root_force: 0.0, mean_root_moment: 0.0 };
    for (t, w) in quadrature_nodes_with(&motion.times, parts) {
        let f = root_wrench_at(body, motion, t, &mut ws);
        let sq = f.norm_squared();
        e.objective += w * sq;
        e.mean_root_wrench += w * sq.sqrt();
        e.mean_root_force += w * f.force.norm();
        e.mean_root_moment += w * f.moment.norm();
    }
    let duration = motion.flight_time() - motion.times[0];
    e.mean_root_wrench /= duration;
    e.mean_root_force /= duration;
    e.mean_root_moment /= duration;
    e
}

/// Evaluates the objective with the stated quadrature.
pub fn evaluate(body: &Body<f64>, motion: &Motion<f64>) -> Evaluation {
    evaluate_with(body, motion, SUBINTERVALS)
}
