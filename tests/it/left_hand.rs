//! Left-handed throwers (issue 31). A left-handed boomerang is the mirror image of a right-handed
//! one, thrown to the left of the wind with the same numbers. Reflect the whole throw through
//! the wind's vertical plane (M = diag(1, −1, 1)): positions and velocities (polar vectors)
//! become M v, the spin (an axial vector) −M ω, so the mirrored throw spins clockwise seen from
//! above, leaves θ_w to the left of the wind with its disc laid over to the left, and — because
//! the air, gravity and the section law are symmetric under M — flies the right-handed path
//! with Y negated. So at every sample X, Z, speed, spin, stand-up, elevation, incidence and ν are
//! the right-handed flight's numbers bit for bit, Y and the direction of travel ψ (an azimuth in
//! the field) are negated bit for bit, and every distance and time of the summary is the same.
//! Checked for the three built-ins and a `design new` plan form, under Hess's model and the rigid
//! body, with and without the arm wake; then `solve --hand left` finds the right-handed search's
//! throw thrown left-handed, and the words (text report, figure header, UI) say left.

use crate::common::{self, boomsim, design};

use boomsim::design::Design;
use boomsim::design::starter::StarterArgs;
use boomsim::sim::{Flight, Hand, Inflow, SimConfig, Simulator, Throw};
use boomsim::study::solve::{Goal, SolveSpec, solve};

/// Runs boomsim with `args`, which must succeed, and returns its standard output.
fn run(args: &[&str]) -> String {
    let out = boomsim().args(args).output().expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn plan_form() -> (Design, Throw) {
    let starter = StarterArgs::default()
        .validate()
        .expect("the defaults are valid");
    let throw = starter.first_throw();
    let text = starter.to_toml(&throw, &[]);
    (
        Design::from_toml("new.toml", &text).expect("design new's default loads"),
        throw,
    )
}

fn cases() -> Vec<(String, Design, Throw)> {
    let mut out: Vec<(String, Design, Throw)> = ["classic2d", "tri3", "hex6"]
        .iter()
        .map(|n| {
            let d = design(n);
            let t = d.throw.expect("a sample throw");
            (n.to_string(), d, t)
        })
        .collect();
    let (d, t) = plan_form();
    out.push(("design new".to_string(), d, t));
    out
}

/// Every sample of `left` is `right`'s mirrored: Y and ψ negated, all else equal, bit for bit.
fn assert_mirrored(what: &str, right: &Flight, left: &Flight) {
    assert_eq!(
        right.samples.len(),
        left.samples.len(),
        "{what}: sample count"
    );
    assert_eq!(right.stop, left.stop, "{what}: stop");
    for (i, (r, l)) in right.samples.iter().zip(&left.samples).enumerate() {
        let at = format!("{what}, sample {i} at {} s", r.t_s);
        assert_eq!(
            l.position_m[0].to_bits(),
            r.position_m[0].to_bits(),
            "{at}: X"
        );
        assert_eq!(
            l.position_m[1].to_bits(),
            (-r.position_m[1]).to_bits(),
            "{at}: Y"
        );
        assert_eq!(
            l.position_m[2].to_bits(),
            r.position_m[2].to_bits(),
            "{at}: Z"
        );
        assert_eq!(l.direction_deg, -r.direction_deg, "{at}: direction");
        let same =
            |a: f64, b: f64, name: &str| assert_eq!(a.to_bits(), b.to_bits(), "{at}: {name}");
        same(l.t_s, r.t_s, "time");
        same(l.speed_m_s, r.speed_m_s, "speed");
        same(l.spin_hz, r.spin_hz, "spin");
        same(l.stand_up_deg, r.stand_up_deg, "stand-up");
        same(l.elevation_deg, r.elevation_deg, "elevation");
        same(l.incidence_deg, r.incidence_deg, "incidence");
        same(l.inflow_m_s, r.inflow_m_s, "inflow");
    }
    let (rs, ls) = (&right.summary, &left.summary);
    assert_eq!(ls.outcome, rs.outcome, "{what}: return");
    assert_eq!(ls.range_m, rs.range_m, "{what}: range");
    assert_eq!(ls.flight_time_s, rs.flight_time_s, "{what}: flight time");
    assert_eq!(
        ls.landing_distance_m, rs.landing_distance_m,
        "{what}: landing"
    );
    assert_eq!(
        ls.landing_point_m.map(|p| [p[0], -p[1]]),
        rs.landing_point_m,
        "{what}: landing point mirrored"
    );
    assert_eq!(
        ls.range_point_m[1], -rs.range_point_m[1],
        "{what}: range point"
    );
    assert_eq!(
        ls.catch.map(|c| c.position_m[1]),
        rs.catch.map(|c| -c.position_m[1]),
        "{what}: catch mirrored"
    );
}

#[test]
fn a_left_handed_flight_is_the_right_handed_one_mirrored_at_every_sample() {
    let models = [
        ("Hess", SimConfig::default()),
        ("rigid", SimConfig::rigid()),
    ];
    for (name, d, throw) in cases() {
        let b = d.boomerang();
        for (model, base) in &models {
            for inflow in [Inflow::None, Inflow::Momentum] {
                let config = SimConfig { inflow, ..*base };
                let sim = Simulator::new(&b, &config).expect("a simulator");
                let right = sim.fly(&throw).expect("the right-handed flight");
                let left_throw = Throw {
                    hand: Hand::Left,
                    ..throw
                };
                let left = sim.fly(&left_throw).expect("the left-handed flight");
                // Not a flight that stays on the axis: the mirror must show.
                assert!(
                    right.samples.iter().any(|s| s.position_m[1].abs() > 1.0),
                    "{name}: the flight leaves the wind's plane"
                );
                assert_mirrored(
                    &format!("{name}, {model}, inflow {}", inflow.name()),
                    &right,
                    &left,
                );
                let summary = sim.fly_summary(&left_throw).expect("the summary");
                assert_eq!(
                    summary, left.summary,
                    "{name}: fly_summary is fly's summary"
                );
            }
        }
    }
}

/// The command line: `--hand left` and `hand = "left"` in a throw file give the mirrored JSON
/// samples; a design file with `hand = "left"` is flown left-handed and written back with it.
#[test]
fn the_command_line_flies_left_handed_from_the_flag_and_the_files() {
    let json = |args: &[&str]| -> serde_json::Value {
        let args: Vec<&str> = ["simulate", "--format", "json"]
            .into_iter()
            .chain(args.iter().copied())
            .collect();
        serde_json::from_str(&run(&args)).expect("JSON")
    };
    let ys = |v: &serde_json::Value| -> Vec<f64> {
        v["samples"]
            .as_array()
            .expect("samples")
            .iter()
            .map(|s| s["position_m"][1].as_f64().expect("Y"))
            .collect()
    };
    let right = json(&["-d", "tri3"]);
    let left = json(&["-d", "tri3", "--hand", "left"]);
    let mirrored: Vec<f64> = ys(&right).iter().map(|y| -y).collect();
    assert_eq!(ys(&left), mirrored);
    assert_eq!(left["throw"]["hand"], "left");
    assert!(
        right["throw"].get("hand").is_none(),
        "a right-handed throw says nothing"
    );

    let dir = tempfile::tempdir().expect("a temporary folder");
    let throw_file = dir.path().join("left.toml");
    let mut t = design("tri3").throw.expect("tri3's throw");
    t.hand = Hand::Left;
    std::fs::write(&throw_file, t.to_toml()).expect("write");
    assert!(t.to_toml().contains("hand = \"left\""));
    let from_file = json(&["-d", "tri3", "-t", throw_file.to_str().expect("utf-8")]);
    assert_eq!(ys(&from_file), mirrored);
    // --hand wins over the file.
    let back = json(&[
        "-d",
        "tri3",
        "-t",
        throw_file.to_str().expect("utf-8"),
        "--hand",
        "right",
    ]);
    assert_eq!(ys(&back), ys(&right));

    let design_file = dir.path().join("lefty.toml");
    let text = std::fs::read_to_string(common::design_path("tri3")).expect("tri3.toml");
    let text = text.replacen("\n[defaults]", "\nhand = \"left\"\n\n[defaults]", 1);
    std::fs::write(&design_file, &text).expect("write");
    let from_design = json(&["-d", design_file.to_str().expect("utf-8")]);
    assert_eq!(ys(&from_design), mirrored);
    let d = Design::from_toml("lefty.toml", &text).expect("loads");
    assert_eq!(d.hand, Hand::Left);
    assert_eq!(d.throw.map(|t| t.hand), Some(Hand::Left));
    let written = d.to_design_file();
    assert_eq!(written.matches("hand = \"left\"").count(), 1, "{written}");
    let again = Design::from_toml("again.toml", &written).expect("reads back");
    assert_eq!(again.hand, Hand::Left);
    assert_eq!(again.throw, d.throw);

    // A left-handed design with a right-handed [throw] table is refused, naming the field.
    let clash = text.replacen("[throw]\n", "[throw]\nhand = \"right\"\n", 1);
    let err = Design::from_toml("clash.toml", &clash).expect_err("refused");
    assert!(err.to_string().contains("throw.hand"), "{err}");
}

/// `solve --hand left` finds the mirrored throw: the right-handed search's numbers thrown with
/// the left hand, whose flight is the right-handed one mirrored (library and command line).
#[test]
fn solve_left_handed_finds_the_mirrored_throw() {
    let d = design("tri3");
    let sim = Simulator::new(&d.boomerang(), &SimConfig::default()).expect("a simulator");
    let start = d.throw.expect("tri3's throw");
    let spec = SolveSpec::new(Goal::Catch);
    let right = solve(&sim, &start, &spec).expect("solves");
    let left = solve(
        &sim,
        &Throw {
            hand: Hand::Left,
            ..start
        },
        &spec,
    )
    .expect("solves");
    assert!(right.found && left.found);
    assert_eq!(left.throw.hand, Hand::Left);
    assert_eq!(
        Throw {
            hand: Hand::Right,
            ..left.throw
        },
        right.throw,
        "the same numbers"
    );
    let fr = sim.fly(&right.throw).expect("flies");
    let fl = sim.fly(&left.throw).expect("flies");
    assert_mirrored("tri3 solved", &fr, &fl);

    let text = run(&["solve", "-d", "tri3", "--hand", "left"]);
    assert!(text.contains("tri3, left-handed"), "{text}");
    assert!(text.contains("left of the wind"), "{text}");
}

/// The words: the text report says left-handed, the angle left of the wind and the landing on
/// the left; the figure's header names the hand and where it was launched; the plan sheet is
/// marked; the UI's header and status line say it after `o`.
#[test]
fn the_words_say_left_handed() {
    let right = run(&["simulate", "-d", "tri3"]);
    let left = run(&["simulate", "-d", "tri3", "--hand", "left"]);
    assert!(left.contains("design   tri3, left-handed (tri3)"), "{left}");
    assert!(
        left.contains("throw    left-handed: spin 27.0 Hz"),
        "{left}"
    );
    assert!(left.contains(", 80° left of the wind,"), "{left}");
    assert!(right.contains(", 80° to the wind,"), "{right}");
    assert!(right.contains("2.3 m right"), "{right}");
    assert!(left.contains("2.3 m left"), "{left}");

    let dir = tempfile::tempdir().expect("a temporary folder");
    run(&[
        "render",
        "-d",
        "tri3",
        "--hand",
        "left",
        "--figure",
        "top",
        "--format",
        "svg",
        "--out",
        dir.path().to_str().expect("utf-8"),
    ]);
    let text = std::fs::read_to_string(dir.path().join("tri3-top.svg")).expect("the SVG");
    assert!(text.contains("tri3, left-handed"), "header names the hand");
    assert!(
        text.contains("launched 80° left of the wind"),
        "and the side"
    );

    let plan = dir.path().join("plan.svg");
    run(&[
        "plan",
        "-d",
        &common::design_path("classic2d-plan"),
        "--hand",
        "left",
        "--out",
        plan.to_str().expect("utf-8"),
    ]);
    let text = std::fs::read_to_string(&plan).expect("the plan");
    assert!(text.contains("1:1 plan, left-handed"), "the plan is marked");

    let mut app = boomsim::tui::App::sample();
    app.update(boomsim::tui::Message::ToggleHand);
    app.settle();
    assert_eq!(app.throw.hand, Hand::Left);
    assert!(
        app.status.starts_with("left-handed: the flight mirrored"),
        "{}",
        app.status
    );
    let mut terminal = ratatui::Terminal::new(ratatui::backend::TestBackend::new(120, 40))
        .expect("a test backend");
    app.screen = ratatui::layout::Rect::new(0, 0, 120, 40);
    terminal
        .draw(|f| f.render_widget(&app, f.area()))
        .expect("draw");
    let buf = terminal.backend().buffer();
    let top: String = (0..buf.area.width).map(|x| buf[(x, 0)].symbol()).collect();
    assert!(top.contains("classic2d, left-handed"), "{top}");
    app.update(boomsim::tui::Message::Undo);
    assert_eq!(
        app.throw.hand,
        Hand::Right,
        "undo throws right-handed again"
    );
}

/// Why the reflection is right, at the level of the loads (PHYSICS.md section 3): the model has
/// no hand of its own. Mirror an element of classic2d (dihedral and twist included) through the
/// plane y = 0 of the flight frame: its centre, aerodynamic centre, span and chord axes and its
/// upper normal (all polar) become M v; its leading edge then faces a clockwise spin. Give it
/// the mirrored body's velocity relative to the air: V − W mirrored, plus the clockwise spin's
/// (−ω ẑ) × M r = M (ω ẑ × r). Then its lift and angle of attack are the same numbers, its force
/// is M f, and its torque about the COM is M r × M f = −M (r × f) (the torque, axial, flips the
/// other way): so dω/dt = T_z/I3 slows the clockwise spin as it slows the counter-clockwise one,
/// and dẑ/dt = T_in-plane/(I3 ω) turns the mirrored ẑ to M ẑ̇ — the mirrored flight. Checked at
/// every element, 12 phases and several flows, to 1e-12 relative.
#[test]
fn the_loads_of_a_mirrored_element_are_the_mirrored_loads() {
    use boomsim::aero::PhaseElement;
    use nalgebra::Vector3;
    let m = |v: Vector3<f64>| Vector3::new(v.x, -v.y, v.z);
    let b = design("classic2d").boomerang();
    let omega = 2.0 * std::f64::consts::PI * 21.0;
    let flows = [
        Vector3::new(-15.0, 0.0, -0.5),
        Vector3::new(-9.0, 0.0, -4.0),
        Vector3::new(-3.0, 1.2, -2.5),
    ];
    let close = |a: Vector3<f64>, b: Vector3<f64>, what: &str| {
        let scale = 1.0 + a.norm().max(b.norm());
        assert!((a - b).norm() <= 1e-12 * scale, "{what}: {a:?} vs {b:?}");
    };
    let mut checked = 0;
    for el in &b.elements {
        for k in 0..12 {
            let e = PhaseElement::new(el, 2.0 * std::f64::consts::PI * k as f64 / 12.0);
            let mirrored = PhaseElement {
                position: m(e.position),
                spin_velocity: m(e.spin_velocity),
                normal: m(e.normal),
                chord_axis: m(e.chord_axis),
                span_axis: m(e.span_axis),
                aero_centre: m(e.aero_centre),
                ..e
            };
            // The mirrored leading edge faces the clockwise spin: ĉ' · (−ẑ × r') > 0 wherever
            // ĉ · (ẑ × r) > 0.
            let cw = -Vector3::z().cross(&mirrored.position);
            assert_eq!(
                (mirrored.chord_axis.dot(&cw) > 0.0),
                (e.chord_axis.dot(&e.spin_velocity) > 0.0)
            );
            for flow in flows {
                let u = flow + omega * e.spin_velocity;
                // The clockwise spin's velocity at M r: (−ω ẑ) × M r.
                let u_mirrored = m(flow) - omega * Vector3::z().cross(&mirrored.position);
                close(u_mirrored, m(u), "the mirrored body's velocity is M u");
                let (Some(l), Some(lm)) = (e.load(&u, 1.2), mirrored.load(&u_mirrored, 1.2)) else {
                    panic!("both have flow");
                };
                assert!((l.lift - lm.lift).abs() <= 1e-12 * (1.0 + l.lift.abs()));
                assert!((l.attack_rad - lm.attack_rad).abs() <= 1e-12);
                close(lm.force, m(l.force), "force");
                let torque = e.aero_centre.cross(&l.force);
                let torque_m = mirrored.aero_centre.cross(&lm.force);
                close(torque_m, -m(torque), "torque");
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 11 * 12 * 3);
}
