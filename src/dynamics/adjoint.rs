//! Reverse-mode derivatives of the root wrench ([`super::root_wrench()`]) with respect to every joint's
//! state and the centre-of-mass path's acceleration: one forward pass, then one reverse sweep per wrench component.
//!
//! The forward computation (root at rest, see `root_wrench`): rotations R_i = R(q_i), world rotations W_i; spatial
//! velocities and the gravity-free accelerations from the root outwards; the centre of mass's acceleration c_a; the
//! shift s = a_path - c_a - g added to every segment's linear acceleration as W_i^T s; the segments' net forces
//! f_i = I_i a_i + v_i x* I_i v_i summed from the leaves; the output (W_0 F_0.lin, W_0 F_0.ang). Each reverse sweep
//! retraces these steps backwards with the chain rule (one line per forward term, named after it). A joint's
//! rotation is differentiated as a body-frame perturbation q exp(delta): its gradient is vee(R^T Rbar - Rbar^T R).
//! Checked against dual numbers in the tests.

use super::state::JointState;
use crate::math::{rotation_matrix, Mat3, Vec3};
use crate::model::{Body, NSEG, PARENT};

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

/// Intermediate values of the forward pass, kept for the reverse sweeps.
#[derive(Clone, Debug)]
struct Tape {
    rot: [Mat3<f64>; NSEG],
    world: [Mat3<f64>; NSEG],
    va: [Vec3<f64>; NSEG],
    vl: [Vec3<f64>; NSEG],
    aa: [Vec3<f64>; NSEG],
    /// Linear acceleration before the shift.
    al: [Vec3<f64>; NSEG],
    /// After the shift.
    al_shifted: [Vec3<f64>; NSEG],
    acc: [Vec3<f64>; NSEG],
    shift: Vec3<f64>,
    pa: [Vec3<f64>; NSEG],
    pl: [Vec3<f64>; NSEG],
    /// Forces after the backward accumulation.
    fa: [Vec3<f64>; NSEG],
    fl: [Vec3<f64>; NSEG],
}

fn zeros3() -> [Vec3<f64>; NSEG] {
    [Vec3::zeros(); NSEG]
}

/// The root wrench `[fx, fy, fz, mx, my, mz]` (as `root_wrench`) and the gradient of each component.
pub fn root_wrench_gradients(
    body: &Body<f64>,
    joints: &[JointState<f64>; NSEG],
    path_acceleration: &Vec3<f64>,
) -> ([f64; 6], [StateGradient; 6]) {
    let t = forward(body, joints, path_acceleration);
    let out = [t.world[0] * t.fl[0], t.world[0] * t.fa[0]];
    let value = [out[0].x, out[0].y, out[0].z, out[1].x, out[1].y, out[1].z];
    let grads = std::array::from_fn(|k| {
        let mut gf = Vec3::zeros();
        let mut gn = Vec3::zeros();
        if k < 3 {
            gf[k] = 1.0;
        } else {
            gn[k - 3] = 1.0;
        }
        reverse(body, joints, &t, &gf, &gn)
    });
    (value, grads)
}

fn forward(body: &Body<f64>, joints: &[JointState<f64>; NSEG], path_acceleration: &Vec3<f64>) -> Tape {
    let mut t = Tape {
        rot: [Mat3::identity(); NSEG],
        world: [Mat3::identity(); NSEG],
        va: zeros3(),
        vl: zeros3(),
        aa: zeros3(),
        al: zeros3(),
        al_shifted: zeros3(),
        acc: zeros3(),
        shift: Vec3::zeros(),
        pa: zeros3(),
        pl: zeros3(),
        fa: zeros3(),
        fl: zeros3(),
    };
    for i in 0..NSEG {
        let j = &joints[i];
        t.rot[i] = rotation_matrix(&j.q);
        match PARENT[i] {
            None => {
                t.world[i] = t.rot[i];
                t.va[i] = j.omega;
                t.aa[i] = j.omega_dot;
            }
            Some(p) => {
                let (e, r) = (t.rot[i].transpose(), body.joint_offset[i]);
                t.world[i] = t.world[p] * t.rot[i];
                t.va[i] = e * t.va[p] + j.omega;
                t.vl[i] = e * (t.vl[p] - r.cross(&t.va[p]));
                t.aa[i] = e * t.aa[p] + j.omega_dot + t.va[i].cross(&j.omega);
                t.al[i] = e * (t.al[p] - r.cross(&t.aa[p])) + t.vl[i].cross(&j.omega);
            }
        }
    }
    let mut ca = Vec3::zeros();
    for i in 0..NSEG {
        let (va, c) = (t.va[i], body.com[i]);
        t.acc[i] = t.al[i] + va.cross(&t.vl[i]) + t.aa[i].cross(&c) + va.cross(&va.cross(&c));
        ca += t.world[i] * t.acc[i] * (body.mass[i] / body.total_mass);
    }
    t.shift = path_acceleration - ca - body.gravity;
    for i in 0..NSEG {
        t.al_shifted[i] = t.al[i] + t.world[i].transpose() * t.shift;
        let s = &body.spatial_inertia[i];
        let (va, vl, aa, al) = (t.va[i], t.vl[i], t.aa[i], t.al_shifted[i]);
        t.pa[i] = s.i_origin * va + s.h.cross(&vl);
        t.pl[i] = vl * s.mass - s.h.cross(&va);
        t.fa[i] = s.i_origin * aa + s.h.cross(&al) + va.cross(&t.pa[i]) + vl.cross(&t.pl[i]);
        t.fl[i] = al * s.mass - s.h.cross(&aa) + va.cross(&t.pl[i]);
    }
    for i in (1..NSEG).rev() {
        let p = PARENT[i].expect("non-root");
        let (rot, r) = (t.rot[i], body.joint_offset[i]);
        let lin = rot * t.fl[i];
        t.fa[p] += rot * t.fa[i] + r.cross(&lin);
        t.fl[p] += lin;
    }
    t
}

/// One reverse sweep for the output cotangent (force part `gf`, moment part `gn`, world axes).
fn reverse(
    body: &Body<f64>,
    joints: &[JointState<f64>; NSEG],
    t: &Tape,
    gf: &Vec3<f64>,
    gn: &Vec3<f64>,
) -> StateGradient {
    let mut rot_bar = [Mat3::zeros(); NSEG];
    let mut world_bar = [Mat3::zeros(); NSEG];
    let (mut fa_bar, mut fl_bar) = (zeros3(), zeros3());
    // Output: (W_0 F_0.lin, W_0 F_0.ang).
    fl_bar[0] = t.world[0].transpose() * gf;
    fa_bar[0] = t.world[0].transpose() * gn;
    world_bar[0] += gf * t.fl[0].transpose() + gn * t.fa[0].transpose();
    // Backward accumulation F_p += (R F_i.ang + r x R F_i.lin, R F_i.lin), parents first in reverse.
    for i in 1..NSEG {
        let p = PARENT[i].expect("non-root");
        let (rot, r) = (t.rot[i], body.joint_offset[i]);
        let (ya, yl) = (fa_bar[p], fl_bar[p]);
        let ya_x_r = ya.cross(&r);
        fa_bar[i] += rot.transpose() * ya;
        fl_bar[i] += rot.transpose() * (yl + ya_x_r);
        rot_bar[i] += ya * t.fa[i].transpose() + (ya_x_r + yl) * t.fl[i].transpose();
    }
    let (mut va_bar, mut vl_bar, mut aa_bar, mut al_bar) = (zeros3(), zeros3(), zeros3(), zeros3());
    let mut shift_bar = Vec3::zeros();
    for i in 0..NSEG {
        let s = &body.spatial_inertia[i];
        let (va, vl) = (t.va[i], t.vl[i]);
        let (fa, fl) = (fa_bar[i], fl_bar[i]);
        // Net force: fa = I aa + h x al' + va x pa + vl x pl;  fl = m al' - h x aa + va x pl.
        aa_bar[i] += s.i_origin * fa + s.h.cross(&fl);
        let al_s_bar = fa.cross(&s.h) + fl * s.mass;
        let pa_bar = fa.cross(&va);
        let pl_bar = fa.cross(&vl) + fl.cross(&va);
        va_bar[i] += t.pa[i].cross(&fa) + t.pl[i].cross(&fl);
        vl_bar[i] += t.pl[i].cross(&fa);
        // Momentum: pa = I va + h x vl;  pl = m vl - h x va.
        va_bar[i] += s.i_origin * pa_bar + s.h.cross(&pl_bar);
        vl_bar[i] += pa_bar.cross(&s.h) + pl_bar * s.mass;
        // Shift: al' = al + W^T s.
        al_bar[i] += al_s_bar;
        shift_bar += t.world[i] * al_s_bar;
        world_bar[i] += t.shift * al_s_bar.transpose();
    }
    // shift = a_path - c_a - g;  c_a = sum (m_i / M) W_i acc_i.
    let path_bar = shift_bar;
    let ca_bar = -shift_bar;
    for i in 0..NSEG {
        let w = body.mass[i] / body.total_mass;
        world_bar[i] += ca_bar * t.acc[i].transpose() * w;
        let acc_bar = t.world[i].transpose() * ca_bar * w;
        // acc = al + va x vl + aa x c + va x (va x c).
        let (va, vl, c) = (t.va[i], t.vl[i], body.com[i]);
        al_bar[i] += acc_bar;
        va_bar[i] += vl.cross(&acc_bar) + acc_bar * va.dot(&c) + c * va.dot(&acc_bar) - va * (2.0 * c.dot(&acc_bar));
        vl_bar[i] += acc_bar.cross(&va);
        aa_bar[i] += c.cross(&acc_bar);
    }
    let mut g = StateGradient::default();
    // Accelerations, leaves first: aa_i = E aa_p + wd_i + va_i x w_i;  al_i = E (al_p - r x aa_p) + vl_i x w_i.
    for i in (1..NSEG).rev() {
        let p = PARENT[i].expect("non-root");
        let (rot, r, w) = (t.rot[i], body.joint_offset[i], joints[i].omega);
        let (ab, lb) = (aa_bar[i], al_bar[i]);
        g.omega_dot[i] += ab;
        aa_bar[p] += rot * ab;
        rot_bar[i] += t.aa[p] * ab.transpose();
        va_bar[i] += w.cross(&ab);
        g.omega[i] += ab.cross(&t.va[i]);
        let u = t.al[p] - r.cross(&t.aa[p]);
        let u_bar = rot * lb;
        rot_bar[i] += u * lb.transpose();
        al_bar[p] += u_bar;
        aa_bar[p] += r.cross(&u_bar);
        vl_bar[i] += w.cross(&lb);
        g.omega[i] += lb.cross(&t.vl[i]);
    }
    g.omega_dot[0] += aa_bar[0];
    // Velocities, leaves first: va_i = E va_p + w_i;  vl_i = E (vl_p - r x va_p).
    for i in (1..NSEG).rev() {
        let p = PARENT[i].expect("non-root");
        let (rot, r) = (t.rot[i], body.joint_offset[i]);
        g.omega[i] += va_bar[i];
        va_bar[p] += rot * va_bar[i];
        rot_bar[i] += t.va[p] * va_bar[i].transpose();
        let u = t.vl[p] - r.cross(&t.va[p]);
        let u_bar = rot * vl_bar[i];
        rot_bar[i] += u * vl_bar[i].transpose();
        vl_bar[p] += u_bar;
        va_bar[p] += r.cross(&u_bar);
    }
    g.omega[0] += va_bar[0];
    // World rotations, leaves first: W_i = W_p R_i.
    for i in (1..NSEG).rev() {
        let p = PARENT[i].expect("non-root");
        world_bar[p] += world_bar[i] * t.rot[i].transpose();
        rot_bar[i] += t.world[p].transpose() * world_bar[i];
    }
    rot_bar[0] += world_bar[0];
    for i in 0..NSEG {
        let m = t.rot[i].transpose() * rot_bar[i];
        g.rotation[i] = Vec3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)]);
    }
    g.path_acceleration = path_bar;
    g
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
        let (value, grads) = root_wrench_gradients(&body, &joints, &acc);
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
