//! What "comes back" means, the same in every output (README, "Comes back: one definition"): a
//! flight comes back only when it is caught, or comes down, within half its range of the
//! thrower. hex6 with the arm wake came down near its farthest point (through the catch band
//! 18.5 m out after a range of 19.2 m): the text, the JSON and the figures say it does not come
//! back, and never call it caught.

use crate::common;

use common::boomsim;

fn run(dir: &std::path::Path, args: &[&str]) -> String {
    let out = boomsim().current_dir(dir).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

const HEX6_WAKE: [&str; 4] = ["--design", "hex6", "--inflow", "momentum"];

#[test]
fn hex6_with_the_wake_is_not_said_to_come_back_in_text_json_or_a_figure() {
    let dir = tempfile::tempdir().unwrap();
    let all = run(dir.path(), &[&["simulate"][..], &HEX6_WAKE].concat());
    // The events score what their rules score: MTA counts a catch anywhere inside its circle.
    let (text, events) = all.split_once("\nevents").expect("an events section");
    assert!(events.contains("MTA              4.0 s"), "{events}");
    assert!(
        text.contains(
            "comes back       does not come back: catchable 18.5 m from the thrower, past half its 19.2 m range\n"
        ),
        "{text}"
    );
    assert!(!text.contains("caught 18.5"), "{text}");
    assert!(
        text.contains("catch            none that comes back (through the band 18.5 m"),
        "{text}"
    );

    let json = run(
        dir.path(),
        &[&["simulate"][..], &HEX6_WAKE, &["--format", "json"]].concat(),
    );
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let outcome = &v["summary"]["outcome"];
    assert_eq!(outcome["kind"], "not_back", "{outcome}");
    assert_eq!(outcome["catchable"], true, "{outcome}");
    let (d, range) = (
        outcome["distance_m"].as_f64().unwrap(),
        outcome["range_m"].as_f64().unwrap(),
    );
    assert!(
        (d - 18.5).abs() < 0.05 && (range - 19.2).abs() < 0.05,
        "{outcome}"
    );

    for figure in ["top", "side"] {
        run(
            dir.path(),
            &[
                &["render"][..],
                &HEX6_WAKE,
                &["--figure", figure, "--format", "svg"],
            ]
            .concat(),
        );
        let svg =
            std::fs::read_to_string(dir.path().join(format!("output/hex6-{figure}.svg"))).unwrap();
        assert!(svg.contains("does not come back"), "{figure}: {svg}");
        assert!(
            !svg.contains("caught 18.5") && !svg.contains("catch, 18.5"),
            "{figure}: {svg}"
        );
    }
}

/// The same throw without the wake comes back, caught, as before.
#[test]
fn hex6_without_the_wake_still_comes_back() {
    let dir = tempfile::tempdir().unwrap();
    let text = run(dir.path(), &["simulate", "--design", "hex6"]);
    assert!(
        text.contains("comes back       caught 1.8 m from the thrower\n"),
        "{text}"
    );
}
