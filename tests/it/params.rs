//! The parameter vocabulary: every parameter of the registry (the throw's, and the tuning of each
//! arm and of all arms) is read by its one name everywhere. For each: the flag gives the value,
//! the value survives the throw (or design) file, a map axis of that name sweeps it, `solve
//! --free` reads the name, and the terminal UI's typed `NAME=VALUE` sets it.

use crate::common;

use boomsim::cli::ScenarioArgs;
use boomsim::cli::syntax;
use boomsim::design::{Design, Param};
use boomsim::sim::{Preset, SimConfig, Simulator, Throw};
use boomsim::study::batch::{Control, Forgiveness, MapSpec, MapValue, Shard, compute_map};
use boomsim::tui::{App, Message};
use clap::Parser;

#[derive(Parser)]
struct Flags {
    #[command(flatten)]
    scenario: ScenarioArgs,
}

/// A value of `p` inside its range, on its step grid, away from the sample throw's (and from 0).
fn value_of(p: Param) -> f64 {
    let step = p.step();
    let (lo, hi) = match p {
        Param::Throw(t) => t.info().typical,
        _ => (p.limits().min, p.limits().max),
    };
    let k = (0.7 * (hi - lo) / step).round();
    lo + k * step
}

fn resolve(args: &[String]) -> boomsim::scenario::Scenario {
    let argv = std::iter::once("boomsim".to_string()).chain(args.iter().cloned());
    Flags::try_parse_from(argv)
        .unwrap_or_else(|e| panic!("{args:?}: {e}"))
        .scenario
        .resolve()
        .unwrap_or_else(|e| panic!("{args:?}: {e}"))
}

/// For a tuning value: what the tuning changed in `tuned` against `design`, arm by arm.
fn tuning_change(p: Param, design: &Design, tuned: &Design) -> Vec<f64> {
    let (arms, value): (Vec<usize>, _) = match p {
        Param::Arm { arm, value } => (vec![arm], value),
        Param::AllArms(value) => ((0..design.arms.len()).collect(), value),
        Param::Throw(_) | Param::Shape(_) => unreachable!("a tuning value"),
    };
    arms.into_iter()
        .map(|a| value.base(tuned, a) - value.base(design, a))
        .collect()
}

#[test]
fn every_parameter_round_trips_through_flags_files_map_solve_and_the_ui() {
    let design = common::design("classic2d");
    let config = SimConfig::preset(Preset::Coarse);
    let sample = design.throw.expect("a sample throw");
    for p in Param::every(&design) {
        let name = p.name(&design);
        let v = value_of(p);
        assert!(p.limits().contains(v), "{name}: test value {v}");

        // Flag → value → file → value.
        if let Param::Throw(t) = p {
            let s = resolve(&[
                "--design".into(),
                "classic2d".into(),
                format!("--{name}"),
                v.to_string(),
            ]);
            assert_eq!(t.get(&s.throw), v, "--{name} {v}");
            let back = Throw::from_toml("file", &s.throw.to_toml()).expect("reads back");
            // Stand-up is written as layover (90 − v) and read back: exact to rounding.
            common::assert_close(&format!("{name} from the file"), t.get(&back), v, 1e-12);
        } else {
            let s = resolve(&["--tune".into(), format!("{name}={v}")]);
            for d in tuning_change(p, &design, &s.design) {
                common::assert_close(&format!("--tune {name}={v}"), d, v, 1e-9);
            }
            let back = Design::from_toml("file", &s.design.to_toml()).expect("reads back");
            for d in tuning_change(p, &design, &back) {
                common::assert_close(&format!("{name} from the design file"), d, v, 1e-6);
            }
        }

        // A map axis of that name sets the parameter in its cells.
        let step = p.step();
        let axis = syntax::axis(&format!("{name}={}:{}:2", v - step, v), &design)
            .unwrap_or_else(|e| panic!("map --x {name}: {e}"));
        assert_eq!(axis.param, p, "{name}");
        let other = if p == Param::Throw(boomsim::sim::ThrowParam::Aim) {
            "speed"
        } else {
            "aim"
        };
        let spec = MapSpec {
            x: axis,
            y: syntax::axis(&format!("{other}=10:10:1"), &design).expect("an axis"),
            value: MapValue::Catch,
            forgiveness: Forgiveness::default(),
        };
        let tuning = boomsim::design::Adjustments::none(design.arms.len());
        let map = compute_map(
            &design,
            &tuning,
            &sample,
            &config,
            &spec,
            Shard::default(),
            &Control::default(),
        )
        .unwrap_or_else(|e| panic!("map --x {name}: {e}"));
        let cell = &map.cells[1];
        assert_eq!(cell.x, v);
        let mut throw = sample;
        let mut t = tuning.clone();
        p.set(&design, &mut throw, &mut t, v);
        boomsim::design::Param::parse(other, &design)
            .expect("a throw parameter")
            .set(&design, &mut throw, &mut t, 10.0);
        assert_eq!(cell.throw, throw, "{name}: the cell's throw");
        let sim = Simulator::new(&design.adjusted(&t).expect("cuts").boomerang(), &config)
            .expect("flies");
        assert_eq!(
            cell.flight.as_ref().expect("flown").summary,
            sim.fly_summary(&throw).expect("flies"),
            "{name}: the cell is the lone flight with {name} = {v}"
        );

        // The terminal UI's typed value.
        let mut app = App::sample();
        app.update(Message::OpenPrompt);
        for c in format!("{name}={v}").chars() {
            app.update(Message::PromptChar(c));
        }
        app.update(Message::PromptSubmit);
        assert_eq!(
            p.get(&app.design, &app.throw, &app.tuning),
            v,
            "typed {name}={v}"
        );
    }
}

#[test]
fn solve_reads_every_name_of_the_registry() {
    let design = common::design("classic2d");
    for p in Param::every(&design) {
        let name = p.name(&design);
        // The release phase changes nothing under Hess's model, so it is searched under the
        // rigid model's.
        let model = if name == "release-phase" {
            "rigid"
        } else {
            "hess"
        };
        let out = common::boomsim()
            .args([
                "solve",
                "--free",
                &name,
                "--max-flights",
                "3",
                "--format",
                "json",
                "--model",
                model,
            ])
            .output()
            .expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        // Found or not in three flights, the name was read: the report names it (a tuning
        // value among the design's free values).
        let report = String::from_utf8_lossy(&out.stdout);
        assert!(
            report.contains(&format!("\"name\": \"{name}\"")),
            "solve --free {name}: {report}{stderr}"
        );
        assert_eq!(
            report.contains("\"design_free\""),
            p.is_tuning(),
            "solve --free {name}: {report}"
        );
    }
}

#[test]
fn old_spellings_keep_working_and_errors_name_the_flag_as_typed() {
    let s = resolve(&["--spin-hz".into(), "23".into()]);
    assert_eq!(s.throw.spin_hz, 23.0);
    let err = common::boomsim()
        .args(["simulate", "--spin-hz", "0"])
        .output()
        .expect("runs");
    assert!(String::from_utf8_lossy(&err.stderr).contains("`--spin-hz` = 0"));
    let err = common::boomsim()
        .args(["simulate", "--spin", "0"])
        .output()
        .expect("runs");
    assert!(String::from_utf8_lossy(&err.stderr).contains("`--spin` = 0"));
    let design = common::design("classic2d");
    // The file's field and the old map alias name the same parameters.
    assert_eq!(
        Param::parse("layover_deg", &design),
        Param::parse("layover", &design)
    );
    assert_eq!(
        Param::parse("to-wind", &design),
        Param::parse("wind-angle", &design)
    );
}

#[test]
fn the_csv_columns_are_the_file_fields() {
    let out = common::boomsim()
        .args([
            "map",
            "--x",
            "stand-up=40:50:2",
            "--y",
            "all.added-mass=0:1:2",
            "--format",
            "csv",
        ])
        .output()
        .expect("runs");
    let csv = String::from_utf8_lossy(&out.stdout);
    let header = csv.lines().next().unwrap_or_default();
    assert!(
        header.starts_with("cell,ix,iy,stand_up_deg,all.added_mass_g,"),
        "{header}"
    );
}

/// classic2d's plan form with two weights, one along an arm and one at a plan position: every
/// shape parameter of the registry but an arm's direction (the elbow places its arms) applies.
fn weighted_plan_form() -> (tempfile::TempDir, String) {
    let text = std::fs::read_to_string(common::design_path("classic2d-plan")).expect("readable");
    let text = format!(
        "{text}\n[[weight]]\nname = \"coin\"\nmass_g = 3.0\narm = \"dingle\"\nalong = 0.8\n\n\
         [[weight]]\nmass_g = 2.0\nx_cm = -12.0\ny_cm = 7.2\n"
    );
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("weighted.toml");
    std::fs::write(&path, text).expect("written");
    (dir, path.display().to_string())
}

/// A shape value a little way from the file's own, inside its range.
fn shape_value_of(p: Param, design: &Design, throw: &Throw) -> f64 {
    let none = boomsim::design::Adjustments::none(design.arms.len());
    let now = p.get(design, throw, &none);
    assert!(now.is_finite(), "{}", p.name(design));
    let l = p.limits();
    let up = now + 2.0 * p.step();
    if l.contains(up) {
        up
    } else {
        now - 2.0 * p.step()
    }
}

/// A three-blader from `design new`: arms placed by their directions, no elbow.
fn three_blader() -> (tempfile::TempDir, String) {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("tri.toml").display().to_string();
    let out = common::boomsim()
        .args([
            "design", "new", "--arms", "3", "--length", "20", "--out", &path,
        ])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (dir, path)
}

#[test]
fn every_shape_parameter_round_trips_through_tune_files_map_solve_and_the_ui() {
    let (_a, weighted) = weighted_plan_form();
    shape_round_trips(
        &weighted,
        &[
            "elbow",
            "lift.length",
            "dingle.chord-tip",
            "all.chord-tip",
            "lift.strips-start",
            "coin.mass",
            "coin.along",
            "weight2.x",
            "weight2.y",
        ],
    );
    let (_b, tri) = three_blader();
    shape_round_trips(
        &tri,
        &[
            "arm1.direction",
            "all.direction",
            "arm2.length",
            "all.chord",
        ],
    );
}

/// Every shape parameter of the design file at `path` (among them `want`): `--tune` → the
/// design cut again → its written file → the value; a map axis; `solve --free`; the UI.
fn shape_round_trips(path: &str, want: &[&str]) {
    let path = path.to_string();
    let design = boomsim::files::load_design(&path).expect("loads");
    let config = SimConfig::preset(Preset::Coarse);
    let sample = design.throw.expect("a sample throw");
    let none = boomsim::design::Adjustments::none(design.arms.len());
    let shapes: Vec<Param> = Param::every(&design)
        .into_iter()
        .filter(|p| matches!(p, Param::Shape(_)))
        .collect();
    let names: Vec<String> = shapes.iter().map(|p| p.name(&design)).collect();
    for want in want {
        assert!(names.iter().any(|n| n == want), "{want} in {names:?}");
    }
    for (p, name) in shapes.iter().copied().zip(&names) {
        let v = shape_value_of(p, &design, &sample);
        // --tune NAME=V → the design cut again → its file → the value.
        let s = resolve(&[
            "--design".into(),
            path.clone(),
            "--tune".into(),
            format!("{name}={v}"),
        ]);
        common::assert_close(
            &format!("--tune {name}={v}"),
            p.get(&s.design, &sample, &none),
            v,
            1e-9,
        );
        assert!(
            s.design.elements != design.elements || s.design.weights != design.weights,
            "--tune {name}={v} changed nothing"
        );
        let back = Design::from_toml("file", &s.design.to_design_file()).expect("reads back");
        common::assert_close(
            &format!("{name} from the design file"),
            p.get(&back, &sample, &none),
            v,
            1e-9,
        );
        assert_eq!(
            back.elements, s.design.elements,
            "{name}: the written file's elements"
        );
        assert_eq!(
            back.weights, s.design.weights,
            "{name}: the written file's weights"
        );

        // A map axis of that name: its cell is the lone flight of the design cut with V.
        let step = p.step();
        let axis = syntax::axis(&format!("{name}={}:{}:2", v - step, v), &design)
            .unwrap_or_else(|e| panic!("map --x {name}: {e}"));
        assert_eq!(axis.param, p, "{name}");
        let spec = MapSpec {
            x: axis,
            y: syntax::axis("aim=10:10:1", &design).expect("an axis"),
            value: MapValue::Catch,
            forgiveness: Forgiveness::default(),
        };
        let map = compute_map(
            &design,
            &none,
            &sample,
            &config,
            &spec,
            Shard::default(),
            &Control::default(),
        )
        .unwrap_or_else(|e| panic!("map --x {name}: {e}"));
        let cell = &map.cells[1];
        assert_eq!(cell.x, v);
        let (mut throw, mut t) = (sample, none.clone());
        p.set(&design, &mut throw, &mut t, v);
        throw.aim_deg = 10.0;
        let tuned = design.adjusted(&t).expect("the value cuts");
        let sim = Simulator::new(&tuned.boomerang(), &config).expect("flies");
        assert_eq!(
            cell.flight.as_ref().expect("flown").summary,
            sim.fly_summary(&throw).expect("flies"),
            "{name}: the cell is the lone flight with {name} = {v}"
        );

        // solve --free reads the name, as a design value.
        let out = common::boomsim()
            .args([
                "solve",
                "--design",
                &path,
                "--free",
                name,
                "--max-flights",
                "3",
                "--format",
                "json",
            ])
            .output()
            .expect("runs");
        let report = String::from_utf8_lossy(&out.stdout);
        assert!(
            report.contains("\"design_free\"") && report.contains(&format!("\"name\": \"{name}\"")),
            "solve --free {name}: {report}{}",
            String::from_utf8_lossy(&out.stderr)
        );

        // The terminal UI's typed value.
        let scenario = resolve(&["--design".into(), path.clone()]);
        let mut app = App::new(scenario, false);
        app.update(Message::OpenPrompt);
        for c in format!("{name}={v}").chars() {
            app.update(Message::PromptChar(c));
        }
        app.update(Message::PromptSubmit);
        // (`all.*` is the arms' mean: exact to rounding.)
        common::assert_close(
            &format!("typed {name}={v}"),
            p.get(&app.design, &app.throw, &app.tuning),
            v,
            1e-12,
        );
    }
}

#[test]
fn a_shape_parameter_the_design_lacks_is_refused_saying_why() {
    let classic = common::design("classic2d");
    let plan = common::design("classic2d-plan");
    let err = |name: &str, d: &Design| Param::parse(name, d).expect_err(name).0;
    assert!(
        err("elbow", &classic).contains("has no elbow"),
        "{}",
        err("elbow", &classic)
    );
    let e = err("lift.length", &classic);
    assert!(e.contains("arm `lift` is a list of elements"), "{e}");
    let e = err("lift.direction", &plan);
    assert!(
        e.contains("takes its direction from the hub's elbow_deg"),
        "{e}"
    );
    let e = err("weight1.mass", &plan);
    assert!(e.contains("weight1"), "{e}");
    let out = common::boomsim()
        .args([
            "map",
            "--x",
            "elbow=90:120:3",
            "--y",
            "dingle.twist=-3:3:3",
            "--format",
            "csv",
        ])
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("`elbow`: design `classic2d` has no elbow"),
        "{stderr}"
    );
    // A shape the file refuses fails the cut, naming why.
    let mut t = boomsim::design::Adjustments::none(2);
    let p = Param::parse("lift.strips-start", &plan).expect("a shape value");
    p.set(&plan, &mut plan.throw.unwrap(), &mut t, 30.0);
    let e = plan
        .adjusted(&t)
        .expect_err("strips beyond the tip")
        .to_string();
    assert!(
        e.contains("strips_start_cm") && e.contains("beyond the arm's length"),
        "{e}"
    );
}

/// The model settings' registry ([`boomsim::sim::SETTINGS`]) is the settings' vocabulary as the
/// throw's is the throw's: each entry is a flag of the scenario commands, shown in the help with
/// its value name and help; a number out of its range is refused naming the flag and the range;
/// and each value other than the default is named by the re-fly flags
/// ([`boomsim::present::model_flags`]), which, typed again, give the same settings to the bit.
#[test]
fn every_model_setting_is_a_flag_checked_by_name_and_given_back_by_the_refly_flags() {
    use boomsim::sim::{SETTINGS, SettingKind};
    let out = common::boomsim()
        .args(["simulate", "--help"])
        .output()
        .expect("boomsim runs");
    let help = String::from_utf8(out.stdout).expect("UTF-8 help");
    for info in &SETTINGS {
        let flag = format!("--{}", info.flag);
        assert!(
            help.contains(&format!(
                "{flag} <{}>\n          {}",
                info.value_name, info.help
            )),
            "{flag} in the help:\n{help}"
        );
        let values: Vec<String> = match info.kind {
            SettingKind::Real { limits, .. } | SettingKind::Count { limits, .. } => {
                let (lo, hi) = limits.searchable();
                let v = lo + 0.7 * (hi - lo);
                vec![match info.kind {
                    SettingKind::Count { .. } => v.round().to_string(),
                    _ => v.to_string(),
                }]
            }
            SettingKind::Choice { choices, .. } => {
                choices.iter().map(|c| c.name.to_string()).collect()
            }
        };
        for v in values {
            let config = resolve(&[flag.clone(), v.clone()]).config;
            let refly = boomsim::present::model_flags(&config);
            if config != SimConfig::default() {
                assert!(
                    refly.iter().any(|f| f.starts_with(&format!("{flag} "))),
                    "{flag} {v}: {refly:?}"
                );
            }
            let again: Vec<String> = refly
                .iter()
                .flat_map(|f| f.split(' ').map(str::to_string))
                .collect();
            assert_eq!(resolve(&again).config, config, "{flag} {v}: {refly:?}");
        }
        if let Some(limits) = info.setting.limits() {
            let outside = limits.max + 1.0;
            let argv = ["boomsim".to_string(), flag.clone(), outside.to_string()];
            let e = Flags::try_parse_from(argv)
                .expect("a number is a value")
                .scenario
                .resolve()
                .expect_err("out of range")
                .to_string();
            assert!(
                e.contains(&format!("`{flag}` = "))
                    && e.contains(&format!("allowed {}", limits.describe(info.unit))),
                "{e}"
            );
        }
    }
}
