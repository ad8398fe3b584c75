//! `drape.png`: the settled garment from the front, the back and the (left) side, three views side
//! by side, drawn on the CPU by a small software rasterizer.
//!
//! Why hand-written: tiny-skia (already a dependency of the render crate) fills 2D paths; it has no
//! depth buffer and no perspective-correct texture mapping, which a cloth surface folding over
//! itself needs. So: a perspective pinhole camera (vertical field of view [`FOV_DEG`], aimed at the
//! centre of the garment's bounding box from the distance at which the box fills the view), per
//! triangle the
//! edge functions over its pixel box (pixel centres, top-left rule not needed since the depth test
//! decides shared edges), a z-buffer on 1/z, barycentrics corrected for perspective (attributes
//! over z interpolated linearly in screen space), bilinear texture lookup in the piece print at
//! the vertex uv, and Lambert shading of the interpolated vertex normal under one directional
//! light from above the camera plus ambient. A triangle seen from behind shows the wrong side of
//! the fabric: its normal is turned towards the camera and the print darkened. The body proxy is
//! drawn in grey. Each view is rendered at [`SUPERSAMPLE`]² samples per pixel and box-filtered.
//! Deterministic: one thread, triangles in garment order.

use crate::body_mesh::PlainMesh;
use crate::glb::vertex_normals;
use crate::run_folder::Texture;
use crate::sewn::SewnGarment;
use crate::vec3::{add, cross, dot, norm, normalize, scale, sub};

/// Vertical field of view, degrees.
pub const FOV_DEG: f64 = 30.0;
/// Samples per pixel along each axis.
pub const SUPERSAMPLE: u32 = 2;
/// Background grey.
const BACKGROUND: [f64; 3] = [0.96, 0.96, 0.96];
/// Body proxy grey.
const BODY_GREY: [f64; 3] = [0.70, 0.70, 0.72];
/// Brightness factor of the fabric's wrong side.
const WRONG_SIDE: f64 = 0.55;

/// A camera: eye, the point looked at, up.
#[derive(Debug, Clone, Copy)]
struct Camera {
    eye: [f64; 3],
    right: [f64; 3],
    up: [f64; 3],
    forward: [f64; 3],
    focal_px: f64,
    width: u32,
    height: u32,
    light: [f64; 3],
}

impl Camera {
    fn new(eye: [f64; 3], target: [f64; 3], width: u32, height: u32) -> Camera {
        let forward = normalize(sub(target, eye));
        let right = normalize(cross(forward, [0.0, 1.0, 0.0]));
        let up = cross(right, forward);
        let focal_px = 0.5 * height as f64 / (0.5 * FOV_DEG.to_radians()).tan();
        let light = normalize(add(add(scale(forward, -1.0), scale(up, 0.8)), scale(right, -0.4)));
        Camera { eye, right, up, forward, focal_px, width, height, light }
    }

    /// Screen position (px, y down) and depth of a point; `None` behind the near plane.
    fn project(&self, p: [f64; 3]) -> Option<[f64; 3]> {
        let q = sub(p, self.eye);
        let z = dot(q, self.forward);
        if z < 0.01 {
            return None;
        }
        let x = dot(q, self.right) / z * self.focal_px + 0.5 * self.width as f64;
        let y = 0.5 * self.height as f64 - dot(q, self.up) / z * self.focal_px;
        Some([x, y, z])
    }
}

/// One image being drawn: colour and 1/z per sample.
struct Frame {
    width: u32,
    height: u32,
    color: Vec<[f64; 3]>,
    inv_z: Vec<f64>,
}

/// What a triangle's surface looks like.
enum Surface<'a> {
    Print { texture: &'a Texture, uv: [[f32; 2]; 3] },
    Grey,
}

fn sample_bilinear(t: &Texture, u: f64, v: f64) -> [f64; 3] {
    let (w, h) = (t.width as usize, t.height as usize);
    if w == 0 || h == 0 {
        return BODY_GREY;
    }
    let x = (u * w as f64 - 0.5).clamp(0.0, (w - 1) as f64);
    let y = (v * h as f64 - 0.5).clamp(0.0, (h - 1) as f64);
    let (x0, y0) = (x.floor() as usize, y.floor() as usize);
    let (x1, y1) = ((x0 + 1).min(w - 1), (y0 + 1).min(h - 1));
    let (fx, fy) = (x - x0 as f64, y - y0 as f64);
    let px = |xx: usize, yy: usize| {
        let i = (yy * w + xx) * 4;
        [t.rgba[i] as f64, t.rgba[i + 1] as f64, t.rgba[i + 2] as f64]
    };
    let (a, b, c, d) = (px(x0, y0), px(x1, y0), px(x0, y1), px(x1, y1));
    let mut out = [0.0; 3];
    for k in 0..3 {
        let top = a[k] + (b[k] - a[k]) * fx;
        let bottom = c[k] + (d[k] - c[k]) * fx;
        out[k] = (top + (bottom - top) * fy) / 255.0;
    }
    out
}

fn draw_triangle(
    f: &mut Frame,
    cam: &Camera,
    p: [[f64; 3]; 3],
    n: [[f64; 3]; 3],
    surface: &Surface,
) {
    let (Some(a), Some(b), Some(c)) = (cam.project(p[0]), cam.project(p[1]), cam.project(p[2]))
    else {
        return;
    };
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if area.abs() < 1e-12 {
        return;
    }
    let face = cross(sub(p[1], p[0]), sub(p[2], p[0]));
    let centre = scale(add(add(p[0], p[1]), p[2]), 1.0 / 3.0);
    let back = dot(face, sub(cam.eye, centre)) < 0.0;
    let x0 = a[0].min(b[0]).min(c[0]).floor().max(0.0) as i64;
    let x1 = a[0].max(b[0]).max(c[0]).ceil().min(f.width as f64 - 1.0) as i64;
    let y0 = a[1].min(b[1]).min(c[1]).floor().max(0.0) as i64;
    let y1 = a[1].max(b[1]).max(c[1]).ceil().min(f.height as f64 - 1.0) as i64;
    let inv = [1.0 / a[2], 1.0 / b[2], 1.0 / c[2]];
    for y in y0..=y1 {
        let sy = y as f64 + 0.5;
        for x in x0..=x1 {
            let sx = x as f64 + 0.5;
            let w0 = ((b[0] - sx) * (c[1] - sy) - (c[0] - sx) * (b[1] - sy)) / area;
            let w1 = ((c[0] - sx) * (a[1] - sy) - (a[0] - sx) * (c[1] - sy)) / area;
            let w2 = 1.0 - w0 - w1;
            if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                continue;
            }
            let iz = w0 * inv[0] + w1 * inv[1] + w2 * inv[2];
            let k = y as usize * f.width as usize + x as usize;
            if iz <= f.inv_z[k] {
                continue;
            }
            f.inv_z[k] = iz;
            // Perspective-correct barycentrics.
            let l = [w0 * inv[0] / iz, w1 * inv[1] / iz, w2 * inv[2] / iz];
            let mut normal =
                normalize(add(add(scale(n[0], l[0]), scale(n[1], l[1])), scale(n[2], l[2])));
            if norm(normal) == 0.0 {
                normal = normalize(face);
            }
            if back {
                normal = scale(normal, -1.0);
            }
            let albedo = match surface {
                Surface::Print { texture, uv } => {
                    let u =
                        l[0] * uv[0][0] as f64 + l[1] * uv[1][0] as f64 + l[2] * uv[2][0] as f64;
                    let v =
                        l[0] * uv[0][1] as f64 + l[1] * uv[1][1] as f64 + l[2] * uv[2][1] as f64;
                    let s = sample_bilinear(texture, u, v);
                    if back { scale(s, WRONG_SIDE) } else { s }
                }
                Surface::Grey => BODY_GREY,
            };
            let shade = 0.35 + 0.65 * dot(normal, cam.light).max(0.0);
            f.color[k] = scale(albedo, shade);
        }
    }
}

/// Axis-aligned bounding box of the garment's positions.
fn bounds(g: &SewnGarment) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in g.pieces.iter().flat_map(|p| &p.position) {
        for c in 0..3 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    if !lo[0].is_finite() {
        return ([-0.5, 0.5, -0.5], [0.5, 1.5, 0.5]);
    }
    (lo, hi)
}

/// Render one view of `width × height` px from direction `dir` (from the centre to the eye).
fn render_view(
    g: &SewnGarment,
    textures: &[Texture],
    body: Option<&PlainMesh>,
    dir: [f64; 3],
    width: u32,
    height: u32,
) -> Vec<[f64; 3]> {
    let (w, h) = (width * SUPERSAMPLE, height * SUPERSAMPLE);
    let (lo, hi) = bounds(g);
    let centre = scale(add(lo, hi), 0.5);
    // Fit the box: in the camera's frame (right, up, towards the eye), the distance at which
    // its half extents across fill the field of view with a 6 % margin, plus its half depth.
    let probe = Camera::new(add(centre, dir), centre, w, h);
    let half = scale(sub(hi, lo), 0.5);
    let extent = |axis: [f64; 3]| -> f64 { (0..3).map(|c| (axis[c] * half[c]).abs()).sum() };
    let tan_v = (0.5 * FOV_DEG.to_radians()).tan();
    let tan_h = tan_v * width as f64 / height as f64;
    let distance =
        1.06 * (extent(probe.up) / tan_v).max(extent(probe.right) / tan_h) + extent(probe.forward);
    let cam = Camera::new(add(centre, scale(dir, distance.max(0.1))), centre, w, h);
    let mut f = Frame {
        width: w,
        height: h,
        color: vec![BACKGROUND; (w * h) as usize],
        inv_z: vec![0.0; (w * h) as usize],
    };
    if let Some(m) = body {
        let normals = vertex_normals(&m.positions, &m.triangles);
        for t in &m.triangles {
            let p = t.map(|i| m.positions[i as usize]);
            let n = t.map(|i| normals[i as usize]);
            draw_triangle(&mut f, &cam, p, n, &Surface::Grey);
        }
    }
    for (piece, texture) in g.pieces.iter().zip(textures) {
        let normals = vertex_normals(&piece.position, &piece.triangles);
        for t in &piece.triangles {
            let p = t.map(|i| piece.position[i as usize]);
            let n = t.map(|i| normals[i as usize]);
            let uv = t.map(|i| piece.uv[i as usize]);
            draw_triangle(&mut f, &cam, p, n, &Surface::Print { texture, uv });
        }
    }
    // Box filter down to the output size.
    let s = SUPERSAMPLE as usize;
    let mut out = vec![[0.0; 3]; (width * height) as usize];
    for y in 0..height as usize {
        for x in 0..width as usize {
            let mut acc = [0.0; 3];
            for dy in 0..s {
                for dx in 0..s {
                    acc = add(acc, f.color[(y * s + dy) * w as usize + x * s + dx]);
                }
            }
            out[y * width as usize + x] = scale(acc, 1.0 / (s * s) as f64);
        }
    }
    out
}

/// The three views (front from +z, back from −z, the left side from +x), each `view_width ×
/// view_height` px, side by side, as RGBA8.
pub fn render_drape(
    g: &SewnGarment,
    textures: &[Texture],
    body: Option<&PlainMesh>,
    view_width: u32,
    view_height: u32,
) -> (Vec<u8>, u32, u32) {
    let dirs = [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]];
    let width = view_width * dirs.len() as u32;
    let mut rgba = vec![0u8; (width * view_height * 4) as usize];
    for (k, dir) in dirs.iter().enumerate() {
        let view = render_view(g, textures, body, *dir, view_width, view_height);
        for y in 0..view_height as usize {
            for x in 0..view_width as usize {
                let c = view[y * view_width as usize + x];
                let i = (y * width as usize + k * view_width as usize + x) * 4;
                for ch in 0..3 {
                    rgba[i + ch] = (c[ch].clamp(0.0, 1.0) * 255.0).round() as u8;
                }
                rgba[i + 3] = 255;
            }
        }
    }
    (rgba, width, view_height)
}
