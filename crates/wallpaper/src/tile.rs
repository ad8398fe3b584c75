//! Tile images: one rectangular repeat cell of a print, loaded from PNG/JPEG, made from a
//! built-in motif, or given as pixels, with its mip chain for the sampler.
//!
//! Convention: the image covers the rectangle [0, repeat.x] × [0, repeat.y] of pattern space —
//! 1 × 1 for the square lattice, 1 × √3 for the hexagonal one (the rectangular repeat spanned by
//! (1, 0) and (0, √3)), 1 × h for rectangular and centred lattices — with the pattern origin (a
//! rotation centre of highest order) at the image's LOWER-LEFT corner and pattern y pointing up
//! the image. `tile_mm` elsewhere is the printed length of the first lattice vector, i.e. of the
//! image's width.

use crate::sampler::{self, MipChain};
use crate::{Group, GroupName, motif};
use std::path::Path;
use std::sync::Arc;
use unseam_geom::{Point, Vec2};

/// Largest accepted image side, in pixels.
pub const MAX_SIDE_PX: u32 = 16384;

/// Why a tile could not be made.
#[derive(Debug, thiserror::Error)]
pub enum TileError {
    /// The file could not be read or decoded.
    #[error("cannot read tile image {path}: {reason} (give a PNG or JPEG file)")]
    Read {
        /// The file.
        path: String,
        /// What went wrong.
        reason: String,
    },
    /// The image has the wrong proportions for the group's repeat rectangle.
    #[error(
        "tile image {path} is {width}×{height} px, but a {group} tile is one repeat rectangle of \
         1 × {ratio:.4} (width × height): expected a height of about {expected} px for its width"
    )]
    Aspect {
        /// The file.
        path: String,
        /// Image width.
        width: u32,
        /// Image height.
        height: u32,
        /// The group.
        group: GroupName,
        /// Height / width of the repeat rectangle.
        ratio: f64,
        /// Expected height in pixels.
        expected: u32,
    },
    /// Bad dimensions.
    #[error("tile {source_name}: {what}")]
    Size {
        /// Which tile.
        source_name: String,
        /// What is wrong.
        what: String,
    },
    /// The group's lattice has no rectangular repeat (oblique with irrational shear).
    #[error(
        "{group} with lattice e₂ = ({x}, {y}) has no rectangular repeat cell within 12 rows; use a rectangular or centred lattice"
    )]
    NoRepeat {
        /// The group.
        group: GroupName,
        /// e₂.x
        x: f64,
        /// e₂.y
        y: f64,
    },
    /// `builtin:NAME` with an unknown name.
    #[error(
        "unknown built-in tile '{name}'; use builtin:GROUP (one of {groups}) or one of: {named}"
    )]
    UnknownBuiltin {
        /// The name asked for.
        name: String,
        /// The group names.
        groups: String,
        /// The named motifs.
        named: String,
    },
    /// Encoding the PNG failed.
    #[error("cannot encode tile {source_name} as PNG: {reason}")]
    Encode {
        /// Which tile.
        source_name: String,
        /// What went wrong.
        reason: String,
    },
}

/// The named built-in motifs: name, group, seed.
pub const NAMED_MOTIFS: [(&str, GroupName, u64); 6] = [
    ("pinwheel", GroupName::P4, 7),
    ("tiles", GroupName::P4m, 3),
    ("weave", GroupName::P4g, 5),
    ("windmill", GroupName::P6, 2),
    ("snowflake", GroupName::P6m, 4),
    ("trefoil", GroupName::P3, 6),
];

/// `builtin:grid`: a bold p4m grid with a disc per cell (`grid_motif.rs`), where a break at a
/// seam shows at a glance.
pub const GRID_MOTIF: &str = "grid";

/// Default seed of `builtin:GROUP`.
pub const DEFAULT_SEED: u64 = 1;

/// Default width of built-in motifs, in pixels.
pub const DEFAULT_SIZE_PX: u32 = 512;

/// One rectangular repeat cell as an sRGB image, origin at the lower-left corner.
#[derive(Debug, Clone)]
pub struct Tile {
    /// Pixels, row-major from the top row, RGBA8 sRGB.
    pub rgba: Vec<[u8; 4]>,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Size of the repeat rectangle in pattern units (1 × 1 square, 1 × √3 hexagonal).
    pub repeat: Vec2,
    /// The group the tile was made for or loaded as (built-in motifs know theirs).
    pub group: Option<GroupName>,
    /// Where the tile came from (a path or `builtin:NAME`), for messages.
    pub source: String,
    mips: Arc<MipChain>,
}

impl Tile {
    /// A tile from sRGB8 RGBA pixels (row-major, top row first) covering `repeat`.
    pub fn from_rgba(
        rgba: Vec<[u8; 4]>,
        width: u32,
        height: u32,
        repeat: Vec2,
        group: Option<GroupName>,
        source: &str,
    ) -> Result<Tile, TileError> {
        let size_err = |what: String| TileError::Size { source_name: source.into(), what };
        if width == 0 || height == 0 || width > MAX_SIDE_PX || height > MAX_SIDE_PX {
            return Err(size_err(format!(
                "{width}×{height} px; each side must be 1 to {MAX_SIDE_PX} px"
            )));
        }
        if rgba.len() != width as usize * height as usize {
            return Err(size_err(format!("{} pixels for a {width}×{height} image", rgba.len())));
        }
        if !(repeat.x > 0.0 && repeat.y > 0.0 && repeat.x.is_finite() && repeat.y.is_finite()) {
            return Err(size_err(format!("repeat rectangle {repeat:?} must be positive")));
        }
        let mips = Arc::new(MipChain::new(&rgba, width as usize, height as usize, repeat));
        Ok(Tile { rgba, width, height, repeat, group, source: source.into(), mips })
    }

    /// Load a PNG or JPEG as a tile of `group`: the image must have the proportions of the
    /// group's repeat rectangle within 1 % (or 1 px). The file is read within the bounds of
    /// [`read_image_file`](crate::read_image_file) (regular file, size, pixels, palette).
    pub fn from_image_path(path: &Path, group: &Group) -> Result<Tile, TileError> {
        let shown = path.display().to_string();
        let (rgba, width, height) = crate::image_file::read_image_file(path)?;
        let repeat = group_repeat(group)?;
        let ratio = repeat.y / repeat.x;
        let expected = width as f64 * ratio;
        if (height as f64 - expected).abs() > (0.01 * expected).max(1.0) {
            return Err(TileError::Aspect {
                path: shown,
                width,
                height,
                group: group.name,
                ratio,
                expected: expected.round() as u32,
            });
        }
        Tile::from_rgba(rgba, width, height, repeat, Some(group.name), &shown)
    }

    /// A built-in tile: `p6m` or `builtin:p6m` (the default motif of a group, default lattice),
    /// or a named motif (`builtin:pinwheel`, see [`NAMED_MOTIFS`]).
    pub fn builtin(name: &str) -> Result<Tile, TileError> {
        let bare = name.trim().strip_prefix("builtin:").unwrap_or(name.trim());
        if bare.eq_ignore_ascii_case(GRID_MOTIF) {
            let rgba = crate::grid_motif::grid_rgba(DEFAULT_SIZE_PX);
            let square = Vec2::new(1.0, 1.0);
            let source = format!("builtin:{GRID_MOTIF}");
            return Tile::from_rgba(
                rgba,
                DEFAULT_SIZE_PX,
                DEFAULT_SIZE_PX,
                square,
                Some(GroupName::P4m),
                &source,
            );
        }
        let (group, seed) = if let Ok(g) = bare.parse::<GroupName>() {
            (g, DEFAULT_SEED)
        } else if let Some((_, g, s)) =
            NAMED_MOTIFS.iter().find(|(n, _, _)| n.eq_ignore_ascii_case(bare))
        {
            (*g, *s)
        } else {
            return Err(TileError::UnknownBuiltin {
                name: name.into(),
                groups: GroupName::ALL.map(|g| g.as_str()).join(", "),
                named: format!("{}, {GRID_MOTIF}", NAMED_MOTIFS.map(|(n, _, _)| n).join(", ")),
            });
        };
        let mut tile = Tile::from_motif(&Group::new(group), seed, DEFAULT_SIZE_PX)?;
        tile.source = format!("builtin:{bare}");
        Ok(tile)
    }

    /// A tile given on the command line: `builtin:NAME`, or an image path loaded as `group`.
    pub fn from_spec(spec: &str, group: &Group) -> Result<Tile, TileError> {
        if spec.trim().starts_with("builtin:") {
            Tile::builtin(spec)
        } else {
            Tile::from_image_path(Path::new(spec), group)
        }
    }

    /// A generated motif, exactly symmetric under `group` by construction, `size_px` wide.
    pub fn from_motif(group: &Group, seed: u64, size_px: u32) -> Result<Tile, TileError> {
        let repeat = group_repeat(group)?;
        let source = format!("builtin:{} (seed {seed})", group.name);
        if !(8..=MAX_SIDE_PX).contains(&size_px) {
            return Err(TileError::Size {
                source_name: source,
                what: format!("size {size_px} px; give 8 to {MAX_SIDE_PX}"),
            });
        }
        let height = ((size_px as f64) * repeat.y / repeat.x).round().max(1.0) as u32;
        if height > MAX_SIDE_PX {
            return Err(TileError::Size {
                source_name: source,
                what: format!("height {height} px exceeds {MAX_SIDE_PX}; give a smaller size"),
            });
        }
        let rgba = motif::render(group, seed, size_px, height, repeat);
        Tile::from_rgba(rgba, size_px, height, repeat, Some(group.name), &source)
    }

    /// Colour at pattern point `p`; `dp_dx`, `dp_dy` are the pattern-space steps of one output
    /// pixel (the footprint). Periodic, trilinear in linear light, returns sRGB8 RGBA.
    #[inline]
    pub fn sample(&self, p: Point, dp_dx: Vec2, dp_dy: Vec2) -> [u8; 4] {
        self.mips.sample(self.repeat, p, dp_dx, dp_dy)
    }

    /// As [`sample`](Self::sample) but linear-light premultiplied RGBA in [0, 1].
    #[inline]
    pub fn sample_linear(&self, p: Point, dp_dx: Vec2, dp_dy: Vec2) -> [f32; 4] {
        self.mips.sample_linear(self.repeat, p, dp_dx, dp_dy)
    }

    /// A run of samples sharing one footprint — a row of output pixels under one affine map:
    /// `out[i] = sample(p0 + i·step, dp_dx, dp_dy)` with the point computed per coordinate as
    /// `p0.x + step.x · i`, `p0.y + step.y · i` (bit-identical to calling [`sample`](Self::sample)
    /// at those points), but the mip level is chosen once for the whole run.
    pub fn sample_row(&self, p0: Point, step: Vec2, dp_dx: Vec2, dp_dy: Vec2, out: &mut [[u8; 4]]) {
        self.mips.sample_row(self.repeat, p0, step, dp_dx, dp_dy, out)
    }

    /// Size of one pixel in pattern units (x, y).
    pub fn pixel_size(&self) -> Vec2 {
        Vec2::new(self.repeat.x / self.width as f64, self.repeat.y / self.height as f64)
    }

    /// Level 0 blurred by a periodic Gaussian (for the symmetry check).
    pub(crate) fn blurred_level(&self, sigma_px: f64) -> crate::level::Level {
        sampler::gaussian_level(&self.mips.levels[0], sigma_px)
    }

    /// Number of mip levels.
    pub fn mip_levels(&self) -> usize {
        self.mips.levels.len()
    }

    /// Encode as PNG (RGBA8).
    pub fn encode_png(&self) -> Result<Vec<u8>, TileError> {
        encode_png(&self.rgba, self.width, self.height)
            .map_err(|reason| TileError::Encode { source_name: self.source.clone(), reason })
    }
}

/// Encode RGBA8 pixels (row-major, top row first) as a PNG.
pub fn encode_png(rgba: &[[u8; 4]], width: u32, height: u32) -> Result<Vec<u8>, String> {
    let flat: Vec<u8> = rgba.iter().flatten().copied().collect();
    let img = image::RgbaImage::from_raw(width, height, flat)
        .ok_or_else(|| format!("{} pixels do not fill {width}×{height}", rgba.len()))?;
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

fn group_repeat(group: &Group) -> Result<Vec2, TileError> {
    group.repeat().ok_or(TileError::NoRepeat {
        group: group.name,
        x: group.lattice[1].x,
        y: group.lattice[1].y,
    })
}
