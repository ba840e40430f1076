//! The README's "Commands" block runs as written (issue 16, section 1): every line, in order,
//! from an empty folder, with the `boomsim` the README says to put on the PATH. Each must
//! succeed, every file it says it wrote (`wrote PATH` on stderr, or a path alone on a line of
//! standard output, as `render` and `map` print them) must be there, every `--out` must be one
//! of them, and nothing else may appear in the folder.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::common::boomsim;

/// The lines of the README's Commands block, comments removed, each split into words.
fn readme_commands() -> Vec<Vec<String>> {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("the README is readable");
    let section = readme
        .split("\n## Commands\n")
        .nth(1)
        .expect("a Commands section");
    let block = section
        .split("```sh\n")
        .nth(1)
        .and_then(|b| b.split("\n```").next())
        .expect("a sh block in Commands");
    block
        .lines()
        .map(|l| l.split(" #").next().unwrap_or(l))
        .map(|l| l.split_whitespace().map(str::to_string).collect::<Vec<_>>())
        .filter(|words| !words.is_empty())
        .collect()
}

/// Every file under `dir`, relative to it.
fn files_under(dir: &Path) -> BTreeSet<PathBuf> {
    let mut found = BTreeSet::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                todo.push(path);
            } else {
                found.insert(path.strip_prefix(dir).unwrap().to_path_buf());
            }
        }
    }
    found
}

#[test]
fn every_line_of_the_commands_block_runs_from_an_empty_folder() {
    let commands = readme_commands();
    assert!(commands.len() >= 10, "{commands:?}");
    let dir = tempfile::tempdir().unwrap();
    let mut said = BTreeSet::new();
    for words in &commands {
        assert_eq!(words[0], "boomsim", "{words:?}");
        let out = boomsim()
            .current_dir(dir.path())
            .args(&words[1..])
            .output()
            .unwrap();
        let (stdout, stderr) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        assert!(out.status.success(), "{words:?}: {stderr}");
        assert!(
            !stderr.contains("warning"),
            "{words:?}: the README uses an old spelling: {stderr}"
        );
        let mut wrote: Vec<PathBuf> = stderr
            .lines()
            .filter_map(|l| l.strip_prefix("wrote "))
            .map(|l| PathBuf::from(l.split(": ").next().unwrap_or(l)))
            .collect();
        wrote.extend(
            stdout
                .lines()
                .filter(|l| !l.contains(' ') && dir.path().join(l).is_file())
                .map(PathBuf::from),
        );
        for path in &wrote {
            assert!(
                dir.path().join(path).is_file(),
                "{words:?} says it wrote {path:?}, which is not there"
            );
        }
        if let Some(i) = words.iter().position(|w| w == "--out") {
            let out = PathBuf::from(&words[i + 1]);
            assert!(
                wrote.contains(&out),
                "{words:?}: `--out {out:?}` is not said to be written: {stderr}"
            );
        }
        said.extend(wrote);
    }
    assert!(
        said.iter().any(|p| p.starts_with("output")),
        "render and map write into output/: {said:?}"
    );
    assert_eq!(
        files_under(dir.path()),
        said,
        "every file made is said to be written"
    );
}
