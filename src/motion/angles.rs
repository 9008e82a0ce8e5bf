//! Joint angles as a coach reads them, converted to the quaternions of the model.
//!
//! Every joint takes [flexion, abduction, rotation] in degrees, applied in that order (flexion about the parent's
//! x axis, abduction about the new z axis, rotation about the segment's own long axis y). Signs per joint:
//! - hips, shoulders: flexion swings the limb forward (and up); abduction away from the midline; rotation is
//!   internal rotation (the front of the limb turns towards the midline).
//! - knees: flexion swings the shank backward. Elbows: flexion swings the forearm forward.
//! - ankles: flexion is plantarflexion (toes pointed).
//! - spine (thorax on abdomen), neck (head on thorax), lumbar (abdomen over pelvis): flexion bends forward,
//!   abduction bends to the athlete's left, rotation turns to the left.
//!
//! The root takes somersault (+ forward), tilt (+ head to the athlete's left) and twist (+ to the left, anticlockwise
//! seen from above), composed as q = Rx(somersault) Rz(-tilt) Ry(twist): the somersault about the world's lateral
//! axis, the twist about the body's long axis (Yeadon's somersault-tilt-twist angles).

use crate::math::{axis_rotation, Quat};
use crate::model::segments::seg;

/// Signs turning anatomical angles into rotations about the segment's x, z, y axes.
fn signs(joint: usize) -> [f64; 3] {
    use seg::*;
    match joint {
        PELVIS => [-1.0, 1.0, -1.0],
        THORAX | HEAD => [1.0, -1.0, 1.0],
        THIGH_L | UPPER_ARM_L => [-1.0, 1.0, -1.0],
        THIGH_R | UPPER_ARM_R => [-1.0, -1.0, 1.0],
        SHANK_L | FOOT_L => [1.0, 1.0, -1.0],
        SHANK_R | FOOT_R => [1.0, -1.0, 1.0],
        FOREARM_L => [-1.0, 1.0, -1.0],
        FOREARM_R => [-1.0, -1.0, 1.0],
        _ => panic!("joint {joint} has no anatomical angles (the root uses root_quaternion)"),
    }
}

/// Quaternion of a (non-root) joint from [flexion, abduction, rotation] in degrees.
pub fn joint_quaternion(joint: usize, angles_deg: [f64; 3]) -> Quat<f64> {
    let [sx, sz, sy] = signs(joint);
    let [flex, abd, rot] = angles_deg.map(f64::to_radians);
    axis_rotation(0, sx * flex) * axis_rotation(2, sz * abd) * axis_rotation(1, sy * rot)
}

/// World orientation of the root from somersault, tilt and twist in degrees.
pub fn root_quaternion(somersault_deg: f64, tilt_deg: f64, twist_deg: f64) -> Quat<f64> {
    axis_rotation(0, somersault_deg.to_radians())
        * axis_rotation(2, -tilt_deg.to_radians())
        * axis_rotation(1, twist_deg.to_radians())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{rotation_matrix, Vec3};

    fn distal_direction(joint: usize, angles: [f64; 3], rest: Vec3<f64>) -> Vec3<f64> {
        rotation_matrix(&joint_quaternion(joint, angles)) * rest
    }

    #[test]
    fn anatomical_signs_move_limbs_the_named_way() {
        let down = -Vec3::y();
        // Hip and shoulder flexion swing the limb forward (+z).
        assert!(distal_direction(seg::THIGH_L, [45.0, 0.0, 0.0], down).z > 0.5);
        assert!(distal_direction(seg::UPPER_ARM_R, [45.0, 0.0, 0.0], down).z > 0.5);
        // Knee flexion swings the shank backward.
        assert!(distal_direction(seg::SHANK_R, [45.0, 0.0, 0.0], down).z < -0.5);
        // Abduction moves the left limb to +x (the athlete's left), the right one to -x.
        assert!(distal_direction(seg::UPPER_ARM_L, [0.0, 45.0, 0.0], down).x > 0.5);
        assert!(distal_direction(seg::UPPER_ARM_R, [0.0, 45.0, 0.0], down).x < -0.5);
        // Plantarflexion points the toes (+z at rest) down.
        assert!(distal_direction(seg::FOOT_L, [45.0, 0.0, 0.0], Vec3::z()).y < -0.5);
        // Spine flexion bends the thorax forward; neck rotation turns the face (+z) to the left (+x).
        assert!(distal_direction(seg::THORAX, [45.0, 0.0, 0.0], Vec3::y()).z > 0.5);
        assert!(distal_direction(seg::HEAD, [0.0, 0.0, 45.0], Vec3::z()).x > 0.5);
    }

    #[test]
    fn root_angles_follow_the_stated_senses() {
        let head = |s, t, w| rotation_matrix(&root_quaternion(s, t, w)) * Vec3::y();
        let face = |s, t, w| rotation_matrix(&root_quaternion(s, t, w)) * Vec3::z();
        assert!(head(45.0, 0.0, 0.0).z > 0.5, "forward somersault: head goes forward");
        assert!(head(0.0, 30.0, 0.0).x > 0.4, "positive tilt: head to the athlete's left");
        assert!(face(0.0, 0.0, 45.0).x > 0.5, "positive twist: face turns left");
    }
}
