//! Issue 33's round of hostile input, the plan form and the cost of a command: a centreline that
//! doubles back, `design new` failing inside its own ranges, loading and whole commands bounded
//! in work, and the words of the refusals. Each test is a reproducer that failed before.

use std::path::Path;
use std::process::Output;
use std::time::Duration;

use boomsim::design::Design;

/// The design header `H`: a material, sections and a throw, no arms.
const H: &str = "name = \"t\"\n[material]\nname = \"birch-ply\"\nthickness_mm = 6\n[defaults]\n\
alpha_s_forward_deg = 4.0\nalpha_s_backward_deg = 0.5\nstall_deg = 10.0\ndrag_chordwise = 0.025\n\
drag_spanwise = 0.01\n[throw]\nspin_hz = 14.0\nspeed_m_s = 15.0\nwind_angle_deg = 85\n\
layover_deg = 41\naim_deg = 16\n";

/// The second arm of the reproducers, clear of the first.
const ARM_B: &str = "[[arm]]\nname = \"b\"\n[arm.plan]\ndirection_deg = -60\nlength_cm = 20\n\
chord_cm = 3\nstrips_start_cm = 3\n";

fn run(dir: &Path, args: &[&str]) -> Output {
    let mut c = crate::common::boomsim();
    // A command that took seconds before must not take minutes: a hang fails the test.
    c.timeout(Duration::from_secs(60));
    c.current_dir(dir).args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Loads `text` as a design file, returning the error's words.
fn refusal(text: &str) -> String {
    Design::from_toml("t.toml", text)
        .err()
        .map(|e| e.to_string())
        .expect("the design is refused")
}

fn arm_a(centreline: &str, chord_cm: f64) -> String {
    format!(
        "[[arm]]\nname = \"a\"\n[arm.plan]\ncentreline_cm = {centreline}\nchord_cm = {chord_cm}\n"
    )
}

#[test]
fn a_centreline_that_doubles_back_is_refused_naming_the_arm_and_the_points() {
    // `plan` wrote `LNaN NaN` into the outline and `design show` counted strips 4–5 on top of
    // 3–2 (area and mass twice).
    let text = format!("{H}{}{ARM_B}", arm_a("[[0, 0], [10, 0], [5, 0]]", 3.0));
    let err = refusal(&text);
    assert!(
        err.contains("arm[0].plan.centreline_cm[2]")
            && err.contains("turns back on itself at point 1 [10, 0]")
            && err.contains("point 2 [5, 0]"),
        "{err}"
    );
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("rev.toml"), &text).unwrap();
    let o = run(
        dir.path(),
        &["plan", "--design", "rev.toml", "--out", "hp.svg"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(!dir.path().join("hp.svg").exists());

    // Almost back along itself: the strips of the way back lie on those of the way out.
    let near = format!("{H}{}{ARM_B}", arm_a("[[0, 0], [10, 0], [4, 0.2]]", 0.5));
    let err = refusal(&near);
    assert!(
        err.contains("arm[0].plan")
            && (err.contains("arm `a` overlaps itself") || err.contains("crosses itself")),
        "{err}"
    );

    // A segment crossing an earlier one, with a chord narrow enough for the outline.
    let crossing = format!(
        "{H}{}{ARM_B}",
        arm_a("[[0, 0], [10, 0], [10, 5], [5, -3]]", 1.0)
    );
    let err = refusal(&crossing);
    assert!(
        err.contains("arm[0].plan.centreline_cm[3]")
            && err.contains("segment from point 0 [0, 0] to point 1 [10, 0] meets its segment from point 2 [10, 5] to point 3 [5, -3]"),
        "{err}"
    );
}

#[test]
fn arms_crossing_away_from_the_hub_are_told_so() {
    // An X-crossing 30 cm out was told "overlap at the hub … open the angle".
    let arc: Vec<String> = (0..21)
        .map(|k| {
            let a = (180.0 + 10.0 * k as f64).to_radians();
            format!("[{:.4}, {:.4}]", 15.0 + 15.0 * a.cos(), 15.0 * a.sin())
        })
        .collect();
    let text = format!(
        "{H}[[arm]]\nname = \"a\"\n[arm.plan]\ndirection_deg = 0\nlength_cm = 40\nchord_cm = 3\n\
         strips_start_cm = 3\n[[arm]]\nname = \"b\"\n[arm.plan]\ncentreline_cm = [{}]\n\
         chord_cm = 1\nstrips_start_cm = 3\n",
        arc.join(", ")
    );
    let err = refusal(&text);
    assert!(
        err.contains("arms `a` and `b` overlap away from the hub, at about (29.")
            && err.contains("the arms cross or lie side by side"),
        "{err}"
    );
    assert!(!err.contains("open the angle"), "{err}");
}

/// The design of `arms` arms of 200 strips each, fanned 3.6° apart.
fn many_strips(arms: usize) -> String {
    let mut text = H.to_string();
    for i in 1..=arms {
        text += &format!(
            "[[arm]]\nname = \"a{i}\"\n[arm.plan]\ndirection_deg = {}\nlength_cm = 99.9\n\
             chord_cm = 0.5\nstrips_start_cm = 60\nstrips = 200\n",
            3.6 * i as f64
        );
    }
    text
}

#[test]
fn a_design_of_20000_strips_loads_without_trying_every_pair() {
    // 100 arms × 200 strips: `design show` took 9.4 s on an idle machine (every pair of strips
    // tried for overlap); now about linear in strips. The 60 s guard fails the old way in a
    // debug build.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("big.toml"), many_strips(100)).unwrap();
    let o = run(dir.path(), &["design", "show", "--design", "big.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("20000 strips"),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    // The sweep finds what every pair finds: two of the arms turned onto each other.
    let clash = many_strips(100).replace("direction_deg = 7.2\n", "direction_deg = 3.65\n");
    let err = refusal(&clash);
    assert!(
        err.contains("`arm[1]`: arms `a1` and `a2` overlap"),
        "{err}"
    );
}

#[test]
fn a_whole_command_is_bounded_in_work_naming_the_limit_and_the_flags() {
    // `scatter --model rigid --throws 100000000` and this robust rigid search were accepted:
    // days of work.
    let dir = tempfile::tempdir().unwrap();
    for (args, count, fewer) in [
        (
            &["scatter", "--model", "rigid", "--throws", "100000000"][..],
            "--throws 100000000 would fly 100000000 flights",
            "use fewer --throws",
        ),
        (
            &[
                "solve",
                "--goal",
                "aussie",
                "--robust",
                "--throws",
                "2000",
                "--max-flights",
                "10005000",
                "--model",
                "rigid",
            ][..],
            "--max-flights 10005000 would fly 10005000 flights",
            "use a smaller --max-flights or fewer --throws",
        ),
        (
            &[
                "map",
                "--model",
                "rigid",
                "--x",
                "layover=10:80:1000",
                "--y",
                "wind-angle=0:150:1000",
                "--format",
                "csv",
            ][..],
            "the map's 1000000 cells × 1 flights each",
            "use fewer cells",
        ),
    ] {
        let o = run(dir.path(), args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(
            err.contains(count)
                && err.contains("element-load evaluations")
                && err.contains("at most 4e12")
                && err.contains(fewer)
                // How to make each flight cheaper (the rigid model's adaptive step: --t-max).
                && err.contains("--t-max"),
            "{args:?}: {err}"
        );
        assert!(o.stdout.is_empty(), "{args:?}");
    }
    // The bound is the flights' work: the same count at the coarse preset of Hess's model (the
    // documented largest scatter) is inside it, up front.
    let sim = boomsim::sim::Simulator::new(
        &Design::builtin("hex6").unwrap().boomerang(),
        &boomsim::sim::SimConfig::default(),
    )
    .unwrap();
    assert!(
        sim.check_command_work(100_000_000, "--throws 100000000", "use fewer --throws")
            .is_ok()
    );
}

#[test]
fn design_new_gives_a_design_that_loads_and_flies_or_names_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    // Too light for the default step: `design new --length 60 --chord 5 --thickness 1` ended
    // "the starting throw cannot be flown … use a smaller --dt, or --preset fine", flags design
    // new does not have. Such a design's first throw diverges at the coarse step and flies at
    // the fine preset's, which design new now uses (and says so in the file); its whole search
    // takes minutes in a debug build, so the command itself is run by hand (see the report).
    let starter = boomsim::design::starter::StarterArgs {
        length_cm: 60.0,
        chord_cm: 5.0,
        thickness_mm: 1.0,
        ..Default::default()
    }
    .validate()
    .unwrap();
    let first = starter.first_throw();
    // The file as design new wrote it before it wrote a [profile] (a fill of 0.8 instead): the
    // light case this fallback was made for (the carved solid's mass flies at the coarse step).
    let text = starter.to_toml(&first, &[]);
    let (before, after) = text.split_once("[profile]\n").unwrap();
    let after = &after[after.find("\n\n").unwrap() + 2..];
    let text =
        format!("{before}{after}").replace("thickness_mm = 1\n", "thickness_mm = 1\nfill = 0.8\n");
    let design = Design::from_toml("light.toml", &text).unwrap();
    let fly = |config| {
        boomsim::sim::Simulator::new(&design.boomerang(), &config)
            .and_then(|sim| sim.fly_summary(&first))
    };
    assert!(matches!(
        fly(boomsim::sim::SimConfig::default()),
        Err(boomsim::sim::SimError::Diverged { .. })
    ));
    assert!(fly(boomsim::sim::SimConfig::preset(boomsim::sim::Preset::Fine)).is_ok());

    // Names TOML must escape its own way: Rust's `"\u{200b}zw"` is not TOML. (A line separator,
    // U+2028, is refused up front by the one printable-name rule, naming --name: see below.)
    for name in [
        "\u{200b}zw",
        "\u{301}a",
        "\u{feff}c",
        "d\u{ad}e",
        "\u{e0001}f",
    ] {
        let o = run(dir.path(), &["design", "new", "--name", name]);
        assert!(o.status.success(), "{name:?}: {}", stderr(&o));
        let design = Design::from_toml("new.toml", &String::from_utf8_lossy(&o.stdout))
            .unwrap_or_else(|e| panic!("{name:?}: {e}"));
        assert_eq!(design.name, name);
    }
    let o = run(dir.path(), &["design", "new", "--name", "a\u{2028}b"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--name") && stderr(&o).contains("U+2028"),
        "{}",
        stderr(&o)
    );

    // 0.435 g at the old 0.8 fill, 0.48 g as its carved solid: refused up front, naming the flag
    // and the limit.
    let o = run(
        dir.path(),
        &[
            "design",
            "new",
            "--arms",
            "2",
            "--elbow",
            "60",
            "--length",
            "8",
            "--chord",
            "1.5",
            "--thickness",
            "1",
            "--material",
            "0.3",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("--thickness 1:") && err.contains("weighs 0.48 g: at least 1 g"),
        "{err}"
    );
    assert!(!err.contains("defect"), "{err}");
}

#[test]
fn design_new_out_is_named_for_what_is_wrong_with_it() {
    let dir = tempfile::tempdir().unwrap();
    // A newline in the file's name blamed `--name`, which was not given.
    let o = run(dir.path(), &["design", "new", "--out", "nl\nname.toml"]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("--out nl\nname.toml: the design's name is taken from the file's name"),
        "{err}"
    );
    assert!(!err.contains("--name \""), "{err}");
    // A dangling symlink is not "the file exists".
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(dir.path().join("nowhere"), dir.path().join("dang.toml"))
            .unwrap();
        let o = run(dir.path(), &["design", "new", "--out", "dang.toml"]);
        assert_eq!(o.status.code(), Some(1));
        let err = stderr(&o);
        assert!(err.contains("a symlink is there"), "{err}");
        assert!(!err.contains("the file exists"), "{err}");
    }
}

#[test]
fn what_changes_nothing_or_is_ignored_is_said() {
    let dir = tempfile::tempdir().unwrap();
    // Under Hess's model the release phase has no effect: a map and a search over it ran.
    for (args, words) in [
        (
            &["map", "--x", "release-phase=0:90:3", "--format", "csv"][..],
            "`--x release-phase=…` maps a value that changes nothing under Hess's model",
        ),
        (
            &["solve", "--free", "release-phase,layover"][..],
            "`--free release-phase` searches a value that changes nothing under Hess's model",
        ),
    ] {
        let o = run(dir.path(), args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains(words), "{args:?}: {}", stderr(&o));
        assert!(o.stdout.is_empty(), "{args:?}");
    }
    // `--max-flights 1e12` got clap's "invalid digit"; `--throws` says "not a whole number".
    let o = run(dir.path(), &["solve", "--max-flights", "1e12"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("`1e12` is not a whole number") && !stderr(&o).contains("digit"),
        "{}",
        stderr(&o)
    );
    // A thread count rayon cannot read was ignored without a word.
    for value in ["abc", "-1", "1.5"] {
        let o = crate::common::boomsim()
            .current_dir(dir.path())
            .env("RAYON_NUM_THREADS", value)
            .args(["design", "list"])
            .output()
            .unwrap();
        assert!(o.status.success());
        assert!(
            stderr(&o).contains(&format!(
                "warning: RAYON_NUM_THREADS=\"{value}\" is not a number of threads"
            )),
            "{value}: {}",
            stderr(&o)
        );
    }
}

#[test]
fn a_comparison_of_two_like_sides_is_refused() {
    // `compare --sides hess,hess` flew the same flight twice and compared it with itself.
    let dir = tempfile::tempdir().unwrap();
    let o = run(dir.path(), &["compare", "--sides", "hess,hess"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("`--sides hess,hess`: both sides fly the same model"),
        "{}",
        stderr(&o)
    );
    // Set apart, they compare.
    let o = run(
        dir.path(),
        &["compare", "--sides", "hess,hess", "--preset-b", "fine"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_weight_too_small_to_show_is_refused() {
    // `mass_g = 5e-324` was shown as "+0.00 g".
    let two = format!(
        "{H}[hub]\nelbow_deg = 105\n[[arm]]\nname = \"lift\"\n[arm.plan]\nlength_cm = 30\n\
         chord_cm = 5\nstrips_start_cm = 2.42\n[[arm]]\nname = \"dingle\"\n[arm.plan]\n\
         length_cm = 30\nchord_cm = 5\nstrips_start_cm = 2.42\n"
    );
    let weight = |mass: &str| {
        format!(
            "{two}[[weight]]\nname = \"coin\"\nmass_g = {mass}\narm = \"dingle\"\nalong = 0.9\n"
        )
    };
    for mass in ["5e-324", "-0.001"] {
        let err = refusal(&weight(mass));
        assert!(
            err.contains("weight[0].mass_g") && err.contains("reads 0.00 g in every report"),
            "{mass}: {err}"
        );
    }
    assert!(Design::from_toml("t.toml", &weight("0.01")).is_ok());
}

#[test]
fn overlapping_tunes_are_refused_in_either_order() {
    // `--tune all.twist=1 --tune lift.twist=2` and the reverse order flew 10.3 m and 3.3 m.
    let dir = tempfile::tempdir().unwrap();
    for args in [
        ["--tune", "all.twist=1", "--tune", "lift.twist=2"],
        ["--tune", "lift.twist=2", "--tune", "all.twist=1"],
        ["--tune", "lift.twist=2", "--tune", "lift.twist=1"],
    ] {
        let o = run(dir.path(), &[&["simulate"][..], &args[..]].concat());
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(
            stderr(&o).contains(&format!(
                "--tune `{}` and --tune `{}` both set",
                args[1], args[3]
            )) && stderr(&o).contains("give each value once"),
            "{args:?}: {}",
            stderr(&o)
        );
    }
    // Different values of one arm are fine.
    let o = run(
        dir.path(),
        &[
            "simulate",
            "--tune",
            "lift.twist=1",
            "--tune",
            "lift.dihedral=2",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The issue's `TWO` with arms of 95 and 5 cm.
fn two_unequal() -> String {
    let arm = |name: &str, cm: u32| {
        format!(
            "[[arm]]\nname = \"{name}\"\n[arm.plan]\nlength_cm = {cm}\nchord_cm = 5\n\
strips_start_cm = 2.42\n"
        )
    };
    format!(
        "{H}[hub]\nelbow_deg = 105\n{}{}",
        arm("lift", 95),
        arm("dingle", 5)
    )
}

#[test]
fn all_length_is_the_arms_mean_and_an_arm_pushed_out_of_range_is_refused() {
    // `--tune all.length=99` on arms of 95 and 5 cm flew 100 and 54 cm (the first arm held at
    // the limit, their mean 77) while a map over `all.length` labelled the cell 99.
    use boomsim::design::params::Param;
    let text = two_unequal();
    let design = Design::from_toml("two.toml", &text).unwrap();
    let all = Param::parse("all.length", &design).unwrap();
    let mut throw = design.throw.unwrap();
    let mut tuning = boomsim::design::Adjustments::none(design.arms.len());
    all.set(&design, &mut throw, &mut tuning, 52.0);
    assert_eq!(all.get(&design, &throw, &tuning), 52.0);
    let tuned = design.adjusted(&tuning).unwrap();
    let length = |d: &Design, arm: &str| {
        Param::parse(&format!("{arm}.length"), d).unwrap().get(
            d,
            &throw,
            &boomsim::design::Adjustments::none(d.arms.len()),
        )
    };
    assert_eq!(
        (length(&tuned, "lift"), length(&tuned, "dingle")),
        (97.0, 7.0)
    );
    all.set(&design, &mut throw, &mut tuning, 99.0);
    assert_eq!(all.get(&design, &throw, &tuning), 99.0);
    let err = design.adjusted(&tuning).unwrap_err().to_string();
    assert!(err.contains("`arm[0].plan.length_cm` = 144"), "{err}");

    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("two.toml"), &text).unwrap();
    let o = run(
        dir.path(),
        &[
            "simulate",
            "--design",
            "two.toml",
            "--tune",
            "all.length=99",
        ],
    );
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("= 144 is out of range"),
        "{}",
        stderr(&o)
    );
}

/// Regression (issue 33, item 10): two arms 85 cm apart with nothing between them loaded and flew
/// as one body. Arms must be one piece: each arm's outline touches or overlaps another's.
#[test]
fn arms_that_do_not_touch_are_refused_as_two_pieces() {
    let apart = format!(
        "{H}{}[[arm]]\nname = \"far\"\n[arm.plan]\ncentreline_cm = [[85, 0], [85, 20]]\n\
         chord_cm = 3\n",
        arm_a("[[0, 0], [20, 0]]", 3.0)
    );
    let err = refusal(&apart);
    assert!(
        err.contains("arm[1]")
            && err.contains("arm `far` is not joined to arm `a`")
            && err.contains("(85, 0) cm"),
        "{err}"
    );
    // The same arm started inside the first arm's outline (1 cm from its tip, on its centreline)
    // is joined, and so is one whose root edge only touches the first arm's tip edge.
    for root in ["[19, 0], [19, 20]", "[21.5, 0], [21.5, 20]"] {
        let joined = format!(
            "{H}{}[[arm]]\nname = \"far\"\n[arm.plan]\ncentreline_cm = [{root}]\nchord_cm = 3\n\
             strips_start_cm = 2\n",
            arm_a("[[0, 0], [20, 0]]", 3.0)
        );
        if let Err(e) = Design::from_toml("t.toml", &joined) {
            panic!("{root}: {e}");
        }
    }
    // Every straight arm starts at the hub, so a star of them is one piece.
    let star = format!(
        "{H}[[arm]]\nname = \"a\"\n[arm.plan]\ndirection_deg = 90\nlength_cm = 20\nchord_cm = 3\n\
         strips_start_cm = 3\n{ARM_B}"
    );
    Design::from_toml("t.toml", &star).expect("straight arms meet at the hub");
    // A third arm joined only through the second is joined.
    let chain = format!(
        "{H}{}[[arm]]\nname = \"b\"\n[arm.plan]\ncentreline_cm = [[20, -1], [40, -1]]\n\
         chord_cm = 3\nstrips_start_cm = 2\n[[arm]]\nname = \"c\"\n[arm.plan]\n\
         centreline_cm = [[40, -1], [40, 20]]\nchord_cm = 3\nstrips_start_cm = 2\n",
        arm_a("[[0, 0], [21, 0]]", 3.0)
    );
    Design::from_toml("t.toml", &chain).expect("joined through the second arm");
}
