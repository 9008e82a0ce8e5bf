//! What a human joint can do: its range of motion and its strength per anatomical axis, in the angles of
//! `motion::angles` ([flexion, abduction, rotation], degrees, each joint's signs as there) and in N m for an athlete
//! of [`STRENGTH_REFERENCE_MASS`], scaled in proportion to body mass. A plausibility envelope for the physics
//! check, not one athlete's measurement; docs/physics-check.md gives the sources and the choices.

use super::segments::{seg, NSEG};

/// The three anatomical axes of every joint, in the order of the angle triples.
pub const AXES: [&str; 3] = ["flexion", "abduction", "rotation"];

/// Body mass (kg) the strength table is stated for.
pub const STRENGTH_REFERENCE_MASS: f64 = 70.0;

/// How many times stronger than the table a body of `body_mass` (kg) is: strength scales in proportion to mass.
pub fn mass_scale(body_mass: f64) -> f64 {
    body_mass / STRENGTH_REFERENCE_MASS
}

/// The largest force (N, at the reference mass) a hand holding a shin in a tuck exerts on it, in any direction:
/// four fifths of the median peak grip of adult men, 51 kg (Dodds et al., PLoS ONE 9:e113637, 2014), since a hand
/// round a shin pulls with its fingers hooked rather than squeezing a dynamometer.
pub const GRIP_STRENGTH: f64 = 400.0;

/// The largest force (N) a hand's grip exerts for a body of `mass_scale` times the reference mass: grip strength
/// scaled with body mass, as the joints' strength is.
pub fn grip_limit(mass_scale: f64) -> f64 {
    GRIP_STRENGTH * mass_scale
}

/// One joint's envelope.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointCapacity {
    /// [least, greatest] angle (degrees) per axis.
    pub range: [[f64; 2]; 3],
    /// The largest moment (N m, at the reference mass) that drives each axis towards its negative and its positive
    /// angles: `[[extension, flexion], [adduction, abduction], [rotation -, rotation +]]` for most joints.
    pub strength: [[f64; 2]; 3],
}

const HIP: JointCapacity = JointCapacity {
    range: [[-30.0, 140.0], [-30.0, 50.0], [-45.0, 45.0]],
    strength: [[250.0, 150.0], [150.0, 150.0], [70.0, 70.0]],
};
// Knee flexion swings the shank backward; its negative side is extension (hyperextension past 5 degrees refused).
// Side bending and twist are a hinge's few degrees.
const KNEE: JointCapacity = JointCapacity {
    range: [[-5.0, 150.0], [-5.0, 5.0], [-10.0, 10.0]],
    strength: [[250.0, 130.0], [60.0, 60.0], [30.0, 30.0]],
};
// Ankle flexion is plantarflexion, its negative side dorsiflexion.
const ANKLE: JointCapacity = JointCapacity {
    range: [[-20.0, 50.0], [-25.0, 25.0], [-15.0, 15.0]],
    strength: [[50.0, 150.0], [40.0, 40.0], [20.0, 20.0]],
};
const SHOULDER: JointCapacity = JointCapacity {
    range: [[-60.0, 180.0], [-30.0, 180.0], [-90.0, 70.0]],
    strength: [[100.0, 100.0], [100.0, 100.0], [60.0, 60.0]],
};
// Elbow rotation is the forearm's pronation and supination.
const ELBOW: JointCapacity = JointCapacity {
    range: [[-5.0, 150.0], [-5.0, 5.0], [-90.0, 90.0]],
    strength: [[60.0, 70.0], [40.0, 40.0], [15.0, 15.0]],
};
const LUMBAR: JointCapacity = JointCapacity {
    range: [[-30.0, 60.0], [-25.0, 25.0], [-15.0, 15.0]],
    strength: [[250.0, 150.0], [150.0, 150.0], [80.0, 80.0]],
};
const SPINE: JointCapacity = JointCapacity {
    range: [[-25.0, 40.0], [-25.0, 25.0], [-35.0, 35.0]],
    strength: [[250.0, 150.0], [150.0, 150.0], [80.0, 80.0]],
};
const NECK: JointCapacity = JointCapacity {
    range: [[-60.0, 50.0], [-45.0, 45.0], [-80.0, 80.0]],
    strength: [[50.0, 40.0], [40.0, 40.0], [20.0, 20.0]],
};

/// The envelope of the joint that moves segment `i`; `None` for the root, which is not a joint of the body.
impl JointCapacity {
    /// The strength (N m) of axis `a` for a moment component `along` (towards the positive side when > 0), for a
    /// body of `mass_scale` times the reference mass.
    pub fn limit(&self, a: usize, along: f64, mass_scale: f64) -> f64 {
        self.strength[a][usize::from(along > 0.0)] * mass_scale
    }

    /// The share of its strength that a moment component `along` (N m) on axis `a` asks of the joint of a body of
    /// `mass_scale` times the reference mass: above 1 past it.
    pub fn share(&self, a: usize, along: f64, mass_scale: f64) -> f64 {
        along.abs() / self.limit(a, along, mass_scale)
    }

    /// The share of its strength that a whole moment `along` (N m per axis, [flexion, abduction, rotation]) asks
    /// of the joint of a body of `mass_scale` times the reference mass: the root of the axes' squared shares, each
    /// against the strength of its own direction. Its level set at 1 is an ellipsoid per octant with the single-axis
    /// strengths as semi-axes, the shape measured for moments between the principal directions
    /// (docs/physics-check.md); where the other axes are zero it is one axis's share.
    pub fn combined_share(&self, along: [f64; 3], mass_scale: f64) -> f64 {
        (0..3).map(|a| self.share(a, along[a], mass_scale).powi(2)).sum::<f64>().sqrt()
    }

    /// How far (degrees) angles from `least` to `greatest` on axis `a` reach past its range; 0 inside.
    pub fn excess(&self, a: usize, least: f64, greatest: f64) -> f64 {
        let [lo, hi] = self.range[a];
        (lo - least).max(greatest - hi).max(0.0)
    }
}

pub fn joint_capacity(i: usize) -> Option<&'static JointCapacity> {
    use seg::*;
    const TABLE: [Option<&JointCapacity>; NSEG] = {
        let mut t = [None; NSEG];
        t[PELVIS] = Some(&LUMBAR);
        t[THIGH_L] = Some(&HIP);
        t[SHANK_L] = Some(&KNEE);
        t[FOOT_L] = Some(&ANKLE);
        t[THIGH_R] = Some(&HIP);
        t[SHANK_R] = Some(&KNEE);
        t[FOOT_R] = Some(&ANKLE);
        t[THORAX] = Some(&SPINE);
        t[HEAD] = Some(&NECK);
        t[UPPER_ARM_L] = Some(&SHOULDER);
        t[FOREARM_L] = Some(&ELBOW);
        t[UPPER_ARM_R] = Some(&SHOULDER);
        t[FOREARM_R] = Some(&ELBOW);
        t
    };
    TABLE[i]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_moments_share_is_taken_against_the_strength_of_its_own_direction() {
        let hip = joint_capacity(seg::THIGH_L).unwrap();
        // 200 N m of extension is within the hip extensors' 250, past the flexors' 150; a heavier body is stronger.
        assert!((hip.share(0, -200.0, 1.0) - 0.8).abs() < 1e-12);
        assert!((hip.share(0, 200.0, 1.0) - 200.0 / 150.0).abs() < 1e-12);
        assert!((hip.share(0, 200.0, 2.0) - 100.0 / 150.0).abs() < 1e-12);
    }

    #[test]
    fn a_whole_moments_share_combines_the_axes_on_an_ellipsoid() {
        let hip = joint_capacity(seg::THIGH_L).unwrap();
        // One axis alone is that axis's share; 0.6 of flexion strength with 0.8 of adduction strength is all of it,
        // each axis taken against its own direction (150 N m flexion, 150 N m adduction, 250 N m extension).
        assert!((hip.combined_share([-200.0, 0.0, 0.0], 1.0) - 0.8).abs() < 1e-12);
        assert!((hip.combined_share([90.0, -120.0, 0.0], 1.0) - 1.0).abs() < 1e-12);
        assert!((hip.combined_share([-150.0, 120.0, 0.0], 1.0) - 1.0).abs() < 1e-12);
        assert!((hip.combined_share([90.0, -120.0, 0.0], 2.0) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn every_joint_but_the_root_has_an_envelope_that_holds_the_standing_pose() {
        assert!(joint_capacity(seg::ABDOMEN).is_none());
        for i in 1..NSEG {
            let c = joint_capacity(i).expect("every joint has an envelope");
            for axis in 0..3 {
                let [lo, hi] = c.range[axis];
                assert!(lo < 0.0 && hi > 0.0, "segment {i} axis {axis}: the reference pose must be inside");
                assert!(c.strength[axis].iter().all(|&s| s > 0.0));
            }
        }
    }
}
