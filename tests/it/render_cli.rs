//! `boomsim render` end to end: the files it writes and the paths it prints, figure selection,
//! SVG, and refused input — an unknown figure, a size too small to draw in, an `--out` that
//! cannot be written — each with a clear message, a non-zero exit and no half-written image.
use crate::common;

use std::path::Path;

use common::boomsim;

/// Runs `boomsim render ARGS` in `dir`; returns (success, stdout, stderr).
fn render_in(dir: &Path, args: &[&str]) -> (bool, String, String) {
    let out = boomsim()
        .current_dir(dir)
        .arg("render")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// The names of the files in `dir`, sorted.
fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = match std::fs::read_dir(dir) {
        Ok(entries) => entries
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect(),
        Err(_) => Vec::new(),
    };
    names.sort();
    names
}

#[test]
fn render_writes_all_seven_pngs_into_output_and_prints_their_paths() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, stdout, stderr) =
        render_in(dir.path(), &["--design", "classic2d", "--size", "480x360"]);
    assert!(ok, "{stderr}");
    let expected = [
        "trajectory3d",
        "angles",
        "spin-speed",
        "top",
        "side",
        "height",
        "plan",
    ]
    .map(|f| format!("output/classic2d-{f}.png"));
    assert_eq!(
        stdout.lines().collect::<Vec<_>>(),
        expected,
        "one path per line, in order"
    );
    for path in &expected {
        let img = image::open(dir.path().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert_eq!((img.width(), img.height()), (480, 360), "{path}");
    }
    assert_eq!(
        files_in(&dir.path().join("output")).len(),
        7,
        "no temporary files left"
    );
}

#[test]
fn figure_flags_choose_and_order_the_figures_once_each() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figs");
    let out = out.to_str().unwrap();
    let (ok, stdout, stderr) = render_in(
        dir.path(),
        &[
            "-d", "tri3", "--out", out, "--figure", "plan", "--figure", "top", "--figure", "plan",
            "--size", "480x360",
        ],
    );
    assert!(ok, "{stderr}");
    assert_eq!(stdout.lines().count(), 2, "{stdout}");
    assert!(
        stdout.lines().next().unwrap().ends_with("tri3-plan.png"),
        "{stdout}"
    );
    assert_eq!(files_in(Path::new(out)), ["tri3-plan.png", "tri3-top.png"]);
}

#[test]
fn svg_is_written_on_request() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, stdout, stderr) = render_in(
        dir.path(),
        &[
            "--figure", "side", "--format", "svg", "--size", "480x360", "--yaw", "-20", "--pitch",
            "45",
        ],
    );
    assert!(ok, "{stderr}");
    assert_eq!(stdout.trim(), "output/classic2d-side.svg");
    let text = std::fs::read_to_string(dir.path().join("output/classic2d-side.svg")).unwrap();
    assert!(
        text.starts_with("<svg") && text.contains("height (m)"),
        "{}",
        &text[..200.min(text.len())]
    );
}

#[test]
fn pdf_is_a_vector_page_a_figure_with_the_font_embedded() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, stdout, stderr) = render_in(
        dir.path(),
        &[
            "--format", "pdf", "--size", "640x480", "--figure", "side", "--figure", "compare",
        ],
    );
    assert!(ok, "{stderr}");
    let paths: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        paths,
        ["output/classic2d-side.pdf", "output/classic2d-compare.pdf"]
    );
    for path in paths {
        let bytes = std::fs::read(dir.path().join(path)).unwrap();
        assert!(bytes.starts_with(b"%PDF-"), "{path}: no PDF header");
        let doc = lopdf::Document::load_mem(&bytes).unwrap_or_else(|e| panic!("{path}: {e}"));
        let pages = doc.get_pages();
        assert_eq!(pages.len(), 1, "{path}: one page a figure");
        // The page is the figure at 150 pixels to the inch: 640×480 px is 307.2×230.4 pt.
        let page = doc.get_dictionary(pages[&1]).unwrap();
        let media: Vec<f32> = page
            .get(b"MediaBox")
            .and_then(|m| m.as_array())
            .expect("a media box")
            .iter()
            .map(|v| v.as_float().unwrap())
            .collect();
        assert!(
            (media[2] - 307.2).abs() < 0.1 && (media[3] - 230.4).abs() < 0.1,
            "{path}: {media:?}"
        );
        // Vector text: a font whose program is embedded in the file, named DejaVu.
        let mut embedded = false;
        for object in doc.objects.values() {
            if let Ok(d) = object.as_dict()
                && d.has(b"FontFile2") | d.has(b"FontFile3")
            {
                let name = d.get(b"FontName").and_then(|n| n.as_name()).unwrap();
                assert!(
                    String::from_utf8_lossy(name).contains("DejaVu"),
                    "{path}: {}",
                    String::from_utf8_lossy(name)
                );
                embedded = true;
            }
        }
        assert!(embedded, "{path}: no embedded font");
        // The drawing operators of the page and the forms it draws.
        let mut ops = Vec::new();
        for object in doc.objects.values() {
            if let Ok(stream) = object.as_stream()
                && stream.dict.get(b"Subtype").and_then(|s| s.as_name()).ok() != Some(b"Image")
                && !stream.dict.has(b"Length1")
                && let Ok(data) = stream.decompressed_content()
                && let Ok(content) = lopdf::content::Content::decode(&data)
            {
                ops.extend(content.operations);
            }
        }
        let count = |op: &str| ops.iter().filter(|o| o.operator == op).count();
        assert!(count("Tj") + count("TJ") > 10, "{path}: text drawn as text");
        assert!(
            count("l") + count("c") > 100,
            "{path}: paths drawn as vectors"
        );
    }
}

/// The decoded pixels of a PNG.
fn pixels(path: &Path) -> Vec<u8> {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8()
        .into_raw()
}

/// Regression: this test used to check only the exit status. An override must change the
/// figure, exactly as the same value given in a throw file does.
#[test]
fn throw_overrides_reach_the_figures() {
    let dir = tempfile::tempdir().unwrap();
    let render = |out: &str, extra: &[&str]| {
        let mut args = vec!["--figure", "angles", "--size", "480x360", "--out", out];
        args.extend_from_slice(extra);
        let (ok, _, stderr) = render_in(dir.path(), &args);
        assert!(ok, "{stderr}");
        pixels(&dir.path().join(out).join("classic2d-angles.png"))
    };
    let mut throw = boomsim::design::Design::builtin("classic2d")
        .unwrap()
        .throw
        .unwrap();
    throw.stand_up_deg = 60.0; // layover 30°
    std::fs::write(dir.path().join("throw.toml"), throw.to_toml()).unwrap();
    let default = render("default", &[]);
    let overridden = render("flag", &["--layover", "30"]);
    let from_file = render("file", &["--throw", "throw.toml"]);
    assert_ne!(
        default, overridden,
        "--layover 30 did not change the figure"
    );
    assert!(
        overridden == from_file,
        "--layover 30 and a throw file with layover 30° drew different figures"
    );
    let (ok, _, stderr) = render_in(dir.path(), &["--figure", "angles", "--layover", "100"]);
    assert!(!ok && stderr.contains("--layover"), "{stderr}");
}

/// Regression: ten renders of different throws run at once into one folder left figures of two
/// throws mixed. Each render's set must replace the whole set at once: at the end every figure
/// in the folder is, pixel for pixel, the figure of one and the same throw.
#[test]
fn concurrent_renders_into_one_folder_leave_one_throw_s_set() {
    let dir = tempfile::tempdir().unwrap();
    let spins: Vec<String> = (0..10).map(|i| format!("{}", 16 + i)).collect();
    let spawn = |spin: &str, out: &str| {
        std::process::Command::new(assert_cmd::cargo::cargo_bin("boomsim"))
            .current_dir(dir.path())
            .args([
                "render",
                "--size",
                "480x360",
                "--spin-hz",
                spin,
                "--out",
                out,
            ])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap()
    };
    // The references, one folder each, then the race, all ten into `shared`.
    let refs: Vec<_> = spins
        .iter()
        .map(|s| spawn(s, &format!("ref-{s}")))
        .collect();
    for child in refs {
        let out = child.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // Three races: without the lock, one race mixes throws more often than not.
    for race in 0..3 {
        let racers: Vec<_> = spins.iter().map(|s| spawn(s, "shared")).collect();
        for child in racers {
            let out = child.wait_with_output().unwrap();
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        check_one_throw(dir.path(), &spins, race);
    }
}

/// Every figure in `dir/shared` equals the figure of one and the same reference throw.
fn check_one_throw(dir: &Path, spins: &[String], race: usize) {
    let shared = dir.join("shared");
    let names = files_in(&shared);
    assert_eq!(names.len(), 7, "seven figures and nothing else: {names:?}");
    let owner = |name: &str| -> Vec<&String> {
        let got = pixels(&shared.join(name));
        spins
            .iter()
            .filter(|s| pixels(&dir.join(format!("ref-{s}")).join(name)) == got)
            .collect()
    };
    let first = owner(&names[0]);
    assert_eq!(
        first.len(),
        1,
        "race {race}: {} matches {first:?}",
        names[0]
    );
    // The plan shows the design alone (its header too), the same for every throw: it must
    // match every reference, this one included.
    for name in &names[1..] {
        if name.ends_with("-plan.png") {
            assert!(
                owner(name).contains(&first[0]),
                "race {race}: {name} is foreign"
            );
            continue;
        }
        assert_eq!(
            owner(name),
            first,
            "race {race}: {name} is not from the same throw as {}",
            names[0]
        );
    }
}

#[test]
fn an_unknown_figure_is_refused_with_the_list() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, stdout, stderr) = render_in(dir.path(), &["--figure", "trajectory"]);
    assert!(!ok && stdout.is_empty());
    assert!(
        stderr.contains("trajectory")
            && stderr.contains("trajectory3d, angles, spin-speed, top, side, height, plan"),
        "{stderr}"
    );
    assert!(!dir.path().join("output").exists(), "nothing written");
}

#[test]
fn a_size_too_small_or_malformed_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for (size, needle) in [
        ("100x80", "too small to draw in: at least 480x360"),
        ("640", "WIDTHxHEIGHT"),
        ("640xabc", "not a whole number"),
        ("20000x480", "too large"),
    ] {
        let (ok, _, stderr) = render_in(dir.path(), &["--size", size]);
        assert!(!ok, "{size} accepted");
        assert!(
            stderr.contains("--size") && stderr.contains(needle),
            "{size}: {stderr}"
        );
    }
    let (ok, _, stderr) = render_in(dir.path(), &["--pitch", "120"]);
    assert!(!ok && stderr.contains("--pitch"), "{stderr}");
    assert!(!dir.path().join("output").exists(), "nothing written");
}

#[test]
fn a_file_in_the_way_of_out_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("figures");
    std::fs::write(&file, "not a folder").unwrap();
    let (ok, stdout, stderr) = render_in(dir.path(), &["--out", "figures", "--size", "480x360"]);
    assert!(!ok && stdout.is_empty());
    assert!(
        stderr.contains("cannot write figures into figures: it is a file, not a folder"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "not a folder");
    // A folder that would have to be made inside a file.
    let (ok, _, stderr) = render_in(dir.path(), &["--out", "figures/more", "--size", "480x360"]);
    assert!(
        !ok && stderr.contains("cannot create the output folder figures/more"),
        "{stderr}"
    );
}

/// Regression: a failure on one figure used to leave the figures before it written. The set is
/// all or nothing: a folder in the way of the second figure leaves the first one unwritten too.
#[test]
fn a_folder_in_the_way_of_a_figure_leaves_no_partial_set() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("output");
    std::fs::create_dir_all(out.join("classic2d-top.png")).unwrap();
    let (ok, stdout, stderr) = render_in(
        dir.path(),
        &["--figure", "plan", "--figure", "top", "--size", "480x360"],
    );
    assert!(!ok && stdout.is_empty(), "{stdout}");
    assert!(
        stderr.contains("classic2d-top.png: it is a folder, not a file"),
        "{stderr}"
    );
    assert_eq!(
        files_in(&out),
        ["classic2d-top.png"],
        "no figure and no temporary left behind"
    );
}

/// Regression: the atomic write used to leave figures readable by their owner only (0600).
#[cfg(unix)]
#[test]
fn figures_get_the_permissions_of_an_ordinary_new_file() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let (ok, _, stderr) = render_in(dir.path(), &["--figure", "plan", "--size", "480x360"]);
    assert!(ok, "{stderr}");
    let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    let plain = dir.path().join("plain");
    std::fs::write(&plain, b"").unwrap();
    assert_eq!(
        mode(&dir.path().join("output/classic2d-plan.png")),
        mode(&plain)
    );
}

#[cfg(unix)]
#[test]
fn a_folder_without_write_permission_is_refused() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let locked = dir.path().join("locked");
    std::fs::create_dir(&locked).unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root writes anyway: then there is nothing to test here.
    if std::fs::write(locked.join("probe"), b"").is_ok() {
        eprintln!("skipped: this user can write into a read-only folder (root)");
        return;
    }
    let (ok, stdout, stderr) = render_in(
        dir.path(),
        &["--out", "locked", "--figure", "plan", "--size", "480x360"],
    );
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    assert!(!ok && stdout.is_empty());
    assert!(stderr.contains("cannot write in locked"), "{stderr}");
    assert!(files_in(&locked).is_empty());
}

/// Issue 16: `--yaw` and `--pitch` turn the 3-D figure only. Every figure asked for is still
/// drawn and rewritten, as the help says, and the others come out byte for byte as without them
/// (so a set in one folder never mixes views or throws); `--figure trajectory3d` writes the
/// 3-D one alone.
#[test]
fn the_view_angles_change_the_3d_figure_only_and_the_help_says_all_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let size = ["--size", "480x360"];
    let (ok, _, stderr) = render_in(dir.path(), &[&size[..], &["--out", "a"]].concat());
    assert!(ok, "{stderr}");
    let view = ["--yaw", "-40", "--pitch", "60"];
    let (ok, stdout, stderr) = render_in(dir.path(), &[&size[..], &view, &["--out", "b"]].concat());
    assert!(ok, "{stderr}");
    assert_eq!(stdout.lines().count(), 7, "all seven are written: {stdout}");
    let names = files_in(&dir.path().join("a"));
    assert_eq!(names, files_in(&dir.path().join("b")));
    assert_eq!(names.len(), 7);
    for name in &names {
        let a = std::fs::read(dir.path().join("a").join(name)).unwrap();
        let b = std::fs::read(dir.path().join("b").join(name)).unwrap();
        if name.contains("trajectory3d") {
            assert_ne!(a, b, "{name}: the view turns the 3-D figure");
        } else {
            assert!(a == b, "{name}: the view changed a figure that has none");
        }
    }
    let (ok, stdout, stderr) = render_in(
        dir.path(),
        &[
            &size[..],
            &view,
            &["--figure", "trajectory3d", "--out", "c"],
        ]
        .concat(),
    );
    assert!(ok, "{stderr}");
    assert_eq!(stdout.trim(), "c/classic2d-trajectory3d.png");
    assert_eq!(
        files_in(&dir.path().join("c")),
        ["classic2d-trajectory3d.png"]
    );
    let out = boomsim().args(["render", "--help"]).output().unwrap();
    let help = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "Only the trajectory3d figure changes with the view; every figure asked for is still drawn and rewritten",
        "give --figure trajectory3d to write the 3-D one only",
        "only trajectory3d changes, but every figure asked for is rewritten",
    ] {
        assert!(
            help.split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
                .contains(needle),
            "{needle:?} missing in\n{help}"
        );
    }
}

#[test]
fn the_compare_figure_takes_compare_s_sides_and_names_them() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, stdout, stderr) = render_in(
        dir.path(),
        &[
            "--design",
            "tri3",
            "--figure",
            "compare",
            "--sides",
            "hess,hess",
            "--inflow-b",
            "momentum",
            "--format",
            "svg",
            "--size",
            "640x480",
        ],
    );
    assert!(ok, "{stderr}");
    assert_eq!(stdout.trim(), "output/tri3-compare.svg");
    let svg = std::fs::read_to_string(dir.path().join("output/tri3-compare.svg")).unwrap();
    for needle in [
        // The title says what the figure is; the legend names each side in full.
        "tri3  —  one throw flown two ways",
        "Hess, momentum inflow: caught",
        "no arm wake",
    ] {
        assert!(
            svg.contains(needle),
            "missing {needle:?} in the figure's text"
        );
    }
    assert!(!svg.contains("rigid body"), "no rigid side");
}
