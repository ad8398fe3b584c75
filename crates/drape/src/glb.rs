//! `garment3d.glb`: the sewn, settled garment as glTF 2.0 binary — one node per piece with
//! POSITION (metres, y up, the body facing +z), NORMAL (area-weighted, printed side),
//! TEXCOORD_0 into its print and the print embedded as PNG (≤ 1024 px, see
//! [`crate::run_folder`]); then the body proxy as one grey node `body_proxy`.
//!
//! Written directly like the run's `garment.glb` (`unseam_render::garment_glb`), which cannot be
//! reused: its pieces are flat and laid out on the fabric, and it takes 2D mesh positions. JSON
//! chunk + BIN chunk, each 4-byte aligned; image origin top-left, so v = row/height. Materials are
//! double-sided (the inside of the garment shows the same print). Bytes are a pure function of
//! the input.

use crate::body_mesh::PlainMesh;
use crate::sewn::SewnGarment;
use crate::vec3::{add, cross, normalize, sub};
use serde_json::{Value, json};

/// Name of the body proxy's node.
pub const BODY_NODE: &str = "body_proxy";

fn pad4(buf: &mut Vec<u8>, byte: u8) {
    while buf.len() % 4 != 0 {
        buf.push(byte);
    }
}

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

struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Builder {
    fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        pad4(&mut self.bin, 0);
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        let mut v = json!({"buffer": 0, "byteOffset": offset, "byteLength": bytes.len()});
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        self.views.push(v);
        self.views.len() - 1
    }

    fn vec3(&mut self, data: &[[f64; 3]], bounds: bool) -> usize {
        let mut bytes = Vec::with_capacity(data.len() * 12);
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for p in data {
            for c in 0..3 {
                let v = p[c] as f32;
                lo[c] = lo[c].min(v);
                hi[c] = hi[c].max(v);
                bytes.extend_from_slice(&v.to_le_bytes());
            }
        }
        let view = self.view(&bytes, Some(34962));
        let mut a = json!({"bufferView": view, "componentType": 5126, "count": data.len(),
            "type": "VEC3"});
        if bounds && !data.is_empty() {
            a["min"] = json!(lo);
            a["max"] = json!(hi);
        }
        self.accessors.push(a);
        self.accessors.len() - 1
    }

    fn vec2(&mut self, data: &[[f32; 2]]) -> usize {
        let bytes: Vec<u8> = data.iter().flatten().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(34962));
        self.accessors.push(json!({"bufferView": view, "componentType": 5126,
            "count": data.len(), "type": "VEC2"}));
        self.accessors.len() - 1
    }

    fn indices(&mut self, triangles: &[[u32; 3]]) -> usize {
        let bytes: Vec<u8> = triangles.iter().flatten().flat_map(|i| i.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(34963));
        self.accessors.push(json!({"bufferView": view, "componentType": 5125,
            "count": triangles.len() * 3, "type": "SCALAR"}));
        self.accessors.len() - 1
    }
}

/// The `.glb` bytes: `pngs[i]` is piece i's texture, `body` the proxy's mesh (or none).
pub fn garment3d_glb(g: &SewnGarment, pngs: &[Vec<u8>], body: Option<&PlainMesh>) -> Vec<u8> {
    let mut b = Builder { bin: Vec::new(), views: Vec::new(), accessors: Vec::new() };
    let (mut meshes, mut nodes, mut images, mut textures, mut materials) =
        (vec![], vec![], vec![], vec![], vec![]);
    for (k, (p, png)) in g.pieces.iter().zip(pngs).enumerate() {
        let pos = b.vec3(&p.position, true);
        let nor = b.vec3(&vertex_normals(&p.position, &p.triangles), false);
        let uv = b.vec2(&p.uv);
        let idx = b.indices(&p.triangles);
        let img = b.view(png, None);
        images.push(json!({"bufferView": img, "mimeType": "image/png", "name": p.name}));
        textures.push(json!({"source": k, "sampler": 0}));
        materials.push(json!({"name": p.name, "doubleSided": true,
            "pbrMetallicRoughness": {"baseColorTexture": {"index": k}, "metallicFactor": 0.0,
            "roughnessFactor": 1.0}}));
        meshes.push(json!({"name": p.name, "primitives": [{"attributes":
            {"POSITION": pos, "NORMAL": nor, "TEXCOORD_0": uv}, "indices": idx,
            "material": k}]}));
        nodes.push(json!({"name": p.name, "mesh": k}));
    }
    if let Some(m) = body {
        let pos = b.vec3(&m.positions, true);
        let nor = b.vec3(&vertex_normals(&m.positions, &m.triangles), false);
        let idx = b.indices(&m.triangles);
        materials.push(json!({"name": BODY_NODE, "pbrMetallicRoughness":
            {"baseColorFactor": [0.62, 0.62, 0.64, 1.0], "metallicFactor": 0.0,
            "roughnessFactor": 1.0}}));
        meshes.push(json!({"name": BODY_NODE, "primitives": [{"attributes":
            {"POSITION": pos, "NORMAL": nor}, "indices": idx, "material": materials.len() - 1}]}));
        nodes.push(json!({"name": BODY_NODE, "mesh": meshes.len() - 1}));
    }
    pad4(&mut b.bin, 0);
    let doc: Value = json!({
        "asset": {"version": "2.0", "generator": "unseam drape"},
        "scene": 0,
        "scenes": [{"nodes": (0..nodes.len()).collect::<Vec<_>>()}],
        "nodes": nodes, "meshes": meshes, "materials": materials, "textures": textures,
        "images": images,
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}],
        "accessors": b.accessors, "bufferViews": b.views,
        "buffers": [{"byteLength": b.bin.len()}],
    });
    unseam_render::glb_container(&doc, std::mem::take(&mut b.bin))
}
