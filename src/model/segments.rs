//! The 14-segment tree of DESIGN.md section 2: names, parents and the joints that move them.
//!
//! Segment frames: x to the athlete's left, y up along the segment (from the proximal joint), z forward, with the
//! origin at the proximal joint. In the reference pose (every joint quaternion the identity) the athlete stands
//! upright facing +z with the arms hanging at the sides, and every frame is aligned with its parent's.

/// Number of rigid segments (and of ball joints: the root's world orientation counts as one).
pub const NSEG: usize = 14;

/// Index of the root segment (the abdomen).
pub const ROOT: usize = 0;

/// Segment indices in tree order: every parent comes before its children.
pub use salto_layout::seg;

/// Segment names as they appear in parameter files, exports and the command line.
pub const SEGMENT_NAMES: [&str; NSEG] = [
    "abdomen",
    "pelvis",
    "thigh_l",
    "shank_l",
    "foot_l",
    "thigh_r",
    "shank_r",
    "foot_r",
    "thorax",
    "head",
    "upper_arm_l",
    "forearm_l",
    "upper_arm_r",
    "forearm_r",
];

/// Parent of each segment; `None` for the root.
pub const PARENT: [Option<usize>; NSEG] = [
    None,
    Some(seg::ABDOMEN),
    Some(seg::PELVIS),
    Some(seg::THIGH_L),
    Some(seg::SHANK_L),
    Some(seg::PELVIS),
    Some(seg::THIGH_R),
    Some(seg::SHANK_R),
    Some(seg::ABDOMEN),
    Some(seg::THORAX),
    Some(seg::THORAX),
    Some(seg::UPPER_ARM_L),
    Some(seg::THORAX),
    Some(seg::UPPER_ARM_R),
];

/// Name of the joint that moves each segment, as used in move files. The root's "joint" is its world orientation.
pub const JOINT_NAMES: [&str; NSEG] = [
    "root",
    "lumbar",
    "hip_l",
    "knee_l",
    "ankle_l",
    "hip_r",
    "knee_r",
    "ankle_r",
    "spine",
    "neck",
    "shoulder_l",
    "elbow_l",
    "shoulder_r",
    "elbow_r",
];

/// Index of a segment by name.
pub fn segment_index(name: &str) -> Option<usize> {
    SEGMENT_NAMES.iter().position(|n| *n == name)
}

/// Index of the segment a joint moves, by joint name.
pub fn joint_index(name: &str) -> Option<usize> {
    JOINT_NAMES.iter().position(|n| *n == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parents_precede_children() {
        assert!(PARENT[ROOT].is_none());
        for (i, p) in PARENT.iter().enumerate().skip(1) {
            assert!(p.expect("only the root has no parent") < i);
        }
    }
}
