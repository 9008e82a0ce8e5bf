//! Our skeleton and a motion written as BVH: joints named after the segments they move, offsets in centimetres
//! from the body's proportions, every joint rotating by "Xrotation Zrotation Yrotation" (the order of the move
//! format's angles), the root also translating. Frames span take-off to landing, both included.

use crate::bvh::{write, Channel, Joint};
use crate::dynamics::Workspace;
use crate::model::anthropometry::{FOOT_HEEL_BEHIND_ANKLE, FOOT_SOLE_BELOW_ANKLE};
use crate::model::segments::seg;
use crate::model::{Body, ParameterSet, NSEG, PARENT, SEGMENT_NAMES};
use crate::motion::angles::xzy_angles;
use crate::motion::Motion;

/// Centimetres per metre: BVH readers (Blender among them) expect centimetre-scale skeletons.
pub const BVH_UNITS_PER_METRE: f64 = 100.0;
/// Frame rate of an export unless asked otherwise (frames per second).
pub const DEFAULT_BVH_FPS: f64 = 60.0;
use crate::limits::BVH_FPS_RANGE;

const ROTATIONS: [Channel; 3] = [Channel::Xrotation, Channel::Zrotation, Channel::Yrotation];

/// End of a chain's last segment in its own frame (m): the toe at the sole, the top of the head, the hand's end.
fn end_site(i: usize, length: f64) -> Option<[f64; 3]> {
    match i {
        seg::FOOT_L | seg::FOOT_R => {
            Some([0.0, -FOOT_SOLE_BELOW_ANKLE * length, (1.0 - FOOT_HEEL_BEHIND_ANKLE) * length])
        }
        seg::HEAD => Some([0.0, length, 0.0]),
        seg::FOREARM_L | seg::FOREARM_R => Some([0.0, -length, 0.0]),
        _ => None,
    }
}

/// The skeleton: one BVH joint per segment, in tree order.
pub fn skeleton(params: &ParameterSet, body: &Body) -> Vec<Joint> {
    let cm = |v: [f64; 3]| v.map(|x| x * BVH_UNITS_PER_METRE);
    (0..NSEG)
        .map(|i| {
            let mut channels = ROTATIONS.to_vec();
            if i == 0 {
                channels.splice(0..0, [Channel::Xposition, Channel::Yposition, Channel::Zposition]);
            }
            let o = body.joint_offset[i];
            Joint {
                name: SEGMENT_NAMES[i].to_owned(),
                parent: PARENT[i],
                offset: cm([o.x, o.y, o.z]),
                channels,
                end_site: end_site(i, params.segments[i].length).map(cm),
            }
        })
        .collect()
}

/// Frame count and frame time for a flight at `fps` frames per second: the frame time is exactly 1 / fps (so a clip
/// plays at its real speed beside a video of the same rate), frames from take-off on, the last within one frame
/// time of landing (at it when the flight time is a whole number of frames).
pub fn frame_grid(flight_time: f64, fps: f64) -> Result<(usize, f64), String> {
    let (lo, hi) = BVH_FPS_RANGE;
    if !(fps.is_finite() && (lo..=hi).contains(&fps)) {
        return Err(format!("frame rate must be from {lo} to {hi} frames per second, got {fps}"));
    }
    // The slack keeps a flight of a whole number of frames (2.04 s at 100 fps) from losing its landing frame to
    // rounding.
    let frames = (flight_time * fps + 1e-9).floor() + 1.0;
    if !(frames.is_finite() && frames <= crate::bvh::MAX_FRAMES as f64) {
        return Err(format!(
            "{flight_time} s at {fps} frames per second would be {frames} frames; a BVH file has at most {}",
            crate::bvh::MAX_FRAMES
        ));
    }
    Ok((frames as usize, 1.0 / fps))
}

/// The motion as a BVH file at `fps` frames per second.
pub fn motion_to_bvh(params: &ParameterSet, body: &Body, motion: &Motion<f64>, fps: f64) -> Result<String, String> {
    let (frames, dt) = frame_grid(motion.flight_time(), fps)?;
    let mut ws = Workspace::default();
    let mut near = [[0.0; 3]; NSEG];
    let rows: Vec<Vec<f64>> = (0..frames)
        .map(|f| {
            let t = motion.times[0] + f as f64 * dt;
            let s = motion.sample(body, t, &mut ws);
            let p = s.root_position * BVH_UNITS_PER_METRE;
            let mut row = vec![p.x, p.y, p.z];
            for i in 0..NSEG {
                near[i] = xzy_angles(&s.joints[i].q, near[i]);
                row.extend_from_slice(&near[i]);
            }
            row
        })
        .collect();
    Ok(write(&skeleton(params, body), dt, &rows))
}
