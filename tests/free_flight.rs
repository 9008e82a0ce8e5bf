//! Free flight: the root turning as the conserved angular momentum demands. Checked against what holds for any
//! free body, computed here without the rate law: a rigid body's kinetic energy and momentum stay constant, the
//! orientation's derivative is the angular velocity reported, full inverse dynamics finds no residual wrench.

use salto::dynamics::{centre_of_mass, centroidal_momentum, composite_inertia, forward_pass, rnea, Gravity, Workspace};
use salto::math::{log_rv, rotation_angle_between, rotation_matrix, Vec3};
use salto::model::{Body, ParameterSet};
use salto::motion::{library_move, Motion};
use salto::optimize::free_flight::{design_angles, fly, free_motion, shoot, ShotStatus, LANDING_TOLERANCE};

fn body() -> Body<f64> {
    Body::new(&ParameterSet::default()).unwrap()
}

fn flight_of(id: &str, h: Vec3<f64>, freeze_joints: bool) -> (Body<f64>, Motion<f64>) {
    let body = body();
    let mut m = library_move(id).unwrap();
    if freeze_joints {
        let first = m.keys[0];
        for k in &mut m.keys {
            k[1..].copy_from_slice(&first[1..]);
        }
    }
    let motion = Motion::interpolate(&m, &body).unwrap();
    let q0 = motion.joint_states(0.0)[0].q;
    let flight = fly(&body, &motion, q0, h);
    (body.clone(), free_motion(&body, &motion, flight))
}

#[test]
fn a_rigid_body_tumbling_freely_keeps_its_kinetic_energy() {
    // Joints frozen, spin about no principal axis: the body tumbles, its angular velocity wandering in its own
    // axes, while 1/2 w.H stays constant (no torque, no internal work).
    let h = Vec3::new(30.0, 6.0, 9.0);
    let (body, motion) = flight_of("M1", h, true);
    let mut ws = Workspace::default();
    let mut energies = vec![];
    let mut rates = vec![];
    for k in 0..=40 {
        let t = motion.flight_time() * k as f64 / 40.0;
        let s = motion.sample(&body, t, &mut ws);
        forward_pass(&body, &s, Gravity::Excluded, &mut ws.kin);
        let [com, _, _] = centre_of_mass(&body, &ws.kin);
        let omega_world = rotation_matrix(&s.joints[0].q) * s.joints[0].omega;
        let i_c = composite_inertia(&body, &ws.kin, &com);
        assert!((i_c * omega_world - h).norm() < 1e-9 * h.norm());
        energies.push(0.5 * omega_world.dot(&h));
        rates.push(s.joints[0].omega);
    }
    let e0 = energies[0];
    for e in &energies {
        assert!((e - e0).abs() < 1e-8 * e0, "energy {e} vs {e0}");
    }
    let spread = rates.iter().map(|w| (w - rates[0]).norm()).fold(0.0, f64::max);
    assert!(spread > 0.5, "the body tumbles: its rate in its own axes changes ({spread})");
}

#[test]
fn the_orientation_turns_at_the_reported_rate_and_needs_no_outside_wrench() {
    // M5 with its joints moving: between the flight's stored times too, the orientation's central difference is
    // the reported angular velocity and the rate's difference its acceleration; full inverse dynamics (gravity as
    // base acceleration) then finds no wrench at the root, and the momentum is the one the flight started with.
    let h = Vec3::new(36.0, 1.0, -7.6);
    let (body, motion) = flight_of("M5", h, false);
    let mut ws = Workspace::default();
    let weight = body.total_mass * body.gravity.norm();
    let d = 1e-5;
    for k in 1..40 {
        let t = motion.flight_time() * (k as f64 + 0.37) / 41.0;
        let [before, now, after] = [t - d, t, t + d].map(|x| motion.joint_states(x)[0]);
        let rate = (log_rv(&(now.q.conjugate() * after.q)) - log_rv(&(now.q.conjugate() * before.q))) / (2.0 * d);
        assert!((rate - now.omega).norm() < 1e-5 * (1.0 + now.omega.norm()), "t {t}: {rate} vs {}", now.omega);
        let acc = (after.omega - before.omega) / (2.0 * d);
        assert!((acc - now.omega_dot).norm() < 1e-4 * (1.0 + now.omega_dot.norm()), "t {t}");
        let s = motion.sample(&body, t, &mut ws);
        let w = rnea(&body, &s, &mut ws);
        assert!(w.force.norm() < 1e-9 * weight && w.moment.norm() < 1e-9 * weight, "t {t}: {w:?}");
        forward_pass(&body, &s, Gravity::Excluded, &mut ws.kin);
        let [com, _, _] = centre_of_mass(&body, &ws.kin);
        assert!((centroidal_momentum(&body, &ws.kin, &com).angular - h).norm() < 1e-9 * h.norm());
    }
}

#[test]
fn shooting_lands_a_twisting_somersault_in_its_last_keyframe() {
    let body = body();
    let m = library_move("M4").unwrap();
    let motion = Motion::interpolate(&m, &body).unwrap();
    let keys: Vec<_> = m.keys.iter().map(|k| k[0]).collect();
    let shot = shoot(&body, &motion, &design_angles(&m));
    assert_eq!(shot.status, ShotStatus::Converged);
    let free = free_motion(&body, &motion, shot.flight);
    let landing = free.joint_states(motion.flight_time())[0].q;
    assert!(rotation_angle_between(&landing, &keys[keys.len() - 1]) < 10.0 * LANDING_TOLERANCE);
    // A twisting somersault needs momentum off the somersault axis: the shooting found a tilt component.
    let h = centroidal_momentum_at(&body, &free, 1.0);
    assert!(h.x.abs() > 20.0 && h.z.abs() > 1.0, "{h}");
}

fn centroidal_momentum_at(body: &Body<f64>, motion: &Motion<f64>, t: f64) -> Vec3<f64> {
    let mut ws = Workspace::default();
    let s = motion.sample(body, t, &mut ws);
    forward_pass(body, &s, Gravity::Excluded, &mut ws.kin);
    let [com, _, _] = centre_of_mass(body, &ws.kin);
    centroidal_momentum(body, &ws.kin, &com).angular
}
