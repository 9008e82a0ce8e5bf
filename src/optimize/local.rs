//! Exact local derivatives by forward-mode dual numbers.
//!
//! The motion at an instant inside keyframe interval k depends only on the four control points of every curve that
//! act on that piece, on the centre-of-mass path, and on the keyframe times within three intervals (through the knots
//! and the instant's own place): at most `MAX_LOCAL` variables. A control point of one joint moves only that joint's
//! curve, so the other 13 curves enter as constants evaluated once in f64; times move every curve. The B-spline
//! window of the piece (4 control points, 8 knots) gives exactly the curve's values there.
//!
//! Uses: [`tangents`] gives how every variable moves the joints' states (the paper model chains them with the
//! reverse-mode gradient of the root wrench, `dynamics::adjoint`), carrying several directions per evaluation in
//! vector duals: a joint's 12 control directions together, the keyframe times together (M7's linearisation: tangents
//! 58 -> 27 ms). [`tangent`] is its one-direction reference. [`dual_sample`] gives the whole motion sample carrying
//! one direction of a scalar dual (keyframe constraints, and the classic model's joint moments).

use num_dual::{Dual64, DualSVec64};

use super::state::{Layout, MotionState};
use crate::curve::knots::{knot, Knots};
use crate::curve::QuatCurve;
use crate::dynamics::{JointState, MotionSample, Workspace};
use crate::math::{c, exp_rv, log_rv_near, Quat, Real, Vec3};
use crate::model::{Body, NSEG};
use crate::motion::trajectory::complete_sample;
use crate::motion::ComPath;
use crate::objective::{quadrature_node, NodeIndex};

/// Most variables one instant depends on: 14 curves x 4 control points x 3, 9 path offsets, 6 keyframe times.
pub const MAX_LOCAL: usize = 14 * 4 * 3 + 9 + 6;
pub type Dual = Dual64;

/// Where to evaluate: a quadrature node, or a keyframe (at its own, moving, time).
#[derive(Clone, Copy, Debug)]
pub enum At {
    Node(NodeIndex),
    Keyframe(usize),
}

/// A local variable: which step variable, and what it moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    /// Keyframe time k (moves every curve and the instant).
    Time(usize),
    /// Component `axis` of control point `control` of `joint`.
    Control { joint: usize, control: usize, axis: usize },
    /// Path offset component (0..9: position, velocity, acceleration).
    Path(usize),
}

/// One instant: its knot span, and the local variables with their indices in the step vector.
pub struct Point {
    pub at: At,
    pub span: usize,
    pub vars: Vec<(usize, Var)>,
    /// The joints' states at the instant in f64 (the constants of directions that do not move them).
    pub base: [JointState<f64>; NSEG],
}

/// The motion at one instant as dual numbers carrying one direction, with the node's time and weight.
pub struct DualSample {
    pub joints: [JointState<Dual>; NSEG],
    pub path: ComPath<Dual>,
    pub time: Dual,
    /// Quadrature weight (1 at keyframes).
    pub weight: Dual,
}

impl DualSample {
    /// The full state, with the root translation (for constraints on it).
    pub fn complete(&self, body: &Body<Dual>, ws: &mut Workspace<Dual>) -> MotionSample<Dual> {
        complete_sample(body, self.joints, &self.path, self.time, ws)
    }
}

/// The local variables of an instant and its f64 joint states.
pub fn point(layout: &Layout, state: &MotionState, at: At, parts: usize) -> Point {
    let n = state.times.len();
    let span = match at {
        At::Node(ix) => ix.interval + 3,
        At::Keyframe(k) => (k + 3).min(n + 1),
    };
    let mut vars = vec![];
    // Keyframe times that reach this piece: through knots u_{span-2} .. u_{span+3} and the instant's interval.
    for k in (span.saturating_sub(5)..=span).filter(|&k| k < n) {
        if let Some(v) = layout.time(k) {
            vars.push((v, Var::Time(k)));
        }
    }
    for joint in 0..NSEG {
        for control in span - 3..=span {
            if let Some(v) = layout.control(joint, control) {
                vars.extend((0..3).map(|axis| (v + axis, Var::Control { joint, control, axis })));
            }
        }
    }
    vars.extend((0..9).map(|k| (layout.path() + k, Var::Path(k))));
    debug_assert!(vars.len() <= MAX_LOCAL);
    let t = match at {
        At::Node(ix) => quadrature_node(&state.times, parts, ix).0,
        At::Keyframe(k) => state.times[k],
    };
    let knots = window_knots(&state.times, span);
    let basis = knots.cumulative(t);
    let base = std::array::from_fn(|j| window_curve(state, j, span, |_| Vec3::zeros()).eval(&basis));
    Point { at, span, vars, base }
}

/// Knots u_{span-3} .. u_{span+4} of the piece.
fn window_knots<T: Real>(times: &[T], span: usize) -> Knots<T> {
    Knots::from_knots((span - 3..=span + 4).map(|m| knot(times, m)).collect())
}

fn to_quat<T: Real>(q: &Quat<f64>) -> Quat<T> {
    Quat::from(q.coords.map(c))
}

/// The four control points of `joint` acting on the piece, each moved by `delta(control index)`, and the
/// increments between them on the branch nearest their current values.
fn window_curve<T: Real>(
    state: &MotionState,
    joint: usize,
    span: usize,
    delta: impl Fn(usize) -> Vec3<T>,
) -> QuatCurve<T> {
    let deltas: Vec<Vec3<T>> = (span - 3..=span).map(delta).collect();
    let controls = (0..4).map(|w| to_quat::<T>(&state.controls[joint][span - 3 + w]) * exp_rv(&deltas[w])).collect();
    let increments: Vec<Vec3<T>> = (1..4)
        .map(|w| {
            let r0 = state.increments[joint][span - 3 + w - 1];
            let moved = exp_rv(&-deltas[w - 1]) * exp_rv(&r0.map(c)) * exp_rv(&deltas[w]);
            log_rv_near(&moved, &r0)
        })
        .collect();
    QuatCurve::from_parts(controls, &increments)
}

/// How one direction moves the inputs of the root wrench: each joint's state (rotation as a body-frame
/// perturbation, rate, acceleration) for the joints it moves, the path's acceleration, and the node's weight.
pub struct Tangent {
    pub joints: Vec<(usize, [Vec3<f64>; 3])>,
    pub path_acceleration: Vec3<f64>,
    pub weight: f64,
}

/// The tangent of direction `var` at the point, from one dual evaluation of only the curves it moves.
pub fn tangent(state: &MotionState, p: &Point, var: Var, parts: usize) -> Tangent {
    let ds = dual_sample(state, p, var, parts);
    let moved: Vec<usize> = match var {
        Var::Time(_) => (0..NSEG).collect(),
        Var::Control { joint, .. } => vec![joint],
        Var::Path(_) => vec![],
    };
    let joints = moved
        .into_iter()
        .map(|j| {
            let q = &ds.joints[j].q;
            let (re, eps) = (Quat::from(q.coords.map(|x| x.re)), Quat::from(q.coords.map(|x| x.eps)));
            let rotation = (re.conjugate() * eps).imag() * 2.0;
            (j, [rotation, ds.joints[j].omega.map(|x| x.eps), ds.joints[j].omega_dot.map(|x| x.eps)])
        })
        .collect();
    Tangent { joints, path_acceleration: ds.path.acceleration.map(|x| x.eps), weight: ds.weight.eps }
}

/// Directions carried together by [`tangents`]: one joint's window (4 control points x 3 axes), or the keyframe
/// times that reach an instant (at most 6).
const WINDOW_DIRECTIONS: usize = 12;
const TIME_DIRECTIONS: usize = 6;

/// The instant's time and quadrature weight (1 at keyframes) as functions of the keyframe times.
fn instant<T: Real>(times: &[T], at: At, parts: usize) -> (T, T) {
    match at {
        At::Node(ix) => quadrature_node(times, parts, ix),
        At::Keyframe(k) => (times[k], T::one()),
    }
}

/// Derivative part `d` of a vector dual (none stored: a constant).
pub(crate) fn eps_of<const N: usize>(x: &DualSVec64<N>, d: usize) -> f64 {
    x.eps.0.as_ref().map_or(0.0, |m| m[d])
}

/// Direction `d` of a joint state carried by vector duals, as a [`Tangent`]'s joint entry.
fn joint_direction<const N: usize>(js: &JointState<DualSVec64<N>>, d: usize) -> [Vec3<f64>; 3] {
    let eps = |x: &DualSVec64<N>| eps_of(x, d);
    let (re, dq) = (Quat::from(js.q.coords.map(|x| x.re)), Quat::from(js.q.coords.map(|x| eps(&x))));
    [(re.conjugate() * dq).imag() * 2.0, js.omega.map(|x| eps(&x)), js.omega_dot.map(|x| eps(&x))]
}

/// The tangents of all the point's variables, in `p.vars` order: equal to [`tangent`] of each, computed with one
/// evaluation per joint for its 12 control directions and one of all curves for the keyframe times (vector duals).
pub fn tangents(state: &MotionState, p: &Point, parts: usize) -> Vec<Tangent> {
    let span = p.span;
    // Keyframe times: each seeded as its own direction.
    let time_dirs: Vec<usize> =
        p.vars.iter().filter_map(|&(_, v)| if let Var::Time(k) = v { Some(k) } else { None }).collect();
    assert!(time_dirs.len() <= TIME_DIRECTIONS, "an instant depends on at most {TIME_DIRECTIONS} keyframe times");
    let seeded: Vec<DualSVec64<TIME_DIRECTIONS>> = state
        .times
        .iter()
        .enumerate()
        .map(|(k, &t)| {
            let x = DualSVec64::<TIME_DIRECTIONS>::from_re(t);
            time_dirs.iter().position(|&tk| tk == k).map_or(x, |d| x.derivative(d))
        })
        .collect();
    let (time, weight) = instant(&seeded, p.at, parts);
    let basis = window_knots(&seeded, span).cumulative(time);
    let by_time: Vec<JointState<DualSVec64<TIME_DIRECTIONS>>> =
        (0..NSEG).map(|j| window_curve(state, j, span, |_| Vec3::zeros()).eval(&basis)).collect();
    // Control points: the instant and the knots are constants; each joint's window carries its 12 directions.
    let constant: Vec<DualSVec64<WINDOW_DIRECTIONS>> = state.times.iter().map(|&t| DualSVec64::from_re(t)).collect();
    let (time, _) = instant(&constant, p.at, parts);
    let basis = window_knots(&constant, span).cumulative(time);
    let mut by_control: [Option<JointState<DualSVec64<WINDOW_DIRECTIONS>>>; NSEG] = [None; NSEG];
    p.vars
        .iter()
        .map(|&(_, var)| match var {
            Var::Time(k) => {
                let d = time_dirs.iter().position(|&tk| tk == k).expect("seeded above");
                Tangent {
                    joints: (0..NSEG).map(|j| (j, joint_direction(&by_time[j], d))).collect(),
                    path_acceleration: Vec3::zeros(),
                    weight: eps_of(&weight, d),
                }
            }
            Var::Control { joint, control, axis } => {
                let js = by_control[joint].get_or_insert_with(|| {
                    window_curve(state, joint, span, |i| {
                        Vec3::from_fn(|a, _| DualSVec64::from_re(0.0).derivative(3 * (i + 3 - span) + a))
                    })
                    .eval(&basis)
                });
                Tangent {
                    joints: vec![(joint, joint_direction(js, 3 * (control + 3 - span) + axis))],
                    path_acceleration: Vec3::zeros(),
                    weight: 0.0,
                }
            }
            // The root wrench sees the path only through its acceleration.
            Var::Path(k) => Tangent {
                joints: vec![],
                path_acceleration: Vec3::from_fn(|i, _| if k == 6 + i { 1.0 } else { 0.0 }),
                weight: 0.0,
            },
        })
        .collect()
}

fn constant_state(s: &JointState<f64>) -> JointState<Dual> {
    JointState { q: to_quat(&s.q), omega: s.omega.map(Dual::from), omega_dot: s.omega_dot.map(Dual::from) }
}

/// The motion at the point with direction `var` seeded (derivatives at the current state, where the step is 0).
pub fn dual_sample(state: &MotionState, p: &Point, var: Var, parts: usize) -> DualSample {
    let seeded = |x: f64, on: bool| if on { Dual::new(x, 1.0) } else { Dual::from(x) };
    let times: Vec<Dual> = state.times.iter().enumerate().map(|(k, &t)| seeded(t, var == Var::Time(k))).collect();
    let (time, weight) = instant(&times, p.at, parts);
    let knots = window_knots(&times, p.span);
    let basis = knots.cumulative(time);
    let joints = std::array::from_fn(|j| match var {
        Var::Time(_) => window_curve(state, j, p.span, |_| Vec3::zeros()).eval(&basis),
        Var::Control { joint, control, axis } if joint == j => window_curve(state, j, p.span, |i| {
            let mut d = Vec3::zeros();
            if i == control {
                d[axis] = Dual::new(0.0, 1.0);
            }
            d
        })
        .eval(&basis),
        _ => constant_state(&p.base[j]),
    });
    let path_var = |k: usize, x: f64| seeded(x, var == Var::Path(k));
    let path = ComPath {
        s0: Vec3::from_fn(|i, _| path_var(i, state.path.s0[i])),
        v0: Vec3::from_fn(|i, _| path_var(3 + i, state.path.v0[i])),
        acceleration: Vec3::from_fn(|i, _| path_var(6 + i, state.path.acceleration[i])),
    };
    DualSample { joints, path, time, weight }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ParameterSet;
    use crate::motion::{library_move, Motion};
    use crate::objective::node_indices;

    /// The batched tangents equal the one-direction-at-a-time ones, for every kind of variable, at nodes of every
    /// interval of a move with many keyframes and at its keyframes.
    #[test]
    fn batched_tangents_equal_single_ones() {
        let body = Body::new(&ParameterSet::default()).unwrap();
        let m = library_move("M7").unwrap();
        let state = MotionState::from_motion(&Motion::interpolate(&m, &body).unwrap());
        let layout = Layout { keyframes: m.keyframe_count(), free_times: true };
        let parts = 2;
        let mut ats: Vec<At> = node_indices(state.times.len(), parts).step_by(3).map(At::Node).collect();
        ats.extend((0..state.times.len()).map(At::Keyframe));
        let close = |a: &Vec3<f64>, b: &Vec3<f64>| (a - b).norm() <= 1e-10 * (1.0 + b.norm());
        for at in ats {
            let p = point(&layout, &state, at, parts);
            for (&(_, var), batched) in p.vars.iter().zip(tangents(&state, &p, parts)) {
                let single = tangent(&state, &p, var, parts);
                assert!((batched.weight - single.weight).abs() <= 1e-12, "{var:?} weight");
                assert!(close(&batched.path_acceleration, &single.path_acceleration), "{var:?} path");
                assert_eq!(batched.joints.len(), single.joints.len(), "{var:?} joints moved");
                for ((jb, b), (js, s)) in batched.joints.iter().zip(&single.joints) {
                    assert_eq!(jb, js);
                    assert!((0..3).all(|k| close(&b[k], &s[k])), "{var:?} at {at:?}: joint {jb} {b:?} vs {s:?}");
                }
            }
        }
    }
}
