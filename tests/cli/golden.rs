//! Byte-identical outputs (issue 13): the demo and every shared GarmentCode garment × every
//! method at one tile size, hashed (SHA-256 of `parameterization.json` and every piece PNG) and
//! compared with `tests/data/golden/hashes.txt`.
//!
//! A refactor must leave every hash as it is. A change that is meant to change the print (a new
//! method stage, a fixed bug) updates the file on purpose: run
//! `UNSEAM_BLESS=1 cargo test --release --test cli golden` and commit the new hashes with the
//! reason in the commit message. The same runs also prove determinism: the file is written by
//! one run and checked by the next.

use crate::util::{GARMENTS, data, root, stderr, temp_dir, unseam};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::Path;

/// (method, pattern, group) — each method on the group family it serves; `naive` as the baseline.
const METHODS: [(&str, &str, &str); 5] = [
    ("naive", "builtin:p4g", "p4g"),
    ("sixfold", "builtin:p6m", "p6m"),
    ("shape", "builtin:p4g", "p4g"),
    ("crossfield", "builtin:p4g", "p4g"),
    ("field", "builtin:p4g", "p4g"),
];

fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// `name → hash` of the run folder's parameterization and piece images, keys prefixed by `case`.
fn hash_run(case: &str, dir: &Path, out: &mut BTreeMap<String, String>) {
    let mut files = vec![dir.join("parameterization.json")];
    let mut pieces: Vec<_> = std::fs::read_dir(dir.join("pieces"))
        .unwrap_or_else(|e| panic!("{case}: no pieces folder in {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "png"))
        .collect();
    pieces.sort();
    files.extend(pieces);
    for f in files {
        let bytes = std::fs::read(&f).unwrap_or_else(|e| panic!("{case}: {}: {e}", f.display()));
        let rel = f.strip_prefix(dir).unwrap_or(&f).to_string_lossy().replace('\\', "/");
        out.insert(format!("{case} {rel}"), sha256_hex(&bytes));
    }
}

fn run_case(garment: &str, method: &str, pattern: &str, group: &str) -> BTreeMap<String, String> {
    let case = format!("{garment}/{method}");
    let dir = temp_dir(&format!("golden-{garment}-{method}"));
    let g = data(&format!("garmentcode/{garment}.json"));
    let o = unseam([
        "run".as_ref(),
        g.as_os_str(),
        "--pattern".as_ref(),
        pattern.as_ref(),
        "--group".as_ref(),
        group.as_ref(),
        "--method".as_ref(),
        method.as_ref(),
        "--tile-mm".as_ref(),
        "60".as_ref(),
        "--dpi".as_ref(),
        "20".as_ref(),
        // The circle skirt's panels are 1416 mm wide with allowance.
        "--fabric-width-mm".as_ref(),
        "2000".as_ref(),
        "-q".as_ref(),
        "-o".as_ref(),
        dir.as_os_str(),
    ]);
    assert!(o.status.code() == Some(0), "{case}: run failed: {}", stderr(&o));
    let mut hashes = BTreeMap::new();
    hash_run(&case, &dir, &mut hashes);
    let _ = std::fs::remove_dir_all(&dir);
    hashes
}

fn run_demo() -> BTreeMap<String, String> {
    let dir = temp_dir("golden-demo");
    let o = unseam(["demo".as_ref(), "-q".as_ref(), "-o".as_ref(), dir.as_os_str()]);
    assert!(o.status.success(), "demo failed: {}", stderr(&o));
    let mut hashes = BTreeMap::new();
    hash_run("demo", &dir, &mut hashes);
    let _ = std::fs::remove_dir_all(&dir);
    hashes
}

#[test]
fn outputs_are_byte_identical_to_the_golden_hashes() {
    let cases: Vec<(&str, (&str, &str, &str))> =
        GARMENTS.iter().flat_map(|g| METHODS.iter().map(move |m| (*g, *m))).collect();
    // Two worker threads: the CI machine has two cores and each run is single-piece-parallel.
    let chunks: Vec<Vec<_>> = cases.chunks(cases.len().div_ceil(2)).map(|c| c.to_vec()).collect();
    let mut got: BTreeMap<String, String> = std::thread::scope(|s| {
        let workers: Vec<_> = chunks
            .into_iter()
            .map(|chunk| {
                s.spawn(move || {
                    let mut h = BTreeMap::new();
                    for (g, (m, p, grp)) in chunk {
                        h.extend(run_case(g, m, p, grp));
                    }
                    h
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    });
    got.extend(run_demo());
    let text: String = got.iter().map(|(k, v)| format!("{k} {v}\n")).collect();
    let golden = root().join("tests/data/golden/hashes.txt");
    if std::env::var_os("UNSEAM_BLESS").is_some() {
        std::fs::write(&golden, &text)
            .unwrap_or_else(|e| panic!("cannot write {}: {e}", golden.display()));
        return;
    }
    let want = std::fs::read_to_string(&golden)
        .unwrap_or_else(|e| panic!("{}: {e} (bless with UNSEAM_BLESS=1)", golden.display()));
    let want: BTreeMap<String, String> = want
        .lines()
        .filter_map(|l| l.rsplit_once(' ').map(|(k, v)| (k.to_string(), v.to_string())))
        .collect();
    let differ: Vec<&String> = want.keys().filter(|k| got.get(*k) != want.get(*k)).collect();
    let extra: Vec<&String> = got.keys().filter(|k| !want.contains_key(*k)).collect();
    assert!(
        differ.is_empty() && extra.is_empty(),
        "outputs changed ({} differ, {} new) — first: {:?} {:?}; if the change is meant, \
         bless with UNSEAM_BLESS=1 and say why in the commit",
        differ.len(),
        extra.len(),
        differ.iter().take(8).collect::<Vec<_>>(),
        extra.iter().take(8).collect::<Vec<_>>()
    );
}
