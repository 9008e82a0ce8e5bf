//! A motion: one quaternion curve per joint on shared keyframe knots, and the root translation that keeps the
//! centre of mass on its ballistic path (paper section 5.3): B(t) = s(t) - s'(t), with s'(t) the centre of mass the
//! rotations alone produce with the root held at the origin. Velocity and acceleration of B follow exactly from the
//! same forward pass, so the total linear momentum changes by gravity alone.

use super::com_path::ComPath;
use super::move_file::Move;
use crate::curve::{fit_curve, Knots, QuatCurve};
use crate::dynamics::{centre_of_mass, forward_pass, Gravity, MotionSample, Workspace};
use crate::math::{Quat, Real};
use crate::model::{Body, JOINT_NAMES, NSEG};

#[derive(Clone, Debug)]
pub struct Motion<T: Real> {
    pub times: Vec<T>,
    pub knots: Knots<T>,
    pub curves: [QuatCurve<T>; NSEG],
    pub com_path: ComPath<T>,
}

/// The full state at time t of the motion given by `curves` on `knots` with its centre of mass on `path`: joint
/// rotations from the curves, root translation from the centre of mass. `ws` is scratch space (its kinematics are
/// overwritten).
pub fn sample_motion<T: Real>(
    body: &Body<T>,
    knots: &Knots<T>,
    curves: &[QuatCurve<T>; NSEG],
    path: &ComPath<T>,
    t: T,
    ws: &mut Workspace<T>,
) -> MotionSample<T> {
    let basis = knots.cumulative(t);
    let mut s = MotionSample::rest();
    for (joint, curve) in s.joints.iter_mut().zip(curves) {
        *joint = curve.eval(&basis);
    }
    // Root at the origin, at rest: the centre of mass then moves by the rotations alone.
    forward_pass(body, &s, Gravity::Excluded, &mut ws.kin);
    let [c, cv, ca] = centre_of_mass(body, &ws.kin);
    s.root_position = path.position(t) - c;
    s.root_velocity = path.velocity(t) - cv;
    s.root_acceleration = path.acceleration - ca;
    s
}

impl<T: Real> Motion<T> {
    /// A motion from keyframe times and each joint's curve (`times.len() + 2` control points each).
    pub fn new(times: Vec<T>, curves: [QuatCurve<T>; NSEG], com_path: ComPath<T>) -> Self {
        let knots = Knots::from_times(&times);
        Self { times, knots, curves, com_path }
    }

    pub fn flight_time(&self) -> T {
        self.times[self.times.len() - 1]
    }

    /// The full state at time t (see [`sample_motion`]).
    pub fn sample(&self, body: &Body<T>, t: T, ws: &mut Workspace<T>) -> MotionSample<T> {
        sample_motion(body, &self.knots, &self.curves, &self.com_path, t, ws)
    }
}

impl Motion<f64> {
    /// The keyframe interpolation of a move: every joint's curve fitted through its keyframes.
    pub fn interpolate(m: &Move, body: &Body<f64>) -> Result<Self, String> {
        let mut curves = Vec::with_capacity(NSEG);
        for i in 0..NSEG {
            let keys: Vec<Quat<f64>> = m.keys.iter().map(|k| k[i]).collect();
            let curve = fit_curve(&m.times, &keys)
                .map_err(|e| format!("move '{}', joint '{}': {e}", m.id(), JOINT_NAMES[i]))?;
            curves.push(curve);
        }
        let curves: [QuatCurve<f64>; NSEG] = curves.try_into().expect("one curve per joint");
        let path = ComPath::ballistic(m.takeoff_position(), m.takeoff_velocity(), body.gravity);
        Ok(Self::new(m.times.clone(), curves, path))
    }
}
