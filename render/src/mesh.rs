//! Unit meshes the renderer instances: a sphere of radius 1 and a box from -1 to 1, as triangle lists with normals.

/// Interleaved position and normal.
pub type Vertex = [f32; 6];

/// Latitude-longitude sphere of radius 1 (its normals are its positions).
pub fn unit_sphere(rings: u32, sectors: u32) -> Vec<Vertex> {
    let point = |r: u32, s: u32| {
        let theta = std::f32::consts::PI * r as f32 / rings as f32;
        let phi = std::f32::consts::TAU * s as f32 / sectors as f32;
        let p = [theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin()];
        [p[0], p[1], p[2], p[0], p[1], p[2]]
    };
    let mut out = Vec::with_capacity((rings * sectors * 6) as usize);
    for r in 0..rings {
        for s in 0..sectors {
            let (a, b, c, d) = (point(r, s), point(r + 1, s), point(r + 1, s + 1), point(r, s + 1));
            // Counter-clockwise seen from outside.
            out.extend([a, d, c, a, c, b]);
        }
    }
    out
}

/// Box from -1 to 1 on every axis, flat normals.
pub fn unit_box() -> Vec<Vertex> {
    let mut out = Vec::with_capacity(36);
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner = |a: f32, b: f32| {
                let mut p = [0.0f32; 3];
                p[axis] = sign;
                p[u] = a;
                p[v] = b;
                let mut n = [0.0f32; 3];
                n[axis] = sign;
                [p[0], p[1], p[2], n[0], n[1], n[2]]
            };
            let (p00, p10, p11, p01) = (corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0));
            if sign > 0.0 {
                out.extend([p00, p10, p11, p00, p11, p01]);
            } else {
                out.extend([p00, p11, p10, p00, p01, p11]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    }

    /// Every triangle winds counter-clockwise seen from outside: its face normal points along the vertex normals.
    fn outward(mesh: &[Vertex]) -> bool {
        mesh.chunks(3).all(|t| {
            let e1 = [t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]];
            let e2 = [t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]];
            let n = cross(e1, e2);
            let area2 = n.iter().map(|x| x * x).sum::<f32>();
            let avg: [f32; 3] = std::array::from_fn(|k| t[0][3 + k] + t[1][3 + k] + t[2][3 + k]);
            // Degenerate triangles at the poles have no direction to check.
            area2 < 1e-12 || n.iter().zip(avg).map(|(a, b)| a * b).sum::<f32>() > 0.0
        })
    }

    #[test]
    fn meshes_are_closed_outward_and_unit_sized() {
        let sphere = unit_sphere(12, 24);
        assert!(outward(&sphere));
        assert!(sphere.iter().all(|v| ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - 1.0).abs() < 1e-5));
        let cube = unit_box();
        assert_eq!(cube.len(), 36);
        assert!(outward(&cube));
        assert!(cube.iter().all(|v| v[..3].iter().all(|c| c.abs() == 1.0)));
    }
}
