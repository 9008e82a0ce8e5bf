//! The joint moments a steered flight asks for, as residuals of the physical model's technique fit: every joint's
//! moment past [`STRENGTH_SHARE`] of its strength, judged on the whole moment as the physics check judges it
//! ([`JointCapacity::combined_share`]), at the technique fit's grid times ([`strength_samples`]).
//!
//! The value is the physics check's load (the hands' grip shared where they hold the shins); the derivatives are
//! exact for the open chain, by dual numbers through the free flight's root rate and acceleration and full inverse
//! dynamics, with the sample's root orientation, the momentum and every technique axis's correction, rate and
//! acceleration as the directions. They are taken only at instants where some joint nears its strength: elsewhere
//! the residual is zero with its derivatives.

// The flight's own dual type: each dual type instantiates the whole inverse dynamics again in the worker's wasm.
use super::flight_derivatives::{seeded, D, DIRECTIONS};
use super::local::eps_of;
use crate::dynamics::{rnea, root_acceleration_for_free_flight, RootInertia, Workspace};
use crate::math::{c, Quat, Real, Vec3};
#[cfg(doc)]
use crate::model::capacity::JointCapacity;
use crate::model::capacity::{joint_capacity, mass_scale};
use crate::model::{Body, NSEG};
use crate::motion::angles::signs;
use crate::motion::grip::joint_loads;
use crate::motion::technique::{steered_states, Technique};
use crate::motion::trajectory::{complete_sample, curve_states};
use crate::motion::ComPath;
use crate::motion::Motion;

/// The fit holds every joint's combined moment within this share of its strength ...
pub const STRENGTH_SHARE: f64 = 0.95;
/// ... by a residual of this weight per share past it (against a keyframe's orientation missed, rad) ...
pub const STRENGTH_WEIGHT: f64 = 10.0;
/// Derivatives are taken where some joint's combined share is above this.
const ACTIVE_SHARE: f64 = 0.85;

/// The grid steps at which strength is judged in a flight of `steps` grid times: `count` of them, every one from
/// take-off, the last repeated where the grid is shorter (the keyframe times move the grid's length; the
/// least-squares residual must keep its own).
pub fn strength_samples(steps: usize, count: usize) -> impl Iterator<Item = usize> {
    (0..count).map(move |i| i.min(steps - 1))
}

/// One instant's inputs: its time, the joints' curve states there, the root's orientation and the momentum.
pub struct Instant<'a> {
    pub t: f64,
    pub motion: &'a Motion<f64>,
    pub technique: &'a Technique,
    pub q: Quat<f64>,
    pub h: Vec3<f64>,
}

/// Every joint's moment (N m, towards positive flexion, abduction, rotation; indexed by the segment it moves) at
/// an instant of the open chain, over any scalar: `rotation` turns the root further (body axes, small), `tracks`
/// are the technique's corrections there. The joint wrenches are left in `ws`.
fn moments<T: Real>(
    body: &Body<T>,
    i: &Instant,
    rotation: Vec3<T>,
    h: Vec3<T>,
    tracks: &[[T; 3]],
    ws: &mut Workspace<T>,
) -> [[T; 3]; NSEG] {
    let curves = curve_states(&i.motion.knots, &i.motion.curves, i.t);
    let mut states = steered_states(&curves, &i.technique.axes, tracks, i.motion.stops);
    let q = Quat::from(i.q.coords.map(c::<T>));
    states[0].q = q * Quat::new(T::one(), rotation.x * c(0.5), rotation.y * c(0.5), rotation.z * c(0.5));
    states[0].omega = RootInertia::of(body, states, ws).rate(&states[0].q, &h);
    states[0].omega_dot = root_acceleration_for_free_flight(body, states, ws);
    let p = &i.motion.com_path;
    let path = ComPath { s0: p.s0.map(c), v0: p.v0.map(c), acceleration: p.acceleration.map(c) };
    let s = complete_sample(body, states, &path, c(i.t), ws);
    rnea(body, &s, ws);
    let mut out = [[T::zero(); 3]; NSEG];
    for (j, o) in out.iter_mut().enumerate().skip(1) {
        let m = ws.joint_wrench(j).moment;
        let [sx, sz, sy] = signs(j);
        *o = [m.x * c(sx), m.z * c(sz), m.y * c(sy)];
    }
    out
}

/// The strength residual of one joint's anatomical moment `m` (N m, per axis): [`STRENGTH_WEIGHT`] times its
/// combined share past [`STRENGTH_SHARE`], and that share.
fn excess(joint: usize, m: [f64; 3], scale: f64) -> (f64, f64) {
    let cap = joint_capacity(joint).expect("every joint has an envelope");
    let share = cap.combined_share(m, scale);
    (STRENGTH_WEIGHT * (share - STRENGTH_SHARE).max(0.0), share)
}

/// The residuals of one instant (one per joint), and where any joint nears its strength, their derivatives by
/// [root rotation (3), momentum (3), then per technique axis its correction, rate and acceleration].
pub fn instant_residuals(body: &Body<f64>, i: &Instant, derivatives: bool) -> (Vec<f64>, Option<Vec<Vec<f64>>>) {
    let scale = mass_scale(body.total_mass);
    let tracks = i.technique.corrections(i.t);
    let mut ws = Workspace::default();
    moments(body, i, Vec3::zeros(), i.h, &tracks, &mut ws);
    // The check's loads: the hands' grip shared where they hold.
    let loads = joint_loads(body, &ws, scale);
    let judged: Vec<(f64, f64)> = (1..NSEG).map(|j| excess(j, loads.moments[j], scale)).collect();
    let out: Vec<f64> = judged.iter().map(|x| x.0).collect();
    if !derivatives || judged.iter().all(|x| x.1 <= ACTIVE_SHARE) {
        return (out, None);
    }
    // The inputs' directions: the root's rotation (3), the momentum (3), then each axis's correction, rate and
    // acceleration; [`DIRECTIONS`] of them an evaluation.
    let n = 6 + 3 * i.technique.axes.len();
    let body_d: Body<D> = body.cast();
    let mut by_input = vec![[[0.0; 3]; NSEG]; n];
    for first in (0..n).step_by(DIRECTIONS) {
        let seed = |input: usize| seeded(0.0, (first..first + DIRECTIONS).contains(&input).then(|| input - first));
        let rotation = Vec3::new(seed(0), seed(1), seed(2));
        let h = Vec3::from_fn(|k, _| D::from(i.h[k]) + seed(3 + k));
        let tracks_d: Vec<[D; 3]> = tracks
            .iter()
            .enumerate()
            .map(|(a, x)| std::array::from_fn(|k| D::from(x[k]) + seed(6 + 3 * a + k)))
            .collect();
        let dual = moments(&body_d, i, rotation, h, &tracks_d, &mut Workspace::default());
        for (input, slot) in by_input.iter_mut().enumerate().skip(first).take(DIRECTIONS) {
            for j in 1..NSEG {
                for a in 0..3 {
                    slot[j][a] = eps_of(&dual[j][a], input - first);
                }
            }
        }
    }
    let rows = (1..NSEG)
        .zip(&judged)
        .map(|(j, &(r, share))| {
            if r == 0.0 {
                return vec![0.0; n];
            }
            let cap = joint_capacity(j).expect("every joint has an envelope");
            let m = loads.moments[j];
            // d share = sum_a share_a d share_a / share, with d share_a = sign(m_a) d m_a / limit_a.
            (0..n)
                .map(|d| {
                    let along = |a: usize| {
                        let limit = cap.limit(a, m[a], scale);
                        let dm = by_input[d][j][a];
                        (m[a].abs() / limit) * m[a].signum() * dm / limit
                    };
                    STRENGTH_WEIGHT * (0..3).map(along).sum::<f64>() / share
                })
                .collect()
        })
        .collect();
    (out, Some(rows))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::exp_rv;
    use crate::model::ParameterSet;
    use crate::motion::library_move;
    use crate::motion::technique::DEFAULT_AXES;
    use std::sync::Arc;

    #[test]
    fn the_strength_rows_derivatives_are_their_central_differences() {
        // M4 (no grip: its hands never reach its shins) spun three times as fast as it flies, so that joints pass
        // their strength, its technique under way: each row's derivative by the root's rotation, the momentum and a
        // technique coefficient (through its basis function) against central differences of the rows.
        let body = Body::new(&ParameterSet::default()).unwrap();
        let m = library_move("M4").unwrap();
        let mut technique = Technique::zero(&DEFAULT_AXES, m.flight_time());
        for (k, x) in technique.coefficients.iter_mut().enumerate() {
            *x = 0.3 * (k as f64 * 0.9).sin();
        }
        let mut motion = Motion::interpolate(&m, &body).unwrap();
        motion.stops = true;
        motion.technique = Some(Arc::new(technique.clone()));
        let (t, h, q) = (0.9, Vec3::new(-160.0, 20.0, 35.0), exp_rv(&Vec3::new(0.4, -0.2, 0.3)));
        let at = |q: Quat<f64>, h: Vec3<f64>, technique: &Technique| {
            instant_residuals(&body, &Instant { t, motion: &motion, technique, q, h }, false).0
        };
        let (values, rows) =
            instant_residuals(&body, &Instant { t, motion: &motion, technique: &technique, q, h }, true);
        let rows = rows.expect("joints past their strength");
        let active: Vec<usize> = (0..values.len()).filter(|&j| values[j] > 0.0).collect();
        assert!(!active.is_empty(), "{values:?}");
        let step = 1e-6;
        let check = |name: &str, plus: Vec<f64>, minus: Vec<f64>, exact: &dyn Fn(usize) -> f64| {
            for &j in &active {
                let want = (plus[j] - minus[j]) / (2.0 * step);
                let got = exact(j);
                assert!((got - want).abs() < 1e-5 * want.abs().max(1.0), "{name}, joint row {j}: {got} vs {want}");
            }
        };
        for d in 0..3 {
            let mut e = Vec3::zeros();
            e[d] = step;
            check("rotation", at(q * exp_rv(&e), h, &technique), at(q * exp_rv(&-e), h, &technique), &|j| rows[j][d]);
            check("momentum", at(q, h + e, &technique), at(q, h - e, &technique), &|j| rows[j][3 + d]);
        }
        // A coefficient of the left shoulder's abduction whose basis function is nonzero at t.
        let (axis, k) = (1, technique.intervals);
        let (i, basis) = technique.basis(t).next().unwrap();
        let moved = |d: f64| {
            let mut x = technique.clone();
            x.coefficients[axis * k + i] += d;
            x
        };
        let exact = |j: usize| (0..3).map(|c| rows[j][6 + 3 * axis + c] * basis[c]).sum();
        check("coefficient", at(q, h, &moved(step)), at(q, h, &moved(-step)), &exact);
    }

    #[test]
    fn the_strength_term_samples_as_many_instants_whatever_the_grid() {
        let count = 52;
        for steps in [2, 7, 51, 52, 53, 229] {
            let k: Vec<usize> = strength_samples(steps, count).collect();
            assert_eq!(k.len(), count, "{steps} steps");
            assert!(k.iter().all(|&k| k < steps) && k[0] == 0, "{k:?}");
            assert!(k.windows(2).all(|w| w[0] <= w[1] && w[1] - w[0] <= 1), "{k:?}");
        }
    }
}
