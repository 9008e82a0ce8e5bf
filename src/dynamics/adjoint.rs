//! Reverse-mode derivatives of the root wrench ([`super::root_wrench()`]) with respect to every joint's state and
//! the centre-of-mass path's acceleration: the primal fills a [`Workspace`] once, then one reverse sweep per wrench
//! component reads it.
//!
//! The sweep retraces `root_wrench` backwards, one block per primal function and one line per primal line, in the
//! same spatial vocabulary: `backward_pass` (output, accumulation, net forces), `shift_accelerations`, the shift
//! s = a_path - c_a - g, `centre_of_mass`, `forward_pass` leaves first. Each primal operation has its adjoint
//! method beside it in [`crate::spatial`]; cotangents of motion vectors are force vectors and vice versa. A joint's
//! rotation is differentiated as a body-frame perturbation q exp(delta): its gradient is vee(R^T Rbar - Rbar^T R).
//! Checked against dual numbers in the tests.

use super::kinematics::point_acceleration;
use super::rnea::{backward_pass, Workspace, Wrench};
use super::root_wrench::{rest_pass, shift_accelerations};
use super::state::JointState;
use crate::math::{Mat3, Vec3};
use crate::model::{Body, NSEG, PARENT};
use crate::spatial::{Force, Motion};

/// Gradient of one scalar output with respect to the inputs of the root wrench.
#[derive(Clone, Copy, Debug, Default)]
pub struct StateGradient {
    /// With respect to the body-frame rotation perturbation delta of each joint (q -> q exp(delta)).
    pub rotation: [Vec3<f64>; NSEG],
    pub omega: [Vec3<f64>; NSEG],
    pub omega_dot: [Vec3<f64>; NSEG],
    /// With respect to the centre-of-mass path's acceleration (world).
    pub path_acceleration: Vec3<f64>,
}

/// What the primal overwrites or derives and every sweep reads: the accelerations before the shift, the shift,
/// and each segment's momentum and centre-of-mass acceleration.
struct Primal {
    a_rest: [Motion<f64>; NSEG],
    shift: Vec3<f64>,
    momentum: [Force<f64>; NSEG],
    com_acceleration: [Vec3<f64>; NSEG],
}

/// The root wrench `[fx, fy, fz, mx, my, mz]` (as `root_wrench`) and the gradient of each component. `ws` is
/// scratch: it holds the primal's kinematics and joint forces afterwards.
pub fn root_wrench_gradients(
    body: &Body<f64>,
    joints: &[JointState<f64>; NSEG],
    path_acceleration: &Vec3<f64>,
    ws: &mut Workspace<f64>,
) -> ([f64; 6], [StateGradient; 6]) {
    // The primal, as `root_wrench`, keeping the accelerations the shift overwrites.
    let (_, [_, _, ca]) = rest_pass(body, *joints, ws);
    let a_rest = ws.kin.a;
    let shift = path_acceleration - ca - body.gravity;
    shift_accelerations(&shift, &mut ws.kin);
    let wrench = backward_pass(body, ws);
    let momentum = std::array::from_fn(|i| body.spatial_inertia[i].mul(&ws.kin.v[i]));
    let com_acceleration = std::array::from_fn(|i| point_acceleration(&ws.kin.v[i], &a_rest[i], &body.com[i]));
    let primal = Primal { a_rest, shift, momentum, com_acceleration };
    let grads = std::array::from_fn(|k| {
        let mut out_bar = Wrench { force: Vec3::zeros(), moment: Vec3::zeros() };
        if k < 3 {
            out_bar.force[k] = 1.0;
        } else {
            out_bar.moment[k - 3] = 1.0;
        }
        reverse(body, joints, ws, &primal, &out_bar)
    });
    (wrench.to_array(), grads)
}

/// One reverse sweep for the cotangent `out_bar` of the root wrench (world axes).
fn reverse(
    body: &Body<f64>,
    joints: &[JointState<f64>; NSEG],
    ws: &Workspace<f64>,
    primal: &Primal,
    out_bar: &Wrench<f64>,
) -> StateGradient {
    let k = &ws.kin;
    let mut g = StateGradient::default();
    // Cotangents of each segment's joint transform rotation E_i, world rotation W_i, net force, velocity and
    // acceleration.
    let mut e_bar = [Mat3::zeros(); NSEG];
    let mut w_bar = [Mat3::zeros(); NSEG];
    let mut f_bar = [Motion::zero(); NSEG];
    let mut v_bar = [Force::zero(); NSEG];
    let mut a_bar = [Force::zero(); NSEG];

    // backward_pass, output: (W_0 f_0.lin, W_0 f_0.ang).
    let w0 = &k.rot_world[0];
    f_bar[0] = Motion::new(w0.tr_mul(&out_bar.moment), w0.tr_mul(&out_bar.force));
    w_bar[0] += out_bar.force * ws.f[0].lin.transpose() + out_bar.moment * ws.f[0].ang.transpose();
    // backward_pass, accumulation f_p += X_i^T f_i, run from the root outwards.
    for i in 1..NSEG {
        let p = PARENT[i].expect("non-root segments have parents");
        let y = f_bar[p];
        f_bar[i] += k.x_parent[i].inv_apply_force_adjoint(&ws.f[i], &y, &mut e_bar[i]);
    }
    // backward_pass, net forces f_i = I_i a_i + v_i x* (I_i v_i).
    for i in 0..NSEG {
        let inertia = &body.spatial_inertia[i];
        a_bar[i] += inertia.mul_adjoint(&f_bar[i]);
        let (v_cross, momentum_bar) = k.v[i].cross_force_adjoint(&primal.momentum[i], &f_bar[i]);
        v_bar[i] += v_cross + inertia.mul_adjoint(&momentum_bar);
    }
    // shift_accelerations: a_i.lin += W_i^T s.
    let mut shift_bar = Vec3::zeros();
    for i in 0..NSEG {
        shift_bar += k.rot_world[i] * a_bar[i].lin;
        w_bar[i] += primal.shift * a_bar[i].lin.transpose();
    }
    // root_wrench: s = a_path - c_a - g.
    g.path_acceleration = shift_bar;
    let ca_bar = -shift_bar;
    // centre_of_mass: c_a = sum_i (m_i / M) W_i acc_i with acc_i = point_acceleration(v_i, a_i, c_i).
    for i in 0..NSEG {
        let share = body.mass[i] / body.total_mass;
        let (v, c) = (&k.v[i], &body.com[i]);
        w_bar[i] += ca_bar * primal.com_acceleration[i].transpose() * share;
        let acc_bar = k.rot_world[i].tr_mul(&ca_bar) * share;
        let (v_point, a_point) = point_acceleration_adjoint(v, c, &acc_bar);
        v_bar[i] += v_point;
        a_bar[i] += a_point;
    }
    // forward_pass, leaves first (a segment's cotangents are complete once its children are done).
    for i in (1..NSEG).rev() {
        let p = PARENT[i].expect("non-root segments have parents");
        let x = &k.x_parent[i];
        let joint_v = Motion::new(joints[i].omega, Vec3::zeros());
        // a_i = X_i a_p + (wd_i, 0) + v_i x (w_i, 0).
        let y = a_bar[i];
        g.omega_dot[i] += y.ang;
        let (v_cross, joint_v_bar) = k.v[i].cross_motion_adjoint(&joint_v, &y);
        v_bar[i] += v_cross;
        g.omega[i] += joint_v_bar.ang;
        a_bar[p] += x.apply_motion_adjoint(&primal.a_rest[p], &y, &mut e_bar[i]);
        // v_i = X_i v_p + (w_i, 0).
        let y = v_bar[i];
        g.omega[i] += y.ang;
        v_bar[p] += x.apply_motion_adjoint(&k.v[p], &y, &mut e_bar[i]);
        // W_i = W_p R_i with R_i = E_i^T.
        w_bar[p] += w_bar[i] * x.e;
        let r_bar = k.rot_world[p].tr_mul(&w_bar[i]) + e_bar[i].transpose();
        g.rotation[i] = rotation_gradient(&x.e.transpose(), &r_bar);
    }
    // forward_pass, root: v_0 = (w_0, 0), a_0 = (wd_0, 0) at rest, W_0 = R_0.
    g.omega_dot[0] += a_bar[0].ang;
    g.omega[0] += v_bar[0].ang;
    g.rotation[0] = rotation_gradient(&k.rot_world[0], &w_bar[0]);
    g
}

/// Reverse of [`point_acceleration`] (the point `c` is body data): the cotangents of `v` and `a` for the result's
/// cotangent `y`.
fn point_acceleration_adjoint(v: &Motion<f64>, c: &Vec3<f64>, y: &Vec3<f64>) -> (Force<f64>, Force<f64>) {
    // acc = a.lin + w x v.lin + a.ang x c + w x (w x c), and w x (w x c) = w (w . c) - c (w . w).
    let w = v.ang;
    let w_bar = v.lin.cross(y) + y * w.dot(c) + c * w.dot(y) - w * (2.0 * c.dot(y));
    (Force { ang: w_bar, lin: y.cross(&w) }, Force { ang: c.cross(y), lin: *y })
}

/// The gradient with respect to a body-frame perturbation R exp(delta) from the cotangent `r_bar` of R.
fn rotation_gradient(r: &Mat3<f64>, r_bar: &Mat3<f64>) -> Vec3<f64> {
    let m = r.tr_mul(r_bar);
    Vec3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::root_wrench;
    use crate::math::{exp_rv, Quat};
    use crate::model::ParameterSet;
    use num_dual::Dual64;

    fn state(seed: u64) -> ([JointState<f64>; NSEG], Vec3<f64>) {
        let mut x = seed;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut v = |s: f64| Vec3::new(next() * s, next() * s, next() * s);
        let joints = std::array::from_fn(|_| JointState { q: exp_rv(&v(2.0)), omega: v(5.0), omega_dot: v(20.0) });
        (joints, v(3.0))
    }

    #[test]
    fn reverse_sweeps_equal_forward_dual_derivatives() {
        let body = Body::new(&ParameterSet::default()).unwrap();
        let bd: Body<Dual64> = body.cast();
        let (joints, acc) = state(12345);
        let mut primal_ws = crate::dynamics::Workspace::default();
        let (value, grads) = root_wrench_gradients(&body, &joints, &acc, &mut primal_ws);
        let lift = |j: &JointState<f64>| JointState {
            q: Quat::from(j.q.coords.map(Dual64::from)),
            omega: j.omega.map(Dual64::from),
            omega_dot: j.omega_dot.map(Dual64::from),
        };
        // Seed one input at a time; compare all six outputs.
        let mut ws = crate::dynamics::Workspace::default();
        for i in 0..NSEG {
            for a in 0..3 {
                for kind in 0..3 {
                    let mut js: [JointState<Dual64>; NSEG] = std::array::from_fn(|k| lift(&joints[k]));
                    let mut e = Vec3::<Dual64>::zeros();
                    e[a] = Dual64::new(0.0, 1.0);
                    match kind {
                        0 => js[i].q *= exp_rv(&e),
                        1 => js[i].omega += e,
                        _ => js[i].omega_dot += e,
                    }
                    let f = root_wrench(&bd, js, acc.map(Dual64::from), &mut ws).to_array();
                    for k in 0..6 {
                        assert!((f[k].re - value[k]).abs() < 1e-9 * (1.0 + value[k].abs()));
                        let g = match kind {
                            0 => grads[k].rotation[i][a],
                            1 => grads[k].omega[i][a],
                            _ => grads[k].omega_dot[i][a],
                        };
                        let d = f[k].eps;
                        assert!(
                            (g - d).abs() < 1e-8 * (1.0 + d.abs()),
                            "output {k}, joint {i}, axis {a}, kind {kind}: {g} vs {d}"
                        );
                    }
                }
            }
        }
        for a in 0..3 {
            let js: [JointState<Dual64>; NSEG] = std::array::from_fn(|k| lift(&joints[k]));
            let mut pa = acc.map(Dual64::from);
            pa[a] = Dual64::new(acc[a], 1.0);
            let f = root_wrench(&bd, js, pa, &mut ws).to_array();
            for k in 0..6 {
                assert!((grads[k].path_acceleration[a] - f[k].eps).abs() < 1e-8 * (1.0 + f[k].eps.abs()));
            }
        }
    }
}
