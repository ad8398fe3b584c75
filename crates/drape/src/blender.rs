//! The Blender path (`unseam drape --blender`): a background-mode Python script that sews and
//! drapes the garment with Blender's cloth simulator and renders it, run when Blender is
//! installed.
//!
//! [`blender_script`] fills the template `assets/drape_blender.py` with the garment as a JSON
//! literal: every piece's 3D start positions, flat rest positions, triangles, UVs and print, the
//! seam vertex pairs (deduplicated, each once), the body proxy (the capsules of
//! [`Body::standard`], the figure the built-in solver uses) and the settings below. The script
//! builds ONE mesh object, adds each seam pair as a loose edge, turns on the cloth modifier's
//! sewing springs (Blender pulls loose edges to length zero), takes the flat pieces as the rest
//! shape (shape key `flat`), simulates [`FRAMES`] frames, saves `drape_blender.blend` and renders
//! `drape_blender.png` (Cycles, CPU) next to itself. [`run_blender`] writes the script as
//! `OUTDIR/drape_blender.py` and runs Blender if it finds it (`$BLENDER`, else `blender` on
//! `PATH`); otherwise it says how to get it. Settings are Blender's cloth names and units,
//! documented in `docs/drape-viewer.md`.
//!
//! Invariants: the script is a pure function of the garment (and of `outdir` only where a
//! texture path is absolute); the JSON literal contains no `'`, so it cannot end the raw
//! triple-quoted string it sits in; the script is written atomically; a garment whose lists
//! disagree (see [`crate::sewn`]) is refused before anything is written.

use crate::body::{Body, SKIN_MM};
use crate::sewn::SewnGarment;
use serde_json::{Value, json};
use std::collections::BTreeSet;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The script template; `__UNSEAM_DATA__` is replaced by the garment's JSON.
const TEMPLATE: &str = include_str!("../assets/drape_blender.py");
const PLACEHOLDER: &str = "__UNSEAM_DATA__";

/// File name of the script in the output directory.
pub const SCRIPT_NAME: &str = "drape_blender.py";
/// File name of the saved Blender scene.
pub const BLEND_NAME: &str = "drape_blender.blend";
/// File name of the render.
pub const RENDER_NAME: &str = "drape_blender.png";
/// File name of Blender's console output.
pub const LOG_NAME: &str = "drape_blender.log";
/// Frames simulated (24 fps: 5 s of settling).
pub const FRAMES: u32 = 120;

/// Blender cloth settings (ClothSettings / ClothCollisionSettings names; SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClothSettings {
    /// Solver steps per frame (Blender's Cotton preset has 5; sewing springs want more).
    pub quality: u32,
    /// Mass of each vertex, kg (Blender's "Vertex Mass").
    pub mass_kg: f64,
    /// Air resistance.
    pub air_damping: f64,
    /// Resistance to stretching.
    pub tension_stiffness: f64,
    /// Resistance to compression.
    pub compression_stiffness: f64,
    /// Resistance to shear.
    pub shear_stiffness: f64,
    /// Resistance to bending (low: jersey drapes).
    pub bending_stiffness: f64,
    /// Damping of stretching.
    pub tension_damping: f64,
    /// Damping of compression.
    pub compression_damping: f64,
    /// Damping of shear.
    pub shear_damping: f64,
    /// Damping of bending.
    pub bending_damping: f64,
    /// Largest force of one sewing spring (0 would be unbounded, which Blender warns is unstable
    /// while the seam sides are still far apart).
    pub sewing_force_max: f64,
    /// Shrinking factor of the rest lengths (0: the pieces keep their cut size).
    pub shrink_min: f64,
    /// Collision passes per step.
    pub collision_quality: u32,
    /// Distance kept from collision objects, m.
    pub collision_distance_m: f64,
    /// Distance kept between two parts of the cloth (self-collision), m.
    pub self_distance_m: f64,
}

/// The settings the script uses: Blender's Cotton preset (mass 0.3 kg, stiffness 15/15/15/0.5,
/// damping 5/5/5/0.5, air 1) with quality 10 and sewing force at most 10.
pub const CLOTH: ClothSettings = ClothSettings {
    quality: 10,
    mass_kg: 0.3,
    air_damping: 1.0,
    tension_stiffness: 15.0,
    compression_stiffness: 15.0,
    shear_stiffness: 15.0,
    bending_stiffness: 0.5,
    tension_damping: 5.0,
    compression_damping: 5.0,
    shear_damping: 5.0,
    bending_damping: 0.5,
    sewing_force_max: 10.0,
    shrink_min: 0.0,
    collision_quality: 4,
    collision_distance_m: SKIN_MM * 1e-3,
    self_distance_m: 0.003,
};

/// Friction of cloth on the body and floor (Blender's collision "Friction", 0–80; its default).
pub const CLOTH_FRICTION: f64 = 5.0;
/// Segments round each capsule of the body proxy mesh.
pub const BODY_SEGMENTS: u32 = 24;
/// Render size, pixels (portrait) and Cycles samples.
pub const RENDER_PX: [u32; 2] = [720, 960];
/// Cycles samples per pixel.
pub const RENDER_SAMPLES: u32 = 32;

/// What [`run_blender`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BlenderOutcome {
    /// Blender ran the script: `output` is the saved scene (`drape_blender.blend`); the render
    /// `drape_blender.png` and the console log `drape_blender.log` are beside it.
    Ran {
        /// The script, `OUTDIR/drape_blender.py`.
        script: PathBuf,
        /// `OUTDIR/drape_blender.blend`.
        output: PathBuf,
    },
    /// No Blender was found; the script was written for the user to run.
    NotInstalled {
        /// The script, `OUTDIR/drape_blender.py`.
        script: PathBuf,
        /// What to do (install Blender or set `$BLENDER`).
        message: String,
    },
}

/// Rounded to 1e-6 (µm for metres; the script needs no more and the file stays small).
fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// A texture path relative to the script's folder: absolute paths under `outdir` lose that prefix.
fn texture_path(texture: &str, outdir: &Path) -> String {
    let p = Path::new(texture);
    match p.strip_prefix(outdir) {
        Ok(rel) if p.is_absolute() => rel.to_string_lossy().replace('\\', "/"),
        _ => texture.to_string(),
    }
}

/// The seam pairs as `[piece_a, vertex_a, piece_b, vertex_b]`, each unordered pair once, in order.
fn seam_edges(garment: &SewnGarment) -> Vec<[u32; 4]> {
    let mut set = BTreeSet::new();
    for s in &garment.seams {
        if s.a != s.b {
            set.insert(if s.a < s.b { (s.a, s.b) } else { (s.b, s.a) });
        }
    }
    set.into_iter().map(|(a, b)| [a.0, a.1, b.0, b.1]).collect()
}

fn data(garment: &SewnGarment, outdir: &Path) -> Value {
    let pieces: Vec<Value> = garment
        .pieces
        .iter()
        .map(|p| {
            json!({
                "name": p.name,
                "texture": texture_path(&p.texture_png, outdir),
                "position": p.position.iter().map(|v| v.map(round6)).collect::<Vec<_>>(),
                "rest": p.rest.iter().map(|v| v.map(|c| (c * 1e3).round() / 1e3)).collect::<Vec<_>>(),
                "uv": p.uv.iter().map(|v| v.map(|c| round6(f64::from(c)))).collect::<Vec<_>>(),
                "triangles": p.triangles,
            })
        })
        .collect();
    let body = Body::standard();
    let capsules: Vec<Value> = body
        .capsules
        .iter()
        .map(|c| {
            json!({"name": c.name, "a": c.a.map(round6), "b": c.b.map(round6),
                "ra": round6(c.ra), "rb": round6(c.rb)})
        })
        .collect();
    let c = CLOTH;
    json!({
        "pieces": pieces,
        "seams": seam_edges(garment),
        "frames": FRAMES,
        "cloth": {
            "quality": c.quality, "mass_kg": c.mass_kg, "air_damping": c.air_damping,
            "tension_stiffness": c.tension_stiffness,
            "compression_stiffness": c.compression_stiffness,
            "shear_stiffness": c.shear_stiffness, "bending_stiffness": c.bending_stiffness,
            "tension_damping": c.tension_damping, "compression_damping": c.compression_damping,
            "shear_damping": c.shear_damping, "bending_damping": c.bending_damping,
            "sewing_force_max": c.sewing_force_max, "shrink_min": c.shrink_min,
            "collision_quality": c.collision_quality,
            "collision_distance_m": c.collision_distance_m, "self_distance_m": c.self_distance_m,
        },
        "body": {
            "capsules": capsules, "floor_y": body.floor_y, "floor_half_size_m": 2.0,
            "skin_m": SKIN_MM * 1e-3, "cloth_friction": CLOTH_FRICTION, "segments": BODY_SEGMENTS,
        },
        "render": {"width_px": RENDER_PX[0], "height_px": RENDER_PX[1], "samples": RENDER_SAMPLES},
    })
}

/// The bpy script for `garment`, to be saved in `outdir` (texture paths are relative to it).
pub fn blender_script(garment: &SewnGarment, outdir: &Path) -> String {
    // `'` only occurs inside JSON strings, where \u0027 means the same.
    let json = data(garment, outdir).to_string().replace('\'', "\\u0027");
    TEMPLATE.replacen(PLACEHOLDER, &json, 1)
}

/// Every piece's lists agree and every index exists (the [`crate::sewn`] invariants).
fn validate(garment: &SewnGarment) -> Result<(), String> {
    let n_pieces = garment.pieces.len();
    for p in &garment.pieces {
        let n = p.position.len();
        if p.rest.len() != n || p.uv.len() != n {
            return Err(format!(
                "piece {}: {} positions, {} rest positions and {} uvs must be as many",
                p.name,
                n,
                p.rest.len(),
                p.uv.len()
            ));
        }
        if let Some(t) = p.triangles.iter().find(|t| t.iter().any(|&i| i as usize >= n)) {
            return Err(format!("piece {}: triangle {t:?} names a vertex past {n}", p.name));
        }
    }
    for s in &garment.seams {
        for (piece, vertex) in [s.a, s.b] {
            let ok = garment
                .pieces
                .get(piece as usize)
                .is_some_and(|p| (vertex as usize) < p.position.len());
            if !ok {
                return Err(format!(
                    "seam pair {:?}–{:?} names vertex {vertex} of piece {piece}, which does not \
                     exist ({n_pieces} pieces)",
                    s.a, s.b
                ));
            }
        }
    }
    Ok(())
}

/// The workspace's one atomic write ([`unseam_io::write_atomic`]), its error as this module's
/// text.
fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    unseam_io::write_atomic(path, bytes).map_err(|e| e.to_string())
}

fn is_executable(path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        path.metadata().is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
    }
    #[cfg(not(unix))]
    {
        path.is_file()
    }
}

/// Blender's executable: `$BLENDER` if set, else `blender` on `PATH`. Err: why none was found.
fn find_blender(
    blender_env: Option<OsString>,
    path_env: Option<OsString>,
) -> Result<PathBuf, String> {
    if let Some(b) = blender_env.filter(|b| !b.is_empty()) {
        let p = PathBuf::from(&b);
        return if is_executable(&p) {
            Ok(p)
        } else {
            Err(format!("$BLENDER is {}, which is not an executable file", p.display()))
        };
    }
    let path = path_env.unwrap_or_default();
    std::env::split_paths(&path)
        .map(|dir| dir.join("blender"))
        .find(|p| is_executable(p))
        .ok_or_else(|| "no `blender` on PATH and $BLENDER is not set".to_string())
}

/// The last `n` lines of `text`.
fn tail(text: &str, n: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

/// Write `OUTDIR/drape_blender.py` and run it in Blender (`$BLENDER`, else `blender` on `PATH`)
/// in background mode; without Blender, say how to get it. Err: the garment is inconsistent, a
/// file cannot be written, or Blender failed (with the end of its output; the whole output is in
/// `OUTDIR/drape_blender.log`).
pub fn run_blender(garment: &SewnGarment, outdir: &Path) -> Result<BlenderOutcome, String> {
    run_with(garment, outdir, std::env::var_os("BLENDER"), std::env::var_os("PATH"))
}

fn run_with(
    garment: &SewnGarment,
    outdir: &Path,
    blender_env: Option<OsString>,
    path_env: Option<OsString>,
) -> Result<BlenderOutcome, String> {
    validate(garment)?;
    let script = outdir.join(SCRIPT_NAME);
    write_atomic(&script, blender_script(garment, outdir).as_bytes())?;
    let exe = match find_blender(blender_env, path_env) {
        Ok(exe) => exe,
        Err(why) => {
            let message = format!(
                "Blender not run: {why}. Wrote {}; to simulate and render it, install Blender 3.0 \
                 or newer (blender.org, or e.g. `apt-get install blender`) and run `blender -b \
                 --factory-startup --python-exit-code 1 --python {SCRIPT_NAME}` in {}, or set \
                 BLENDER=/path/to/blender and run `unseam drape --blender` again",
                script.display(),
                outdir.display()
            );
            return Ok(BlenderOutcome::NotInstalled { script, message });
        }
    };
    let out = Command::new(&exe)
        .args(["-b", "--factory-startup", "--python-exit-code", "1", "--python", SCRIPT_NAME])
        .current_dir(outdir)
        .output()
        .map_err(|e| format!("cannot start Blender ({}): {e}", exe.display()))?;
    let log_text = format!(
        "{}\n--- stderr ---\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let log = outdir.join(LOG_NAME);
    write_atomic(&log, log_text.as_bytes())?;
    let blend = outdir.join(BLEND_NAME);
    if !out.status.success() {
        return Err(format!(
            "Blender ({}) failed ({}) running {}; its output is in {}. Last lines:\n{}",
            exe.display(),
            out.status,
            script.display(),
            log.display(),
            tail(&log_text, 15)
        ));
    }
    if !blend.is_file() {
        return Err(format!(
            "Blender ({}) exited successfully but wrote no {}; its output is in {}",
            exe.display(),
            blend.display(),
            log.display()
        ));
    }
    Ok(BlenderOutcome::Ran { script, output: blend })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sewn::{SeamPair, SewnPiece};

    fn in_ci() -> bool {
        std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "0" && v != "false")
    }

    /// A fresh, empty scratch folder for one test.
    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("unseam-blender-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch dir");
        dir
    }

    /// A 100 mm square as two triangles, `x0` m along x, 1 m up, facing +z.
    fn square(name: &str, x0: f64) -> SewnPiece {
        let rest = vec![[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]];
        SewnPiece {
            name: name.into(),
            texture_png: format!("pieces/{name}.png"),
            position: rest.iter().map(|[x, y]| [x0 + x * 1e-3, 1.0 + y * 1e-3, 0.1]).collect(),
            uv: vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
            rest,
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        }
    }

    /// Two squares sewn along the right edge of `left` and the left edge of `right` (each pair
    /// listed twice, once reversed, as seams from both sides would be).
    fn two_squares() -> SewnGarment {
        let pairs = [((0, 1), (1, 0)), ((0, 2), (1, 3))];
        let mut seams = Vec::new();
        for (a, b) in pairs {
            seams.push(SeamPair { a, b });
            seams.push(SeamPair { a: b, b: a });
        }
        SewnGarment { pieces: vec![square("left", 0.0), square("right's", 0.15)], seams }
    }

    /// The tshirt sewn at its GarmentCode placement, meshed at 20 mm.
    fn tshirt() -> SewnGarment {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/garmentcode/tshirt.json");
        let g = unseam_garment::load_garment(&path).expect("tshirt").garment;
        let opts = unseam_mesh::MeshOptions { spacing_mm: 20.0, ..Default::default() };
        let mesh = unseam_mesh::mesh_garment(&g, &opts).expect("mesh");
        let seams = crate::assembly::seam_pairs(&g, &mesh.pieces).expect("seam pairs");
        let rest: Vec<Vec<[f64; 2]>> =
            mesh.pieces.iter().map(|m| m.vertices.iter().map(|p| [p.x, p.y]).collect()).collect();
        let (start, _) = crate::placement::start_positions(&g, &rest);
        let pieces = g
            .pieces
            .iter()
            .zip(&mesh.pieces)
            .enumerate()
            .map(|(i, (p, m))| SewnPiece {
                name: p.name.clone(),
                texture_png: format!("pieces/{}.png", p.name),
                rest: rest[i].clone(),
                position: start[i].iter().map(|q| q.map(|c| c * 1e-3)).collect(),
                uv: vec![[0.5, 0.5]; m.vertices.len()],
                triangles: m.triangles.clone(),
            })
            .collect();
        SewnGarment { pieces, seams }
    }

    /// `python3 script --check`'s JSON, or None when python3 is missing outside CI.
    fn check_counts(script: &Path) -> Option<Value> {
        let out = match Command::new("python3").arg(script).arg("--check").output() {
            Ok(out) => out,
            Err(e) => {
                assert!(!in_ci(), "python3 is needed to check the Blender script: {e}");
                eprintln!("skipping the script check: no python3 ({e})");
                return None;
            }
        };
        assert!(out.status.success(), "--check failed: {}", String::from_utf8_lossy(&out.stderr));
        Some(serde_json::from_slice(&out.stdout).expect("--check prints JSON"))
    }

    fn py_compiles(script: &Path) {
        match Command::new("python3").args(["-m", "py_compile"]).arg(script).output() {
            Ok(out) => assert!(
                out.status.success(),
                "not valid Python: {}",
                String::from_utf8_lossy(&out.stderr)
            ),
            Err(e) => {
                assert!(!in_ci(), "python3 is needed to compile the Blender script: {e}");
                eprintln!("skipping py_compile: no python3 ({e})");
            }
        }
    }

    /// Stand-ins for Blender's `bpy`, `bmesh` and `mathutils` that record what the script asks
    /// for, and a harness that runs the script with them and prints the record as JSON. They
    /// catch mistakes in the script's own Python (names, arguments, flow), not in Blender's API.
    const FAKE_BPY: &str = r#"
import json, os
from types import SimpleNamespace
from unittest.mock import MagicMock
import mathutils
LOG = {"meshes": {}, "uv_values": 0, "objects": [], "frames": 0, "saved": None}
OBJECTS = {}
def _mesh(name):
    m = MagicMock()
    def from_pydata(v, e, f):
        LOG["meshes"][name] = [len(v), len(e), len(f)]
    m.from_pydata.side_effect = from_pydata
    def uv_set(attr, values):
        LOG["uv_values"] += len(values)
    m.uv_layers.new.return_value.data.foreach_set.side_effect = uv_set
    return m
def _object(name, data):
    o = MagicMock()
    o.bound_box = [(x, y, z) for x in (0.0, 0.5) for y in (0.0, 0.3) for z in (0.9, 1.4)]
    o.matrix_world = mathutils.Matrix()
    keys = []
    def shape_key_add(name, from_mix):
        keys.append(SimpleNamespace(name=name, data=MagicMock(), value=1.0))
        return keys[-1]
    o.shape_key_add.side_effect = shape_key_add
    LOG["objects"].append(name)
    OBJECTS[name] = o
    return o
data = MagicMock()
data.meshes.new.side_effect = _mesh
data.meshes.new_from_object.side_effect = lambda ob: _mesh("settled")
data.objects.new.side_effect = _object
data.cameras.new.return_value = SimpleNamespace(sensor_width=36.0, lens=50.0)
context = MagicMock()
def _frame_set(f):
    LOG["frames"] += 1
context.scene.frame_set.side_effect = _frame_set
ops = MagicMock()
def _save(filepath, check_existing):
    open(filepath, "w").write("blend")
    LOG["saved"] = os.path.basename(filepath)
ops.wm.save_as_mainfile.side_effect = _save
def _render(write_still):
    open(context.scene.render.filepath, "w").write("png")
ops.render.render.side_effect = _render
"#;

    const FAKE_BMESH: &str = r#"
CALLS = {"cone": 0, "sphere": 0}
class _BM:
    def to_mesh(self, mesh): pass
    def free(self): pass
def new(): return _BM()
class ops:
    @staticmethod
    def create_cone(bm, **kw):
        assert set(kw) <= {"cap_ends", "cap_tris", "segments", "radius1", "radius2", "depth",
                           "matrix", "calc_uvs"}, kw
        assert kw["radius1"] > 0 and kw["radius2"] > 0 and kw["depth"] > 0, kw
        CALLS["cone"] += 1
    @staticmethod
    def create_uvsphere(bm, **kw):
        assert set(kw) <= {"u_segments", "v_segments", "radius", "matrix", "calc_uvs"}, kw
        assert kw["radius"] > 0, kw
        CALLS["sphere"] += 1
"#;

    const FAKE_MATHUTILS: &str = r#"
import math
class Vector(tuple):
    def __new__(cls, v): return tuple.__new__(cls, tuple(float(x) for x in v))
    def __add__(a, b): return Vector(x + y for x, y in zip(a, b))
    def __sub__(a, b): return Vector(x - y for x, y in zip(a, b))
    def __mul__(a, k): return Vector(x * k for x in a)
    __rmul__ = __mul__
    def __truediv__(a, k): return Vector(x / k for x in a)
    def __neg__(a): return Vector(-x for x in a)
    length = property(lambda a: math.sqrt(sum(x * x for x in a)))
    x = property(lambda a: a[0])
    y = property(lambda a: a[1])
    z = property(lambda a: a[2])
    def normalized(a): return a / a.length
    def rotation_difference(a, b): return _Rotation()
    def to_track_quat(a, track, up): return _Rotation()
class _Rotation:
    def to_matrix(self): return Matrix()
    def to_euler(self): return (0.0, 0.0, 0.0)
class Matrix:
    def to_4x4(self): return Matrix()
    def __matmul__(self, o): return o if isinstance(o, Vector) else Matrix()
    @staticmethod
    def Translation(v): return Matrix()
"#;

    const FAKE_RUN: &str = r#"
import json, os, runpy, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
script = sys.argv[1]
sys.argv = [script]
import bpy, bmesh
runpy.run_path(script, run_name="__main__")
g = bpy.OBJECTS["garment"]
cloth = g.modifiers.new.return_value
s, cs = cloth.settings, cloth.collision_settings
print(json.dumps({
    "log": bpy.LOG, "bmesh": bmesh.CALLS,
    "cloth_modifier": list(g.modifiers.new.call_args.args),
    "body_modifier": list(bpy.OBJECTS["body_proxy"].modifiers.new.call_args.args),
    "use_sewing_springs": s.use_sewing_springs, "sewing_force_max": s.sewing_force_max,
    "quality": s.quality, "mass": s.mass, "shrink_min": s.shrink_min,
    "bending_stiffness": s.bending_stiffness, "rest_shape_key": s.rest_shape_key.name,
    "use_self_collision": cs.use_self_collision, "distance_min": cs.distance_min,
    "frame_end": cloth.point_cache.frame_end, "garment_hidden": g.hide_render,
    "files": sorted(os.listdir(os.path.dirname(os.path.abspath(script)))),
}))
"#;

    #[test]
    fn script_runs_end_to_end_against_a_fake_bpy() {
        let dir = scratch("fake-bpy");
        let fake = dir.join("fake");
        std::fs::create_dir_all(&fake).expect("fake dir");
        for (name, text) in [
            ("bpy.py", FAKE_BPY),
            ("bmesh.py", FAKE_BMESH),
            ("mathutils.py", FAKE_MATHUTILS),
            ("run.py", FAKE_RUN),
        ] {
            std::fs::write(fake.join(name), text).expect("fake module");
        }
        let g = tshirt();
        let script = dir.join(SCRIPT_NAME);
        std::fs::write(&script, blender_script(&g, &dir)).expect("write");
        let out = match Command::new("python3").arg(fake.join("run.py")).arg(&script).output() {
            Ok(out) => out,
            Err(e) => {
                assert!(!in_ci(), "python3 is needed to run the Blender script: {e}");
                eprintln!("skipping the fake-bpy run: no python3 ({e})");
                return;
            }
        };
        assert!(out.status.success(), "script failed: {}", String::from_utf8_lossy(&out.stderr));
        let stdout = String::from_utf8_lossy(&out.stdout);
        let last = stdout.lines().last().unwrap_or_default();
        let r: Value = serde_json::from_str(last).expect("harness JSON");
        let vertices: usize = g.pieces.iter().map(|p| p.position.len()).sum();
        let faces: usize = g.pieces.iter().map(|p| p.triangles.len()).sum();
        // One garment mesh: every vertex, one loose edge per unique seam pair, every triangle,
        // a (u, v) per triangle corner.
        assert_eq!(r["log"]["meshes"]["garment"], json!([vertices, seam_edges(&g).len(), faces]));
        assert_eq!(r["log"]["uv_values"], 2 * 3 * faces);
        let objects = r["log"]["objects"].as_array().cloned().unwrap_or_default();
        for name in ["garment", "body_proxy", "floor", "garment_draped", "camera", "sun"] {
            assert!(objects.iter().any(|o| o == name), "no object {name}: {objects:?}");
        }
        assert_eq!(r["log"]["frames"], FRAMES);
        assert_eq!(r["frame_end"], FRAMES);
        // Body proxy: a cone per capsule with length, spheres at its ends; one for a point capsule.
        let body = Body::standard();
        let cones = body.capsules.iter().filter(|c| c.a != c.b).count();
        assert_eq!(r["bmesh"]["cone"], cones);
        assert_eq!(r["bmesh"]["sphere"], 2 * cones + (body.capsules.len() - cones));
        assert_eq!(r["cloth_modifier"], json!(["Cloth", "CLOTH"]));
        assert_eq!(r["body_modifier"], json!(["Collision", "COLLISION"]));
        assert_eq!(r["use_sewing_springs"], true);
        assert_eq!(r["sewing_force_max"], CLOTH.sewing_force_max);
        assert_eq!(r["quality"], CLOTH.quality);
        assert_eq!(r["mass"], CLOTH.mass_kg);
        assert_eq!(r["shrink_min"], CLOTH.shrink_min);
        assert_eq!(r["bending_stiffness"], CLOTH.bending_stiffness);
        assert_eq!(r["rest_shape_key"], "flat");
        assert_eq!(r["use_self_collision"], true);
        assert_eq!(r["distance_min"], CLOTH.collision_distance_m);
        assert_eq!(r["garment_hidden"], true, "the simulated object is hidden, the frozen shown");
        assert_eq!(r["log"]["saved"], BLEND_NAME);
        let files = r["files"].as_array().cloned().unwrap_or_default();
        assert!(files.iter().any(|f| f == RENDER_NAME), "render renamed into place: {files:?}");
        assert!(
            !files.iter().any(|f| f.as_str().is_some_and(|f| f.contains(".tmp-"))),
            "{files:?}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn script_builds_one_mesh_with_every_vertex_and_each_seam_once() {
        let dir = scratch("squares");
        let g = two_squares();
        let script = dir.join(SCRIPT_NAME);
        std::fs::write(&script, blender_script(&g, &dir)).expect("write");
        py_compiles(&script);
        if let Some(c) = check_counts(&script) {
            assert_eq!(c["vertices"], 8);
            assert_eq!(c["rest_vertices"], 8);
            assert_eq!(c["faces"], 4);
            assert_eq!(c["uv_loops"], 12);
            assert_eq!(c["seam_edges"], 2, "each of the 2 pairs once, listed 4 times");
            assert_eq!(c["materials"], 2);
            assert_eq!(c["frames"], FRAMES);
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn tshirt_script_holds_the_whole_garment() {
        let dir = scratch("tshirt");
        let g = tshirt();
        let text = blender_script(&g, &dir);
        assert_eq!(text, blender_script(&g, &dir), "deterministic");
        let script = dir.join(SCRIPT_NAME);
        std::fs::write(&script, &text).expect("write");
        py_compiles(&script);
        let vertices: usize = g.pieces.iter().map(|p| p.position.len()).sum();
        let faces: usize = g.pieces.iter().map(|p| p.triangles.len()).sum();
        let unique = seam_edges(&g).len();
        assert!(unique > 100, "the tshirt's seams join many vertex pairs: {unique}");
        if let Some(c) = check_counts(&script) {
            assert_eq!(c["vertices"], vertices);
            assert_eq!(c["faces"], faces);
            assert_eq!(c["uv_loops"], 3 * faces);
            assert_eq!(c["seam_edges"], unique);
            assert_eq!(c["materials"], g.pieces.len());
        }
        // The embedded data: the body proxy and the settings the docs name.
        let start = text.find("r'''").expect("data literal") + 4;
        let end = text[start..].find("'''").expect("literal closed") + start;
        let data: Value = serde_json::from_str(&text[start..end]).expect("JSON");
        assert_eq!(
            data["body"]["capsules"].as_array().map(Vec::len),
            Some(Body::standard().capsules.len())
        );
        assert_eq!(data["cloth"]["sewing_force_max"], CLOTH.sewing_force_max);
        assert_eq!(data["cloth"]["quality"], CLOTH.quality);
        assert_eq!(data["pieces"][0]["texture"], format!("pieces/{}.png", g.pieces[0].name));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn quotes_in_names_cannot_break_the_literal() {
        let dir = Path::new("/out");
        let text = blender_script(&two_squares(), dir);
        let start = text.find("r'''").expect("literal") + 4;
        let end = text[start..].find("'''").expect("closed") + start;
        let data: Value = serde_json::from_str(&text[start..end]).expect("JSON");
        assert_eq!(data["pieces"][1]["name"], "right's");
        assert!(!text.contains(PLACEHOLDER));
    }

    #[test]
    fn absolute_texture_paths_become_relative_to_the_script() {
        let out = Path::new("/runs/a");
        assert_eq!(texture_path("/runs/a/pieces/front.png", out), "pieces/front.png");
        assert_eq!(texture_path("pieces/front.png", out), "pieces/front.png");
        assert_eq!(texture_path("/elsewhere/front.png", out), "/elsewhere/front.png");
    }

    #[test]
    fn without_blender_the_script_is_written_and_the_message_says_what_to_do() {
        let dir = scratch("none");
        let g = two_squares();
        let outcome = run_with(&g, &dir, None, Some(OsString::new())).expect("runs");
        let BlenderOutcome::NotInstalled { script, message } = outcome else {
            panic!("expected NotInstalled, got {outcome:?}");
        };
        assert_eq!(script, dir.join(SCRIPT_NAME));
        assert_eq!(std::fs::read_to_string(&script).expect("script"), blender_script(&g, &dir));
        assert!(message.contains("no `blender` on PATH"), "{message}");
        assert!(message.contains("BLENDER=") && message.contains("install Blender"), "{message}");
        // A $BLENDER that is not a program is named.
        let outcome = run_with(&g, &dir, Some("/nonexistent/blender".into()), None).expect("runs");
        let BlenderOutcome::NotInstalled { message, .. } = outcome else { panic!("{outcome:?}") };
        assert!(message.contains("/nonexistent/blender"), "{message}");
        let leftovers: Vec<_> = std::fs::read_dir(&dir)
            .expect("dir")
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
            .collect();
        assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[cfg(unix)]
    fn fake_blender(dir: &Path, body: &str) -> PathBuf {
        use std::os::unix::fs::PermissionsExt;
        let exe = dir.join("bin").join("blender");
        std::fs::create_dir_all(exe.parent().expect("bin")).expect("bin dir");
        std::fs::write(&exe, format!("#!/bin/sh\n{body}\n")).expect("fake blender");
        std::fs::set_permissions(&exe, std::fs::Permissions::from_mode(0o755)).expect("chmod");
        exe
    }

    #[cfg(unix)]
    #[test]
    fn blender_on_path_runs_the_script_in_background_mode() {
        let dir = scratch("fake");
        let exe = fake_blender(
            &dir,
            "[ \"$*\" = \"-b --factory-startup --python-exit-code 1 --python drape_blender.py\" ] \
             || { echo \"bad args: $*\" >&2; exit 3; }\n\
             [ -f drape_blender.py ] || exit 4\n\
             echo blend > drape_blender.blend; echo png > drape_blender.png; echo simulated",
        );
        let path = exe.parent().map(|p| p.as_os_str().to_owned());
        let outcome = run_with(&two_squares(), &dir, None, path).expect("fake Blender succeeds");
        assert_eq!(
            outcome,
            BlenderOutcome::Ran { script: dir.join(SCRIPT_NAME), output: dir.join(BLEND_NAME) }
        );
        let log = std::fs::read_to_string(dir.join(LOG_NAME)).expect("log");
        assert!(log.contains("simulated"), "{log}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[cfg(unix)]
    #[test]
    fn a_failing_blender_is_an_error_with_its_output() {
        let dir = scratch("failing");
        let exe = fake_blender(&dir, "echo 'Traceback: no bpy here' >&2; exit 1");
        let err = run_with(&two_squares(), &dir, Some(exe.into_os_string()), None)
            .expect_err("Blender failed");
        assert!(err.contains("failed") && err.contains("Traceback: no bpy here"), "{err}");
        assert!(err.contains(LOG_NAME), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_inconsistent_garment_is_refused_before_writing() {
        let dir = scratch("bad");
        let mut g = two_squares();
        g.seams.push(SeamPair { a: (0, 0), b: (1, 99) });
        let err = run_with(&g, &dir, None, None).expect_err("bad seam");
        assert!(err.contains("vertex 99 of piece 1"), "{err}");
        let mut g = two_squares();
        g.pieces[1].uv.pop();
        let err = run_with(&g, &dir, None, None).expect_err("short uv");
        assert!(err.contains("piece right's"), "{err}");
        assert!(!dir.join(SCRIPT_NAME).exists());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
