//! The shape of `src/`: data flows one way, from the physics up. This reads the `crate::…` and
//! `super::…` paths of every file under `src/` (its code before `#[cfg(test)]`; a test module's
//! `tests.rs` not at all) and fails on a
//! circle between the top-level modules, or between sibling modules inside one folder; and on a
//! file over 1,000 lines. A path through a parent's `pub use` (`super::Axis` for `axes::Axis`)
//! names the parent's item, not the sibling: such an import is not followed. A circle made by
//! adding `use super::map::MapValue;` to `study/batch/scatter.rs` was seen (`map ↔ scatter`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Circles other work is opening as this is written, as `(folder, the modules of the circle)`:
/// the lead empties this list as those branches merge. Any other circle fails, and so does a
/// listed one that no longer exists (so the list cannot go stale).
const KNOWN_CYCLES: &[(&str, &[&str])] = &[];

const MAX_LINES: usize = 1000;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src/ is readable") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module path of a file: `src/study/batch/map.rs` → `study::batch::map`, `src/sim/mod.rs` →
/// `sim`; `lib.rs` and `main.rs` are the root.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).expect("under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts
}

/// Every `crate::a::b` and `super::…::x` path in `code`, resolved to a path from the crate root.
fn paths_in(code: &str, here: &[String], is_dir_module: bool) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for line in code.lines() {
        let line = line.trim_start();
        if line.starts_with("//") {
            continue;
        }
        let bytes: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i < bytes.len() {
            let rest: String = bytes[i..].iter().collect();
            let starts = (rest.starts_with("crate::") || rest.starts_with("super::"))
                && (i == 0 || !(bytes[i - 1].is_alphanumeric() || bytes[i - 1] == '_'));
            if !starts {
                i += 1;
                continue;
            }
            let segs: Vec<String> = rest
                .split("::")
                .map(|s| {
                    s.chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect::<String>()
                })
                .take_while(|s| !s.is_empty())
                .collect();
            i += segs.iter().map(|s| s.len() + 2).sum::<usize>().max(1);
            // Resolve `super`s: a file's own module is `here`; its parent is one up (for a
            // `mod.rs` or folder's file, `here` is already the folder).
            let mut base: Vec<String> = if segs[0] == "crate" {
                Vec::new()
            } else {
                let mut b = here.to_vec();
                if !is_dir_module || !here.is_empty() {
                    b.pop();
                }
                b
            };
            let mut rest_segs = &segs[1..];
            if segs[0] == "super" {
                while rest_segs.first().is_some_and(|s| s == "super") {
                    base.pop();
                    rest_segs = &rest_segs[1..];
                }
            }
            base.extend(rest_segs.iter().cloned());
            out.push(base);
        }
    }
    out
}

/// The edges `a → b` between sibling modules (keyed by their folder), for every module named in
/// `modules`.
fn edges(src: &Path) -> BTreeMap<String, BTreeSet<(String, String)>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(src, f)).collect();
    let mut out: BTreeMap<String, BTreeSet<(String, String)>> = BTreeMap::new();
    for file in &files {
        // A `tests.rs` is a test module's file (`#[cfg(test)] mod tests;`): all of it is test
        // code, which may reach anywhere, like the code after a `#[cfg(test)]`.
        if file.file_name().is_some_and(|n| n == "tests.rs") {
            continue;
        }
        let text = std::fs::read_to_string(file).expect("readable");
        let code = text.split("#[cfg(test)]").next().unwrap_or_default();
        let here = module_of(src, file);
        let name = file.file_name().unwrap_or_default().to_string_lossy();
        let is_dir_module = matches!(&*name, "mod.rs" | "lib.rs" | "main.rs");
        for target in paths_in(code, &here, is_dir_module) {
            let d = here.iter().zip(&target).take_while(|(a, b)| a == b).count();
            if d >= here.len() || d >= target.len() {
                continue; // a parent naming its child, or a module naming itself
            }
            if !modules.contains(&target[..=d]) {
                continue; // an item, not a module
            }
            out.entry(here[..d].join("/"))
                .or_default()
                .insert((here[d].clone(), target[d].clone()));
        }
    }
    out
}

/// The circles of a directed graph, each as its sorted list of modules.
fn cycles(edges: &BTreeSet<(String, String)>) -> Vec<Vec<String>> {
    let nodes: BTreeSet<&String> = edges.iter().flat_map(|(a, b)| [a, b]).collect();
    let reach = |from: &String| {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.clone()];
        while let Some(n) = stack.pop() {
            for (_, b) in edges.iter().filter(|(a, _)| *a == n) {
                if seen.insert(b.clone()) {
                    stack.push(b.clone());
                }
            }
        }
        seen
    };
    let reaches: BTreeMap<&String, BTreeSet<String>> =
        nodes.iter().map(|n| (*n, reach(n))).collect();
    let mut out: BTreeSet<Vec<String>> = BTreeSet::new();
    for n in &nodes {
        if reaches[n].contains(*n) {
            let mut component: Vec<String> = nodes
                .iter()
                .filter(|m| reaches[n].contains(**m) && reaches[*m].contains(*n))
                .map(|m| (*m).clone())
                .collect();
            component.sort();
            out.insert(component);
        }
    }
    out.into_iter().collect()
}

fn known(folder: &str, component: &[String]) -> bool {
    KNOWN_CYCLES.iter().any(|(f, c)| {
        *f == folder && c.len() == component.len() && c.iter().zip(component).all(|(a, b)| a == b)
    })
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

#[test]
fn no_circle_between_modules() {
    let mut found = Vec::new();
    for (folder, e) in edges(&src()) {
        for c in cycles(&e) {
            if !known(&folder, &c) {
                found.push(format!("src/{folder}: {}", c.join(" ↔ ")));
            }
        }
    }
    assert!(
        found.is_empty(),
        "modules that import each other:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_check_sees_a_circle() {
    // The test above must be able to fail: a made-up folder whose two files import each other.
    let dir = tempfile::tempdir().expect("a temporary folder");
    let src = dir.path().join("src");
    std::fs::create_dir_all(src.join("room")).expect("folders");
    std::fs::write(src.join("lib.rs"), "pub mod room;\n").expect("written");
    std::fs::write(src.join("room/mod.rs"), "mod a;\nmod b;\n").expect("written");
    std::fs::write(src.join("room/a.rs"), "use super::b::Thing;\n").expect("written");
    std::fs::write(
        src.join("room/b.rs"),
        "pub fn f() { crate::room::a::g(); }\n",
    )
    .expect("written");
    let e = edges(&src);
    assert_eq!(
        cycles(&e["room"]),
        vec![vec!["a".to_string(), "b".to_string()]]
    );
    // One way only is no circle.
    std::fs::write(src.join("room/b.rs"), "pub fn f() {}\n").expect("written");
    assert!(cycles(&edges(&src)["room"]).is_empty());
}

#[test]
fn no_file_over_a_thousand_lines() {
    let mut files = Vec::new();
    rust_files(&src(), &mut files);
    let long: Vec<String> = files
        .iter()
        .filter_map(|f| {
            let n = std::fs::read_to_string(f)
                .expect("readable")
                .lines()
                .count();
            (n > MAX_LINES).then(|| format!("{} ({n} lines)", f.display()))
        })
        .collect();
    assert!(long.is_empty(), "files over {MAX_LINES} lines: {long:?}");
}

/// The commands in `cli/` import what they share from `cli/common.rs` (and the small shared
/// rooms beside it), never each other: no edge from one command's file to another's.
#[test]
fn no_command_imports_another() {
    let commands = [
        "compare_cmd",
        "design_cmd",
        "map_cmd",
        "plan_cmd",
        "render_cmd",
        "scatter_cmd",
        "simulate",
        "solve_cmd",
        "tui_cmd",
    ];
    let edges = edges(&src());
    let between: Vec<_> = edges
        .get("cli")
        .into_iter()
        .flatten()
        .filter(|(a, b)| commands.contains(&a.as_str()) && commands.contains(&b.as_str()))
        .collect();
    assert!(
        between.is_empty(),
        "commands importing each other: {between:?}"
    );
    // The check sees such an edge: `cli` has edges at all (commands → common).
    assert!(
        edges
            .get("cli")
            .is_some_and(|e| e.iter().any(|(a, b)| a == "simulate" && b == "common")),
        "the check reads cli's imports"
    );
}

/// Every folder under `src/` (`study/batch`, …): each one's face (`mod.rs`, or `folder.rs` beside
/// the folder) is only a face, its children never importing an item the face itself defines (an
/// arrow back up, tying parent and child both ways). An item the face re-exports (`pub use
/// child::X`) is the child's, not the face's.
fn folders(src: &Path) -> Vec<String> {
    fn walk(src: &Path, dir: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).expect("a readable folder") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                let rel = path.strip_prefix(src).expect("under src");
                out.push(rel.to_string_lossy().replace('\\', "/"));
                walk(src, &path, out);
            }
        }
    }
    let mut out = Vec::new();
    walk(src, src, &mut out);
    out.sort();
    out
}

/// The names of the items `code` defines at its top level (a line that starts at column 0 with
/// an item keyword, after any visibility): `pub use` and `mod` lines define nothing.
fn items_defined(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in code.lines() {
        if line.starts_with(char::is_whitespace) || line.starts_with("//") {
            continue;
        }
        let mut rest = line;
        if let Some(r) = rest.strip_prefix("pub") {
            rest = r.trim_start();
            if rest.starts_with('(') {
                rest = rest.split_once(')').map_or("", |(_, r)| r).trim_start();
            }
        }
        for qualifier in ["unsafe ", "async ", "extern \"C\" "] {
            rest = rest.strip_prefix(qualifier).unwrap_or(rest);
        }
        if let Some(r) = rest.strip_prefix("const fn ") {
            rest = r;
        } else {
            let Some((keyword, r)) = rest.split_once(' ') else {
                continue;
            };
            if !matches!(
                keyword,
                "struct" | "enum" | "fn" | "const" | "static" | "trait" | "type" | "union"
            ) {
                continue;
            }
            rest = r;
        }
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.insert(name);
        }
    }
    out
}

/// The paths of a `use` tree, `super::{a::{B, c}, D as E}` → `super::a::B`, `super::a::c`,
/// `super::D` (a `self` leaf names its prefix).
fn expand_use(tree: &str) -> Vec<String> {
    let tree = tree.trim();
    let Some(open) = tree.find('{') else {
        // `a::B as C` names `a::B`.
        let path = tree.split(" as ").next().unwrap_or_default().trim();
        return vec![path.to_string()];
    };
    let prefix: String = tree[..open]
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect();
    let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
    // Split the group at its top-level commas.
    let (mut depth, mut start, mut parts) = (0, 0, Vec::new());
    for (i, c) in inner.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&inner[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&inner[start..]);
    let mut out = Vec::new();
    for part in parts.into_iter().filter(|p| !p.trim().is_empty()) {
        for leaf in expand_use(part) {
            out.push(if leaf == "self" {
                prefix.trim_end_matches("::").to_string()
            } else {
                format!("{prefix}{leaf}")
            });
        }
    }
    out
}

/// Every path `code` names: its `use` declarations expanded, and the paths written out in it,
/// one per line so that [`paths_in`] can resolve them.
fn named_paths(code: &str) -> String {
    let mut out = String::new();
    let mut statement: Option<String> = None;
    for line in code.lines() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("//") {
            continue;
        }
        if let Some(s) = statement.as_mut() {
            s.push(' ');
            s.push_str(trimmed);
        } else {
            let after_vis = trimmed
                .strip_prefix("pub ")
                .or_else(|| {
                    trimmed
                        .strip_prefix("pub(")
                        .and_then(|r| r.split_once(") "))
                        .map(|(_, r)| r)
                })
                .unwrap_or(trimmed);
            if let Some(tree) = after_vis.strip_prefix("use ") {
                statement = Some(tree.to_string());
            } else {
                out.push_str(line);
                out.push('\n');
                continue;
            }
        }
        if let Some(s) = statement.take_if(|s| s.contains(';')) {
            for path in expand_use(s.trim_end_matches(';')) {
                out.push_str(&path);
                out.push('\n');
            }
        }
    }
    out
}

/// Where a child of `folder` imports an item defined in `folder`'s face: `file: path` lines.
fn imports_from_face(src: &Path, folder: &str) -> Vec<String> {
    let dir = src.join(folder);
    let face = if dir.join("mod.rs").exists() {
        dir.join("mod.rs")
    } else {
        src.join(format!("{folder}.rs"))
    };
    let face_text = std::fs::read_to_string(&face).expect("the face is readable");
    let defined = items_defined(face_text.split("#[cfg(test)]").next().unwrap_or_default());
    let face_module: Vec<String> = folder.split('/').map(str::to_string).collect();
    let mut files = Vec::new();
    rust_files(&dir, &mut files);
    files.sort();
    let mut out = Vec::new();
    for file in files.iter().filter(|f| **f != face) {
        if file.file_name().is_some_and(|n| n == "tests.rs") {
            continue;
        }
        let text = std::fs::read_to_string(file).expect("readable");
        let code = text.split("#[cfg(test)]").next().unwrap_or_default();
        let here = module_of(src, file);
        let is_dir_module = file.file_name().is_some_and(|n| n == "mod.rs");
        for path in paths_in(&named_paths(code), &here, is_dir_module) {
            let Some((name, module)) = path.split_last() else {
                continue;
            };
            if *module == face_module[..] && defined.contains(name) {
                let rel = file.strip_prefix(src).unwrap_or(file).display().to_string();
                out.push(format!("src/{rel}: {}::{name}", folder.replace('/', "::")));
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

#[test]
fn no_child_imports_from_its_face() {
    let folders = folders(&src());
    // The walk sees the folders (18 when this was written), so the check is not vacuous.
    assert!(
        folders.iter().any(|f| f == "study/batch") && folders.iter().any(|f| f == "tui/app"),
        "{folders:?}"
    );
    let found: Vec<String> = folders
        .iter()
        .flat_map(|f| imports_from_face(&src(), f))
        .collect();
    assert!(
        found.is_empty(),
        "children importing an item their folder's face defines (move it into a room of its \
         own and import it from there):\n{}",
        found.join("\n")
    );
}

#[test]
fn the_check_sees_an_import_from_the_face() {
    // The test above must be able to fail: a made-up folder whose face defines a type that a
    // child imports, once in a nested, multi-line group and once written out in the code.
    let dir = tempfile::tempdir().expect("a temporary folder");
    let src = dir.path().join("src");
    std::fs::create_dir_all(src.join("room")).expect("folders");
    std::fs::write(
        src.join("room/mod.rs"),
        "mod a;\nmod b;\npub use b::Other;\n\n/// A thing.\npub(crate) struct Thing;\npub const LIMIT: f64 = 1.0;\n",
    )
    .expect("written");
    std::fs::write(
        src.join("room/a.rs"),
        "use super::{\n    b::{self, Other},\n    Thing,\n};\npub fn f() -> f64 { crate::room::LIMIT }\n",
    )
    .expect("written");
    std::fs::write(src.join("room/b.rs"), "pub struct Other;\n").expect("written");
    assert_eq!(
        imports_from_face(&src, "room"),
        vec![
            "src/room/a.rs: room::LIMIT".to_string(),
            "src/room/a.rs: room::Thing".to_string()
        ]
    );
    // A re-export is the child's item: importing it through the face is no arrow back up.
    std::fs::write(
        src.join("room/a.rs"),
        "use super::Other;\nuse super::b::Other as O;\n",
    )
    .expect("written");
    assert!(imports_from_face(&src, "room").is_empty());
}
