//! A motion capture (BVH) retargeted onto the 14 segments: which capture joint drives which segment, the rest-pose
//! correction between the two skeletons, every frame's joint rotations (continuous move-format angles) and the
//! centre of mass our body would have in that pose.
//!
//! Our segment i follows capture joint b(i): its world orientation is W_i = G_b(i) A_i, where G is the capture
//! joint's world rotation and A_i the rest correction, the smallest rotation taking our segment's rest direction
//! (towards its distal joint) onto the capture bone's rest direction (so a capture in T-pose drives our
//! arms-down reference correctly). Joint rotations follow as q_i = W_parent(i)^-1 W_i.
//!
//! Captures are y-up by convention, but some tools write z-up (Blender's exporter, for one). The file's up axis is
//! the coordinate axis closest to its rest pose's pelvis-to-head direction; a fixed rotation C turns that axis into
//! our y, and W_i = C G_b(i) A_i, positions C p.

use std::collections::BTreeMap;

use super::problem::CaptureProblem;
use crate::bvh::Bvh;
use crate::dynamics::{centre_of_mass, forward_pass, Gravity, Kinematics, MotionSample};
use crate::math::{exp_rv, Quat, Vec3};
use crate::model::segments::seg;
use crate::model::{Body, NSEG, PARENT, SEGMENT_NAMES};
use crate::motion::angles::{joint_angles, root_angles};

/// Capture joint names each segment takes by default, in order of preference, normalised (see [`normalise`]):
/// our own export's names, then the CMU database's (as converted to BVH), then Mixamo's, then common variants.
const BUILTIN_NAMES: [&[&str]; NSEG] = [
    &["abdomen", "lowerback", "spine", "spine01"],
    &["pelvis", "hips", "hip", "root"],
    &["thighl", "leftupleg", "lthigh", "leftthigh", "lupleg", "lhip"],
    &["shankl", "leftleg", "lshin", "leftshin", "leftlowleg", "lknee", "leftknee"],
    &["footl", "leftfoot", "lfoot", "leftankle", "lankle"],
    &["thighr", "rightupleg", "rthigh", "rightthigh", "rupleg", "rhip"],
    &["shankr", "rightleg", "rshin", "rightshin", "rightlowleg", "rknee", "rightknee"],
    &["footr", "rightfoot", "rfoot", "rightankle", "rankle"],
    &["thorax", "spine2", "chest", "spine1", "upperback"],
    &["head"],
    &["upperarml", "leftarm", "luparm", "leftuparm", "lshldr", "lupperarm", "leftupperarm"],
    &["forearml", "leftforearm", "llowarm", "leftlowarm", "lforearm", "lelbow", "leftelbow"],
    &["upperarmr", "rightarm", "ruparm", "rightuparm", "rshldr", "rupperarm", "rightupperarm"],
    &["forearmr", "rightforearm", "rlowarm", "rightlowarm", "rforearm", "relbow", "rightelbow"],
];

/// The segment whose proximal joint marks each segment's distal end (None: a chain's last segment, or the pelvis,
/// whose distal end is the midpoint of the hips).
const DISTAL: [Option<usize>; NSEG] = {
    use seg::*;
    [
        Some(THORAX),
        None,
        Some(SHANK_L),
        Some(FOOT_L),
        None,
        Some(SHANK_R),
        Some(FOOT_R),
        None,
        Some(HEAD),
        None,
        Some(FOREARM_L),
        None,
        Some(FOREARM_R),
        None,
    ]
};

/// Lower-case letters and digits only, after any namespace prefix ("mixamorig:LeftArm" -> "leftarm").
pub fn normalise(name: &str) -> String {
    let base = name.rsplit(':').next().unwrap_or(name);
    base.chars().filter(char::is_ascii_alphanumeric).map(|c| c.to_ascii_lowercase()).collect()
}

/// Which capture joint drives each segment: the built-in names, with `overrides` (segment name -> capture joint
/// name, exact) taking precedence.
pub fn map_joints(bvh: &Bvh, overrides: &BTreeMap<String, String>) -> Result<[usize; NSEG], CaptureProblem> {
    let names: Vec<String> = bvh.joints.iter().map(|j| normalise(&j.name)).collect();
    let mut out = [usize::MAX; NSEG];
    for (segment, joint) in overrides {
        let i = SEGMENT_NAMES.iter().position(|n| n == segment).ok_or_else(|| CaptureProblem::UnknownSegment {
            segment: segment.clone(),
            segments: SEGMENT_NAMES.iter().map(|&n| n.to_owned()).collect(),
        })?;
        out[i] = bvh.joint(joint).ok_or_else(|| CaptureProblem::NoSuchJoint {
            joint: joint.clone(),
            segment: segment.clone(),
            joints: joint_list(bvh),
        })?;
    }
    let mut missing = Vec::new();
    for i in 0..NSEG {
        if out[i] == usize::MAX {
            match BUILTIN_NAMES[i].iter().find_map(|c| names.iter().position(|n| n == c)) {
                Some(b) => out[i] = b,
                None => missing.push(SEGMENT_NAMES[i].to_owned()),
            }
        }
    }
    if !missing.is_empty() {
        return Err(CaptureProblem::Unmapped { segments: missing, joints: joint_list(bvh) });
    }
    for i in 0..NSEG {
        if let Some(j) = (0..i).find(|&j| out[j] == out[i]) {
            return Err(CaptureProblem::SharedJoint {
                joint: bvh.joints[out[i]].name.clone(),
                first: SEGMENT_NAMES[j].into(),
                second: SEGMENT_NAMES[i].into(),
            });
        }
    }
    Ok(out)
}

fn joint_list(bvh: &Bvh) -> Vec<String> {
    bvh.joints.iter().map(|j| j.name.clone()).collect()
}

/// The smallest rotation taking direction `from` onto direction `to` (identity when either is zero).
fn rotation_between(from: Vec3<f64>, to: Vec3<f64>) -> Quat<f64> {
    let (Some(a), Some(b)) = (from.try_normalize(1e-12), to.try_normalize(1e-12)) else {
        return Quat::identity();
    };
    let axis = a.cross(&b);
    let angle = axis.norm().atan2(a.dot(&b));
    if angle < 1e-12 {
        return Quat::identity();
    }
    let axis = axis.try_normalize(1e-12).unwrap_or_else(|| {
        // Opposite directions: any axis perpendicular to a.
        let p = if a.x.abs() < 0.9 { Vec3::x() } else { Vec3::y() };
        a.cross(&p).normalize()
    });
    exp_rv(&(axis * angle))
}

/// First nonzero offset below a capture joint (its bone's direction at rest), through its first children.
fn bone_direction(bvh: &Bvh, joint: usize) -> Vec3<f64> {
    let mut j = joint;
    for _ in 0..bvh.joints.len() {
        let child = (0..bvh.joints.len()).find(|&c| bvh.joints[c].parent == Some(j));
        match child {
            Some(c) if Vec3::from(bvh.joints[c].offset).norm() > 1e-9 => return Vec3::from(bvh.joints[c].offset),
            Some(c) => j = c,
            None => return bvh.joints[j].end_site.map_or(Vec3::zeros(), Vec3::from),
        }
    }
    Vec3::zeros()
}

/// Rest directions of every segment, ours (body frames) and the capture's (file units).
fn rest_directions(bvh: &Bvh, map: &[usize; NSEG], body: &Body, up: Vec3<f64>) -> [(Vec3<f64>, Vec3<f64>); NSEG] {
    let rest = bvh.rest_positions();
    std::array::from_fn(|i| {
        let (ours, theirs) = match (DISTAL[i], i) {
            (Some(d), _) => (body.joint_offset[d], rest[map[d]] - rest[map[i]]),
            (None, seg::PELVIS) => {
                let (l, r) = (seg::THIGH_L, seg::THIGH_R);
                let mid = (rest[map[l]] + rest[map[r]]) * 0.5;
                ((body.joint_offset[l] + body.joint_offset[r]) * 0.5, mid - rest[map[i]])
            }
            (None, seg::HEAD) => (Vec3::y(), bone_direction(bvh, map[i])),
            (None, seg::FOOT_L | seg::FOOT_R) => {
                // Only the foot's heading counts: captures put the toe joint lower than the ankle by different
                // amounts, while both rest poses stand flat.
                let t = bone_direction(bvh, map[i]);
                (Vec3::z(), t - up * t.dot(&up))
            }
            (None, _) => (-Vec3::y(), bone_direction(bvh, map[i])),
        };
        (ours, theirs)
    })
}

/// The coordinate axis (as a signed unit vector) nearest the capture's rest pelvis-to-head direction.
fn up_axis(bvh: &Bvh, map: &[usize; NSEG]) -> Result<Vec3<f64>, CaptureProblem> {
    let rest = bvh.rest_positions();
    let up = rest[map[seg::HEAD]] - rest[map[seg::PELVIS]];
    let k = (0..3).max_by(|&a, &b| up[a].abs().total_cmp(&up[b].abs())).unwrap_or(1);
    if up[k].abs() < 1e-9 {
        return Err(CaptureProblem::HeadAtPelvis);
    }
    let mut axis = Vec3::zeros();
    axis[k] = up[k].signum();
    Ok(axis)
}

/// Name of a signed axis, as "+y".
fn axis_name(a: &Vec3<f64>) -> String {
    let k = (0..3).find(|&k| a[k] != 0.0).unwrap_or(1);
    format!("{}{}", if a[k] > 0.0 { '+' } else { '-' }, ['x', 'y', 'z'][k])
}

/// Metres per capture unit: our legs' length over the capture's (hip to knee to ankle, both legs).
fn scale(bvh: &Bvh, map: &[usize; NSEG], body: &Body) -> Result<f64, CaptureProblem> {
    let rest = bvh.rest_positions();
    let (mut ours, mut theirs) = (0.0, 0.0);
    for (hip, knee, ankle) in [(seg::THIGH_L, seg::SHANK_L, seg::FOOT_L), (seg::THIGH_R, seg::SHANK_R, seg::FOOT_R)] {
        ours += body.joint_offset[knee].norm() + body.joint_offset[ankle].norm();
        theirs += (rest[map[knee]] - rest[map[hip]]).norm() + (rest[map[ankle]] - rest[map[knee]]).norm();
    }
    if theirs < 1e-9 {
        return Err(CaptureProblem::NoLegs);
    }
    Ok(ours / theirs)
}

/// A capture on our skeleton.
#[derive(Clone, Debug)]
pub struct Capture {
    /// s between frames.
    pub frame_time: f64,
    /// poses[f][i]: joint i's rotation in frame f (root: world orientation).
    pub poses: Vec<[Quat<f64>; NSEG]>,
    /// angles[f][i]: the same as move-format angles in degrees (root: somersault, tilt, twist), continuous from
    /// frame to frame.
    pub angles: Vec<[[f64; 3]; NSEG]>,
    /// World position of our root (the abdomen's proximal joint) in each frame, m.
    pub root_position: Vec<Vec3<f64>>,
    /// Centre of mass of our body in each frame's pose, m.
    pub com: Vec<Vec3<f64>>,
    /// Capture joint name driving each segment.
    pub mapping: [String; NSEG],
    /// Metres per capture unit.
    pub scale: f64,
    /// The file's up axis ("+y" for the usual BVH, "+z" for a z-up one).
    pub up_axis: String,
}

impl Capture {
    pub fn frame_count(&self) -> usize {
        self.poses.len()
    }

    /// Retargets every frame of `bvh` onto `body`.
    pub fn from_bvh(bvh: &Bvh, overrides: &BTreeMap<String, String>, body: &Body) -> Result<Self, CaptureProblem> {
        let map = map_joints(bvh, overrides)?;
        let scale = scale(bvh, &map, body)?;
        let up = up_axis(bvh, &map)?;
        let to_ours = rotation_between(up, Vec3::y());
        let to_ours_m = crate::math::rotation_matrix(&to_ours);
        let correction: [Quat<f64>; NSEG] = rest_directions(bvh, &map, body, up).map(|(o, t)| rotation_between(o, t));
        let frames = bvh.frame_count();
        let mut c = Self {
            frame_time: bvh.frame_time,
            poses: Vec::with_capacity(frames),
            angles: Vec::with_capacity(frames),
            root_position: Vec::with_capacity(frames),
            com: Vec::with_capacity(frames),
            mapping: map.map(|b| bvh.joints[b].name.clone()),
            scale,
            up_axis: axis_name(&up),
        };
        let mut kin = Kinematics::default();
        let mut near = [[0.0; 3]; NSEG];
        for f in 0..frames {
            let g = bvh.world_poses(f);
            let world: [Quat<f64>; NSEG] = std::array::from_fn(|i| to_ours * g[map[i]].rotation * correction[i]);
            let q: [Quat<f64>; NSEG] =
                std::array::from_fn(|i| PARENT[i].map_or(world[i], |p| world[p].conjugate() * world[i]).normalize());
            let angles: [[f64; 3]; NSEG] =
                std::array::from_fn(
                    |i| {
                        if i == 0 {
                            root_angles(&q[i], near[i])
                        } else {
                            joint_angles(i, &q[i], near[i])
                        }
                    },
                );
            near = angles;
            let root = to_ours_m * g[map[0]].position * scale;
            let mut s = MotionSample::rest();
            s.root_position = root;
            for i in 0..NSEG {
                s.joints[i].q = q[i];
            }
            forward_pass(body, &s, Gravity::Excluded, &mut kin);
            c.com.push(centre_of_mass(body, &kin)[0]);
            c.root_position.push(root);
            c.poses.push(q);
            c.angles.push(angles);
        }
        Ok(c)
    }

    /// Least-squares ballistic fit of the centre of mass over frames `first..=last`, with time measured from
    /// `first`: take-off position and velocity, and the RMS distance of the captured centre of mass from the arc.
    pub fn ballistic_fit(&self, first: usize, last: usize, gravity: Vec3<f64>) -> (Vec3<f64>, Vec3<f64>, f64) {
        let n = (last - first + 1) as f64;
        let t = |f: usize| (f - first) as f64 * self.frame_time;
        // c(t) - g t^2 / 2 = p + v t: one straight-line fit per axis.
        let (mut st, mut stt) = (0.0, 0.0);
        let (mut sy, mut sty) = (Vec3::zeros(), Vec3::zeros());
        for f in first..=last {
            let y = self.com[f] - gravity * (0.5 * t(f) * t(f));
            st += t(f);
            stt += t(f) * t(f);
            sy += y;
            sty += y * t(f);
        }
        let det = n * stt - st * st;
        let (p, v) = if det.abs() < 1e-15 {
            (sy / n, Vec3::zeros())
        } else {
            ((sy * stt - sty * st) / det, (sty * n - sy * st) / det)
        };
        let sq: f64 =
            (first..=last).map(|f| (self.com[f] - (p + v * t(f) + gravity * (0.5 * t(f) * t(f)))).norm_squared()).sum();
        (p, v, (sq / n).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_between_turns_one_direction_onto_another() {
        let pairs =
            [(Vec3::y(), Vec3::x()), (Vec3::new(1.0, 2.0, 3.0), Vec3::new(-3.0, 0.5, 1.0)), (Vec3::y(), -Vec3::y())];
        for (a, b) in pairs {
            let q = rotation_between(a, b);
            let turned = crate::math::rotation_matrix(&q) * a.normalize();
            assert!((turned - b.normalize()).norm() < 1e-12, "{a:?} -> {b:?}");
        }
        assert_eq!(rotation_between(Vec3::y(), Vec3::y() * 3.0), Quat::identity());
    }

    #[test]
    fn names_normalise_across_conventions() {
        assert_eq!(normalise("mixamorig:LeftUpLeg"), "leftupleg");
        assert_eq!(normalise("thigh_l"), "thighl");
        assert_eq!(normalise("L_Thigh"), "lthigh");
    }
}
