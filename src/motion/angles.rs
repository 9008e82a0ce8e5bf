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

use crate::math::{axis_rotation, rotation_matrix, Quat, Vec3};
use crate::model::capacity::JointCapacity;
use crate::model::segments::seg;

/// Abduction (degrees) past which a joint's flexion and rotation are not told apart: towards 90 degrees (gimbal
/// lock) only their sum or difference is defined, and a limb circling a few degrees round the lock winds each of
/// them a whole turn. The joints' stops let go of a joint there, and its range is not judged on them.
pub const LOCK_ABDUCTION_DEG: f64 = 80.0;

/// A joint moment (the joint's own axes) as its components towards positive flexion, abduction and rotation.
pub fn anatomical_moment(joint: usize, moment: &Vec3<f64>) -> [f64; 3] {
    let sign = signs(joint);
    [sign[0] * moment.x, sign[1] * moment.z, sign[2] * moment.y]
}

/// Signs turning anatomical angles into rotations about the segment's x, z, y axes (also the signs that turn a
/// joint moment's x, z, y components into moments towards positive flexion, abduction, rotation).
pub fn signs(joint: usize) -> [f64; 3] {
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

/// The two angle triples [a, b, c] (rad) with R = Rx(a) Rz(b) Ry(c); at gimbal lock (|b| = 90 degrees) c is set to 0.
fn euler_xzy(q: &Quat<f64>) -> [[f64; 3]; 2] {
    let r = rotation_matrix(&q.normalize());
    let b = (-r[(0, 1)]).clamp(-1.0, 1.0).asin();
    let (a, c) = if b.cos() > 1e-9 {
        (r[(2, 1)].atan2(r[(1, 1)]), r[(0, 2)].atan2(r[(0, 0)]))
    } else {
        // Rx(a) Rz(+-pi/2): only a -+ c is determined; take c = 0 and read a from the remaining columns.
        (r[(2, 0)].atan2(r[(2, 2)]) * b.signum(), 0.0)
    };
    let pi = std::f64::consts::PI;
    [[a, b, c], [a + pi, pi - b, c + pi]]
}

/// The candidate angles closest to `near` (degrees): each angle may shift by whole turns.
fn closest(candidates: [[f64; 3]; 2], near: [f64; 3]) -> [f64; 3] {
    let unwrap = |x: f64, n: f64| x + 360.0 * ((n - x) / 360.0).round();
    let shifted = candidates.map(|c| std::array::from_fn(|i| unwrap(c[i].to_degrees(), near[i])));
    let dist = |c: &[f64; 3]| c.iter().zip(near).map(|(x, n)| (x - n).powi(2)).sum::<f64>();
    if dist(&shifted[0]) <= dist(&shifted[1]) {
        shifted[0]
    } else {
        shifted[1]
    }
}

/// [flexion, abduction, rotation] (degrees) of a joint quaternion: the inverse of [`joint_quaternion`], choosing
/// among the equivalent triples the one nearest `near` (the previous frame's angles, for continuity).
pub fn joint_angles(joint: usize, q: &Quat<f64>, near: [f64; 3]) -> [f64; 3] {
    let [sx, sz, sy] = signs(joint);
    // Angles a = sx flex, b = sz abd, c = sy rot; the signs are +-1, so dividing is multiplying.
    let [a, b, c] = xzy_angles(q, [sx * near[0], sz * near[1], sy * near[2]]);
    [sx * a, sz * b, sy * c]
}

/// A joint's angles (degrees) as its range of motion judges them, from angles followed from sample to sample
/// ([`joint_angles`], which keeps the choice between equivalent triples continuous): each within half a turn of
/// the middle of its range, so no reading spans more than a turn; flexion and rotation `None` where the
/// abduction is within [`LOCK_ABDUCTION_DEG`] of 90 degrees, where they are not defined apart.
pub fn range_reading(followed: [f64; 3], cap: &JointCapacity) -> [Option<f64>; 3] {
    let locked = followed[1].to_radians().cos().abs() < LOCK_ABDUCTION_DEG.to_radians().cos();
    std::array::from_fn(|a| {
        let [lo, hi] = cap.range[a];
        let middle = 0.5 * (lo + hi);
        // Inside half a turn of the middle the followed angle itself, to the bit.
        let x = followed[a] - middle;
        let wrapped = if x.abs() <= 180.0 { followed[a] } else { middle + x - 360.0 * (x / 360.0).round() };
        (a == 1 || !locked).then_some(wrapped)
    })
}

/// Angles [a, b, c] (degrees) with q = Rx(a) Rz(b) Ry(c) (BVH channels "Xrotation Zrotation Yrotation"), nearest
/// `near`.
pub fn xzy_angles(q: &Quat<f64>, near: [f64; 3]) -> [f64; 3] {
    closest(euler_xzy(q), near)
}

/// [somersault, tilt, twist] (degrees) of a root orientation: the inverse of [`root_quaternion`], nearest `near`.
pub fn root_angles(q: &Quat<f64>, near: [f64; 3]) -> [f64; 3] {
    let [a, b, c] = xzy_angles(q, [near[0], -near[1], near[2]]);
    [a, -b, c]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{rotation_angle_between, Vec3};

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
    fn angles_invert_the_quaternions() {
        let mut x = 0.3_f64;
        let mut next = || {
            x = (x * 997.0 + 0.123).fract();
            360.0 * x - 180.0
        };
        for _ in 0..200 {
            let a = [next(), 0.45 * next(), next()];
            let q = root_quaternion(a[0], a[1], a[2]);
            let back = root_angles(&q, a);
            assert!(a.iter().zip(back).all(|(u, v)| (u - v).abs() < 1e-7), "{a:?} {back:?}");
            for j in 1..crate::model::NSEG {
                let q = joint_quaternion(j, a);
                let b = joint_angles(j, &q, [0.0; 3]);
                let again = joint_quaternion(j, b);
                assert!(rotation_angle_between(&q, &again) < 1e-9, "joint {j}: {a:?} -> {b:?}");
                let near = joint_angles(j, &q, a);
                assert!(a.iter().zip(near).all(|(u, v)| (u - v).abs() < 1e-7), "joint {j}: {a:?} -> {near:?}");
            }
        }
        // Whole turns follow the reference: a somersault of 400 degrees reads back as 400 beside 390.
        let q = root_quaternion(400.0, 0.0, 0.0);
        assert!((root_angles(&q, [390.0, 0.0, 0.0])[0] - 400.0).abs() < 1e-9);
        // Gimbal lock still returns angles that rebuild the rotation.
        let q = root_quaternion(30.0, 90.0, 20.0);
        let b = root_angles(&q, [0.0; 3]);
        assert!(rotation_angle_between(&q, &root_quaternion(b[0], b[1], b[2])) < 1e-7);
    }

    #[test]
    fn a_limb_circling_near_the_gimbal_lock_reads_inside_a_turn() {
        use crate::model::capacity::joint_capacity;
        // Rx(-a) Rz(89) Ry(-a) (the left shoulder at [a, 89, a]) for a over a turn: the arm wobbles a degree round
        // its sideways pose while the followed flexion and rotation each wind a whole turn.
        let j = seg::UPPER_ARM_L;
        let cap = joint_capacity(j).unwrap();
        let mut followed = [45.0, 89.0, 45.0];
        let (mut least, mut greatest) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..=360 {
            let a = 45.0 + k as f64;
            let q = joint_quaternion(j, [a, 89.0, a]);
            followed = joint_angles(j, &q, followed);
            let read = range_reading(followed, cap);
            assert!(read[0].is_none() && read[2].is_none(), "flexion and rotation are not read at the lock");
            let abduction = read[1].unwrap();
            (least, greatest) = (least.min(abduction), greatest.max(abduction));
        }
        assert!(followed[0] > 400.0, "the followed flexion winds a turn ({followed:?})");
        assert!((least - 89.0).abs() < 1e-6 && (greatest - 89.0).abs() < 1e-6, "{least} {greatest}");
        // Clear of the lock every angle is read, within half a turn of its range's middle.
        let read = range_reading([45.0 + 720.0, 30.0, -370.0], cap);
        assert_eq!(read.map(|x| x.map(|x| (x * 1e9).round() / 1e9)), [Some(45.0), Some(30.0), Some(-10.0)]);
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
