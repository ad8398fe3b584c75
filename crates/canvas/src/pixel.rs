//! Integer floor and ceiling for pixel indices: which pixel centres i + ½ fall in a span is
//! ⌈lo − ½⌉ ..= ⌊hi − ½⌋, asked millions of times per image by the rasterizers.
//!
//! Without a libm call: the default x86-64 target has no rounding instruction, so `f64::floor`
//! is a function call per use; a truncating cast plus one comparison is the same value for every
//! finite input (tested against libm), saturates at the `i64` range and maps NaN to 0.

/// ⌊v⌋ as an integer (saturating; NaN → 0).
#[inline]
pub fn floor_i64(v: f64) -> i64 {
    let i = v as i64;
    if (i as f64) > v { i.saturating_sub(1) } else { i }
}

/// ⌈v⌉ as an integer (saturating; NaN → 0), like [`floor_i64`].
#[inline]
pub fn ceil_i64(v: f64) -> i64 {
    let i = v as i64;
    if (i as f64) < v { i.saturating_add(1) } else { i }
}

#[cfg(test)]
mod tests {
    use super::{ceil_i64, floor_i64};

    #[test]
    fn integer_floor_and_ceil_match_libm() {
        for v in [-2.5, -2.0, -1e-300, -0.0, 0.0, 0.4999, 0.5, 1.0, 7.25, 1e15 + 0.5, -1e15 - 0.5] {
            assert_eq!(floor_i64(v), v.floor() as i64, "floor {v}");
            assert_eq!(ceil_i64(v), v.ceil() as i64, "ceil {v}");
        }
        assert_eq!(floor_i64(f64::INFINITY), i64::MAX);
        assert_eq!(ceil_i64(f64::NEG_INFINITY), i64::MIN);
        assert_eq!(floor_i64(f64::NAN), 0);
    }
}
