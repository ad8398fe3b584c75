//! The tile sampler: pattern point → colour, periodic over the tile's repeat rectangle, bilinear
//! within a mip level and trilinear across levels, the level chosen from the longer axis of the
//! pixel footprint (the Jacobian columns dp/dx, dp/dy) as in OpenGL's `textureGrad`.
//!
//! Filtering is in linear light with premultiplied alpha: each level stores f32 RGBA, linear and
//! premultiplied, built by 2×2 box averaging of the level above (periodic, so odd sizes wrap).
//! The result is un-premultiplied and encoded to sRGB8 through a table. No crate offers
//! periodic trilinear sampling of f32 mips at this speed, hence the hand-written loop.

use crate::color;
use kurbo::{Point, Vec2};

/// One mip level: `w × h` texels, row-major from the top row, linear premultiplied RGBA.
#[derive(Clone)]
pub(crate) struct Level {
    pub w: usize,
    pub h: usize,
    pub texels: Vec<[f32; 4]>,
}

/// All mip levels of a tile, level 0 the full image, the last 1 × 1.
#[derive(Clone)]
pub(crate) struct MipChain {
    pub levels: Vec<Level>,
    encode: &'static [u8],
}

impl std::fmt::Debug for MipChain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "MipChain({} levels)", self.levels.len())
    }
}

impl MipChain {
    /// Build from sRGB8 RGBA pixels (row-major, top row first).
    pub(crate) fn new(rgba: &[[u8; 4]], w: usize, h: usize) -> MipChain {
        let dec = color::decode_table();
        let texels = rgba
            .iter()
            .map(|p| {
                let a = p[3] as f32 / 255.0;
                [dec[p[0] as usize] * a, dec[p[1] as usize] * a, dec[p[2] as usize] * a, a]
            })
            .collect();
        let mut levels = vec![Level { w, h, texels }];
        while let Some(last) = levels.last() {
            if last.w == 1 && last.h == 1 {
                break;
            }
            let next = downsample(last);
            levels.push(next);
        }
        MipChain { levels, encode: color::encode_table() }
    }

    /// Trilinear sample at tile coordinates (u, v) ∈ ℝ² (period 1, v up) with footprint `rho`
    /// in level-0 texels; linear premultiplied RGBA.
    #[inline]
    pub(crate) fn sample_linear(&self, u: f64, v: f64, rho: f32) -> [f32; 4] {
        // Periodic wrap once in f64, so large pattern coordinates keep their precision.
        let u = wrap_unit(u);
        let v = wrap_unit(v);
        let top = self.levels.len() - 1;
        if rho <= 1.0 {
            return bilinear(&self.levels[0], u, v);
        }
        let lod = fast_log2(rho).min(top as f32);
        let l0 = lod as usize;
        let t = lod - l0 as f32;
        let a = bilinear(&self.levels[l0], u, v);
        if t <= 1e-4 || l0 >= top {
            return a;
        }
        let b = bilinear(&self.levels[l0 + 1], u, v);
        [
            a[0] + (b[0] - a[0]) * t,
            a[1] + (b[1] - a[1]) * t,
            a[2] + (b[2] - a[2]) * t,
            a[3] + (b[3] - a[3]) * t,
        ]
    }

    /// Un-premultiply and encode to sRGB8.
    #[inline]
    pub(crate) fn encode(&self, c: [f32; 4]) -> [u8; 4] {
        let a = c[3];
        if a <= 1e-6 {
            return [0, 0, 0, 0];
        }
        let inv = 1.0 / a;
        [
            color::encode(self.encode, c[0] * inv),
            color::encode(self.encode, c[1] * inv),
            color::encode(self.encode, c[2] * inv),
            (a.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
        ]
    }
}

/// Footprint in level-0 texels: the longer of the two Jacobian columns, in texel units.
#[inline]
pub(crate) fn footprint(dp_dx: Vec2, dp_dy: Vec2, texels_per_unit: Vec2) -> f32 {
    let sx = texels_per_unit.x;
    let sy = texels_per_unit.y;
    let lx = (dp_dx.x * sx).powi(2) + (dp_dx.y * sy).powi(2);
    let ly = (dp_dy.x * sx).powi(2) + (dp_dy.y * sy).powi(2);
    (lx.max(ly) as f32).sqrt()
}

/// log₂ for x ≥ 1, from the exponent bits plus a quadratic fit of the mantissa (error < 0.01,
/// plenty for choosing a mip blend weight).
#[inline]
fn fast_log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as f32 - 127.0;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000); // in [1, 2)
    e + (-0.344_845_6 * m + 2.024_659) * m - 1.674_877_6
}

/// floor without a libm call (baseline x86-64 has no rounding instruction): truncate, then
/// step down for negative non-integers.
#[inline(always)]
fn floor_f64(x: f64) -> f64 {
    let t = x as i64 as f64;
    if t > x { t - 1.0 } else { t }
}

/// x mod 1 in [0, 1]; non-finite or astronomically large coordinates map to 0, so no index
/// can leave the level.
#[inline(always)]
fn wrap_unit(x: f64) -> f32 {
    let f = x - floor_f64(x);
    if (0.0..=1.0).contains(&f) { f as f32 } else { 0.0 }
}

/// Bilinear, periodic, at tile coordinates u, v ∈ [0, 1] (v up).
#[inline(always)]
fn bilinear(l: &Level, u: f32, v: f32) -> [f32; 4] {
    let x = u * l.w as f32 - 0.5;
    let y = (1.0 - v) * l.h as f32 - 0.5;
    // x, y ≥ −0.5, so floor is truncation of (x + 1) minus 1.
    let xi = (x + 1.0) as isize - 1;
    let yi = (y + 1.0) as isize - 1;
    let fx = x - xi as f32;
    let fy = y - yi as f32;
    let wrap = |i: isize, n: usize| -> usize {
        if i < 0 {
            n - 1
        } else if i as usize >= n {
            (i as usize) - n
        } else {
            i as usize
        }
    };
    let x0 = wrap(xi, l.w);
    let y0 = wrap(yi, l.h);
    let x1 = if x0 + 1 == l.w { 0 } else { x0 + 1 };
    let y1 = if y0 + 1 == l.h { 0 } else { y0 + 1 };
    let r0 = y0 * l.w;
    let r1 = y1 * l.w;
    let t = &l.texels;
    let (a, b, c, d) = (t[r0 + x0], t[r0 + x1], t[r1 + x0], t[r1 + x1]);
    let w00 = (1.0 - fx) * (1.0 - fy);
    let w10 = fx * (1.0 - fy);
    let w01 = (1.0 - fx) * fy;
    let w11 = fx * fy;
    std::array::from_fn(|k| a[k] * w00 + b[k] * w10 + c[k] * w01 + d[k] * w11)
}

/// Halve a level: each new texel averages four bilinear samples of the level above at ±¼ of
/// the new texel from its centre. For an even size these are exactly the 2×2 texel centres (a
/// box); for an odd size (⌈n/2⌉ texels) the new grid still spans the same period, so texel
/// centres stay aligned with pattern space and the symmetry of the tile survives every level.
fn downsample(l: &Level) -> Level {
    let w = l.w.div_ceil(2).max(1);
    let h = l.h.div_ceil(2).max(1);
    let mut texels = Vec::with_capacity(w * h);
    for j in 0..h {
        for i in 0..w {
            let mut acc = [0f32; 4];
            for (du, dv) in [(-0.25, -0.25), (0.25, -0.25), (-0.25, 0.25), (0.25, 0.25)] {
                let u = ((i as f32 + 0.5 + du) / w as f32).rem_euclid(1.0);
                let v = 1.0 - ((j as f32 + 0.5 + dv) / h as f32).rem_euclid(1.0);
                let t = bilinear(l, u, v);
                for k in 0..4 {
                    acc[k] += 0.25 * t[k];
                }
            }
            texels.push(acc);
        }
    }
    Level { w, h, texels }
}

/// Convert a pattern point to tile coordinates (period 1).
#[inline]
pub(crate) fn tile_coords(p: Point, repeat: Vec2) -> (f64, f64) {
    (p.x / repeat.x, p.y / repeat.y)
}

/// Level 0 blurred by a periodic Gaussian of `sigma_px` texels (separable, kernel to ±3σ): a
/// band-limited copy whose bilinear reconstruction is accurate at any sub-texel offset.
pub(crate) fn gaussian_level(l: &Level, sigma_px: f64) -> Level {
    let r = (3.0 * sigma_px).ceil() as isize;
    let kernel: Vec<f32> =
        (-r..=r).map(|k| (-(k * k) as f64 / (2.0 * sigma_px * sigma_px)).exp() as f32).collect();
    let norm: f32 = kernel.iter().sum();
    let kernel: Vec<f32> = kernel.iter().map(|k| k / norm).collect();
    let (w, h) = (l.w as isize, l.h as isize);
    let pass = |src: &[[f32; 4]], horizontal: bool| -> Vec<[f32; 4]> {
        let mut out = vec![[0f32; 4]; src.len()];
        for y in 0..h {
            for x in 0..w {
                let mut acc = [0f32; 4];
                for (k, wt) in kernel.iter().enumerate() {
                    let o = k as isize - r;
                    let (sx, sy) = if horizontal {
                        ((x + o).rem_euclid(w), y)
                    } else {
                        (x, (y + o).rem_euclid(h))
                    };
                    let t = src[(sy * w + sx) as usize];
                    for c in 0..4 {
                        acc[c] += wt * t[c];
                    }
                }
                out[(y * w + x) as usize] = acc;
            }
        }
        out
    };
    let tmp = pass(&l.texels, true);
    Level { w: l.w, h: l.h, texels: pass(&tmp, false) }
}

/// Bilinear periodic sample of one level at tile coordinates (u, v), any real values.
#[inline]
pub(crate) fn bilinear_periodic(l: &Level, u: f64, v: f64) -> [f32; 4] {
    bilinear(l, wrap_unit(u), wrap_unit(v))
}
