//! Built-in motifs: colourful, high-contrast, clearly oriented prints that are G-symmetric by
//! construction.
//!
//! Random shapes (discs, rings, tapered curved strokes, irregular triangles, dots — the strokes
//! and triangles are chiral) are drawn with their centres in the fundamental domain. A pixel's
//! colour is a function of its whole orbit: each shape's signed distance is the minimum over the
//! orbit points g(x) near the domain, so colour(g·x) = colour(x) for every g in G exactly, before
//! pixel sampling; edges are anti-aliased over one pixel from the same distances. Deterministic
//! for a seed (ChaCha8).

use crate::Group;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use unseam_geom::{Point, Vec2};

type Rgb = [f64; 3];

enum Form {
    Disc {
        c: Point,
        r: f64,
    },
    Ring {
        c: Point,
        r: f64,
        w: f64,
    },
    /// Polyline with width tapering linearly from w0 to w1 (a comma: chiral).
    Stroke {
        pts: Vec<Point>,
        w0: f64,
        w1: f64,
    },
    /// Convex or not, CCW or CW, any simple polygon.
    Polygon {
        pts: Vec<Point>,
    },
}

struct Shape {
    form: Form,
    fill: Rgb,
    outline: f64,
    /// Bounding circle of the shape (with its outline).
    bc: Point,
    br: f64,
}

impl Form {
    fn sdf(&self, q: Point) -> f64 {
        match self {
            Form::Disc { c, r } => (q - *c).hypot() - r,
            Form::Ring { c, r, w } => ((q - *c).hypot() - r).abs() - w,
            Form::Stroke { pts, w0, w1 } => {
                let n = pts.len().saturating_sub(1).max(1) as f64;
                let mut best = f64::INFINITY;
                for (k, s) in pts.windows(2).enumerate() {
                    let (a, b) = (s[0], s[1]);
                    let ab = b - a;
                    let t = ((q - a).dot(ab) / ab.hypot2().max(1e-18)).clamp(0.0, 1.0);
                    let along = (k as f64 + t) / n;
                    let w = w0 + (w1 - w0) * along;
                    best = best.min((q - (a + ab * t)).hypot() - w);
                }
                best
            }
            Form::Polygon { pts } => {
                let mut d2 = f64::INFINITY;
                let mut inside = false;
                for k in 0..pts.len() {
                    let a = pts[k];
                    let b = pts[(k + 1) % pts.len()];
                    let ab = b - a;
                    let t = ((q - a).dot(ab) / ab.hypot2().max(1e-18)).clamp(0.0, 1.0);
                    d2 = d2.min((q - (a + ab * t)).hypot2());
                    if (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * ab.x {
                        inside = !inside;
                    }
                }
                if inside { -d2.sqrt() } else { d2.sqrt() }
            }
        }
    }

    fn bounds(&self) -> (Point, f64) {
        match self {
            Form::Disc { c, r } => (*c, *r),
            Form::Ring { c, r, w } => (*c, r + w),
            Form::Stroke { pts, w0, w1 } => bound_points(pts, w0.max(*w1)),
            Form::Polygon { pts } => bound_points(pts, 0.0),
        }
    }
}

fn bound_points(pts: &[Point], pad: f64) -> (Point, f64) {
    let n = pts.len().max(1) as f64;
    let c = pts.iter().fold(Vec2::ZERO, |s, p| s + p.to_vec2()) / n;
    let c = c.to_point();
    let r = pts.iter().map(|p| (*p - c).hypot()).fold(0.0, f64::max);
    (c, r + pad)
}

fn hsv(h: f64, s: f64, v: f64) -> Rgb {
    let h = h.rem_euclid(1.0) * 6.0;
    let i = h.floor();
    let f = h - i;
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
    match i as u32 {
        0 => [v, t, p],
        1 => [q, v, p],
        2 => [p, v, t],
        3 => [p, q, v],
        4 => [t, p, v],
        _ => [v, p, q],
    }
}

/// A random point of the fundamental domain (rejection sampling in its bounding box).
fn point_in(domain: &[Point], rng: &mut ChaCha8Rng) -> Point {
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in domain {
        x0 = x0.min(p.x);
        y0 = y0.min(p.y);
        x1 = x1.max(p.x);
        y1 = y1.max(p.y);
    }
    let mut last = Point::new(0.5 * (x0 + x1), 0.5 * (y0 + y1));
    for _ in 0..64 {
        let p = Point::new(rng.random_range(x0..=x1), rng.random_range(y0..=y1));
        last = p;
        if unseam_geom::point_in_polygon(domain, p) {
            return p;
        }
    }
    last
}

fn design(group: &Group, seed: u64) -> (Rgb, Rgb, Vec<Shape>) {
    // The group takes part in the seed so each group's default motif has its own palette.
    let salt = crate::GroupName::ALL.iter().position(|g| *g == group.name).unwrap_or(0) as u64;
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x756e_7365_616d ^ (salt << 40));
    let domain = group.fundamental_domain();
    let order = group.cosets().len() as f64;
    // Length scale: side of a square with the fundamental domain's area.
    let s = (group.cell_area() / order).sqrt();
    let hue = rng.random::<f64>();
    let dark_bg = rng.random_bool(0.4);
    let bg = if dark_bg { hsv(hue + 0.6, 0.55, 0.18) } else { hsv(hue + 0.1, 0.12, 0.97) };
    let ink = if dark_bg { hsv(hue + 0.1, 0.1, 0.98) } else { hsv(hue + 0.65, 0.5, 0.12) };
    let offsets = [0.0, 0.08, 0.5, 0.58, 0.33, 0.92];
    let palette: Vec<Rgb> = offsets
        .iter()
        .map(|o| hsv(hue + o, rng.random_range(0.6..0.9), rng.random_range(0.7..0.98)))
        .collect();
    let pick = |rng: &mut ChaCha8Rng| palette[rng.random_range(0..palette.len())];
    let ow = 0.025 * s;
    let mut forms: Vec<(Form, Rgb, f64)> = Vec::new();
    // Large soft discs first (the background rhythm).
    for _ in 0..2 {
        let c = point_in(&domain, &mut rng);
        let r = rng.random_range(0.25..0.45) * s;
        forms.push((Form::Disc { c, r }, pick(&mut rng), ow));
    }
    // Irregular triangles: chiral.
    for _ in 0..2 {
        let c = point_in(&domain, &mut rng);
        let size = rng.random_range(0.18..0.32) * s;
        let a0 = rng.random_range(0.0..std::f64::consts::TAU);
        let pts = (0..3)
            .map(|k| {
                let a = a0 + k as f64 * 2.1 + if k == 1 { 0.5 } else { 0.0 };
                let r = size * [1.0, 0.7, 0.45][k];
                c + Vec2::new(a.cos(), a.sin()) * r
            })
            .collect();
        forms.push((Form::Polygon { pts }, pick(&mut rng), ow));
    }
    // Curved tapered strokes, each with a dot at its head: commas, clearly oriented.
    for _ in 0..3 {
        let start = point_in(&domain, &mut rng);
        let len = rng.random_range(0.7..1.3) * s;
        let a0 = rng.random_range(0.0..std::f64::consts::TAU);
        let bend = rng.random_range(1.2..2.6) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
        let n = 14;
        let mut pts = Vec::with_capacity(n + 1);
        let mut p = start;
        for k in 0..=n {
            pts.push(p);
            let a = a0 + bend * k as f64 / n as f64;
            p += Vec2::new(a.cos(), a.sin()) * (len / n as f64);
        }
        let w0 = rng.random_range(0.07..0.11) * s;
        let head = pts[0];
        let colour = pick(&mut rng);
        forms.push((Form::Stroke { pts, w0, w1: 0.012 * s }, colour, ow));
        forms.push((Form::Disc { c: head, r: w0 * 0.45 }, ink, 0.0));
    }
    // Rings and dots.
    let c = point_in(&domain, &mut rng);
    forms.push((
        Form::Ring { c, r: rng.random_range(0.1..0.18) * s, w: 0.03 * s },
        pick(&mut rng),
        ow,
    ));
    for _ in 0..4 {
        let c = point_in(&domain, &mut rng);
        forms.push((Form::Disc { c, r: rng.random_range(0.03..0.06) * s }, pick(&mut rng), ow));
    }
    let shapes = forms
        .into_iter()
        .map(|(form, fill, outline)| {
            let (bc, br) = form.bounds();
            Shape { form, fill, outline, bc, br: br + outline }
        })
        .collect();
    (bg, ink, shapes)
}

/// Render the motif of `group` (seed) as `width × height` sRGB8 RGBA pixels (top row first)
/// covering the repeat rectangle `repeat`.
pub(crate) fn render(
    group: &Group,
    seed: u64,
    width: u32,
    height: u32,
    repeat: Vec2,
) -> Vec<[u8; 4]> {
    let (bg, ink, shapes) = design(group, seed);
    let centre = group.domain_centre();
    let px = (repeat.x / width as f64).max(repeat.y / height as f64);
    let reach =
        shapes.iter().map(|s| (s.bc - centre).hypot() + s.br + 2.0 * px).fold(0.0, f64::max);
    let (w, h) = (width as usize, height as usize);
    let rows: Vec<Vec<[u8; 4]>> = (0..h)
        .into_par_iter()
        .map(|j| {
            let mut orbit: Vec<Point> = Vec::with_capacity(64);
            let mut dists = vec![0.0f64; shapes.len()];
            (0..w)
                .map(|i| {
                    let x = Point::new(
                        (i as f64 + 0.5) / w as f64 * repeat.x,
                        (1.0 - (j as f64 + 0.5) / h as f64) * repeat.y,
                    );
                    orbit.clear();
                    group.for_each_orbit_point(x, centre, reach, |q| orbit.push(q));
                    for (d, s) in dists.iter_mut().zip(&shapes) {
                        let lim = s.br + 2.0 * px;
                        *d = orbit
                            .iter()
                            .filter(|q| (**q - s.bc).hypot2() <= lim * lim)
                            .map(|q| s.form.sdf(*q))
                            .fold(f64::INFINITY, f64::min);
                    }
                    let mut c = bg;
                    for (d, s) in dists.iter().zip(&shapes) {
                        if s.outline > 0.0 {
                            blend(&mut c, ink, coverage(d - s.outline, px));
                        }
                        blend(&mut c, s.fill, coverage(*d, px));
                    }
                    let q = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
                    [q(c[0]), q(c[1]), q(c[2]), 255]
                })
                .collect()
        })
        .collect();
    rows.into_iter().flatten().collect()
}

/// Coverage of a pixel of size `px` by {sdf < 0}: a linear ramp over one pixel.
#[inline]
fn coverage(d: f64, px: f64) -> f64 {
    (0.5 - d / px).clamp(0.0, 1.0)
}

#[inline]
fn blend(c: &mut Rgb, over: Rgb, a: f64) {
    if a > 0.0 {
        for k in 0..3 {
            c[k] += (over[k] - c[k]) * a;
        }
    }
}
