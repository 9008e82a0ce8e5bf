//! Spatial (6-D) vector algebra after Featherstone, "Rigid Body Dynamics Algorithms" (2008), chapter 2.
//!
//! Motion vectors are (angular, linear) = (omega, v_O): the body's angular velocity and the velocity of the body-fixed
//! point that coincides with the frame origin O. Force vectors are (moment about O, force). A [`Xform`] maps
//! coordinates from frame A to frame B.

use crate::math::{skew, Mat3, Real, Vec3};

/// A spatial motion vector (velocity or acceleration).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion<T: Real> {
    pub ang: Vec3<T>,
    pub lin: Vec3<T>,
}

/// A spatial force vector (wrench): moment about the frame origin and force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Force<T: Real> {
    pub ang: Vec3<T>,
    pub lin: Vec3<T>,
}

impl<T: Real> Motion<T> {
    pub fn zero() -> Self {
        Self { ang: Vec3::zeros(), lin: Vec3::zeros() }
    }

    pub fn new(ang: Vec3<T>, lin: Vec3<T>) -> Self {
        Self { ang, lin }
    }

    /// Motion cross product v x m (Featherstone's crm).
    pub fn cross_motion(&self, m: &Motion<T>) -> Motion<T> {
        Motion { ang: self.ang.cross(&m.ang), lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang) }
    }

    /// Force cross product v x* f (Featherstone's crf).
    pub fn cross_force(&self, f: &Force<T>) -> Force<T> {
        Force { ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin), lin: self.ang.cross(&f.lin) }
    }
}

impl<T: Real> std::ops::Add for Motion<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self { ang: self.ang + o.ang, lin: self.lin + o.lin }
    }
}

impl<T: Real> Force<T> {
    pub fn zero() -> Self {
        Self { ang: Vec3::zeros(), lin: Vec3::zeros() }
    }
}

impl<T: Real> Default for Force<T> {
    fn default() -> Self {
        Force::zero()
    }
}

impl<T: Real> std::ops::Add for Force<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self { ang: self.ang + o.ang, lin: self.lin + o.lin }
    }
}

impl<T: Real> std::ops::AddAssign for Force<T> {
    fn add_assign(&mut self, o: Self) {
        self.ang += o.ang;
        self.lin += o.lin;
    }
}

/// Plucker transform from frame A to frame B: `e` rotates A coordinates into B coordinates, `r` is the position of
/// B's origin relative to A's origin, in A coordinates (Featherstone's B_X_A = rot(E) xlt(r)).
#[derive(Clone, Copy, Debug)]
pub struct Xform<T: Real> {
    pub e: Mat3<T>,
    pub r: Vec3<T>,
}

impl<T: Real> Xform<T> {
    pub fn identity() -> Self {
        Self { e: Mat3::identity(), r: Vec3::zeros() }
    }

    /// B_X_A m: a motion vector from A to B coordinates.
    pub fn apply_motion(&self, m: &Motion<T>) -> Motion<T> {
        Motion { ang: self.e * m.ang, lin: self.e * (m.lin - self.r.cross(&m.ang)) }
    }

    /// (B_X_A)^T f = A_X*_B f: a force vector from B back to A coordinates.
    pub fn inv_apply_force(&self, f: &Force<T>) -> Force<T> {
        let lin = self.e.transpose() * f.lin;
        Force { ang: self.e.transpose() * f.ang + self.r.cross(&lin), lin }
    }
}

/// Spatial inertia of a rigid body about its frame origin: mass, first moment h = m c, and the rotational inertia
/// about the origin (Featherstone eq. 2.63).
#[derive(Clone, Copy, Debug)]
pub struct Inertia<T: Real> {
    pub mass: T,
    pub h: Vec3<T>,
    pub i_origin: Mat3<T>,
}

impl<T: Real> Inertia<T> {
    /// From mass, centre of mass `com` (frame coordinates) and the inertia tensor about the centre of mass.
    pub fn from_com(mass: T, com: Vec3<T>, i_com: Mat3<T>) -> Self {
        let cx = skew(&com);
        Self { mass, h: com * mass, i_origin: i_com - cx * cx * mass }
    }

    /// I v: the momentum of a body moving with spatial velocity v.
    pub fn mul(&self, v: &Motion<T>) -> Force<T> {
        Force { ang: self.i_origin * v.ang + self.h.cross(&v.lin), lin: v.lin * self.mass - self.h.cross(&v.ang) }
    }

    /// Converts the scalar type (e.g. f64 body data into dual numbers).
    pub fn cast<U: Real + From<T>>(&self) -> Inertia<U> {
        Inertia { mass: self.mass.into(), h: self.h.map(Into::into), i_origin: self.i_origin.map(Into::into) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{exp_rv, rotation_matrix};

    fn sample_xform() -> Xform<f64> {
        Xform { e: rotation_matrix(&exp_rv(&Vec3::new(0.3, -0.7, 1.1))), r: Vec3::new(0.2, -0.4, 0.9) }
    }

    #[test]
    fn power_is_invariant_under_change_of_frame() {
        // f . v is frame independent: (X^T f_B) . v_A == f_B . (X v_A).
        let x = sample_xform();
        let v = Motion::new(Vec3::new(1.0, 2.0, -0.5), Vec3::new(-0.3, 0.8, 0.1));
        let f = Force { ang: Vec3::new(0.4, -1.2, 2.0), lin: Vec3::new(3.0, 0.5, -1.0) };
        let vb = x.apply_motion(&v);
        let fa = x.inv_apply_force(&f);
        let pa = fa.ang.dot(&v.ang) + fa.lin.dot(&v.lin);
        let pb = f.ang.dot(&vb.ang) + f.lin.dot(&vb.lin);
        assert!((pa - pb).abs() < 1e-12);
    }

    #[test]
    fn kinetic_energy_of_point_mass_matches_classical() {
        // A point mass at c moving with spatial velocity v: T = 1/2 m |v_O + omega x c|^2.
        let m: f64 = 2.5;
        let com = Vec3::new(0.1, -0.3, 0.2);
        let inertia = Inertia::from_com(m, com, Mat3::zeros());
        let v = Motion::new(Vec3::new(0.7, -1.1, 0.4), Vec3::new(0.2, 0.5, -0.9));
        let p = inertia.mul(&v);
        let spatial_t = 0.5 * (p.ang.dot(&v.ang) + p.lin.dot(&v.lin));
        let vc = v.lin + v.ang.cross(&com);
        assert!((spatial_t - 0.5 * m * vc.norm_squared()).abs() < 1e-12);
    }
}
