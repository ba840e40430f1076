//! What an installed binary wants beside it: `boomsim completions SHELL` and `boomsim man`,
//! both generated from the clap definitions. They must cover every command (a command added
//! later is completed and has its page without anyone remembering to), and be the same bytes on
//! every run, so packagers can ship them.

use crate::common::boomsim;

fn stdout_of(args: &[&str]) -> Vec<u8> {
    let out = boomsim().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// The commands `boomsim --help` lists (its "Commands:" block), `help` aside.
fn commands() -> Vec<String> {
    let help = String::from_utf8(stdout_of(&["--help"])).unwrap();
    let block = help
        .split("Commands:\n")
        .nth(1)
        .expect("--help lists the commands");
    let names: Vec<String> = block
        .lines()
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|n| *n != "help")
        .map(str::to_string)
        .collect();
    assert!(names.len() >= 10, "{names:?}");
    names
}

#[test]
fn every_shell_completes_every_command() {
    let commands = commands();
    for shell in ["bash", "zsh", "fish", "powershell", "elvish"] {
        let script = String::from_utf8(stdout_of(&["completions", shell])).unwrap();
        for cmd in &commands {
            assert!(script.contains(cmd.as_str()), "{shell}: no `{cmd}`");
        }
        // A flag of a sub-command, not only the names.
        assert!(script.contains("wind-angle"), "{shell}: no --wind-angle");
        assert_eq!(
            script.as_bytes(),
            stdout_of(&["completions", shell]),
            "{shell}: same bytes every run"
        );
    }
    let refused = boomsim().args(["completions", "tcsh"]).output().unwrap();
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("possible values"));
}

#[test]
fn the_manual_has_a_page_for_every_command_and_the_same_bytes_every_run() {
    let top = String::from_utf8(stdout_of(&["man"])).unwrap();
    assert!(
        top.contains(".TH boomsim 1"),
        "{}",
        &top[..top.len().min(300)]
    );
    for cmd in commands() {
        assert!(top.contains(&cmd), "boomsim(1) names `{cmd}`");
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("man1");
    let said = String::from_utf8(stdout_of(&["man", "--out", out.to_str().unwrap()])).unwrap();
    let listed: Vec<&str> = said.lines().collect();
    assert_eq!(listed[0], out.join("boomsim.1").to_str().unwrap(), "{said}");
    assert_eq!(
        listed.len(),
        std::fs::read_dir(&out).unwrap().count(),
        "every page written is listed, one a line"
    );
    let page = |name: &str| std::fs::read(out.join(name)).unwrap_or_else(|_| panic!("{name}"));
    assert_eq!(
        page("boomsim.1"),
        top.as_bytes(),
        "the folder's top page is the printed one"
    );
    for cmd in commands() {
        let text = String::from_utf8(page(&format!("boomsim-{cmd}.1"))).unwrap();
        assert!(text.contains(&format!(".TH boomsim-{cmd} 1")), "{cmd}");
    }
    // Nested commands have their own pages, with their options.
    let new = String::from_utf8(page("boomsim-design-new.1")).unwrap();
    assert!(new.contains("elbow"), "design new's page lists its flags");
    assert_eq!(stdout_of(&["man"]), top.as_bytes(), "same bytes every run");
}

/// Regression: `boomsim completions bash > /dev/full` panicked inside clap_complete (exit 101).
/// Standard output's failures are errors like everywhere else (exit 1, said on stderr), and a
/// reader that closes the pipe early (`| head`) ends it quietly.
#[cfg(target_os = "linux")]
#[test]
fn a_full_or_closed_standard_output_is_reported_not_a_panic() {
    use std::io::Read;
    use std::process::Stdio;
    for args in [&["completions", "bash"][..], &["man"]] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_boomsim"))
            .args(args)
            .stdout(full)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.contains("cannot write to standard output") && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_boomsim"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = [0u8; 16];
        child.stdout.take().unwrap().read_exact(&mut first).unwrap();
        let out = child.wait_with_output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        assert!(out.stderr.is_empty(), "{args:?}: {:?}", out.stderr);
    }
}
