//! The body description the algorithms read: tree, joint offsets, masses, centres of mass and inertias, derived
//! once from a validated [`ParameterSet`]. Immutable during evaluation (the per-call buffers live elsewhere).

use super::anthropometry as anthro;
use super::params::{ParamError, ParameterSet};
use super::segments::{seg, NSEG, PARENT};
use super::solids::segment_semi_axes;
use crate::math::{Mat3, Real, Vec3};
use crate::spatial::Inertia;

#[derive(Clone, Debug)]
pub struct Body<T: Real = f64> {
    /// Joint origin of each segment in its parent's frame (zero for the root).
    pub joint_offset: [Vec3<T>; NSEG],
    pub mass: [T; NSEG],
    /// Centre of mass in the segment frame.
    pub com: [Vec3<T>; NSEG],
    /// Inertia tensor about the centre of mass, segment axes.
    pub inertia_com: [Mat3<T>; NSEG],
    /// Spatial inertia about the segment frame's origin.
    pub spatial_inertia: [Inertia<T>; NSEG],
    pub gravity: Vec3<T>,
    pub total_mass: T,
    /// Semi-axes of each segment's solid ([`super::solids`]), segment axes: the body's outline, as the page draws it
    /// and as contact with the bed is measured.
    pub solids: [[f64; 3]; NSEG],
    /// Each segment's length (m), from its proximal joint.
    pub lengths: [f64; NSEG],
}

/// Which way a segment extends from its proximal joint in the reference pose.
fn axis_direction(i: usize) -> f64 {
    match i {
        seg::ABDOMEN | seg::THORAX | seg::HEAD => 1.0,
        _ => -1.0,
    }
}

impl Body<f64> {
    /// Builds the body from a parameter set, validating it first.
    pub fn new(p: &ParameterSet) -> Result<Self, ParamError> {
        p.validate()?;
        let len: [f64; NSEG] = std::array::from_fn(|i| p.segments[i].length);
        let half_hip = 0.5 * p.hip_width;
        let half_shoulder = 0.5 * p.shoulder_width;
        let joint_offset: [Vec3<f64>; NSEG] = std::array::from_fn(|i| match i {
            seg::ABDOMEN | seg::PELVIS => Vec3::zeros(),
            seg::THIGH_L => Vec3::new(half_hip, -len[seg::PELVIS], 0.0),
            seg::THIGH_R => Vec3::new(-half_hip, -len[seg::PELVIS], 0.0),
            seg::THORAX => Vec3::new(0.0, len[seg::ABDOMEN], 0.0),
            seg::HEAD => Vec3::new(0.0, len[seg::THORAX], 0.0),
            seg::UPPER_ARM_L => Vec3::new(half_shoulder, len[seg::THORAX], 0.0),
            seg::UPPER_ARM_R => Vec3::new(-half_shoulder, len[seg::THORAX], 0.0),
            // Shanks, feet and forearms hang from the distal end of their parent.
            _ => Vec3::new(0.0, -len[PARENT[i].expect("non-root")], 0.0),
        });
        let com: [Vec3<f64>; NSEG] = std::array::from_fn(|i| {
            let f = anthro::com_fraction(i);
            match i {
                seg::FOOT_L | seg::FOOT_R => Vec3::new(
                    0.0,
                    -0.5 * anthro::FOOT_SOLE_BELOW_ANKLE * len[i],
                    (f - anthro::FOOT_HEEL_BEHIND_ANKLE) * len[i],
                ),
                _ => Vec3::new(0.0, axis_direction(i) * f * len[i], 0.0),
            }
        });
        let mass: [f64; NSEG] = std::array::from_fn(|i| p.segments[i].mass);
        let inertia_com: [Mat3<f64>; NSEG] =
            std::array::from_fn(|i| Mat3::from_diagonal(&Vec3::from(p.segments[i].inertia)));
        let spatial_inertia = std::array::from_fn(|i| Inertia::from_com(mass[i], com[i], inertia_com[i]));
        Ok(Self {
            joint_offset,
            mass,
            com,
            inertia_com,
            spatial_inertia,
            gravity: Vec3::from(p.gravity),
            total_mass: mass.iter().sum(),
            solids: segment_semi_axes(p),
            lengths: len,
        })
    }

    /// The same body over another scalar type (dual numbers for derivatives).
    pub fn cast<U: Real + From<f64>>(&self) -> Body<U> {
        let v = |x: &Vec3<f64>| x.map(U::from);
        Body {
            joint_offset: self.joint_offset.each_ref().map(v),
            mass: self.mass.map(U::from),
            com: self.com.each_ref().map(v),
            inertia_com: self.inertia_com.each_ref().map(|m| m.map(U::from)),
            spatial_inertia: self.spatial_inertia.each_ref().map(|s| s.cast()),
            gravity: v(&self.gravity),
            total_mass: U::from(self.total_mass),
            solids: self.solids,
            lengths: self.lengths,
        }
    }
}
