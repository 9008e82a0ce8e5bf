//! Exact local derivatives by forward-mode dual numbers.
//!
//! The motion at an instant inside keyframe interval k depends only on the four control points of every curve that
//! act on that piece, on the centre-of-mass path, and on the keyframe times within three intervals (through the knots
//! and the instant's own place). Those at most `LOCAL` variables are seeded as dual directions; everything else
//! enters as a constant. The B-spline window of that piece (4 control points, 8 knots) gives exactly the curve's
//! values there, so each evaluation touches only what it depends on.

use num_dual::{Derivative, DualSVec64};

use super::state::{Layout, MotionState};
use crate::curve::knots::{knot, Knots};
use crate::curve::QuatCurve;
use crate::dynamics::{MotionSample, Workspace};
use crate::math::{exp_rv, log_rv_near, Quat, Vec3};
use crate::model::{Body, NSEG};
use crate::motion::trajectory::sample_motion;
use crate::motion::ComPath;
use crate::objective::{quadrature_node, NodeIndex};

/// Dual directions per pass. An instant depends on up to `MAX_LOCAL` variables (14 curves x 4 control points x 3,
/// 9 path offsets, 6 keyframe times); they are covered in chunks of `LOCAL`, since narrow dual numbers are much
/// faster per direction than wide ones (less data moved per operation).
pub const LOCAL: usize = 32;
pub const MAX_LOCAL: usize = 14 * 4 * 3 + 9 + 6;
pub type Dual = DualSVec64<LOCAL>;

/// Where to evaluate: a quadrature node, or a keyframe (at its own, moving, time).
#[derive(Clone, Copy, Debug)]
pub enum At {
    Node(NodeIndex),
    Keyframe(usize),
}

/// The motion at one instant with its derivatives, and which step variable each dual direction stands for.
pub struct LocalSample {
    pub sample: MotionSample<Dual>,
    pub time: Dual,
    /// Quadrature weight (1 at keyframes).
    pub weight: Dual,
    pub vars: Vec<usize>,
}

/// Appends the derivatives a dual number of chunk `chunk` carries, as (step variable, value) pairs.
pub fn push_gradient(x: &Dual, vars: &[usize], chunk: usize, out: &mut Vec<(usize, f64)>) {
    if let Some(e) = &x.eps.0 {
        for (slot, &v) in vars.iter().enumerate().skip(chunk * LOCAL).take(LOCAL) {
            let d = e[slot % LOCAL];
            if d != 0.0 {
                out.push((v, d));
            }
        }
    }
}

/// Number of chunks for `vars` local variables.
pub fn chunks(vars: usize) -> usize {
    vars.div_ceil(LOCAL)
}

/// Numbers the local variables in the order they are met, and seeds those of the current chunk.
struct Seeder {
    vars: Vec<usize>,
    chunk: usize,
}

impl Seeder {
    fn seed(&mut self, var: usize, value: f64) -> Dual {
        let slot = self.vars.len();
        assert!(slot < MAX_LOCAL, "more local variables than the model has");
        self.vars.push(var);
        if slot / LOCAL != self.chunk {
            return Dual::from(value);
        }
        let mut e = nalgebra::SVector::<f64, LOCAL>::zeros();
        e[slot % LOCAL] = 1.0;
        Dual::new(value, Derivative::some(e))
    }

    fn seed3(&mut self, first: Option<usize>, value: Vec3<f64>) -> Vec3<Dual> {
        match first {
            Some(v) => Vec3::new(self.seed(v, value.x), self.seed(v + 1, value.y), self.seed(v + 2, value.z)),
            None => value.map(Dual::from),
        }
    }
}

fn dual_quat(q: &Quat<f64>) -> Quat<Dual> {
    Quat::from(q.coords.map(Dual::from))
}

/// Evaluates the state's motion at `at` with derivatives with respect to chunk `chunk` of the local step variables
/// (the step is zero there: derivatives at the current state). `vars` always lists all local variables.
pub fn local_sample(
    layout: &Layout,
    state: &MotionState,
    body: &Body<Dual>,
    at: At,
    parts: usize,
    chunk: usize,
    ws: &mut Workspace<Dual>,
) -> LocalSample {
    let n = state.times.len();
    // Knot span of the piece (global knot index).
    let span = match at {
        At::Node(ix) => ix.interval + 3,
        At::Keyframe(k) => (k + 3).min(n + 1),
    };
    let mut s = Seeder { vars: Vec::with_capacity(MAX_LOCAL), chunk };
    // Keyframe times that reach this piece: through knots u_{span-2} .. u_{span+3} and the instant's interval.
    let times: Vec<Dual> = (0..n)
        .map(|k| match layout.time(k) {
            Some(v) if k + 5 >= span && k <= span => s.seed(v, state.times[k]),
            _ => Dual::from(state.times[k]),
        })
        .collect();
    let knots = Knots::from_knots((span - 3..=span + 4).map(|m| knot(&times, m)).collect());
    let curves: [QuatCurve<Dual>; NSEG] = std::array::from_fn(|j| {
        let deltas: Vec<Vec3<Dual>> = (span - 3..=span).map(|i| s.seed3(layout.control(j, i), Vec3::zeros())).collect();
        let controls = (0..4).map(|w| dual_quat(&state.controls[j][span - 3 + w]) * exp_rv(&deltas[w])).collect();
        let increments: Vec<Vec3<Dual>> = (1..4)
            .map(|w| {
                let r0 = state.increments[j][span - 3 + w - 1];
                let moved = exp_rv(&-deltas[w - 1]) * exp_rv(&r0.map(Dual::from)) * exp_rv(&deltas[w]);
                log_rv_near(&moved, &r0)
            })
            .collect();
        QuatCurve::from_parts(controls, &increments)
    });
    let p = layout.path();
    let path = ComPath {
        s0: s.seed3(Some(p), state.path.s0),
        v0: s.seed3(Some(p + 3), state.path.v0),
        acceleration: s.seed3(Some(p + 6), state.path.acceleration),
    };
    let (time, weight) = match at {
        At::Node(ix) => quadrature_node(&times, parts, ix),
        At::Keyframe(k) => (times[k], Dual::from(1.0)),
    };
    let sample = sample_motion(body, &knots, &curves, &path, time, ws);
    LocalSample { sample, time, weight, vars: s.vars }
}
