//! The classic spacetime-constraints model, for comparison (the paper's section 3.2):
//!
//!   minimise   integral sum_joints |joint moment|^2 dt              (effort; the stated quadrature)
//!   subject to |root wrench(t)| <= epsilon at every quadrature node (Newton's law as a relaxed constraint)
//!              the paper model's pose constraints (eps1, eps2) at fixed keyframe times.
//!
//! It starts from the same keyframe interpolation, which breaks the Newton constraint wherever its root wrench
//! exceeds epsilon; the paper found workable epsilon from about 10 (M1) to about 500 (M7).

use super::local::{dual_sample, point, At, Dual};
use super::paper_model::{accumulate, KeyframeTargets};
use super::sqp::{tightened, ConeRow, Model, Subproblem};
use super::state::{Layout, MotionState};
use crate::dynamics::root_wrench;
use crate::dynamics::Workspace;
use crate::model::{Body, NSEG};
use crate::motion::{Motion, Move};
use crate::objective::{node_indices, quadrature_node, SUBINTERVALS};
use nalgebra::{DMatrix, DVector};

pub struct ClassicModel {
    pub body: Body<f64>,
    body_dual: Body<Dual>,
    pub layout: Layout,
    pub targets: KeyframeTargets,
    /// Bound on the 6-D root wrench's norm at every node.
    pub epsilon: f64,
}

impl ClassicModel {
    pub fn new(m: &Move, body: &Body<f64>, start: &Motion<f64>, epsilon: f64) -> Self {
        Self {
            body: body.clone(),
            body_dual: body.cast(),
            layout: Layout { keyframes: m.keyframe_count(), free_times: false },
            targets: KeyframeTargets::new(m, body, start),
            epsilon,
        }
    }

    /// Effort integral and the largest scaled violation of the Newton constraint.
    pub fn effort_and_newton_violation(&self, motion: &Motion<f64>) -> (f64, f64) {
        let mut ws = Workspace::default();
        let (mut effort, mut worst) = (0.0, 0.0f64);
        for ix in node_indices(motion.times.len(), SUBINTERVALS) {
            let (t, w) = quadrature_node(&motion.times, SUBINTERVALS, ix);
            let f = root_wrench(&self.body, motion.joint_states(t), motion.com_path.acceleration, &mut ws);
            effort += w * (1..NSEG).map(|i| ws.f[i].ang.norm_squared()).sum::<f64>();
            worst = worst.max((f.norm_squared().sqrt() - self.epsilon) / self.epsilon);
        }
        (effort, worst.max(0.0))
    }
}

impl Model for ClassicModel {
    type State = MotionState;

    fn dimension(&self) -> usize {
        self.layout.len()
    }

    fn evaluate(&self, s: &MotionState) -> (f64, f64) {
        let motion = s.motion();
        let (effort, newton) = self.effort_and_newton_violation(&motion);
        let pose = self.targets.violation(&self.body, &motion);
        (effort, if pose.is_nan() || newton.is_nan() { f64::NAN } else { pose.max(newton) })
    }

    fn linearize(&self, s: &MotionState, interrupt: &mut dyn FnMut() -> bool) -> Option<Subproblem> {
        let n = self.layout.len();
        let mut h = DMatrix::zeros(n, n);
        let mut g = DVector::zeros(n);
        let mut ws = Workspace::<Dual>::default();
        let mut cones = vec![];
        for ix in node_indices(s.times.len(), SUBINTERVALS) {
            if interrupt() {
                return None;
            }
            let p = point(&self.layout, s, At::Node(ix), SUBINTERVALS);
            let mut effort: Vec<(f64, Vec<(usize, f64)>)> = vec![(0.0, vec![]); 3 * (NSEG - 1)];
            let mut newton: Vec<(f64, Vec<(usize, f64)>)> = vec![(0.0, vec![]); 6];
            for &(var, kind) in &p.vars {
                let ds = dual_sample(s, &p, kind, SUBINTERVALS);
                let wrench = root_wrench(&self.body_dual, ds.joints, ds.path.acceleration, &mut ws).to_array();
                let sw = nalgebra::ComplexField::sqrt(ds.weight);
                let moments = (1..NSEG).flat_map(|i| (0..3).map(move |a| (i, a)));
                for (row, (i, a)) in effort.iter_mut().zip(moments) {
                    let r = ws.f[i].ang[a] * sw;
                    row.0 = r.re;
                    if r.eps != 0.0 {
                        row.1.push((var, r.eps));
                    }
                }
                for (row, f) in newton.iter_mut().zip(wrench) {
                    row.0 = f.re;
                    if f.eps != 0.0 {
                        row.1.push((var, f.eps));
                    }
                }
            }
            accumulate(&mut h, &mut g, &effort);
            let (value, jacobian) = newton.into_iter().unzip();
            cones.push(ConeRow { radius: tightened(self.epsilon), value, jacobian });
        }
        let mut linear = vec![];
        self.targets.linearize(&self.layout, s, &self.body_dual, &mut ws, &mut cones, &mut linear);
        Some(Subproblem { hessian: h, gradient: g, linear, cones })
    }

    fn retract(&self, s: &MotionState, d: &[f64]) -> MotionState {
        self.layout.retract(s, d)
    }

    fn step_scale(&self) -> Vec<f64> {
        self.layout.step_scale()
    }
}
