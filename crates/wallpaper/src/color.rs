//! sRGB ↔ linear-light conversion (IEC 61966-2-1 transfer curve) through lookup tables, so the
//! sampler filters in linear light and returns sRGB8 without calling `powf` per sample.

use std::sync::OnceLock;

/// Entries of the linear → sRGB8 table; 2¹⁴ keeps the error within one 8-bit level down to black.
pub(crate) const TO_SRGB_LEN: usize = 1 << 14;

/// sRGB transfer curve, decode: sRGB in \[0,1\] → linear.
pub fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// sRGB transfer curve, encode: linear in \[0,1\] → sRGB.
pub fn linear_to_srgb(c: f64) -> f64 {
    if c <= 0.003_130_8 { c * 12.92 } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}

/// The 256 linear values of the sRGB8 codes.
pub(crate) fn decode_table() -> &'static [f32; 256] {
    static T: OnceLock<[f32; 256]> = OnceLock::new();
    T.get_or_init(|| std::array::from_fn(|i| srgb_to_linear(i as f64 / 255.0) as f32))
}

/// linear → sRGB8, indexed by round(c · (LEN − 1)).
pub(crate) fn encode_table() -> &'static [u8; TO_SRGB_LEN] {
    static T: OnceLock<[u8; TO_SRGB_LEN]> = OnceLock::new();
    T.get_or_init(|| {
        std::array::from_fn(|i| {
            let c = i as f64 / (TO_SRGB_LEN - 1) as f64;
            (linear_to_srgb(c) * 255.0).round().clamp(0.0, 255.0) as u8
        })
    })
}

/// Encode one linear value with the table: clamp to [0, 1] (NaN → 1), then round to the
/// nearest index by adding 2²³ — for 0 ≤ x < 2²³ the sum's low mantissa bits are round(x) —
/// so there is no float-to-int conversion and, with the mask, no bounds check.
#[inline(always)]
pub(crate) fn encode(table: &[u8; TO_SRGB_LEN], c: f32) -> u8 {
    const MAGIC: f32 = 8_388_608.0; // 2²³
    // `if` chains rather than f32::max/min: one minss and one maxss (NaN → 1 → white).
    let c = if c < 1.0 { c } else { 1.0 };
    let c = if c > 0.0 { c } else { 0.0 };
    let x = c * (TO_SRGB_LEN - 1) as f32 + MAGIC;
    table[(x.to_bits() as usize) & (TO_SRGB_LEN - 1)]
}
