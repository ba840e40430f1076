//! Hostile input the earlier rounds missed: long and bidi names, a folder left behind by a failed
//! render, advice that does not apply, silent no-ops, "-0°", and the rigid model's work bound.

use std::path::Path;
use std::process::Output;

use crate::common::{boomsim, design_path};

fn run(dir: &Path, args: &[&str]) -> Output {
    boomsim().current_dir(dir).args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// classic2d's file with its `name` replaced.
fn renamed(dir: &Path, name: &str) -> String {
    let text = std::fs::read_to_string(design_path("classic2d")).unwrap();
    let text = text.replacen("name = \"classic2d\"", &format!("name = \"{name}\""), 1);
    let path = dir.join("renamed.toml");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn a_long_design_name_gives_short_file_names() {
    let dir = tempfile::tempdir().unwrap();
    let design = renamed(dir.path(), &"n".repeat(300));
    let o = run(
        dir.path(),
        &[
            "render", "--design", &design, "--figure", "top", "--out", "figs",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(
        dir.path(),
        &[
            "scatter", "--design", &design, "--throws", "3", "--format", "svg",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let mut names: Vec<String> = Vec::new();
    for sub in ["figs", "output"] {
        for e in std::fs::read_dir(dir.path().join(sub)).unwrap() {
            names.push(e.unwrap().file_name().to_string_lossy().into_owned());
        }
    }
    assert_eq!(names.len(), 2, "{names:?}");
    for n in &names {
        assert!(n.len() < 100, "{n} is {} bytes", n.len());
        assert!(n.starts_with("nnnnnnnn"), "{n}");
    }
}

#[test]
fn bidi_overrides_in_a_name_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    for c in ['\u{202E}', '\u{2066}', '\u{200F}'] {
        let design = renamed(dir.path(), &format!("ab{c}cd"));
        let o = run(dir.path(), &["simulate", "--design", &design]);
        assert_eq!(o.status.code(), Some(1));
        let err = stderr(&o);
        assert!(
            err.contains(&format!(
                "contains the bidirectional-text control U+{:04X} (character 3)",
                c as u32
            )),
            "{err}"
        );
        assert!(stdout(&o).is_empty());
    }
}

#[cfg(unix)]
#[test]
fn a_failed_render_leaves_no_folder_it_made() {
    // A file-size limit of one block (with SIGXFSZ ignored, so the write fails with EFBIG
    // instead of ending the process) makes every figure's write fail.
    let dir = tempfile::tempdir().unwrap();
    let o = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f 1; exec '{}' render --out made/for/figures",
            env!("CARGO_BIN_EXE_boomsim")
        ))
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("cannot write made/for/figures/"),
        "{}",
        stderr(&o)
    );
    assert!(
        !dir.path().join("made").exists(),
        "the folders made are removed"
    );
    // A folder that was there before stays.
    std::fs::create_dir(dir.path().join("kept")).unwrap();
    let o = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f 1; exec '{}' render --out kept/new",
            env!("CARGO_BIN_EXE_boomsim")
        ))
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(dir.path().join("kept").is_dir() && !dir.path().join("kept/new").exists());
}

/// A mistyped built-in design name is answered as clap answers a mistyped flag.
#[test]
fn a_mistyped_design_name_gets_did_you_mean() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(dir.path(), &["simulate", "--design", "clasic2d"]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("did you mean classic2d?"), "{err}");
    let o = run(dir.path(), &["simulate", "--design", "boomerang"]);
    assert!(!stderr(&o).contains("did you mean"), "{}", stderr(&o));
}

/// The report's `model` line says what applies: under RK4 the loads are evaluated at every
/// stage, so no refresh count is named (`loads every 10 steps, Rk4` was printed before); under
/// Euler the refresh count and the integrator's name are given in words.
#[test]
fn the_model_line_says_what_applies_to_each_integrator() {
    let dir = tempfile::tempdir().unwrap();
    let model_line = |args: &[&str]| {
        let o = run(dir.path(), args);
        assert!(o.status.success(), "{}", stderr(&o));
        String::from_utf8(o.stdout)
            .unwrap()
            .lines()
            .find(|l| l.starts_with("model "))
            .expect("a model line")
            .to_string()
    };
    let rk4 = model_line(&["simulate", "--integrator", "rk4"]);
    assert!(
        rk4.contains("12 spin phases, RK4, loads at every stage)"),
        "{rk4}"
    );
    assert!(!rk4.contains("loads every"), "{rk4}");
    let euler = model_line(&["simulate"]);
    assert!(
        euler.contains("12 spin phases, loads every 10 steps, Euler)"),
        "{euler}"
    );
    let rigid = model_line(&["simulate", "--model", "rigid", "--dt", "1e-4"]);
    assert!(
        rigid.contains("rigid body (Δt 0.0001 s, RK4, loads at the instant)"),
        "{rigid}"
    );
    let adaptive = model_line(&["simulate", "--model", "rigid"]);
    assert!(
        adaptive.contains("rigid body (adaptive step: Bogacki–Shampine 3(2) at tolerance 2.5e-6, tested within 1 mm of RK4 at Δt 0.0001 s; loads at the instant)"),
        "{adaptive}"
    );
}

#[test]
fn advice_names_only_what_applies() {
    let dir = tempfile::tempdir().unwrap();
    // compare's rigid step is --rigid-dt, not --dt.
    let o = run(dir.path(), &["compare", "--rigid-dt", "1e-7"]);
    let err = stderr(&o);
    assert!(err.contains("use --rigid-dt 5e-5 s or more"), "{err}");
    assert!(!err.contains("use --dt"), "{err}");
    // Under RK4 the loads are evaluated at every stage: --refresh is not advised.
    let o = run(
        dir.path(),
        &[
            "simulate",
            "--integrator",
            "rk4",
            "--dt",
            "1e-4",
            "--phases",
            "100",
            "--t-max",
            "10",
        ],
    );
    let err = stderr(&o);
    assert!(err.contains("RK4 stages"), "{err}");
    assert!(!err.contains("a larger --refresh"), "{err}");
    // Just short of 40 steps a revolution reads as short of 40.
    let o = run(
        dir.path(),
        &[
            "simulate",
            "--model",
            "rigid",
            "--dt",
            "2.5000001e-4",
            "--spin-hz",
            "100",
        ],
    );
    let err = stderr(&o);
    assert!(
        err.contains("it gives 39.999998 steps per revolution"),
        "{err}"
    );
    assert!(!err.contains("40.0 steps"), "{err}");
}

#[test]
fn silent_no_ops_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(
        dir.path(),
        &["simulate", "--throws", "20", "--format", "csv"],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("`--throws` with `--format csv`"),
        "{}",
        stderr(&o)
    );
    assert!(stdout(&o).is_empty());
    let o = run(dir.path(), &["simulate", "--t-max", "1e-9"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains(
            "`--t-max` = 1e-9 is out of range: allowed at least one time step (--dt 0.01 s)"
        ),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_value_that_rounds_to_zero_is_never_minus_zero() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(
        dir.path(),
        &["simulate", "--wind-angle", "-0.01", "--aim", "-0.001"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("aim 0°, 0° to the wind"), "{out}");
    assert!(!out.contains("-0°") && !out.contains("-0.0°"), "{out}");
}

/// A design of `n` foil elements in two straight arms, 48 g in all.
fn many_elements(dir: &Path, n: usize) -> String {
    let mut text = String::from("name = \"many\"\n[defaults]\nspan_cm = 0.03\nchord_cm = 5.0\n");
    text += &format!("mass_g = {}\n", 48.0 / n as f64);
    text += "alpha_s_forward_deg = 4.0\nalpha_s_backward_deg = 0.5\nstall_deg = 10.0\n";
    text +=
        "drag_chordwise = 0.025\ndrag_spanwise = 0.01\nspanwise_lift = 0.4\naero_centre = 0.25\n";
    text += "[throw]\nspin_hz = 21.0\nspeed_m_s = 15.0\nwind_angle_deg = 89.0\nlayover_deg = 40.0\naim_deg = 10.0\n";
    for (arm, dir_deg) in [("lift", 149.0_f64), ("dingle", 31.0)] {
        text += &format!("[[arm]]\nname = \"{arm}\"\nelements = [\n");
        let (c, s) = (dir_deg.to_radians().cos(), dir_deg.to_radians().sin());
        for i in 0..n / 2 {
            let r = 6.15 + 30.0 * i as f64 / (n / 2) as f64;
            text += &format!(
                "  {{ x_cm = {:.4}, y_cm = {:.4}, span_dir_deg = {dir_deg} }},\n",
                r * c,
                r * s
            );
        }
        text += "]\n";
    }
    let path = dir.join("many.toml");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn the_rigid_models_work_is_bounded_as_documented() {
    // 2,006 elements for 1 s at the rigid model's Δt of 1e-4 s: 10,000 steps of four RK4 stages,
    // each a pass over the elements about 3.3 times a phase-table evaluation's cost: 2.6e8, over
    // the 2e8 (about two seconds) allowed. It took 4.9 s before the bound counted that cost.
    let dir = tempfile::tempdir().unwrap();
    let design = many_elements(dir.path(), 2006);
    let o = run(
        dir.path(),
        &[
            "simulate", "--design", &design, "--model", "rigid", "--t-max", "1", "--dt", "1e-4",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("2.65e8 element-load evaluations (2006 elements × 40000 RK4 stages"),
        "{err}"
    );
    // The adaptive step (the default) is bounded by as many evaluations as that fixed step.
    let o = run(
        dir.path(),
        &[
            "simulate", "--design", &design, "--model", "rigid", "--t-max", "1",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains(
            "2.65e8 element-load evaluations (2006 elements × up to 40000 stages of the adaptive step"
        ),
        "{err}"
    );
    assert!(
        !err.contains("--refresh") && !err.contains("--phases"),
        "{err}"
    );
    // Half as long fits.
    let o = run(
        dir.path(),
        &[
            "simulate", "--design", &design, "--model", "rigid", "--t-max", "0.5",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
}
