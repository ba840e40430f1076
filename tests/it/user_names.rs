//! One rule for every name a user gives (issue 33, items 3 and 7): a design's, an arm's and a
//! weight's name, a description and a label may hold no control character, bidi control, line
//! separator or noncharacter (U+FFFE and U+FFFF are not allowed in XML); an arm's or a weight's
//! name must also be typeable before a value's name (`NAME.twist=1`) and head CSV columns of its
//! own: not empty, not `all`, no `.`, `,` or `=`, no leading or trailing space, and unique among
//! the arms and weights once `-` is spelt `_` as the columns spell it.

use std::path::Path;
use std::process::Output;

use crate::common::boomsim;

/// The issue's `TWO`: two 30 cm plan-form arms at a 105° elbow, `lift` and `dingle`.
const TWO: &str = r#"name = "t"
[material]
name = "birch-ply"
thickness_mm = 6
[defaults]
alpha_s_forward_deg = 4.0
alpha_s_backward_deg = 0.5
stall_deg = 10.0
drag_chordwise = 0.025
drag_spanwise = 0.01
[throw]
spin_hz = 14.0
speed_m_s = 15.0
wind_angle_deg = 85
layover_deg = 41
aim_deg = 16
[hub]
elbow_deg = 105
[[arm]]
name = "lift"
[arm.plan]
length_cm = 30
chord_cm = 5
strips_start_cm = 2.42
[[arm]]
name = "dingle"
[arm.plan]
length_cm = 30
chord_cm = 5
strips_start_cm = 2.42
"#;

/// A weight at 0.9 of `arm`, its `name` line as given (or none).
fn weight(name: Option<&str>, arm: &str) -> String {
    let name = name.map_or(String::new(), |n| format!("name = \"{n}\"\n"));
    format!("[[weight]]\n{name}mass_g = 3\narm = \"{arm}\"\nalong = 0.9\n")
}

fn write(dir: &Path, text: &str) -> String {
    let path = dir.join("d.toml");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn run(dir: &Path, args: &[&str]) -> Output {
    boomsim().current_dir(dir).args(args).output().unwrap()
}

/// `design show` of `text` must be refused (status 1, nothing on stdout); its error.
fn refused(dir: &Path, text: &str) -> String {
    let design = write(dir, text);
    let o = run(dir, &["design", "show", "--design", &design]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "{text}\n{err}");
    assert!(o.stdout.is_empty(), "{text}");
    err
}

#[test]
fn a_weight_name_with_an_escape_is_refused_before_anything_is_printed_or_written() {
    // Regression: `design show` printed the raw clear-screen escape, `plan --out w.svg` wrote
    // invalid XML with exit 0 and `plan --out w.pdf` failed with an SVG parse error.
    let dir = tempfile::tempdir().unwrap();
    let text = format!("{TWO}{}", weight(Some("co\\u001b[2Jin"), "dingle"));
    let err = refused(dir.path(), &text);
    assert!(
        err.contains("`weight[0].name`: contains the control character U+001B (character 3)"),
        "{err}"
    );
    for out in ["w.svg", "w.pdf"] {
        let o = run(dir.path(), &["plan", "--design", "d.toml", "--out", out]);
        assert_eq!(o.status.code(), Some(1), "{out}");
        assert!(!dir.path().join(out).exists(), "{out}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("U+001B") && !err.contains("SVG"), "{err}");
    }
}

#[test]
fn characters_xml_does_not_allow_are_refused_in_every_name() {
    // Regression: U+FFFE and U+FFFF passed the design and arm name checks, and then `render`
    // failed with "cannot turn the figure's vector drawing into pixels or PDF" (PNG, PDF) or
    // wrote invalid XML (SVG).
    let dir = tempfile::tempdir().unwrap();
    for (code, kind) in [
        ("FFFE", "noncharacter"),
        ("FFFF", "noncharacter"),
        ("2028", "line separator"),
        ("0007", "control character"),
        ("202E", "bidirectional-text control"),
    ] {
        let c = format!("\\u{code}");
        let cases = [
            (
                TWO.replacen("name = \"t\"", &format!("name = \"a{c}b\""), 1),
                "`name`",
            ),
            (
                TWO.replacen("name = \"lift\"", &format!("name = \"a{c}b\""), 1),
                "`arm[0].name`",
            ),
            (
                format!("{TWO}{}", weight(Some(&format!("a{c}b")), "lift")),
                "`weight[0].name`",
            ),
            (
                TWO.replacen(
                    "name = \"t\"",
                    &format!("name = \"t\"\ndescription = \"a{c}b\""),
                    1,
                ),
                "`description`",
            ),
        ];
        for (text, field) in cases {
            let err = refused(dir.path(), &text);
            assert!(
                err.contains(&format!(
                    "{field}: contains the {kind} U+{code} (character 2)"
                )),
                "{field} {code}: {err}"
            );
        }
        // `render` (all three formats) is refused the same way, writing nothing.
        let design = write(
            dir.path(),
            &TWO.replacen("name = \"t\"", &format!("name = \"a{c}b\""), 1),
        );
        for format in ["png", "svg", "pdf"] {
            let o = run(
                dir.path(),
                &[
                    "render", "--design", &design, "--figure", "top", "--format", format, "--out",
                    "figs",
                ],
            );
            assert_eq!(o.status.code(), Some(1), "{format}");
            let err = String::from_utf8_lossy(&o.stderr);
            assert!(err.contains(&format!("U+{code}")), "{err}");
            assert!(!dir.path().join("figs").exists());
        }
    }
    // A label and `design new --name` follow the same rule.
    let o = run(dir.path(), &["compare", "--label-a", "a\u{1b}b"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains(
            "`--label-a` = \"a\\u{1b}b\": contains the control character U+001B (character 2)"
        ),
        "{err}"
    );
    let o = run(dir.path(), &["design", "new", "--name", "a\u{FFFF}"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("--name") && err.contains("U+FFFF"), "{err}");
}

#[test]
fn printable_unicode_names_load_and_draw_as_valid_svg() {
    let dir = tempfile::tempdir().unwrap();
    let text = TWO
        .replacen("name = \"t\"", "name = \"Bumerang Ä 日本 \u{200B}z\"", 1)
        .replacen("name = \"lift\"", "name = \"Flügel\"", 1)
        + &weight(Some("münze"), "dingle");
    let design = write(dir.path(), &text);
    let o = run(dir.path(), &["plan", "--design", &design, "--out", "p.svg"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.path().join("p.svg")).unwrap();
    assert!(svg.contains("münze") && svg.contains("Flügel"), "{svg}");
    usvg::Tree::from_str(&svg, &usvg::Options::default()).expect("valid SVG");
}

#[test]
fn names_that_collide_or_cannot_be_typed_are_refused() {
    // Regression: an arm named `all` was shadowed (`--tune all.length=25` shortened only that
    // arm), `x,y` broke the CSV header, `k=1` could not be tuned, `ab-c` and `ab_c` gave two
    // columns named `ab_c.twist_deg`, weights could repeat a name (`--tune coin.mass=10`
    // changed the first), `weight2` collided with an unnamed second weight's automatic name,
    // and an empty weight name was addressed as `.mass`.
    let dir = tempfile::tempdir().unwrap();
    let arm = |name: &str| TWO.replacen("name = \"lift\"", &format!("name = \"{name}\""), 1);
    let cases: Vec<(String, &str)> = vec![
        (arm("all"), "`arm[0].name`: `all` means every arm"),
        (arm("x,y"), "`arm[0].name`: `x,y` holds `,`"),
        (arm("k=1"), "`arm[0].name`: `k=1` holds `=`"),
        (arm("a.b"), "`arm[0].name`: `a.b` holds `.`"),
        (
            arm(" lift"),
            "`arm[0].name`: ` lift` starts or ends with a space",
        ),
        (arm(""), "`arm[0].name`: every arm needs a name"),
        (
            arm("ab-c").replacen("name = \"dingle\"", "name = \"ab_c\"", 1),
            "`arm[1].name`: `ab_c` and arm `ab-c` are one name in the CSV and JSON columns",
        ),
        (
            arm("dingle"),
            "`arm[1].name`: two arms are named `dingle`: arm names must be unique",
        ),
        (
            format!(
                "{TWO}{}{}",
                weight(Some("coin"), "lift"),
                weight(Some("coin"), "dingle")
            ),
            "`weight[1].name`: two weights are named `coin`",
        ),
        (
            format!(
                "{TWO}{}{}",
                weight(Some("weight2"), "lift"),
                weight(None, "dingle")
            ),
            "`weight[1]`: this weight has no name, so it is called `weight2`, as weight `weight2` is",
        ),
        (
            format!("{TWO}{}", weight(Some(""), "lift")),
            "`weight[0].name`: every weight needs a name",
        ),
        (
            format!("{TWO}{}", weight(Some("all"), "lift")),
            "`weight[0].name`: `all` means every arm",
        ),
        (
            format!("{TWO}{}", weight(Some("lift"), "lift")),
            "`weight[0].name`: arm `lift` has this name too",
        ),
        (
            format!("{TWO}{}", weight(Some("co,in"), "lift")),
            "`weight[0].name`: `co,in` holds `,`",
        ),
    ];
    for (text, expected) in cases {
        let err = refused(dir.path(), &text);
        assert!(err.contains(expected), "{expected}\n{err}");
    }
    // Named weights and unnamed ones with their own automatic names still load.
    let text = format!(
        "{TWO}{}{}{}",
        weight(Some("coin"), "lift"),
        weight(None, "dingle"),
        weight(Some("tape-1"), "dingle")
    );
    let design = write(dir.path(), &text);
    let o = run(
        dir.path(),
        &[
            "simulate",
            "--design",
            &design,
            "--tune",
            "weight2.mass=4",
            "--tune",
            "coin.mass=5",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
