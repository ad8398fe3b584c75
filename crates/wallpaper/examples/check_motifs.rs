//! Print the symmetry check of every built-in motif against its own group (a quick look at the
//! margins of the check's threshold).

use unseam_wallpaper::{Group, GroupName, Tile, check_tile};

fn main() {
    let size = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(256);
    for &name in &GroupName::ALL {
        let g = Group::new(name);
        match Tile::from_motif(&g, 1, size) {
            Ok(tile) => {
                let r = check_tile(&tile, &g);
                let cells: Vec<String> = r
                    .per_generator
                    .iter()
                    .map(|(l, v)| format!("{l}: {:.2}%", 100.0 * v))
                    .collect();
                println!(
                    "{name:5} {}  {}",
                    if r.pass { "pass" } else { "FAIL" },
                    cells.join(" | ")
                );
            }
            Err(e) => println!("{name}: {e}"),
        }
    }
}
