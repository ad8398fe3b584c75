//! `parameterization.json` round trip, contract violations, and the group rebuilt from the
//! file's lattice.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use unseam_geom::{Point, Vec2};
use unseam_param::{
    MethodName, Parameterization, PieceParam, read_parameterization, write_parameterization_json,
};
use unseam_wallpaper::{Group, GroupName};

fn sample(group: GroupName, lattice: [Vec2; 2]) -> Parameterization {
    let p = |x, y| Point::new(x, y);
    let piece = PieceParam::new(
        "front",
        vec![p(0.0, 0.0), p(10.0, 0.0), p(0.0, 10.0)],
        vec![[0, 1, 2]],
        vec![[p(0.0, 0.0), p(0.25, 0.0), p(1.0 / 3.0, 0.1)]],
    )
    .unwrap();
    Parameterization::new(MethodName::Naive, group, lattice, 40.0, vec![piece]).unwrap()
}

fn file(name: &str, text: &str) -> std::path::PathBuf {
    let path =
        std::env::temp_dir().join(format!("unseam-param-{}-{name}.json", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn write_then_read_is_the_identity() {
    let g = Group::new(GroupName::P6m);
    let p = sample(GroupName::P6m, g.lattice);
    let text = write_parameterization_json(&p);
    assert!(text.starts_with(r#"{"format":"unseam-parameterization","version":1,"#));
    assert_eq!(read_parameterization(&file("roundtrip", &text)).unwrap(), p);
    assert_eq!(p.group().unwrap(), g);
}

#[test]
fn a_broken_contract_is_refused_with_the_piece_named() {
    let p = sample(GroupName::P1, Group::new(GroupName::P1).lattice);
    let text = write_parameterization_json(&p);
    let out_of_range = text.replace("[[0,1,2]]", "[[0,1,7]]");
    let err = read_parameterization(&file("range", &out_of_range)).unwrap_err();
    assert!(
        err.to_string().contains("piece 'front': triangle 0 has an index out of range"),
        "{err}"
    );
    let clockwise = text.replace("[[0,1,2]]", "[[0,2,1]]");
    let err = read_parameterization(&file("clockwise", &clockwise)).unwrap_err();
    assert!(err.to_string().contains("piece 'front': triangle 0 is clockwise"), "{err}");
    let unknown = text.replace("\"naive\"", "\"tiled\"");
    let err = read_parameterization(&file("method", &unknown)).unwrap_err();
    assert!(err.to_string().contains("unknown variant `tiled`"), "{err}");
    let text =
        write_parameterization_json(&sample(GroupName::P1, Group::new(GroupName::P1).lattice))
            .replace("\"version\":1", "\"version\":2");
    let err = read_parameterization(&file("version", &text)).unwrap_err();
    assert!(err.to_string().contains("version 2"), "{err}");
}

#[test]
fn the_group_is_rebuilt_with_the_file_lattice() {
    let rect = [Vec2::new(1.0, 0.0), Vec2::new(0.0, 2.0)];
    let g = sample(GroupName::Pmm, rect).group().unwrap();
    assert_eq!(g.lattice, rect);
    // A square group cannot have a rectangular lattice: the message says so.
    assert!(sample(GroupName::P4, rect).group().is_err());
}
