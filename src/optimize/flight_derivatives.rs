//! Exact derivatives of a free flight ([`super::free_flight`]) with respect to its take-off angular momentum and
//! the coefficients of its technique ([`Technique`]), by forward-mode dual numbers.
//!
//! The root turns at w = a R^T H - b, with a and b fixed by the joints' pose and rates ([`RootInertia`]). A
//! technique coefficient moves a and b only where its basis function is nonzero, through one joint's correction and
//! its rate; so the partials of a and b by every axis's correction and rate are computed once per grid state (dual
//! numbers through the corrections, the stops and the composite inertia; the rates' in closed form, b being linear
//! in them), and the flight's tangent then carries every variable through the Runge-Kutta steps at once, chained
//! with the basis functions.

use nalgebra::{DMatrix, SVector};
use num_dual::{Derivative, Dual64, DualSVec64};

use super::free_flight::JointGrid;
use super::local::eps_of;
use crate::dynamics::{RootInertia, Workspace};
use crate::math::{rotation_matrix, Mat3, Quat, Vec3};
use crate::model::Body;
use crate::motion::technique::{steered_states, Technique};
use crate::motion::trajectory::curve_states;
use crate::motion::Motion;

/// Directions one dual number carries (the inertia's partials by this many axes' corrections at once, the strength
/// rows' derivatives).
pub const DIRECTIONS: usize = 16;

pub(crate) type D = DualSVec64<DIRECTIONS>;

/// A dual number with value `re`, its derivative 1 in `direction` (none: a constant).
pub(crate) fn seeded(re: f64, direction: Option<usize>) -> D {
    let mut e = SVector::zeros();
    if let Some(d) = direction {
        e[d] = 1.0;
    }
    D::new(re, Derivative::some(e))
}

/// How a grid state's [`RootInertia`] moves with one technique axis's correction (`[0]`) and its rate (`[1]`).
pub type AxisPartials = [RootInertia<f64>; 2];

/// The partials of every grid state's [`RootInertia`] by every technique axis's correction and rate:
/// `[state][axis]`. `motion` carries `technique`; its stops, if on, are differentiated through.
pub fn inertia_partials(
    body: &Body<f64>,
    motion: &Motion<f64>,
    technique: &Technique,
    grid: &JointGrid,
) -> Vec<Vec<AxisPartials>> {
    let body_d: Body<D> = body.cast();
    let mut ws = Workspace::default();
    let mut ws_f64 = Workspace::default();
    let zero = RootInertia { a: Mat3::zeros(), b: Vec3::zeros() };
    (0..grid.states.len())
        .map(|p| {
            let t = grid.state_time(p);
            let curves = curve_states(&motion.knots, &motion.curves, t);
            let tracks = technique.corrections(t);
            let axes = technique.axes.len();
            let mut out = vec![[zero; 2]; axes];
            // By the corrections: dual numbers, DIRECTIONS axes a pass.
            for first in (0..axes).step_by(DIRECTIONS) {
                let seeded: Vec<[D; 3]> = tracks
                    .iter()
                    .enumerate()
                    .map(|(a, x)| {
                        let direction = (first..first + DIRECTIONS).contains(&a).then(|| a - first);
                        [seeded(x[0], direction), D::from(x[1]), D::from(x[2])]
                    })
                    .collect();
                let states = steered_states(&curves, &technique.axes, &seeded, motion.stops);
                let inertia = RootInertia::of(&body_d, states, &mut ws);
                for (a, o) in out.iter_mut().enumerate().skip(first).take(DIRECTIONS) {
                    let d = a - first;
                    o[0] = RootInertia { a: inertia.a.map(|x| eps_of(&x, d)), b: inertia.b.map(|x| eps_of(&x, d)) };
                }
            }
            // By the rates: at a given pose a does not depend on the joints' rates and b = a h is linear in them
            // (the corrections add to the joints' angular velocities linearly, the stops map them linearly, and the
            // momentum h is linear in the velocities), so b's change for a unit rate is its partial, exactly: plain
            // evaluations, far cheaper than a second pass of the wide dual numbers. The grid holds b at the rates
            // as they are.
            for (a, o) in out.iter_mut().enumerate() {
                let mut moved = tracks.clone();
                moved[a][1] += 1.0;
                let states = steered_states(&curves, &technique.axes, &moved, motion.stops);
                o[1] = RootInertia {
                    a: Mat3::zeros(),
                    b: RootInertia::of(body, states, &mut ws_f64).b - grid.inertia[p].b,
                };
            }
            out
        })
        .collect()
}

/// The variables of a flight's derivatives: the take-off momentum (3), then the technique's coefficients.
pub fn variable_count(technique: &Technique) -> usize {
    3 + technique.coefficients.len()
}

/// The derivatives of the root's orientation at grid times `at` (indices into the grid's times) of the flight on
/// `grid` from `q0` with momentum `h`, by every variable ([`variable_count`]): `out[i][v]` is d q(at[i]) / d v.
///
/// The tangent of each Runge-Kutta stage by hand (every variable at once, as a 4 x n matrix): the stage rate
/// k = q (0, w) / 2 with w = a R(q)^T H - b moves by dq (0, w) / 2 + q (0, dw) / 2, and dw = a d(R^T H) + da R^T H -
/// db, where a and b move only by the coefficients whose basis function is nonzero at the stage's state.
pub fn flight_tangents(
    grid: &JointGrid,
    partials: &[Vec<AxisPartials>],
    technique: &Technique,
    q0: Quat<f64>,
    h: Vec3<f64>,
    at: &[usize],
) -> Vec<Vec<Quat<f64>>> {
    let n = variable_count(technique);
    let mut out = vec![vec![Quat::new(0.0, 0.0, 0.0, 0.0); n]; at.len()];
    // Each state's inertia moved by each coefficient whose basis function is nonzero there.
    let local: Vec<Vec<(usize, RootInertia<f64>)>> = (0..grid.states.len())
        .map(|p| {
            let basis: Vec<_> = technique.basis(grid.state_time(p)).collect();
            let mut moved = Vec::new();
            for (axis, part) in partials.get(p).map_or(&[][..], |v| &v[..]).iter().enumerate() {
                for &(i, [b, b1, _]) in &basis {
                    let v = 3 + axis * technique.intervals + i;
                    moved.push((
                        v,
                        RootInertia { a: part[0].a * b + part[1].a * b1, b: part[0].b * b + part[1].b * b1 },
                    ));
                }
            }
            moved
        })
        .collect();
    let stage = |p: usize, q: &Quat<f64>, dq: &DMatrix<f64>| -> (Quat<f64>, DMatrix<f64>) {
        let inertia = &grid.inertia[p];
        let v = rotation_matrix(q).transpose() * h;
        let w = inertia.a * v - inertia.b;
        // d(R(q)^T H) by each quaternion coordinate, through one-direction duals.
        let m = nalgebra::Matrix3x4::from_fn(|r, c| {
            let qd = Quat::from(
                q.coords.map(Dual64::from).map_with_location(|i, _, x| if i == c { x.derivative() } else { x }),
            );
            let hd = h.map(Dual64::from);
            (rotation_matrix(&qd).transpose() * hd)[r].eps
        });
        let rt = rotation_matrix(q).transpose();
        let mut dv = m * dq;
        for c in 0..3 {
            for r in 0..3 {
                dv[(r, c)] += rt[(r, c)];
            }
        }
        let mut dw = inertia.a * dv;
        for (var, moved) in &local[p] {
            let extra = moved.a * v - moved.b;
            for r in 0..3 {
                dw[(r, *var)] += extra[r];
            }
        }
        let k = q * Quat::from_imag(w) * 0.5;
        let w_hat = Quat::from_imag(w);
        let mut dk = DMatrix::zeros(4, n);
        for c in 0..n {
            let dqc = Quat::new(dq[(3, c)], dq[(0, c)], dq[(1, c)], dq[(2, c)]);
            let dwc = Quat::from_imag(Vec3::new(dw[(0, c)], dw[(1, c)], dw[(2, c)]));
            let d = (dqc * w_hat + q * dwc) * 0.5;
            dk.set_column(c, &d.coords);
        }
        (k, dk)
    };
    let mut q = q0;
    let mut dq = DMatrix::zeros(4, n);
    let mut next = 0;
    let mut record = |k: usize, dq: &DMatrix<f64>, out: &mut Vec<Vec<Quat<f64>>>| {
        while next < at.len() && at[next] == k {
            for (v, o) in out[next].iter_mut().enumerate() {
                *o = Quat::new(dq[(3, v)], dq[(0, v)], dq[(1, v)], dq[(2, v)]);
            }
            next += 1;
        }
    };
    record(0, &dq, &mut out);
    for (k, t) in grid.times.windows(2).enumerate() {
        let dt = t[1] - t[0];
        let (k1, d1) = stage(2 * k, &q, &dq);
        let (k2, d2) = stage(2 * k + 1, &(q + k1 * (dt / 2.0)), &(&dq + &d1 * (dt / 2.0)));
        let (k3, d3) = stage(2 * k + 1, &(q + k2 * (dt / 2.0)), &(&dq + &d2 * (dt / 2.0)));
        let (k4, d4) = stage(2 * k + 2, &(q + k3 * dt), &(&dq + &d3 * dt));
        let p = q + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        let dp = &dq + (d1 + d2 * 2.0 + d3 * 2.0 + d4) * (dt / 6.0);
        // Normalised: d(p / |p|) = (dp - q q^T dp) / |p| with q = p / |p|.
        let norm = p.norm();
        q = p / norm;
        let qv = DMatrix::from_column_slice(4, 1, q.coords.as_slice());
        let along = qv.transpose() * &dp;
        dq = (dp - qv * along) / norm;
        record(k + 1, &dq, &mut out);
    }
    out
}

/// The derivative (rad per unit of the variable) of the root's [somersault, tilt, twist]
/// ([`crate::motion::angles::root_angles`]) at `q` moved by `dq`, where the angles read `angles` (degrees): the
/// somersault, the tilt and the twist are the angles of R = Rx(s) Rz(-tilt) Ry(twist); where the reading is the
/// second of the two equivalent triples (cos of the tilt below zero) the tilt runs the other way.
pub fn root_angle_derivative(q: &Quat<f64>, dq: &Quat<f64>, angles: [f64; 3]) -> [f64; 3] {
    let r = rotation_matrix(&q.normalize());
    // dR = R [w]x with w the body-frame rotation dq makes: w = 2 Im(q* dq) for a unit q (dq tangent).
    let w = (q.conjugate() * dq).imag() * (2.0 / q.norm_squared());
    let dr = r * crate::math::skew(&w);
    // b = asin(-r01), a = atan2(r21, r11), c = atan2(r02, r00).
    let db = -dr[(0, 1)] / (1.0 - r[(0, 1)] * r[(0, 1)]).sqrt();
    let da = (r[(1, 1)] * dr[(2, 1)] - r[(2, 1)] * dr[(1, 1)]) / (r[(1, 1)].powi(2) + r[(2, 1)].powi(2));
    let dc = (r[(0, 0)] * dr[(0, 2)] - r[(0, 2)] * dr[(0, 0)]) / (r[(0, 0)].powi(2) + r[(0, 2)].powi(2));
    // The tilt is -b; on the second triple b reads pi - b.
    let second = (-angles[1]).to_radians().cos() < 0.0;
    [da, if second { db } else { -db }, dc]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::exp_rv;
    use crate::model::ParameterSet;
    use crate::motion::angles::root_angles;
    use crate::motion::library_move;
    use crate::motion::technique::DEFAULT_AXES;
    use crate::optimize::free_flight::{fly_on, FIT_STEPS_PER_SECOND};
    use std::sync::Arc;

    /// M5's keyframe motion, its stops on, steered by `technique`.
    fn steered(body: &Body<f64>, technique: &Technique) -> Motion<f64> {
        let m = library_move("M5").unwrap();
        let mut motion = Motion::interpolate(&m, body).unwrap();
        motion.stops = true;
        motion.technique = Some(Arc::new(technique.clone()));
        motion
    }

    #[test]
    fn the_flights_derivatives_are_its_central_differences() {
        // The landing orientation's derivatives by the momentum and by coefficients of every axis, against central
        // differences of whole flights (each perturbed technique flown on its own grid of joint states).
        let body = Body::new(&ParameterSet::default()).unwrap();
        let mut technique = Technique::zero(&DEFAULT_AXES, 2.04);
        for (i, x) in technique.coefficients.iter_mut().enumerate() {
            *x = 0.4 * ((i as f64) * 1.3).sin();
        }
        let h = Vec3::new(60.0, 8.0, -5.0);
        let land = |technique: &Technique, h: Vec3<f64>| {
            let grid = JointGrid::new(&body, &steered(&body, technique), FIT_STEPS_PER_SECOND);
            *fly_on(&grid, grid.takeoff(), h).orientations.last().unwrap()
        };
        let grid = JointGrid::new(&body, &steered(&body, &technique), FIT_STEPS_PER_SECOND);
        let partials = inertia_partials(&body, &steered(&body, &technique), &technique, &grid);
        let last = grid.times.len() - 1;
        let exact = &flight_tangents(&grid, &partials, &technique, grid.takeoff(), h, &[last])[0];
        let k = technique.intervals;
        // The momentum, then coefficients early, in the middle and late of the flight, of several axes.
        let vars = [0, 1, 2, 3, 3 + k + 2, 3 + 4 * k + k / 2, 3 + 9 * k + k - 1, 3 + 15 * k + 1];
        for v in vars {
            let step = if v < 3 { 1e-4 } else { 1e-6 };
            let at = |d: f64| {
                let (mut t, mut hh) = (technique.clone(), h);
                if v < 3 {
                    hh[v] += d;
                } else {
                    t.coefficients[v - 3] += d;
                }
                land(&t, hh)
            };
            let want = (at(step) - at(-step)) / (2.0 * step);
            let got = exact[v];
            let scale = want.norm().max(1e-3);
            assert!((got - want).norm() < 1e-5 * scale, "variable {v}: {got:?} vs {want:?}");
        }
    }

    #[test]
    fn the_root_angles_derivative_is_their_rate_of_change() {
        for (r, w) in [
            (Vec3::new(0.3, -0.2, 1.1), Vec3::new(0.5, 0.1, -0.7)),
            (Vec3::new(2.9, 0.4, -0.3), Vec3::new(-0.2, 0.9, 0.3)),
            (Vec3::new(0.1, 2.0, 0.6), Vec3::new(1.0, -0.4, 0.2)),
        ] {
            let q = exp_rv(&r);
            let at = |s: f64| q * exp_rv(&(w * s));
            let angles = root_angles(&q, [0.0; 3]);
            let dq = (at(1e-7) - at(-1e-7)) / 2e-7;
            let got = root_angle_derivative(&q, &dq, angles);
            let h = 1e-6;
            let (plus, minus) = (root_angles(&at(h), angles), root_angles(&at(-h), angles));
            for i in 0..3 {
                let want = (plus[i] - minus[i]).to_radians() / (2.0 * h);
                assert!((got[i] - want).abs() < 1e-5, "{r} {i}: {} vs {want}", got[i]);
            }
        }
    }
}
