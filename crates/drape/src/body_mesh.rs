//! Triangle meshes of the body proxy's capsules, for the renders and the glb (grey, untextured).
//!
//! A tapered capsule a→b (radii ra, rb) is tessellated as two hemispheres — around a with ra and
//! around b with rb, in the frame (u, w, axis) — whose equator rings are joined by the tapered
//! tube between them: [`RINGS`] rings per hemisphere, [`SEGMENTS`] vertices per ring, one pole
//! vertex at each end. Triangles are counter-clockwise seen from outside.

use crate::body::{Body, Capsule};
use crate::vec3::{add, cross, normalize, scale, sub};

/// Rings per hemisphere.
pub const RINGS: usize = 6;
/// Vertices per ring.
pub const SEGMENTS: usize = 20;

/// An untextured triangle mesh, metres.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlainMesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
}

/// The mesh of every capsule of `body`, in one list.
pub fn body_mesh(body: &Body) -> PlainMesh {
    let mut m = PlainMesh::default();
    for c in &body.capsules {
        capsule_mesh(c, &mut m);
    }
    m
}

fn capsule_mesh(c: &Capsule, m: &mut PlainMesh) {
    let axis = {
        let d = sub(c.b, c.a);
        if d == [0.0; 3] { [0.0, 1.0, 0.0] } else { normalize(d) }
    };
    let helper = if axis[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 0.0, 1.0] };
    let u = normalize(cross(axis, helper));
    let w = cross(axis, u);
    let base = m.positions.len() as u32;
    // South pole (below a), rings of the a hemisphere, rings of the b hemisphere, north pole.
    m.positions.push(sub(c.a, scale(axis, c.ra)));
    let mut rings = 0u32;
    for (centre, r, range) in [(c.a, c.ra, (-1.0, 0.0)), (c.b, c.rb, (0.0, 1.0))] {
        for k in 0..RINGS {
            let f =
                if range.0 < 0.0 { (k + 1) as f64 / RINGS as f64 } else { k as f64 / RINGS as f64 };
            let phi = std::f64::consts::FRAC_PI_2 * (range.0 + f);
            let (s, co) = phi.sin_cos();
            for j in 0..SEGMENTS {
                let theta = std::f64::consts::TAU * j as f64 / SEGMENTS as f64;
                let radial = add(scale(u, theta.cos()), scale(w, theta.sin()));
                m.positions.push(add(centre, add(scale(radial, r * co), scale(axis, r * s))));
            }
            rings += 1;
        }
    }
    m.positions.push(add(c.b, scale(axis, c.rb)));
    let seg = SEGMENTS as u32;
    let ring = |k: u32, j: u32| base + 1 + k * seg + (j % seg);
    let north = base + 1 + rings * seg;
    for j in 0..seg {
        m.triangles.push([base, ring(0, j + 1), ring(0, j)]);
        m.triangles.push([north, ring(rings - 1, j), ring(rings - 1, j + 1)]);
    }
    for k in 0..rings - 1 {
        for j in 0..seg {
            m.triangles.push([ring(k, j), ring(k, j + 1), ring(k + 1, j + 1)]);
            m.triangles.push([ring(k, j), ring(k + 1, j + 1), ring(k + 1, j)]);
        }
    }
}
