//! Command-line tests: the run folder contract (`docs/output.md`) and a `check` that cannot be
//! fooled (issue 14). Every tampering of the issue → exit 1 naming what; malformed files → exit
//! 2 naming the file and the field; runs killed with SIGKILL at spread-out moments leave the old
//! run or the new one, never a mix, and `check` passes on whichever is there; two concurrent
//! runs into one folder: one wins, the other exits 2 naming the holder; a rerun with another
//! garment leaves none of the old files; refusals come before any work and leave the folder as
//! it was.

use crate::util::{data, stderr, stdout, temp_dir, unseam};
use serde_json::Value;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};
use unseam_io::Manifest;

/// Settings of the earlier run in the kill test: the defaults (60 mm tile, 10 mm allowance).
const OLD: &[&str] = &[];
/// Settings of the later run: another allowance, so every piece image and job.toml differ.
const NEW: &[&str] = &["--allowance-mm", "5"];

/// `unseam run` arguments of a small, fast run (GarmentCode `garment`, p6m, sixfold, 20 dpi)
/// with `settings` into `out`.
fn run_args(garment: &str, settings: &[&str], out: &Path) -> Vec<OsString> {
    let g = data(&format!("garmentcode/{garment}.json"));
    let mut a: Vec<OsString> = vec!["run".into(), g.into()];
    for s in ["--pattern", "builtin:p6m", "--dpi", "20", "-q"].iter().chain(settings) {
        a.push(s.into());
    }
    a.push("-o".into());
    a.push(out.into());
    a
}

fn run_into(garment: &str, settings: &[&str], out: &Path) -> Output {
    let o = unseam(run_args(garment, settings, out));
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    o
}

fn spawn_run(garment: &str, settings: &[&str], out: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_unseam"))
        .args(run_args(garment, settings, out))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start unseam: {e}"))
}

fn check(dir: &Path) -> Output {
    unseam(["check".as_ref(), dir.as_os_str()])
}

fn copy_dir(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to).unwrap_or_else(|e| panic!("{e}"));
    for e in std::fs::read_dir(from).unwrap_or_else(|e| panic!("{e}")) {
        let e = e.unwrap_or_else(|e| panic!("{e}"));
        let target = to.join(e.file_name());
        if e.path().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), &target).unwrap_or_else(|e| panic!("{e}"));
        }
    }
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap_or_default()).unwrap_or_default()
}

/// A copy of `good` whose parameterization.json is edited by `edit`, with the manifest rewritten
/// to match: only the integrity rules can catch it.
fn tampered(good: &Path, name: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let dir = good.with_file_name(format!("tampered-{name}"));
    copy_dir(good, &dir);
    let path = dir.join("parameterization.json");
    let mut v = read_json(&path);
    edit(&mut v);
    std::fs::write(&path, v.to_string()).unwrap_or_else(|e| panic!("{e}"));
    let m = Manifest::of_folder(&dir).unwrap_or_else(|e| panic!("{e}"));
    m.write(&dir).unwrap_or_else(|e| panic!("{e}"));
    dir
}

/// `check` exits `code` and prints (stdout or stderr) every one of `needles`.
fn assert_check(dir: &Path, code: i32, needles: &[&str]) {
    let o = check(dir);
    let said = format!("{}{}", stdout(&o), stderr(&o));
    assert_eq!(o.status.code(), Some(code), "{}: {said}", dir.display());
    for n in needles {
        assert!(said.contains(n), "{}: `{n}` not in\n{said}", dir.display());
    }
}

fn good_run(test: &str) -> PathBuf {
    let out = temp_dir(test).join("good");
    run_into("tshirt", OLD, &out);
    assert_check(&out, 0, &["ok: every seam within"]);
    out
}

#[test]
fn every_tampering_of_the_parameterization_fails_check_naming_it() {
    let good = good_run("tamper");
    let pieces = |v: &mut Value| v["pieces"].as_array_mut().map(std::mem::take).unwrap_or_default();
    let half = tampered(&good, "half", |v| {
        let p = &mut v["pieces"][0];
        for key in ["triangles", "uv"] {
            if let Some(a) = p[key].as_array_mut() {
                a.truncate(a.len() / 2);
            }
        }
    });
    let first = read_json(&good.join("parameterization.json"))["pieces"][0]["name"]
        .as_str()
        .unwrap_or_default()
        .to_string();
    assert_check(&half, 1, &[&format!("FAIL: piece '{first}': the mesh covers"), "mesh boundary"]);

    // A torso and a sleeve: different shapes.
    let swapped = tampered(&good, "swap", |v| {
        let mut ps = pieces(v);
        let i = ps.iter().position(|p| p["name"] == "left_ftorso").unwrap_or(0);
        let j = ps.iter().position(|p| p["name"] == "left_sleeve_f").unwrap_or(0);
        ps[i]["name"] = "left_sleeve_f".into();
        ps[j]["name"] = "left_ftorso".into();
        v["pieces"] = Value::Array(ps);
    });
    assert_check(
        &swapped,
        1,
        &[
            "FAIL: piece 'left_ftorso': the mesh boundary is",
            "FAIL: piece 'left_sleeve_f': the mesh boundary is",
        ],
    );

    let duplicated = tampered(&good, "dup", |v| {
        let mut ps = pieces(v);
        ps.push(ps[0].clone());
        v["pieces"] = Value::Array(ps);
    });
    assert_check(&duplicated, 1, &[&format!("FAIL: piece '{first}' appears 2 times")]);

    let flipped = tampered(&good, "flip", |v| {
        let p = &mut v["pieces"][0];
        for key in ["triangles", "uv"] {
            if let Some(c) = p[key][0].as_array_mut() {
                c.swap(1, 2);
            }
        }
    });
    // The parameterization's own constructor refuses a clockwise triangle on reading; check
    // reports that as tampering (exit 1), naming the piece and triangle.
    assert_check(
        &flipped,
        1,
        &["FAIL: ", &format!("piece '{first}': triangle 0 is clockwise in mm")],
    );

    let tiny = tampered(&good, "tile", |v| v["tile_mm"] = 1e-9.into());
    assert_check(&tiny, 1, &["FAIL: tile_mm 0.000000001: only", "not of one run"]);
}

#[test]
fn changed_missing_extra_and_unlisted_files_fail_check_naming_them() {
    let good = good_run("files");
    let copy = |name: &str| {
        let d = good.with_file_name(name);
        copy_dir(&good, &d);
        d
    };
    let png = read_json(&good.join("manifest.json"))["files"]
        .as_object()
        .and_then(|f| f.keys().find(|k| k.starts_with("pieces/")).cloned())
        .unwrap_or_default();
    let changed = copy("changed");
    let mut bytes = std::fs::read(changed.join(&png)).unwrap_or_default();
    let last = bytes.len() - 20;
    bytes[last] ^= 1;
    std::fs::write(changed.join(&png), bytes).unwrap_or_default();
    assert_check(&changed, 1, &[&format!("FAIL: {png}: changed since the run")]);

    let missing = copy("missing");
    std::fs::remove_file(missing.join("layout.pdf")).unwrap_or_default();
    assert_check(&missing, 1, &["FAIL: layout.pdf: listed in manifest.json but missing"]);

    let extra = copy("extra");
    std::fs::write(extra.join("pieces/stale.png"), b"old").unwrap_or_default();
    assert_check(&extra, 1, &["FAIL: pieces/stale.png: not in manifest.json"]);

    let unlisted = copy("no-manifest");
    std::fs::remove_file(unlisted.join("manifest.json")).unwrap_or_default();
    assert_check(&unlisted, 1, &["FAIL: manifest.json: missing"]);
}

#[test]
fn malformed_files_exit_2_naming_the_file_and_the_field() {
    let good = good_run("malformed");
    let with = |name: &str, file: &str, edit: &dyn Fn(String) -> String| {
        let d = good.with_file_name(name);
        copy_dir(&good, &d);
        let text = std::fs::read_to_string(d.join(file)).unwrap_or_default();
        std::fs::write(d.join(file), edit(text)).unwrap_or_default();
        d
    };
    // The first pattern point's first coordinate becomes NaN.
    let nan = with("nan", "parameterization.json", &|t| {
        let at = t.find("\"uv\":[[[").map_or(0, |i| i + 8);
        let end = at + t[at..].find(',').unwrap_or(0);
        format!("{}NaN{}", &t[..at], &t[end..])
    });
    assert_check(&nan, 2, &["parameterization.json: field `pieces[0].uv[0][0][0]`"]);
    let cut = with("cut", "parameterization.json", &|t| t[..t.len() / 2].to_string());
    assert_check(&cut, 2, &["parameterization.json: field `pieces["]);
    let manifest = with("bad-manifest", "manifest.json", &|t| t.replace("\"files\"", "\"filez\""));
    assert_check(&manifest, 2, &["manifest.json: field `files`"]);
    let sha =
        with("bad-sha", "manifest.json", &|t| t.replacen("\"sha256\": \"", "\"sha256\": \"x", 1));
    assert_check(&sha, 2, &["manifest.json: field `files.", ".sha256`: must be 64 hex digits"]);
}

/// The files of a run folder, as the manifest lists them, and its job.toml's bytes.
fn state(dir: &Path) -> (Vec<String>, Vec<u8>) {
    let files = Manifest::read(dir)
        .ok()
        .flatten()
        .map(|m| m.files().keys().cloned().collect())
        .unwrap_or_default();
    (files, std::fs::read(dir.join("job.toml")).unwrap_or_default())
}

#[test]
fn a_run_killed_at_any_moment_leaves_the_old_run_or_the_new_one() {
    let base = temp_dir("kill");
    let (old_dir, new_dir, out) = (base.join("old"), base.join("new"), base.join("out"));
    run_into("tshirt", OLD, &old_dir);
    let t0 = Instant::now();
    run_into("tshirt", NEW, &new_dir);
    let full = t0.elapsed();
    let (old, new) = (state(&old_dir), state(&new_dir));
    assert_ne!(old.1, new.1);
    copy_dir(&old_dir, &out);
    // 10 moments spread over a run's duration, jittered by a fixed-seed generator.
    let mut seed: u64 = 0x5eed;
    let mut outcomes = Vec::new();
    for i in 0..10 {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        let jitter = 0.8 + 0.4 * ((seed >> 33) as f64 / (1u64 << 31) as f64);
        let delay = full.mul_f64((i as f64 + 0.5) / 10.0 * jitter);
        let mut child = spawn_run("tshirt", NEW, &out);
        std::thread::sleep(delay);
        let _ = child.kill(); // SIGKILL
        let status = child.wait().unwrap_or_else(|e| panic!("{e}"));
        let now = state(&out);
        let which = if now == old {
            "old"
        } else if now == new {
            "new"
        } else {
            panic!("killed after {delay:?} ({status}): a mix of runs in {}", out.display())
        };
        assert_check(&out, 0, &["every file as the run wrote it"]);
        outcomes.push(which);
        if which == "new" {
            copy_dir(&old_dir, &out);
        }
    }
    assert!(outcomes.contains(&"old"), "{outcomes:?}");
    // What the killed runs left beside the folder (staging folders, a stale lock) goes with the
    // next run, which says it broke the lock.
    run_into("tshirt", NEW, &out);
    assert_eq!(state(&out), new);
    let names: Vec<String> = std::fs::read_dir(&base)
        .unwrap_or_else(|e| panic!("{e}"))
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.starts_with(".out."))
        .collect();
    assert!(names.is_empty(), "left beside the folder: {names:?}");
}

#[test]
fn of_two_concurrent_runs_into_one_folder_one_wins_and_the_other_exits_2() {
    let out = temp_dir("concurrent").join("out");
    let (a, b) = (spawn_run("tshirt", OLD, &out), spawn_run("pants", OLD, &out));
    let (pa, pb) = (a.id(), b.id());
    let (oa, ob) = (
        a.wait_with_output().unwrap_or_else(|e| panic!("{e}")),
        b.wait_with_output().unwrap_or_else(|e| panic!("{e}")),
    );
    let codes = (oa.status.code(), ob.status.code());
    let (loser, winner_pid) = match codes {
        (Some(0), Some(2)) => (&ob, pa),
        (Some(2), Some(0)) => (&oa, pb),
        _ => panic!("{codes:?}: {} / {}", stderr(&oa), stderr(&ob)),
    };
    let said = stderr(loser);
    assert!(
        said.contains(&format!("is being written by another unseam process (pid {winner_pid}")),
        "{said}"
    );
    assert_check(&out, 0, &["every file as the run wrote it"]);
}

#[test]
fn a_rerun_with_another_garment_leaves_none_of_the_old_files() {
    let out = temp_dir("rerun").join("out");
    run_into("tshirt", OLD, &out);
    let o = run_into("pants", OLD, &out);
    let files = state(&out).0;
    assert!(files.iter().all(|f| !f.contains("torso") && !f.contains("sleeve")), "{files:?}");
    assert!(files.iter().any(|f| f.starts_with("pieces/pant_")), "{files:?}");
    let mut on_disk = Manifest::of_folder(&out).unwrap_or_else(|e| panic!("{e}"));
    on_disk.insert(Path::new("manifest.json"), b"").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(on_disk.files().len(), files.len() + 1, "nothing but the manifest's files");
    assert!(stdout(&o).contains("wrote"), "{}", stdout(&o));
    assert_check(&out, 0, &["every file as the run wrote it"]);
}

#[test]
fn a_stale_lock_is_broken_with_a_message() {
    let base = temp_dir("stale-lock");
    let mut dead = Command::new("true").spawn().unwrap_or_else(|e| panic!("{e}"));
    let pid = dead.id();
    let _ = dead.wait();
    std::fs::write(base.join(".out.unseam-lock"), format!("pid {pid}\nstart 1\n"))
        .unwrap_or_else(|e| panic!("{e}"));
    let o = run_into("tshirt", OLD, &base.join("out"));
    assert!(stderr(&o).contains("removed the stale lock"), "{}", stderr(&o));
    assert!(stderr(&o).contains(&format!("of process {pid}")), "{}", stderr(&o));
    assert!(!base.join(".out.unseam-lock").exists());
}

#[test]
fn refusals_come_before_any_work_and_leave_the_folder_as_it_was() {
    let good = good_run("refusals");
    let before = state(&good);
    let started = Instant::now();
    let mut args = run_args("tshirt", OLD, &good);
    args[3] = good.join("preview.png").into(); // --pattern OUT/preview.png
    let o = unseam(args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("is inside the output folder"), "{}", stderr(&o));

    // A piece name of 5000 characters cannot be a file name.
    let tube = std::fs::read_to_string(crate::util::root().join("examples/tube.unseam.json"))
        .unwrap_or_default();
    let long = "f".repeat(5000);
    let garment = good.with_file_name("long-name.unseam.json");
    std::fs::write(&garment, tube.replace("\"front", &format!("\"{long}")))
        .unwrap_or_else(|e| panic!("{e}"));
    let o = unseam([
        "run".as_ref(),
        garment.as_os_str(),
        "--pattern".as_ref(),
        "builtin:p4".as_ref(),
        "-q".as_ref(),
        "-o".as_ref(),
        good.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("5000"), "{}", stderr(&o));

    // A folder of other files is never emptied.
    let foreign = good.with_file_name("letters");
    std::fs::create_dir_all(&foreign).unwrap_or_default();
    std::fs::write(foreign.join("keep.txt"), b"mine").unwrap_or_default();
    let o = unseam(run_args("tshirt", OLD, &foreign));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("not an unseam run"), "{}", stderr(&o));
    assert_eq!(std::fs::read(foreign.join("keep.txt")).unwrap_or_default(), b"mine");

    assert!(started.elapsed() < Duration::from_secs(20), "refusals take no work");
    assert_eq!(state(&good), before);
    assert_check(&good, 0, &["every file as the run wrote it"]);
}
