//! Inverse dynamics by the recursive Newton-Euler algorithm (Featherstone 2008, section 5.3), with the root as a
//! floating base whose residual wrench is what the surroundings would have to supply.

use super::kinematics::{forward_pass, Gravity, Kinematics};
use super::state::MotionSample;
use crate::math::{Real, Vec3};
use crate::model::{Body, NSEG, PARENT};
use crate::spatial::Force;

/// A force and a moment (about a stated point, in stated axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrench<T: Real> {
    pub force: Vec3<T>,
    pub moment: Vec3<T>,
}

impl<T: Real> Wrench<T> {
    /// `[fx, fy, fz, mx, my, mz]`.
    pub fn to_array(&self) -> [T; 6] {
        [self.force.x, self.force.y, self.force.z, self.moment.x, self.moment.y, self.moment.z]
    }

    pub fn norm_squared(&self) -> T {
        self.force.norm_squared() + self.moment.norm_squared()
    }
}

/// Per-call buffers of inverse dynamics.
#[derive(Clone, Debug)]
pub struct Workspace<T: Real> {
    pub kin: Kinematics<T>,
    /// After `rnea`: the spatial force transmitted across each joint from parent to child, child coordinates at
    /// the joint origin. For the root: the residual wrench in root coordinates.
    pub f: [Force<T>; NSEG],
}

// Not derived: a derive would demand `T: Default`, which dual numbers do not implement.
impl<T: Real> Default for Workspace<T> {
    fn default() -> Self {
        Self { kin: Kinematics::default(), f: [Force::zero(); NSEG] }
    }
}

impl<T: Real> Workspace<T> {
    /// The wrench from parent to child at joint `i` (child axes, about the joint origin), after `rnea`.
    pub fn joint_wrench(&self, i: usize) -> Wrench<T> {
        Wrench { force: self.f[i].lin, moment: self.f[i].ang }
    }
}

/// Runs inverse dynamics and returns the root residual wrench: force in world axes, moment about the root frame's
/// origin in world axes. Joint wrenches are left in `ws.f`.
pub fn rnea<T: Real>(body: &Body<T>, s: &MotionSample<T>, ws: &mut Workspace<T>) -> Wrench<T> {
    forward_pass(body, s, Gravity::AsBaseAcceleration, &mut ws.kin);
    backward_pass(body, ws)
}

/// The backward pass of [`rnea`] over kinematics already in `ws.kin` (accelerations including -g).
pub fn backward_pass<T: Real>(body: &Body<T>, ws: &mut Workspace<T>) -> Wrench<T> {
    let k = &ws.kin;
    for i in 0..NSEG {
        let inertia = &body.spatial_inertia[i];
        ws.f[i] = inertia.mul(&k.a[i]) + k.v[i].cross_force(&inertia.mul(&k.v[i]));
    }
    for i in (1..NSEG).rev() {
        let p = PARENT[i].expect("non-root segments have parents");
        let to_parent = k.x_parent[i].inv_apply_force(&ws.f[i]);
        ws.f[p] += to_parent;
    }
    let r0 = &k.rot_world[0];
    Wrench { force: r0 * ws.f[0].lin, moment: r0 * ws.f[0].ang }
}
