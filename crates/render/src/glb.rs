//! `garment.glb`: glTF 2.0 binary with the flat pieces (metres, laid out as in the OBJ), per-vertex
//! texture coordinates and each piece's texture embedded as a PNG. Written directly (JSON chunk
//! + BIN chunk, each 4-byte aligned) — the format is small and a writer crate would add nothing.
//!
//! glTF images have their origin at the top-left, so v = row / height (no flip).

use crate::obj::{ExportPiece, world_m};
use serde_json::{Value, json};

/// One piece with the PNG its material uses (`texture` frame may be a lower resolution than the
/// print; `ExportPiece::frame` must be that texture's frame).
#[derive(Debug, Clone, Copy)]
pub struct GlbPiece<'a> {
    /// Mesh, frame (of `png`), placement and name.
    pub piece: ExportPiece<'a>,
    /// PNG bytes of the texture.
    pub png: &'a [u8],
}

fn pad4(buf: &mut Vec<u8>, byte: u8) {
    while buf.len() % 4 != 0 {
        buf.push(byte);
    }
}

/// The glTF 2.0 binary container around a document and its buffer: the 12-byte header, the JSON
/// chunk padded with spaces and the BIN chunk padded with zeros to 4 bytes (glTF 2.0 §4.4).
pub fn glb_container(doc: &Value, mut bin: Vec<u8>) -> Vec<u8> {
    pad4(&mut bin, 0);
    let mut js = doc.to_string().into_bytes();
    pad4(&mut js, b' ');
    let total = 12 + 8 + js.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(js.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&js);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}

/// The `.glb` bytes.
pub fn garment_glb(pieces: &[GlbPiece]) -> Vec<u8> {
    let mut bin: Vec<u8> = Vec::new();
    let (mut views, mut accessors, mut meshes, mut nodes) = (vec![], vec![], vec![], vec![]);
    let (mut images, mut textures, mut materials) = (vec![], vec![], vec![]);
    let mut view = |bin: &mut Vec<u8>, bytes: &[u8], target: Option<u32>| -> usize {
        pad4(bin, 0);
        let offset = bin.len();
        bin.extend_from_slice(bytes);
        let mut v = json!({"buffer": 0, "byteOffset": offset, "byteLength": bytes.len()});
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        views.push(v);
        views.len() - 1
    };
    for (k, gp) in pieces.iter().enumerate() {
        let p = &gp.piece;
        let mut pos = Vec::with_capacity(p.mesh.vertices().len() * 12);
        let mut uv = Vec::with_capacity(p.mesh.vertices().len() * 8);
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for &v in p.mesh.vertices() {
            let w = world_m(p, v).map(|c| c as f32);
            for c in 0..3 {
                lo[c] = lo[c].min(w[c]);
                hi[c] = hi[c].max(w[c]);
                pos.extend_from_slice(&w[c].to_le_bytes());
            }
            let t = p.frame.texcoord(v);
            uv.extend_from_slice(&(t[0] as f32).to_le_bytes());
            uv.extend_from_slice(&((1.0 - t[1]) as f32).to_le_bytes());
        }
        let idx: Vec<u8> =
            p.mesh.triangles().iter().flatten().flat_map(|i| i.to_le_bytes()).collect();
        let vp = view(&mut bin, &pos, Some(34962));
        let vt = view(&mut bin, &uv, Some(34962));
        let vi = view(&mut bin, &idx, Some(34963));
        let vimg = view(&mut bin, gp.png, None);
        let n = p.mesh.vertices().len();
        accessors.push(json!({"bufferView": vp, "componentType": 5126, "count": n, "type": "VEC3",
            "min": lo, "max": hi}));
        accessors
            .push(json!({"bufferView": vt, "componentType": 5126, "count": n, "type": "VEC2"}));
        accessors.push(json!({"bufferView": vi, "componentType": 5125,
            "count": p.mesh.triangles().len() * 3, "type": "SCALAR"}));
        images.push(json!({"bufferView": vimg, "mimeType": "image/png", "name": p.file_stem}));
        textures.push(json!({"source": k, "sampler": 0}));
        materials.push(json!({"name": p.file_stem, "doubleSided": true,
            "pbrMetallicRoughness": {"baseColorTexture": {"index": k}, "metallicFactor": 0.0,
            "roughnessFactor": 1.0}}));
        meshes.push(json!({"name": p.file_stem, "primitives": [{"attributes":
            {"POSITION": 3 * k, "TEXCOORD_0": 3 * k + 1}, "indices": 3 * k + 2, "material": k}]}));
        nodes.push(json!({"name": p.file_stem, "mesh": k}));
    }
    pad4(&mut bin, 0);
    let doc: Value = json!({
        "asset": {"version": "2.0", "generator": "unseam"},
        "scene": 0,
        "scenes": [{"nodes": (0..nodes.len()).collect::<Vec<_>>()}],
        "nodes": nodes, "meshes": meshes, "materials": materials, "textures": textures,
        "images": images,
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}],
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": bin.len()}],
    });
    glb_container(&doc, bin)
}
