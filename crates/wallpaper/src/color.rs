//! sRGB ↔ linear-light conversion (IEC 61966-2-1 transfer curve) through lookup tables, so the
//! sampler filters in linear light and returns sRGB8 without calling `powf` per sample.

use std::sync::OnceLock;

/// Entries of the linear → sRGB8 table; 2¹⁴ keeps the error within one 8-bit level down to black.
pub(crate) const TO_SRGB_LEN: usize = 1 << 14;

/// sRGB transfer curve, decode: sRGB in [0,1] → linear.
pub fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// sRGB transfer curve, encode: linear in [0,1] → sRGB.
pub fn linear_to_srgb(c: f64) -> f64 {
    if c <= 0.003_130_8 { c * 12.92 } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}

/// The 256 linear values of the sRGB8 codes.
pub(crate) fn decode_table() -> &'static [f32; 256] {
    static T: OnceLock<[f32; 256]> = OnceLock::new();
    T.get_or_init(|| std::array::from_fn(|i| srgb_to_linear(i as f64 / 255.0) as f32))
}

/// linear → sRGB8, indexed by round(c · (LEN − 1)).
pub(crate) fn encode_table() -> &'static [u8] {
    static T: OnceLock<Vec<u8>> = OnceLock::new();
    T.get_or_init(|| {
        (0..TO_SRGB_LEN)
            .map(|i| {
                let c = i as f64 / (TO_SRGB_LEN - 1) as f64;
                (linear_to_srgb(c) * 255.0).round().clamp(0.0, 255.0) as u8
            })
            .collect()
    })
}

/// Encode one linear value with the table.
#[inline]
pub(crate) fn encode(table: &[u8], c: f32) -> u8 {
    let i = (c.clamp(0.0, 1.0) * (TO_SRGB_LEN - 1) as f32 + 0.5) as usize;
    table[i.min(TO_SRGB_LEN - 1)]
}
