//! The evaluation path is generic over the scalar: run on dual numbers it gives exact derivatives with respect to
//! keyframe times and curve parameters, equal to central differences.

use nalgebra::Quaternion;
use num_dual::Dual64;
use salto::curve::QuatCurve;
use salto::dynamics::Workspace;
use salto::math::Vec3;
use salto::model::{Body, ParameterSet, NSEG};
use salto::motion::{library_move, ComPath, Motion};
use salto::objective::root_wrench_at;

/// What can be nudged: a keyframe time, or one component of one joint's increment.
#[derive(Clone, Copy)]
enum Nudge {
    Time(usize),
    Increment { joint: usize, index: usize, axis: usize },
}

/// The motion over dual numbers, with `nudge` moved by `h` and seeded with derivative 1.
fn dual_motion(m: &Motion<f64>, nudge: Nudge, h: f64) -> Motion<Dual64> {
    let seed = |x: f64, on: bool| if on { Dual64::new(x + h, 1.0) } else { Dual64::from(x) };
    let times = m.times.iter().enumerate().map(|(i, &t)| seed(t, matches!(nudge, Nudge::Time(k) if k == i))).collect();
    let curves: [QuatCurve<Dual64>; NSEG] = std::array::from_fn(|j| {
        let c = &m.curves[j];
        let incs: Vec<Vec3<Dual64>> = c
            .increments()
            .iter()
            .enumerate()
            .map(|(i, r)| {
                Vec3::from_fn(|a, _| {
                    seed(r[a], matches!(nudge, Nudge::Increment { joint, index, axis } if joint == j && index == i && axis == a))
                })
            })
            .collect();
        QuatCurve::from_increments(Quaternion::from(c.controls()[0].coords.map(Dual64::from)), &incs)
    });
    let p = &m.com_path;
    let path = ComPath {
        s0: p.s0.map(Dual64::from),
        v0: p.v0.map(Dual64::from),
        acceleration: p.acceleration.map(Dual64::from),
    };
    Motion::new(times, curves, path)
}

fn wrench(body: &Body<Dual64>, m: &Motion<f64>, nudge: Nudge, h: f64, t: f64) -> [Dual64; 6] {
    root_wrench_at(body, &dual_motion(m, nudge, h), Dual64::from(t), &mut Workspace::default()).to_array()
}

#[test]
fn dual_number_derivatives_equal_central_differences() {
    let body = Body::new(&ParameterSet::default()).unwrap();
    let dual_body: Body<Dual64> = body.cast();
    let m = Motion::interpolate(&library_move("M5").unwrap(), &body).unwrap();
    let nudges = [
        Nudge::Time(3),
        Nudge::Time(7),
        Nudge::Increment { joint: 0, index: 4, axis: 1 },
        Nudge::Increment { joint: 5, index: 6, axis: 0 },
        Nudge::Increment { joint: 10, index: 2, axis: 2 },
    ];
    let h = 1e-6;
    for nudge in nudges {
        for t in [0.3, 0.95, 1.5] {
            let exact = wrench(&dual_body, &m, nudge, 0.0, t);
            let (up, down) = (wrench(&dual_body, &m, nudge, h, t), wrench(&dual_body, &m, nudge, -h, t));
            for k in 0..6 {
                let fd = (up[k].re - down[k].re) / (2.0 * h);
                let scale = 1.0 + exact[k].eps.abs();
                assert!((exact[k].eps - fd).abs() < 1e-5 * scale, "component {k} at t = {t}: {} vs {fd}", exact[k].eps);
            }
        }
    }
}
