//! The hands' hold on the shins in a tuck, and the joint loads it shares. An athlete in a tuck holds the shins:
//! the arms then help the hip and trunk flexors keep the tuck closed against the somersault's spin. With a hand on
//! a shin the body is a closed loop, and inverse dynamics of the open chain no longer fixes the joints' moments:
//! any force the hand and the shin exert on each other adds to them. Which force the athlete uses is a choice;
//! here it is the one that spreads the load best, the squared shares of the strength of every joint in the loop
//! and of the grip least (the static optimisation of biomechanics), kept only where it lowers the largest share.
//!
//! The pair acts at one point, the hand's centre, on both the shank and the forearm: equal and opposite at one
//! point, it adds nothing to the body's total force or moment, so Newton's laws are untouched.

use nalgebra::{DMatrix, DVector};

use crate::dynamics::{Kinematics, Workspace, Wrench};
use crate::math::Vec3;
use crate::model::anthropometry::hand_centre_fraction;
use crate::model::capacity::{grip_limit, joint_capacity};
use crate::model::segments::{seg, PARENT, ROOT};
use crate::model::{Body, NSEG};
use crate::motion::angles::anatomical_moment;

/// A hand holds its shin where the hand's centre is within this distance (m) of the shin's surface: about half
/// a hand's breadth, the fingers wrapped round.
pub const GRIP_REACH: f64 = 0.05;

/// Each hand (its forearm-and-hand segment) and the shin it holds: left, right.
const HOLDS: [(usize, usize); 2] = [(seg::FOREARM_L, seg::SHANK_L), (seg::FOREARM_R, seg::SHANK_R)];

/// Passes of the least squares, each with every moment's strength on the side the last pass left it.
const PASSES: usize = 3;

/// Where hand `side` (0 left, 1 right) holds its shin (world, m), after a forward pass in `kin`; `None` where the
/// hand is out of reach of it.
pub fn grip_point(body: &Body<f64>, kin: &Kinematics<f64>, side: usize) -> Option<Vec3<f64>> {
    let (hand, shank) = HOLDS[side];
    let along = |i: usize, length: f64| kin.pos_world[i] + kin.rot_world[i] * Vec3::new(0.0, -length, 0.0);
    let centre = along(hand, hand_centre_fraction() * body.lengths[hand]);
    let (knee, ankle) = (kin.pos_world[shank], along(shank, body.lengths[shank]));
    let axis = ankle - knee;
    let s = ((centre - knee).dot(&axis) / axis.norm_squared()).clamp(0.0, 1.0);
    let gap = (centre - (knee + axis * s)).norm();
    let radius = body.solids[shank][0].max(body.solids[shank][2]);
    (gap <= radius + GRIP_REACH).then_some(centre)
}

/// What the joints supply, the grip included.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLoads {
    /// Each joint's moment towards positive flexion, abduction and rotation (N m), indexed by the segment it moves
    /// (the root's entry is zero).
    pub moments: [[f64; 3]; NSEG],
    /// The force each hand exerts on its shin (world, N): left, right; zero where it does not hold it.
    pub grips: [Vec3<f64>; 2],
}

impl JointLoads {
    /// The largest share of a strength: every joint's, its axes combined, and each hand's grip.
    pub fn largest_share(&self, mass_scale: f64) -> f64 {
        let joints = (1..NSEG).map(|j| {
            joint_capacity(j).expect("every joint has an envelope").combined_share(self.moments[j], mass_scale)
        });
        let grips = self.grips.iter().map(|g| g.norm() / grip_limit(mass_scale));
        joints.chain(grips).fold(0.0, f64::max)
    }
}

/// The segments whose joints carry a force applied to segment `i`: `i` and its ancestors below the root.
fn carriers(i: usize) -> impl Iterator<Item = usize> {
    std::iter::successors(Some(i), |&j| PARENT[j]).take_while(|&j| j != ROOT)
}

/// How hand `side` pulling its shin with `force` at `point` (world) changes each joint wrench it passes through:
/// (joint, change of force, change of moment), child axes. The joint wrench is what the parent supplies to the
/// child's subtree: a force from outside the subtree lowers it by that force and by its moment about the joint.
fn grip_changes<'a>(
    kin: &'a Kinematics<f64>,
    side: usize,
    point: Vec3<f64>,
    force: Vec3<f64>,
) -> impl Iterator<Item = (usize, Vec3<f64>, Vec3<f64>)> + 'a {
    let (hand, shank) = HOLDS[side];
    [(shank, force), (hand, -force)].into_iter().flat_map(move |(segment, applied)| {
        carriers(segment).map(move |j| {
            let to_child = kin.rot_world[j].transpose();
            (j, -(to_child * applied), -(to_child * (point - kin.pos_world[j]).cross(&applied)))
        })
    })
}

/// The joints' anatomical moments added by hand `side` pulling its shin with `force` at `point` (world).
fn grip_effect(kin: &Kinematics<f64>, side: usize, point: &Vec3<f64>, force: &Vec3<f64>) -> [[f64; 3]; NSEG] {
    let mut out = [[0.0; 3]; NSEG];
    for (j, _, moment) in grip_changes(kin, side, *point, *force) {
        let along = anatomical_moment(j, &moment);
        (0..3).for_each(|a| out[j][a] += along[a]);
    }
    out
}

/// Each hand's grip of `loads` where it holds its shin: the point it acts at (world, m) and the force the hand exerts
/// on the shin (world, N); `None` where the hand does not pull.
pub fn grip_contacts(body: &Body<f64>, ws: &Workspace<f64>, loads: &JointLoads) -> [Option<(Vec3<f64>, Vec3<f64>)>; 2] {
    std::array::from_fn(|side| {
        let force = loads.grips[side];
        (force != Vec3::zeros()).then(|| grip_point(body, &ws.kin, side).map(|p| (p, force))).flatten()
    })
}

/// Every joint's wrench from its parent (child axes, about the joint, as [`Workspace::joint_wrench`] gives the open
/// chain's) with the hands' grip of `loads` applied where they hold the shins: the loads the physics check judges,
/// whose anatomical moments are `loads.moments`. The root's entry is the open chain's residual: the grip's pair
/// adds nothing to the whole body.
pub fn shared_wrenches(body: &Body<f64>, ws: &Workspace<f64>, loads: &JointLoads) -> [Wrench<f64>; NSEG] {
    let mut out: [Wrench<f64>; NSEG] = std::array::from_fn(|i| ws.joint_wrench(i));
    for (side, contact) in grip_contacts(body, ws, loads).into_iter().enumerate() {
        let Some((point, force)) = contact else { continue };
        for (j, df, dm) in grip_changes(&ws.kin, side, point, force) {
            out[j].force += df;
            out[j].moment += dm;
        }
    }
    out
}

/// The joints' moments as inverse dynamics of the open chain in `ws` leaves them, no grip.
fn open_chain_loads(ws: &Workspace<f64>) -> JointLoads {
    let mut moments = [[0.0; 3]; NSEG];
    for (j, m) in moments.iter_mut().enumerate().skip(1) {
        *m = anatomical_moment(j, &ws.joint_wrench(j).moment);
    }
    JointLoads { moments, grips: [Vec3::zeros(); 2] }
}

/// The joints' moments after inverse dynamics in `ws` ([`crate::dynamics::rnea`]), with the hands' grip on the
/// shins where they reach them (module docs), for a body of `mass_scale` times the strength table's mass.
pub fn joint_loads(body: &Body<f64>, ws: &Workspace<f64>, mass_scale: f64) -> JointLoads {
    let open = open_chain_loads(ws);
    let holds: Vec<(usize, Vec3<f64>)> =
        (0..2).filter_map(|side| grip_point(body, &ws.kin, side).map(|p| (side, p))).collect();
    if holds.is_empty() {
        return open;
    }
    // Every load is linear in the grip forces: one column per hand and world axis.
    let columns: Vec<[[f64; 3]; NSEG]> = holds
        .iter()
        .flat_map(|(side, p)| (0..3).map(move |c| (*side, *p, Vec3::from_fn(|r, _| f64::from(u8::from(r == c))))))
        .map(|(side, p, unit)| grip_effect(&ws.kin, side, &p, &unit))
        .collect();
    let rows: Vec<(usize, usize)> = (1..NSEG)
        .flat_map(|j| (0..3).map(move |a| (j, a)))
        .filter(|&(j, a)| columns.iter().any(|c| c[j][a] != 0.0))
        .collect();
    let hand_limit = grip_limit(mass_scale);
    let with = |g: &DVector<f64>| {
        let mut loads = open;
        for (k, column) in columns.iter().enumerate() {
            for &(j, a) in &rows {
                loads.moments[j][a] += column[j][a] * g[k];
            }
        }
        for (h, (side, _)) in holds.iter().enumerate() {
            loads.grips[*side] = Vec3::new(g[3 * h], g[3 * h + 1], g[3 * h + 2]);
        }
        loads
    };
    let n = columns.len();
    let mut g = DVector::zeros(n);
    for _ in 0..PASSES {
        // Each moment as a share of its strength on the side it now has; each grip force as a share of the grip's.
        let current = with(&g);
        let mut a = DMatrix::zeros(rows.len() + n, n);
        let mut b = DVector::zeros(rows.len() + n);
        for (r, &(j, axis)) in rows.iter().enumerate() {
            let limit = joint_capacity(j).expect("every joint has an envelope").limit(
                axis,
                current.moments[j][axis],
                mass_scale,
            );
            for (k, column) in columns.iter().enumerate() {
                a[(r, k)] = column[j][axis] / limit;
            }
            b[r] = -open.moments[j][axis] / limit;
        }
        for k in 0..n {
            a[(rows.len() + k, k)] = 1.0 / hand_limit;
        }
        match (a.transpose() * &a).cholesky() {
            Some(normal) => g = normal.solve(&(a.transpose() * b)),
            None => return open,
        }
    }
    let gripped = with(&g);
    if gripped.largest_share(mass_scale) < open.largest_share(mass_scale) {
        gripped
    } else {
        open
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{point_acceleration, rnea};
    use crate::model::ParameterSet;
    use crate::motion::{library_move, Motion};

    /// M7's tuck with the hands on the shins, as inverse dynamics leaves it at its middle keyframe.
    fn tucked(body: &Body<f64>) -> Workspace<f64> {
        let m = library_move("M7").unwrap();
        let tuck = m.spec.keyframes.iter().position(|k| k.t > 0.5).unwrap();
        let motion = Motion::interpolate(&m, body).unwrap();
        let mut ws = Workspace::default();
        let s = motion.sample(body, m.spec.keyframes[tuck].t, &mut ws);
        rnea(body, &s, &mut ws);
        ws
    }

    #[test]
    fn the_hands_hold_the_shins_in_a_tuck_and_not_in_a_layout() {
        let body = Body::new(&ParameterSet::default()).unwrap();
        let ws = tucked(&body);
        assert!((0..2).all(|side| grip_point(&body, &ws.kin, side).is_some()));
        let layout = library_move("M1").unwrap();
        let motion = Motion::interpolate(&layout, &body).unwrap();
        let mut ws = Workspace::default();
        for k in 0..=20 {
            let s = motion.sample(&body, motion.flight_time() * k as f64 / 20.0, &mut ws);
            rnea(&body, &s, &mut ws);
            assert!((0..2).all(|side| grip_point(&body, &ws.kin, side).is_none()), "sample {k}");
            assert_eq!(joint_loads(&body, &ws, 1.0).grips, [Vec3::zeros(); 2]);
        }
    }

    /// The moment joint `j` supplies (world axes, about the joint), from Newton-Euler of every segment beyond it and
    /// the grip forces on them, without the recursion: the sum of the segments' rates of change of momentum about the
    /// joint (gravity as the base's acceleration), less the grip forces' moments.
    fn subtree_moment(body: &Body<f64>, ws: &Workspace<f64>, j: usize, loads: &JointLoads) -> Vec3<f64> {
        let k = &ws.kin;
        let o = k.pos_world[j];
        let beyond = |i: usize| carriers(i).any(|c| c == j);
        let mut m = Vec3::zeros();
        for i in (1..NSEG).filter(|&i| beyond(i)) {
            let r = k.rot_world[i];
            let c = k.pos_world[i] + r * body.com[i];
            let acc = r * point_acceleration(&k.v[i], &k.a[i], &body.com[i]);
            let (w, alpha) = (r * k.v[i].ang, r * k.a[i].ang);
            let inertia = r * body.inertia_com[i] * r.transpose();
            m += (c - o).cross(&(acc * body.mass[i])) + inertia * alpha + w.cross(&(inertia * w));
        }
        for (side, (hand, shank)) in HOLDS.iter().enumerate() {
            let Some(p) = grip_point(body, k, side) else { continue };
            let g = loads.grips[side];
            for (segment, force) in [(*shank, g), (*hand, -g)] {
                if beyond(segment) {
                    m -= (p - o).cross(&force);
                }
            }
        }
        m
    }

    /// The force joint `j` supplies (world axes), by Newton's second law of every segment beyond it and the grip
    /// forces on them, without the recursion.
    fn subtree_force(body: &Body<f64>, ws: &Workspace<f64>, j: usize, loads: &JointLoads) -> Vec3<f64> {
        let k = &ws.kin;
        let beyond = |i: usize| carriers(i).any(|c| c == j);
        let mut f = Vec3::zeros();
        for i in (1..NSEG).filter(|&i| beyond(i)) {
            f += k.rot_world[i] * point_acceleration(&k.v[i], &k.a[i], &body.com[i]) * body.mass[i];
        }
        for (side, (hand, shank)) in HOLDS.iter().enumerate() {
            if grip_point(body, k, side).is_some() {
                let g = loads.grips[side];
                f -= if beyond(*shank) { g } else { Vec3::zeros() } - if beyond(*hand) { g } else { Vec3::zeros() };
            }
        }
        f
    }

    #[test]
    fn the_shared_wrenches_are_the_shared_loads_and_balance_the_segments_with_the_grip() {
        let body = Body::new(&ParameterSet::default()).unwrap();
        let ws = tucked(&body);
        let loads = joint_loads(&body, &ws, 1.0);
        let shared = shared_wrenches(&body, &ws, &loads);
        assert_eq!(shared[0], ws.joint_wrench(0), "the root's residual is the open chain's");
        let mut moved = 0;
        for j in 1..NSEG {
            let to_child = ws.kin.rot_world[j].transpose();
            let along = anatomical_moment(j, &shared[j].moment);
            let force = to_child * subtree_force(&body, &ws, j, &loads);
            let moment = to_child * subtree_moment(&body, &ws, j, &loads);
            for a in 0..3 {
                assert!((along[a] - loads.moments[j][a]).abs() < 1e-8 * (1.0 + along[a].abs()), "joint {j} axis {a}");
            }
            assert!((shared[j].force - force).norm() < 1e-8 * (1.0 + force.norm()), "joint {j}: {force}");
            assert!((shared[j].moment - moment).norm() < 1e-8 * (1.0 + moment.norm()), "joint {j}: {moment}");
            moved += usize::from((shared[j].force - ws.joint_wrench(j).force).norm() > 1.0);
        }
        assert!(moved >= 4, "the grip changes the forces of the legs' and arms' joints ({moved})");
    }

    #[test]
    fn the_shared_loads_balance_every_joints_segments_with_the_grip_forces() {
        let body = Body::new(&ParameterSet::default()).unwrap();
        let ws = tucked(&body);
        let loads = joint_loads(&body, &ws, 1.0);
        assert!(loads.grips.iter().all(|g| g.norm() > 10.0), "{:?}", loads.grips);
        for j in 1..NSEG {
            let world = subtree_moment(&body, &ws, j, &loads);
            let expected = anatomical_moment(j, &(ws.kin.rot_world[j].transpose() * world));
            for a in 0..3 {
                let got = loads.moments[j][a];
                assert!(
                    (got - expected[a]).abs() < 1e-8 * (1.0 + got.abs()),
                    "joint {j} axis {a}: {got} vs {expected:?}"
                );
            }
        }
        // The grip lowers the largest share of a strength below the open chain's, where the hip and trunk flexors
        // hold the tuck alone.
        assert!(loads.largest_share(1.0) < 0.9 * open_chain_loads(&ws).largest_share(1.0), "{loads:?}");
    }
}
