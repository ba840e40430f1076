//! Property test over the command line (issue 16): random commands — `simulate`, `scatter`,
//! `map`, `solve`, `design show` — with the new names and the old spellings mixed, values in and
//! out of range, under random `RAYON_NUM_THREADS`, `COLUMNS`, `NO_COLOR` and `TERM`. Every run
//! must end one of three ways: success (its JSON parses, an old spelling's note is on stderr), a
//! refusal by boomsim (status 1, `error: …`), or clap's refusal of the command line (status 2,
//! `error: …`). A panic, a signal, or another status fails the test.
//!
//! 24 cases run in `cargo test` (each starts the binary); `BOOMSIM_COMMAND_CASES=500 cargo test
//! --test it any_command` runs more.

use proptest::prelude::*;

use crate::common::boomsim;

fn cases() -> u32 {
    std::env::var("BOOMSIM_COMMAND_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(24)
}

/// A generated run: the arguments, the environment, whether an old spelling is among the
/// arguments, and whether success prints JSON on standard output.
#[derive(Debug, Clone)]
struct Run {
    args: Vec<String>,
    env: Vec<(&'static str, String)>,
    old_spelling: bool,
    json_out: bool,
}

/// A count, mostly in range, sometimes out (0, negative, not a number).
fn count(hi: u64) -> impl Strategy<Value = String> {
    prop_oneof![
        6 => (1..=hi).prop_map(|n| n.to_string()),
        1 => Just("0".to_string()),
        1 => (-5i64..0).prop_map(|n| n.to_string()),
        1 => Just("1.5".to_string()),
    ]
}

/// A distance in metres, mostly in range.
fn metres() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => (0.0f64..30.0).prop_map(|v| format!("{v:.2}")),
        1 => Just("-1".to_string()),
        1 => Just("1e9".to_string()),
        1 => Just("nan".to_string()),
    ]
}

fn format_of(formats: &'static [&'static str]) -> impl Strategy<Value = Option<&'static str>> {
    prop::option::of(prop::sample::select(formats))
}

fn simulate() -> impl Strategy<Value = Run> {
    (
        prop::option::of((any::<bool>(), count(40))),
        prop::option::of(metres()),
        format_of(&["text", "json", "csv"]),
        prop::option::of((0.3f64..4.0).prop_map(|t| format!("{t:.2}"))),
    )
        .prop_map(|(scatter, within, format, t_max)| {
            let mut args = vec!["simulate".to_string()];
            let mut old_spelling = false;
            if let Some((old, n)) = scatter {
                old_spelling = old;
                args.extend([if old { "--scatter" } else { "--throws" }.to_string(), n]);
            }
            push_opt(&mut args, "--within", within);
            push_opt(&mut args, "--format", format.map(str::to_string));
            push_opt(&mut args, "--t-max", t_max);
            Run {
                json_out: format == Some("json"),
                args,
                env: Vec::new(),
                old_spelling,
            }
        })
}

fn scatter() -> impl Strategy<Value = Run> {
    (
        any::<bool>(),
        count(40),
        prop::option::of(metres()),
        format_of(&["text", "json", "csv"]),
    )
        .prop_map(|(old, n, within, format)| {
            let mut args = vec![
                "scatter".to_string(),
                if old { "-n" } else { "--throws" }.to_string(),
                n,
                "--t-max".to_string(),
                "3".to_string(),
            ];
            push_opt(&mut args, "--within", within);
            push_opt(&mut args, "--format", format.map(str::to_string));
            Run {
                json_out: format == Some("json"),
                args,
                env: Vec::new(),
                old_spelling: old,
            }
        })
}

fn map() -> impl Strategy<Value = Run> {
    (
        prop::collection::vec(
            prop::sample::select(
                &[
                    "catch",
                    "range",
                    "time-aloft",
                    "height",
                    "landing",
                    "forgiveness",
                    "speed",
                ][..],
            ),
            1..=3,
        ),
        count(3),
        prop::option::of(prop::sample::select(
            &["maps", "m.csv", "maps/", "m.json"][..],
        )),
        format_of(&["csv", "json", "svg"]),
    )
        .prop_map(|(values, throws, out, format)| {
            let mut args: Vec<String> = [
                "map",
                "--x",
                "layover=30:50:2",
                "--y",
                "aim=5:15:2",
                "--t-max",
                "3",
                "--throws",
            ]
            .map(str::to_string)
            .to_vec();
            args.push(throws);
            // Several values go to files in a folder, one value (repeated or not) to stdout.
            let one_value = values.iter().all(|v| *v == values[0]);
            for v in values {
                args.extend(["--value".to_string(), v.to_string()]);
            }
            push_opt(&mut args, "--out", out.map(str::to_string));
            push_opt(&mut args, "--format", format.map(str::to_string));
            Run {
                json_out: one_value && out.is_none() && format == Some("json"),
                args,
                env: Vec::new(),
                old_spelling: false,
            }
        })
}

fn solve() -> impl Strategy<Value = Run> {
    (
        prop::sample::select(&["catch", "time-aloft", "aussie"][..]),
        prop::option::of((any::<bool>(), metres())),
        prop::option::of((any::<bool>(), count(6))),
        (5u32..25).prop_map(|n| n.to_string()),
    )
        .prop_map(|(goal, within, robust, flights)| {
            let mut args: Vec<String> = ["solve", "--format", "json", "--goal", goal]
                .map(str::to_string)
                .to_vec();
            let mut old_spelling = false;
            if let Some((old, m)) = within {
                old_spelling |= old;
                args.extend([
                    if old { "--within" } else { "--aloft-within" }.to_string(),
                    m,
                ]);
            }
            if let Some((old, n)) = robust {
                old_spelling |= old;
                args.push("--robust".to_string());
                args.extend([
                    if old { "--robust-throws" } else { "--throws" }.to_string(),
                    n,
                ]);
            }
            args.extend(["--max-flights".to_string(), flights]);
            Run {
                json_out: true,
                args,
                env: Vec::new(),
                old_spelling,
            }
        })
}

fn design_show() -> impl Strategy<Value = Run> {
    (
        prop::sample::select(&["classic2d", "tri3", "hex6", "tri4", "no/such.toml"][..]),
        any::<bool>(),
        prop::option::of(any::<bool>()),
    )
        .prop_map(|(name, old_name, json)| {
            let mut args = vec!["design".to_string(), "show".to_string()];
            if old_name {
                args.push(name.to_string());
            } else {
                args.extend(["--design".to_string(), name.to_string()]);
            }
            let old_json = json == Some(true);
            match json {
                Some(true) => args.push("--json".to_string()),
                Some(false) => args.extend(["--format".to_string(), "json".to_string()]),
                None => {}
            }
            Run {
                json_out: json.is_some(),
                args,
                env: Vec::new(),
                old_spelling: old_name || old_json,
            }
        })
}

fn push_opt(args: &mut Vec<String>, flag: &str, value: Option<String>) {
    if let Some(v) = value {
        args.extend([flag.to_string(), v]);
    }
}

/// The environment a user may have: thread counts of every kind, odd terminal widths, colour
/// switched off, dumb terminals.
fn env() -> impl Strategy<Value = Vec<(&'static str, String)>> {
    (
        prop::option::of(prop::sample::select(
            &["1", "2", "0", "x", "99999999999"][..],
        )),
        prop::option::of(prop::sample::select(&["0", "10", "300", "-5", "x"][..])),
        prop::option::of(prop::sample::select(&["", "1"][..])),
        prop::option::of(prop::sample::select(&["dumb", "xterm-256color", ""][..])),
    )
        .prop_map(|(threads, columns, no_color, term)| {
            [
                ("RAYON_NUM_THREADS", threads),
                ("COLUMNS", columns),
                ("NO_COLOR", no_color),
                ("TERM", term),
            ]
            .into_iter()
            .filter_map(|(k, v)| v.map(|v| (k, v.to_string())))
            .collect()
        })
}

fn any_run() -> impl Strategy<Value = Run> {
    (
        prop_oneof![simulate(), scatter(), map(), solve(), design_show()],
        env(),
    )
        .prop_map(|(mut run, env)| {
            run.env = env;
            run
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn any_command_succeeds_or_is_refused_by_name(run in any_run()) {
        let dir = tempfile::tempdir().unwrap();
        let mut cmd = boomsim();
        cmd.current_dir(dir.path()).args(&run.args);
        for (k, v) in &run.env {
            cmd.env(k, v);
        }
        let out = cmd.output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        prop_assert!(!stderr.contains("panicked"), "{run:?}: {stderr}");
        let code = out.status.code();
        prop_assert!(matches!(code, Some(0..=2)), "{run:?}: status {:?}: {stderr}", out.status);
        match code {
            Some(0) => {
                if run.old_spelling {
                    prop_assert!(stderr.contains("warning: `"), "{run:?}: no note: {stderr}");
                }
                if run.json_out {
                    let parsed: Result<serde_json::Value, _> = serde_json::from_slice(&out.stdout);
                    prop_assert!(parsed.is_ok(), "{run:?}: broken JSON");
                }
            }
            // solve reports its best throw and exits 1 when the goal is not met.
            Some(1) if run.args[0] == "solve" && !out.stdout.is_empty() => {
                let parsed: Result<serde_json::Value, _> = serde_json::from_slice(&out.stdout);
                prop_assert!(parsed.is_ok(), "{run:?}: broken JSON");
                prop_assert!(stderr.contains("error: best found"), "{run:?}: {stderr}");
            }
            _ => {
                prop_assert!(
                    stderr.starts_with("error: ") || stderr.contains("\nerror: "),
                    "{run:?}: a refusal without an error line: {stderr}"
                );
            }
        }
    }
}
