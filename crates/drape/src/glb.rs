//! `garment3d.glb`: the sewn, settled garment as glTF 2.0 binary — one node per piece with
//! POSITION (metres, y up, the body facing +z), NORMAL (area-weighted, printed side),
//! TEXCOORD_0 into its print and the print embedded as PNG (≤ 1024 px, see
//! [`crate::run_folder`]); then the body proxy as one grey node `body_proxy`.
//!
//! Written by the workspace's one glTF writer, `unseam_render::GlbWriter` (its conventions: f32
//! attributes, u32 indices, 4-byte aligned views, image origin top-left so v = row/height,
//! double-sided textured materials); only the geometry differs from the run's `garment.glb`,
//! whose pieces are flat and laid out on the fabric. Bytes are a pure function of the input.

use crate::body_mesh::PlainMesh;
use crate::sewn::SewnGarment;
use crate::vec3::{add, cross, normalize, sub};
use unseam_render::{Attributes, GlbWriter};

/// Name of the body proxy's node.
pub const BODY_NODE: &str = "body_proxy";

/// Area-weighted vertex normals (unit; zero for an unused vertex).
pub fn vertex_normals(positions: &[[f64; 3]], triangles: &[[u32; 3]]) -> Vec<[f64; 3]> {
    let mut n = vec![[0.0; 3]; positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let f = cross(sub(b, a), sub(c, a));
        for &i in t {
            n[i as usize] = add(n[i as usize], f);
        }
    }
    n.into_iter().map(normalize).collect()
}

/// The `.glb` bytes: `pngs[i]` is piece i's texture, `body` the proxy's mesh (or none).
pub fn garment3d_glb(g: &SewnGarment, pngs: &[Vec<u8>], body: Option<&PlainMesh>) -> Vec<u8> {
    let mut w = GlbWriter::new();
    for (p, png) in g.pieces.iter().zip(pngs) {
        let position = w.vec3(&p.position, true);
        let normal = Some(w.vec3(&vertex_normals(&p.position, &p.triangles), false));
        let texcoord = Some(w.vec2(&p.uv));
        let indices = w.indices(&p.triangles);
        let material = w.textured_material(&p.name, png);
        w.node(&p.name, Attributes { position, normal, texcoord, indices }, material);
    }
    if let Some(m) = body {
        let position = w.vec3(&m.positions, true);
        let normal = Some(w.vec3(&vertex_normals(&m.positions, &m.triangles), false));
        let indices = w.indices(&m.triangles);
        let material = w.plain_material(BODY_NODE, [0.62, 0.62, 0.64, 1.0]);
        w.node(BODY_NODE, Attributes { position, normal, texcoord: None, indices }, material);
    }
    w.finish("unseam drape")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sewn::SewnPiece;

    fn png_1x1() -> Vec<u8> {
        let mut out = Vec::new();
        let enc = image::codecs::png::PngEncoder::new(&mut out);
        image::ImageEncoder::write_image(
            enc,
            &[200, 10, 10, 255],
            1,
            1,
            image::ExtendedColorType::Rgba8,
        )
        .expect("png");
        out
    }

    /// garment3d.glb read back with the `gltf` crate: the piece nodes then `body_proxy`, the
    /// positions, normals (unit, towards +z for a counter-clockwise triangle in the xy plane)
    /// and texture coordinates as given.
    #[test]
    fn garment3d_glb_reads_back_with_the_gltf_crate() {
        let piece = SewnPiece {
            name: "sleeve".into(),
            texture_png: "pieces/sleeve.png".into(),
            rest: vec![[0.0, 0.0], [100.0, 0.0], [0.0, 100.0]],
            position: vec![[0.0, 1.0, 0.1], [0.1, 1.0, 0.1], [0.0, 1.1, 0.1]],
            uv: vec![[0.0, 1.0], [1.0, 1.0], [0.0, 0.0]],
            triangles: vec![[0, 1, 2]],
        };
        let g = SewnGarment { pieces: vec![piece.clone()], seams: vec![] };
        let body = PlainMesh {
            positions: vec![[0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.2]],
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        };
        let bytes = garment3d_glb(&g, &[png_1x1()], Some(&body));
        let (doc, buffers, images) = gltf::import_slice(&bytes).expect("glb reads back");
        let names: Vec<_> = doc.nodes().filter_map(|n| n.name().map(String::from)).collect();
        assert_eq!(names, ["sleeve", BODY_NODE]);
        assert_eq!(images.len(), 1);
        let meshes: Vec<_> = doc.meshes().collect();
        let prim = meshes[0].primitives().next().expect("piece primitive");
        let r = prim.reader(|b| Some(&buffers[b.index()]));
        let pos: Vec<[f32; 3]> = r.read_positions().expect("positions").collect();
        let want: Vec<[f32; 3]> = piece.position.iter().map(|p| p.map(|c| c as f32)).collect();
        assert_eq!(pos, want);
        let uv: Vec<[f32; 2]> = r.read_tex_coords(0).expect("uv").into_f32().collect();
        assert_eq!(uv, piece.uv);
        for n in r.read_normals().expect("normals") {
            assert!((n[2] - 1.0).abs() < 1e-6 && n[0].abs() < 1e-6 && n[1].abs() < 1e-6, "{n:?}");
        }
        let body_prim = meshes[1].primitives().next().expect("body primitive");
        let r = body_prim.reader(|b| Some(&buffers[b.index()]));
        assert_eq!(r.read_positions().expect("body positions").count(), 4);
        assert_eq!(r.read_indices().expect("body indices").into_u32().count(), 12);
        assert!(body_prim.get(&gltf::Semantic::TexCoords(0)).is_none());
    }
}
