//! The renderer's view data: poses and centre of mass agree with the test's own kinematics, and the solids carry
//! the segments' inertia.

#![allow(clippy::needless_range_loop)]

mod common;

use salto::api::evaluate_request;
use salto::math::{axis_rotation, rotation_angle_between, rotation_matrix, Quat, Vec3};
use salto::model::solids::ellipsoid_semi_axes;
use salto::model::{Body, ParameterSet, NSEG, PARENT};
use salto::motion::{library_move, Motion};
use salto::view::{view_data, LOAD_FLOATS, POSE_FLOATS, SHAPE_FLOATS};

#[test]
fn segment_poses_match_independent_kinematics_and_rebuild_the_centre_of_mass() {
    let body = Body::new(&ParameterSet::default()).unwrap();
    let m = library_move("M7").unwrap();
    let motion = Motion::interpolate(&m, &body).unwrap();
    let r = evaluate_request(r#"{"move": "M7", "samples": 9}"#).unwrap();
    let v = &r.view;
    assert_eq!(v.times.len(), 9);
    assert_eq!(v.poses.len(), 9 * NSEG * POSE_FLOATS);
    assert_eq!(v.keyframe_poses.len(), m.keyframe_count() * NSEG * POSE_FLOATS);
    let mut ws = salto::dynamics::Workspace::default();
    for (k, &t) in v.times.iter().enumerate() {
        let s = motion.sample(&body, t, &mut ws);
        let expected = common::world_poses(&body, &s);
        let mut com = Vec3::zeros();
        for i in 0..NSEG {
            let p = &v.poses[(k * NSEG + i) * POSE_FLOATS..][..POSE_FLOATS];
            let origin = Vec3::new(p[0], p[1], p[2]).cast::<f64>();
            let rot = rotation_matrix(&Quat::new(p[3], p[4], p[5], p[6]).cast::<f64>());
            assert!((origin - expected[i].1).norm() < 1e-5, "sample {k} segment {i} origin");
            assert!((rot - expected[i].0).norm() < 1e-5, "sample {k} segment {i} rotation");
            com += (origin + rot * body.com[i]) * body.mass[i];
        }
        let c = &v.com[3 * k..3 * k + 3];
        let reported = Vec3::new(c[0], c[1], c[2]).cast::<f64>();
        assert!((com / body.total_mass - reported).norm() < 1e-5, "sample {k} centre of mass");
    }
}

#[test]
fn the_ghosts_are_the_designs_keyframes_where_the_motion_passes_them() {
    // A motion flown from M4's keyframes shown against a design that asks for 40 degrees more twist at every
    // keyframe and another left hip: each ghost has the design's orientation and joints, and its centre of mass
    // where the motion's is at that keyframe's time.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let m = library_move("M4").unwrap();
    let motion = Motion::interpolate(&m, &body).unwrap();
    let mut design = m.clone();
    let hip = salto::model::joint_index("hip_l").unwrap();
    for keys in &mut design.keys {
        keys[0] = axis_rotation(1, 40f64.to_radians()) * keys[0];
        keys[hip] = axis_rotation(0, 0.5) * keys[hip];
    }
    let v = view_data(&body, &design, &motion, 5);
    assert_eq!(v.keyframe_poses.len(), m.keyframe_count() * NSEG * POSE_FLOATS);
    let mut ws = salto::dynamics::Workspace::default();
    for (k, &t) in motion.times.iter().enumerate() {
        let pose = |i: usize| &v.keyframe_poses[(k * NSEG + i) * POSE_FLOATS..][..POSE_FLOATS];
        let rotation = |i: usize| {
            let p = pose(i);
            Quat::new(p[3], p[4], p[5], p[6]).cast::<f64>()
        };
        assert!(rotation_angle_between(&rotation(0), &design.keys[k][0]) < 1e-5, "keyframe {k}: root");
        let parent = PARENT[hip].unwrap();
        let relative = rotation(parent).conjugate() * rotation(hip);
        assert!(rotation_angle_between(&relative, &design.keys[k][hip]) < 1e-5, "keyframe {k}: left hip");
        let mut com = Vec3::zeros();
        for i in 0..NSEG {
            let p = pose(i);
            let origin = Vec3::new(p[0], p[1], p[2]).cast::<f64>();
            com += (origin + rotation_matrix(&rotation(i)) * body.com[i]) * body.mass[i];
        }
        let flown = common::world_poses(&body, &motion.sample(&body, t, &mut ws));
        let expected: Vec3<f64> =
            (0..NSEG).map(|i| (flown[i].0 * body.com[i] + flown[i].1) * body.mass[i]).sum::<Vec3<f64>>();
        assert!((com - expected).norm() / body.total_mass < 1e-5, "keyframe {k}: centre of mass");
    }
}

/// The force on a segment's centre of mass that moves it as drawn: its mass times its acceleration less gravity,
/// the acceleration by central differences of the sampled poses (kinematics only, no dynamics).
fn force_to_move(body: &Body, motion: &Motion<f64>, segments: &[usize], t: f64) -> f64 {
    let h = 1e-3;
    let mut ws = salto::dynamics::Workspace::default();
    let com_at = |t: f64, ws: &mut salto::dynamics::Workspace<f64>| {
        let poses = common::world_poses(body, &motion.sample(body, t, ws));
        segments.iter().map(|&i| (poses[i].0 * body.com[i] + poses[i].1) * body.mass[i]).sum::<Vec3<f64>>()
    };
    let mass: f64 = segments.iter().map(|&i| body.mass[i]).sum();
    let (a, b, c) = (com_at(t - h, &mut ws), com_at(t, &mut ws), com_at(t + h, &mut ws));
    ((a - 2.0 * b + c) / (h * h) - body.gravity * mass).norm()
}

#[test]
fn the_loads_are_the_forces_that_move_the_segments_as_drawn() {
    // M5's keyframe interpolation flies its centre of mass on the ballistic path, so the force the surroundings
    // would supply (the root's entry) is nil; its residual is a moment.
    let body = Body::new(&ParameterSet::default()).unwrap();
    let motion = Motion::interpolate(&library_move("M5").unwrap(), &body).unwrap();
    let v = evaluate_request(r#"{"move": "M5", "samples": 11}"#).unwrap().view;
    assert_eq!(v.loads.len(), v.times.len() * NSEG * LOAD_FLOATS);
    let force = |k: usize, i: usize| {
        let f = &v.loads[(k * NSEG + i) * LOAD_FLOATS..][..3];
        Vec3::new(f[0], f[1], f[2]).cast::<f64>().norm()
    };
    // Segments at the ends of the tree (feet, hands, head) carry from their joint just what moves them; the root's
    // entry is what the surroundings would have to supply to move the whole body.
    let ends: Vec<usize> = (1..NSEG).filter(|&i| !PARENT.contains(&Some(i))).collect();
    assert_eq!(ends.len(), 5);
    let all: Vec<usize> = (0..NSEG).collect();
    for k in 1..v.times.len() - 1 {
        let t = v.times[k];
        for &i in &ends {
            let expected = force_to_move(&body, &motion, &[i], t);
            assert!(
                (force(k, i) - expected).abs() < 1e-3 * expected + 1e-2,
                "segment {i} at {t}: {} vs {expected}",
                force(k, i)
            );
        }
        let expected = force_to_move(&body, &motion, &all, t);
        assert!((force(k, 0) - expected).abs() < 1e-3 * expected + 1e-2, "root at {t}: {} vs {expected}", force(k, 0));
    }
}

#[test]
fn uncapped_solids_have_the_segment_inertia() {
    // A solid ellipsoid: I_x = m (b^2 + c^2) / 5 and cyclic.
    let (m, inertia) = (4.58, [0.0256, 0.0176, 0.0237]);
    let [a, b, c] = ellipsoid_semi_axes(m, inertia, 1.0);
    for (got, want) in
        [m * (b * b + c * c) / 5.0, m * (a * a + c * c) / 5.0, m * (a * a + b * b) / 5.0].iter().zip(inertia)
    {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
    // A long thin segment is capped by its length.
    let capped = ellipsoid_semi_axes(10.0, [0.2, 0.041, 0.19], 0.4);
    assert!(capped[1] <= 0.55 * 0.4 + 1e-12 && capped[1] > 0.2);
}

#[test]
fn every_segment_gets_a_solid_centred_on_its_centre_of_mass() {
    let body = Body::new(&ParameterSet::default()).unwrap();
    let r = evaluate_request(r#"{"move": "M1", "samples": 2}"#).unwrap();
    assert_eq!(r.view.shapes.len(), NSEG * SHAPE_FLOATS);
    for i in 0..NSEG {
        let s = &r.view.shapes[i * SHAPE_FLOATS..][..SHAPE_FLOATS];
        let centre = Vec3::new(s[0], s[1], s[2]).cast::<f64>();
        assert!((centre - body.com[i]).norm() < 1e-6);
        assert!(s[3..].iter().all(|&a| a > 0.01 && a < 0.3), "segment {i} semi-axes {:?}", &s[3..]);
    }
}

#[test]
fn the_root_angles_count_the_designed_turns_so_far() {
    // Followed sample by sample, the angles' change from take-off is the turns done: at landing M3's two back
    // somersaults and M5's somersault with one and a half twists, as their move files design them (the keyframe
    // curves pass through every keyframe); half way, part of it.
    for (id, somersault, twist) in [("M3", -720.0, 0.0), ("M5", 360.0, 540.0)] {
        let r = evaluate_request(&format!(r#"{{"move": "{id}", "samples": 241}}"#)).unwrap();
        let a = &r.view.root_angles;
        assert_eq!(a.len(), 3 * 241);
        let (first, last) = (&a[..3], &a[a.len() - 3..]);
        assert!((f64::from(last[0] - first[0]) - somersault).abs() < 0.01, "{id}: {last:?} - {first:?}");
        assert!((f64::from(last[2] - first[2]) - twist).abs() < 0.01, "{id}: {last:?} - {first:?}");
        let mid = f64::from(a[3 * 120] - first[0]);
        assert!(mid.abs() > 0.2 * somersault.abs() && mid.abs() < 0.8 * somersault.abs(), "{id} half way: {mid}");
    }
}

#[test]
fn the_joint_angles_pass_through_the_keyframes_in_the_move_files_terms() {
    // M2's first and last keyframes are samples of the view: there every joint's angles (the curves pass through
    // the keyframes) are the move file's, read back in the same anatomical terms.
    let m = library_move("M2").unwrap();
    let r = evaluate_request(r#"{"move": "M2", "samples": 21}"#).unwrap();
    let a = &r.view.joint_angles;
    assert_eq!(a.len(), 21 * NSEG * 3);
    let names = salto::model::JOINT_NAMES;
    for (sample, key) in [(0, &m.spec.keyframes[0]), (20, m.spec.keyframes.last().unwrap())] {
        for j in 1..NSEG {
            let want = key.joints.get(names[j]).copied().unwrap_or([0.0; 3]);
            let got = &a[(sample * NSEG + j) * 3..][..3];
            for k in 0..3 {
                assert!(
                    (f64::from(got[k]) - want[k]).abs() < 1e-3,
                    "{} at sample {sample}: {got:?} vs {want:?}",
                    names[j]
                );
            }
        }
        let root = &a[sample * NSEG * 3..][..3];
        assert_eq!(root, &r.view.root_angles[sample * 3..][..3], "the root's entry is its root angles");
    }
}

#[test]
fn the_view_names_the_surroundings_the_contact_check_uses() {
    // The dive leaves the platform (its take-off 6 m up); the trampoline moves leave the bed.
    for (id, scene, surface) in [("dive5m", "dive", "platform"), ("M1", "trampoline", "bed")] {
        let r = evaluate_request(&format!(r#"{{"move": "{id}", "samples": 3}}"#)).unwrap();
        assert_eq!(r.view.scene, scene, "{id}");
        assert_eq!(r.check.contact.takeoff_surface, surface, "{id}");
    }
}
