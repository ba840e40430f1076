//! One rule for `--out` and `--format` in every command: the format follows the file's
//! extension unless `--format` is given, a contradiction is an error, a folder is refused where
//! one file is written (and a file name where a folder is), every report written is announced
//! with "wrote PATH", and missing folders are created.

use std::path::Path;
use std::process::Output;

use crate::common::boomsim;

fn run(dir: &Path, args: &[&str]) -> Output {
    boomsim().current_dir(dir).args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A small map: four cells.
const SMALL: [&str; 4] = ["--x", "spin=20:22:2", "--y", "speed=20:22:2"];

fn starts(path: &Path, prefix: &[u8]) -> bool {
    std::fs::read(path).unwrap().starts_with(prefix)
}

#[test]
fn the_format_follows_the_extension() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = run(d, &[&["map"][..], &SMALL, &["--out", "x.svg"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        starts(&d.join("x.svg"), b"<svg"),
        "map --out x.svg writes SVG"
    );
    let o = run(d, &["scatter", "--throws", "4", "--out", "s.png"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        starts(&d.join("s.png"), b"\x89PNG"),
        "scatter --out s.png writes PNG"
    );
    let o = run(d, &["simulate", "--out", "f.csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        starts(&d.join("f.csv"), b"t_s,"),
        "simulate --out f.csv writes CSV"
    );
    let o = run(d, &["compare", "--out", "c.json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        starts(&d.join("c.json"), b"{"),
        "compare --out c.json writes JSON"
    );
    // An extension that names no format leaves the default (and --format) in charge.
    let o = run(d, &["simulate", "--out", "f.out"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(starts(&d.join("f.out"), b"design"));
    let o = run(d, &["simulate", "--format", "json", "--out", "g.out"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(starts(&d.join("g.out"), b"{"));
}

#[test]
fn a_contradiction_or_a_format_not_written_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = run(
        d,
        &[&["map"][..], &SMALL, &["--format", "csv", "--out", "x.png"]].concat(),
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("`--format csv` but `--out x.png` names a png file"),
        "{}",
        stderr(&o)
    );
    let o = run(d, &["simulate", "--out", "f.png"]);
    assert!(
        stderr(&o)
            .contains("`--out f.png` names a png file, but `simulate` writes text, json or csv"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read_dir(d).unwrap().count(), 0, "nothing written");
}

#[test]
fn folders_where_one_file_is_written_and_files_where_a_folder_is() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = run(d, &["render", "--figure", "top", "--out", "top.png"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains(
            "`--out top.png` names a png file, but `render` writes its files into a folder"
        ),
        "{}",
        stderr(&o)
    );
    assert!(!d.join("top.png").exists(), "no folder named top.png");
    for (cmd, example) in [("map", "maps/map.png"), ("scatter", "maps/scatter.csv")] {
        let o = run(d, &[cmd, "--out", "maps/"]);
        assert_eq!(o.status.code(), Some(1));
        let err = stderr(&o);
        assert!(err.contains("it is a folder, not a file"), "{err}");
        assert!(
            err.contains(&format!("writes one file: name it, e.g. {example}")),
            "{err}"
        );
    }
}

#[test]
fn every_report_written_says_wrote_and_its_folder_is_made() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for args in [
        &["simulate", "--out", "a/f.json"][..],
        &["compare", "--out", "nd3/c.txt"],
        &["scatter", "--throws", "3", "--out", "b/s.csv"],
        &[&["map"][..], &SMALL, &["--out", "c/m.csv"]].concat(),
    ] {
        let o = run(d, args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let path = args.last().unwrap();
        assert_eq!(stderr(&o), format!("wrote {path}\n"), "{args:?}");
        assert!(o.stdout.is_empty(), "{args:?}: standard output stays empty");
        assert!(d.join(path).is_file(), "{args:?}");
    }
}
