//! BVH export and import: round trips through our own skeleton, a hand-written capture in the CMU naming, and
//! hostile input.

use std::collections::BTreeMap;

use salto::bvh::{channel_rotation, parse};
use salto::capture::to_bvh::{motion_to_bvh, BVH_UNITS_PER_METRE};
use salto::capture::to_move::{move_from_capture, suggest_keyframes, CaptureWarning, FIT_TOLERANCE_DEG};
use salto::capture::{Capture, CaptureProblem};
use salto::math::{rotation_angle_between, Vec3};
use salto::model::{joint_index, Body, ParameterSet, NSEG};
use salto::motion::{library_move, Motion};

fn m3() -> (ParameterSet, Body, salto::motion::Move, Motion<f64>) {
    let p = ParameterSet::default();
    let body = Body::new(&p).unwrap();
    let m = library_move("M3").unwrap();
    let motion = Motion::interpolate(&m, &body).unwrap();
    (p, body, m, motion)
}

#[test]
fn written_motion_reads_back_to_the_same_rotations_and_root_path() {
    let (p, body, _, motion) = m3();
    let text = motion_to_bvh(&p, &body, &motion, 60.0).unwrap();
    let bvh = parse(&text).unwrap();
    let frames = bvh.frame_count();
    let dt = bvh.frame_time;
    // Exactly the asked rate (2.04 s at 60 fps is 122.4 frame times: the last frame 0.4 of one before landing).
    assert_eq!(dt, 1.0 / 60.0);
    let last = (frames - 1) as f64 * dt;
    assert!(last <= motion.flight_time() && motion.flight_time() - last < dt, "frames span the flight");
    let mut ws = salto::dynamics::Workspace::default();
    let mut worst: f64 = 0.0;
    for f in 0..frames {
        let s = motion.sample(&body, f as f64 * dt, &mut ws);
        let row = &bvh.values[f * bvh.channel_count..(f + 1) * bvh.channel_count];
        let root = Vec3::new(row[0], row[1], row[2]) / BVH_UNITS_PER_METRE;
        assert!((root - s.root_position).norm() < 1e-12, "frame {f}: root position");
        for i in 0..NSEG {
            let at = 3 + 3 * i;
            let q = channel_rotation(&bvh.joints[i].channels, &row[at - if i == 0 { 3 } else { 0 }..at + 3]);
            worst = worst.max(rotation_angle_between(&q, &s.joints[i].q));
        }
    }
    assert!(worst < 1e-9, "joint rotations agree to {worst:e} rad");
}

#[test]
fn our_own_export_imports_back_into_the_same_move() {
    let (p, body, m, motion) = m3();
    let bvh = parse(&motion_to_bvh(&p, &body, &motion, 100.0).unwrap()).unwrap();
    let capture = Capture::from_bvh(&bvh, &BTreeMap::new(), &body).unwrap();
    assert!((capture.scale - 1.0 / BVH_UNITS_PER_METRE).abs() < 1e-12);
    let mut ws = salto::dynamics::Workspace::default();
    for f in (0..capture.frame_count()).step_by(7) {
        let s = motion.sample(&body, (f as f64 * bvh.frame_time).min(motion.flight_time()), &mut ws);
        for i in 0..NSEG {
            assert!(rotation_angle_between(&capture.poses[f][i], &s.joints[i].q) < 1e-9, "frame {f} joint {i}");
        }
    }
    let last = capture.frame_count() - 1;
    let (keys, worst) = suggest_keyframes(&capture, 0, last).unwrap_or_else(|e| panic!("{e}"));
    assert!(worst <= FIT_TOLERANCE_DEG, "suggested keyframes fit the capture within {worst} degrees");
    let (imported, report) = move_from_capture(&capture, &keys, body.gravity, "M3bvh", "M3 from BVH").unwrap();
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    // The ballistic fit of the centre of mass recovers the take-off the motion was made from.
    assert!(report.ballistic_rms < 1e-9, "the exported centre of mass is ballistic: {}", report.ballistic_rms);
    assert!((imported.takeoff_velocity() - m.takeoff_velocity()).norm() < 1e-7);
    assert!((imported.takeoff_position() - m.takeoff_position()).norm() < 1e-7);
    assert!((imported.flight_time() - m.flight_time()).abs() < 1e-12);
    // The imported move interpolates to a motion close to the original in every frame.
    let again = Motion::interpolate(&imported, &body).unwrap();
    for f in 0..=last {
        let t = (f as f64 * bvh.frame_time).min(m.flight_time());
        let (a, b) = (again.joint_states(t), motion.joint_states(t));
        for i in 0..NSEG {
            let d = rotation_angle_between(&a[i].q, &b[i].q).to_degrees();
            assert!(d <= FIT_TOLERANCE_DEG + 0.01, "frame {f} joint {i}: {d} degrees");
        }
    }
}

#[test]
fn a_capture_whose_centre_of_mass_is_not_ballistic_is_flagged_as_data() {
    // A capture that includes contact (here: the centre of mass lifted by up to 0.3 m mid-flight, as a bounce
    // would) cannot be one flight; the report says so as a warning the page can word in its language.
    let (p, body, _, motion) = m3();
    let bvh = parse(&motion_to_bvh(&p, &body, &motion, 100.0).unwrap()).unwrap();
    let mut capture = Capture::from_bvh(&bvh, &BTreeMap::new(), &body).unwrap();
    let last = capture.frame_count() - 1;
    let (keys, _) = suggest_keyframes(&capture, 0, last).unwrap();
    for (f, c) in capture.com.iter_mut().enumerate() {
        c.y += 0.3 * (std::f64::consts::PI * f as f64 / last as f64).sin();
    }
    let (_, report) = move_from_capture(&capture, &keys, body.gravity, "bounce", "bounce").unwrap();
    let [CaptureWarning::NotBallistic { rms, limit }] = report.warnings[..] else {
        panic!("one warning expected: {:?}", report.warnings)
    };
    assert!(rms > limit && (rms - report.ballistic_rms).abs() < 1e-12, "{rms} {limit}");
    assert!(report.warnings[0].to_string().contains("choose the airborne frames"));
}

#[test]
fn a_capture_in_cmu_naming_maps_and_corrects_its_t_pose() {
    let p = ParameterSet::default();
    let body = Body::new(&p).unwrap();
    let bvh = parse(include_str!("fixtures/cmu_names.bvh")).unwrap();
    let c = Capture::from_bvh(&bvh, &BTreeMap::new(), &body).unwrap();
    let expected_map = [
        ("abdomen", "LowerBack"),
        ("pelvis", "Hips"),
        ("thigh_l", "LeftUpLeg"),
        ("shank_r", "RightLeg"),
        ("foot_l", "LeftFoot"),
        ("thorax", "Spine1"),
        ("head", "Head"),
        ("upper_arm_l", "LeftArm"),
        ("forearm_r", "RightForeArm"),
    ];
    for (segment, joint) in expected_map {
        let i = salto::model::segment_index(segment).unwrap();
        assert_eq!(c.mapping[i], joint, "{segment}");
    }
    // Scale from the legs: our thigh and shank against the file's 7.2 + 7.0 units.
    let ours = p.segments[2].length + p.segments[3].length;
    assert!((c.scale - ours / 14.2).abs() < 1e-12);
    assert!((c.root_position[0] - Vec3::new(0.0, 20.0 * c.scale, 0.0)).norm() < 1e-12);

    let angle = |f: usize, joint: &str, k: usize| c.angles[f][joint_index(joint).unwrap()][k];
    // Frame 0 is the file's T-pose: our arms (hanging at rest) come out abducted 90 degrees, all else at rest.
    for f in 0..4 {
        assert!((angle(f, "shoulder_l", 1) - 90.0).abs() < 1e-9, "frame {f}");
        assert!((angle(f, "shoulder_r", 1) - 90.0).abs() < 1e-9, "frame {f}");
    }
    let others_at_rest = |f: usize, except: &[(&str, usize)]| {
        for j in 0..NSEG {
            for k in 0..3 {
                let name = salto::model::JOINT_NAMES[j];
                let skip = name.starts_with("shoulder") && k == 1 || except.contains(&(name, k));
                if !skip {
                    assert!(c.angles[f][j][k].abs() < 1e-9, "frame {f}: {name}[{k}] = {}", c.angles[f][j][k]);
                }
            }
        }
    };
    others_at_rest(0, &[]);
    // Frame 1: LeftUpLeg Xrotation -45 swings the thigh forward: hip flexion 45.
    assert!((angle(1, "hip_l", 0) - 45.0).abs() < 1e-9);
    others_at_rest(1, &[("hip_l", 0)]);
    // Frame 2: Hips Yrotation 90 turns the whole body to its left: twist 90.
    assert!((angle(2, "root", 2) - 90.0).abs() < 1e-9);
    others_at_rest(2, &[("root", 2)]);
    // Frame 3: LeftForeArm Yrotation -90 swings the T-posed forearm forward: elbow flexion 90.
    assert!((angle(3, "elbow_l", 0) - 90.0).abs() < 1e-9);
    others_at_rest(3, &[("elbow_l", 0)]);

    let (m, report) = move_from_capture(&c, &[0, 1, 2, 3], body.gravity, "cmu", "CMU fixture").unwrap();
    assert_eq!(m.keyframe_count(), 4);
    assert!((m.flight_time() - 0.3).abs() < 1e-12);
    assert_eq!(report.mapping["thigh_l"], "LeftUpLeg");
}

#[test]
fn a_joint_map_overrides_and_unknown_names_are_explained() {
    let body = Body::new(&ParameterSet::default()).unwrap();
    let bvh = parse(include_str!("fixtures/cmu_names.bvh")).unwrap();
    let map = BTreeMap::from([("thorax".to_owned(), "Spine".to_owned())]);
    let c = Capture::from_bvh(&bvh, &map, &body).unwrap();
    assert_eq!(c.mapping[8], "Spine");
    let bad = BTreeMap::from([("thorax".to_owned(), "Chest".to_owned())]);
    match Capture::from_bvh(&bvh, &bad, &body).unwrap_err() {
        CaptureProblem::NoSuchJoint { joint, segment, joints } => {
            assert_eq!((joint.as_str(), segment.as_str()), ("Chest", "thorax"));
            assert!(joints.iter().any(|j| j == "Spine1"), "{joints:?}");
        }
        e => panic!("{e}"),
    }
    let bad = BTreeMap::from([("tail".to_owned(), "Spine".to_owned())]);
    let e = Capture::from_bvh(&bvh, &bad, &body).unwrap_err();
    assert!(matches!(&e, CaptureProblem::UnknownSegment { segment, .. } if segment == "tail"), "{e}");
    let renamed = include_str!("fixtures/cmu_names.bvh").replace("LeftUpLeg", "Femur_L");
    match Capture::from_bvh(&parse(&renamed).unwrap(), &BTreeMap::new(), &body).unwrap_err() {
        CaptureProblem::Unmapped { segments, joints } => {
            assert_eq!(segments, ["thigh_l"]);
            assert!(joints.iter().any(|j| j == "Femur_L"), "{joints:?}");
        }
        e => panic!("{e}"),
    }
}

#[test]
fn bad_keyframe_choices_are_refused() {
    let body = Body::new(&ParameterSet::default()).unwrap();
    let c =
        Capture::from_bvh(&parse(include_str!("fixtures/cmu_names.bvh")).unwrap(), &BTreeMap::new(), &body).unwrap();
    let g = body.gravity;
    let refused = |frames: &[usize]| move_from_capture(&c, frames, g, "x", "x").unwrap_err();
    assert_eq!(refused(&[0]), CaptureProblem::TooFewKeyframes { count: 1 });
    assert_eq!(refused(&[0, 2, 1, 3]), CaptureProblem::KeyframesOutOfOrder { before: 2, after: 1 });
    let max = c.frame_count() - 1;
    assert_eq!(refused(&[0, max + 1]), CaptureProblem::FrameRange { first: 0, last: max + 1, max });
}

/// A small deterministic generator for the fuzz tests.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

#[test]
fn mutated_and_random_files_never_panic() {
    let body = Body::new(&ParameterSet::default()).unwrap();
    let base = include_str!("fixtures/cmu_names.bvh").as_bytes().to_vec();
    let alphabet = b" \n{}-.0123456789eEJOINTRootEndSiteCHANNELSXrotation:Frames";
    let mut rng = Lcg(7);
    let (mut parsed, mut imported) = (0, 0);
    for case in 0..3000 {
        let mut bytes = if case % 10 == 0 {
            (0..rng.below(400)).map(|_| alphabet[rng.below(alphabet.len())]).collect()
        } else {
            base.clone()
        };
        for _ in 0..1 + rng.below(4) {
            if bytes.is_empty() {
                break;
            }
            let at = rng.below(bytes.len());
            match rng.below(4) {
                0 => bytes[at] = alphabet[rng.below(alphabet.len())],
                1 => {
                    bytes.remove(at);
                }
                2 => bytes.truncate(at),
                _ => bytes.insert(at, alphabet[rng.below(alphabet.len())]),
            }
        }
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(bvh) = parse(&text) {
            parsed += 1;
            if let Ok(c) = Capture::from_bvh(&bvh, &BTreeMap::new(), &body) {
                imported += 1;
                if let Ok((keys, _)) = suggest_keyframes(&c, 0, c.frame_count() - 1) {
                    let _ = move_from_capture(&c, &keys, body.gravity, "fuzz", "fuzz");
                }
            }
        } else {
            let e = parse(&text).unwrap_err();
            assert!(e.line >= 1 && !e.to_string().is_empty());
        }
    }
    assert!(parsed > 100 && imported > 50, "the mutations leave some files readable: {parsed} {imported}");
}

#[test]
fn a_z_up_file_written_by_blender_imports_to_the_motion_it_came_from() {
    // `salto export M5 --bvh --fps 30`, imported into Blender 3.4 (y up, scale 0.01) and exported again by Blender:
    // z up, six decimals, position channels on every joint (scripts/check-blender.sh made it).
    let p = ParameterSet::default();
    let body = Body::new(&p).unwrap();
    let m = library_move("M5").unwrap();
    let motion = Motion::interpolate(&m, &body).unwrap();
    let bvh = parse(include_str!("fixtures/blender_m5.bvh")).unwrap();
    let c = Capture::from_bvh(&bvh, &BTreeMap::new(), &body).unwrap();
    assert_eq!(c.up_axis, "+z");
    let frames = c.frame_count();
    let dt = m.flight_time() / (frames - 1) as f64;
    let mut ws = salto::dynamics::Workspace::default();
    let (mut rotation, mut position): (f64, f64) = (0.0, 0.0);
    for f in 0..frames {
        let s = motion.sample(&body, f as f64 * dt, &mut ws);
        for i in 0..NSEG {
            rotation = rotation.max(rotation_angle_between(&c.poses[f][i], &s.joints[i].q));
        }
        position = position.max((c.root_position[f] - s.root_position).norm());
    }
    // Blender keeps single precision and writes six decimals (of degrees and of centimetres).
    assert!(rotation < 1e-4, "joint rotations agree to {rotation:e} rad");
    assert!(position < 1e-4, "root positions agree to {position:e} m");
    let (keys, _) = suggest_keyframes(&c, 0, frames - 1).unwrap();
    let (imported, report) = move_from_capture(&c, &keys, body.gravity, "M5blender", "M5 via Blender").unwrap();
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    assert!((imported.takeoff_velocity() - m.takeoff_velocity()).norm() < 0.01);
    assert!((imported.flight_time() - m.flight_time()).abs() < 1e-3, "Blender rounds the frame time to 1e-6 s");
}

#[test]
fn the_export_frame_count_is_bounded_before_anything_is_allocated() {
    use salto::capture::to_bvh::frame_grid;
    let (frames, dt) = frame_grid(10.0, 1000.0).unwrap();
    assert_eq!(frames, 10_001);
    assert!((dt - 1e-3).abs() < 1e-15);
    let e = frame_grid(2000.0, 1000.0).unwrap_err();
    assert!(e.contains("at most") && e.contains(&salto::bvh::MAX_FRAMES.to_string()), "{e}");
    assert!(frame_grid(f64::INFINITY, 60.0).is_err());
}

/// M3 exported at 100 frames per second with its frames repeated `times` over: `2 times` somersaults.
fn repeated_m3(times: usize) -> String {
    let (p, body, _, motion) = m3();
    let text = motion_to_bvh(&p, &body, &motion, 100.0).unwrap();
    let (head, rest) = text.split_once("Frames:").unwrap();
    let mut lines = rest.lines();
    let count: usize = lines.next().unwrap().trim().parse().unwrap();
    let frame_time = lines.next().unwrap().to_owned();
    let frames: Vec<&str> = lines.filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(frames.len(), count);
    let all: Vec<&str> = (0..times).flat_map(|_| frames.iter().copied()).collect();
    format!("{head}Frames: {}\n{frame_time}\n{}\n", all.len(), all.join("\n"))
}

#[test]
fn a_capture_with_many_turns_gets_at_most_the_documented_keyframes() {
    use salto::capture::to_move::MAX_KEYFRAMES;
    let body = Body::new(&ParameterSet::default()).unwrap();
    let c = Capture::from_bvh(&parse(&repeated_m3(4)).unwrap(), &BTreeMap::new(), &body).unwrap();
    match suggest_keyframes(&c, 0, c.frame_count() - 1) {
        Ok((keys, _)) => assert!(keys.len() <= MAX_KEYFRAMES, "{} keyframes", keys.len()),
        Err(e) => assert!(matches!(e, CaptureProblem::Move { .. }), "{e}"),
    }
    // Longer than any flight: refused by its frames and duration before any fitting.
    let long = Capture::from_bvh(&parse(&repeated_m3(5)).unwrap(), &BTreeMap::new(), &body).unwrap();
    let e = suggest_keyframes(&long, 0, long.frame_count() - 1).unwrap_err();
    assert!(matches!(e, CaptureProblem::FlightTooLong { first: 0, .. }), "{e}");
}
