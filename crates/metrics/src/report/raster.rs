//! The report pictures' pixels: the workspace's one canvas and font (`unseam-canvas`: exact,
//! non-antialiased triangle coverage so adjacent triangles of a heat map leave no hairline gaps;
//! the 3 × 5 digits face for legend labels), the PNG encoding of the report (fast settings:
//! these are previews, not print files) and the heat maps' colour map.

use image::ImageEncoder;
pub use unseam_canvas::Canvas;

/// Encode `canvas` as PNG with fdeflate's fast compression and adaptive row filters.
pub fn png(canvas: &Canvas) -> Vec<u8> {
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    let mut out = Vec::new();
    let enc = PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Adaptive);
    let (w, h) = (canvas.width, canvas.height);
    // Encoding an in-memory buffer of the right size into a Vec cannot fail.
    match enc.write_image(canvas.bytes(), w, h, image::ExtendedColorType::Rgba8) {
        Ok(()) => out,
        Err(_) => Vec::new(),
    }
}

/// Viridis-like colour for t ∈ [0, 1] (dark purple → yellow), perceptually ordered.
pub fn colormap(t: f64) -> [u8; 4] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 1.0 } * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    let c = |k: usize| (STOPS[i][k] + (STOPS[i + 1][k] - STOPS[i][k]) * f).round() as u8;
    [c(0), c(1), c(2), 255]
}
