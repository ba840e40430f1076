//! Helpers shared by the integration tests: the shipped designs read from `designs/` on disk
//! (so the tests check the files a user edits, not only the copies compiled into the binary).
#![allow(dead_code)]

pub mod starts;

use boomsim::design::Boomerang;
use boomsim::design::Design;
use boomsim::sim::{Flight, Preset, SimConfig, Simulator, Throw};

/// The path of a shipped design file.
pub fn design_path(name: &str) -> String {
    format!("{}/designs/{name}.toml", env!("CARGO_MANIFEST_DIR"))
}

/// A shipped design, read from `designs/NAME.toml`.
pub fn design(name: &str) -> Design {
    let path = design_path(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
    Design::from_toml(&path, &text).unwrap_or_else(|e| panic!("{e}"))
}

/// The design's own throw flown with `preset`.
pub fn fly(design: &Design, preset: Preset) -> Flight {
    let throw = design.throw.expect("shipped designs carry a throw");
    simulate(&design.boomerang(), &throw, &SimConfig::preset(preset))
}

/// Flies `throw` through a [`Simulator`], panicking with the error if the settings are refused
/// or the flight fails.
pub fn simulate(boomerang: &Boomerang, throw: &Throw, config: &SimConfig) -> Flight {
    Simulator::new(boomerang, config)
        .unwrap_or_else(|e| panic!("{e}"))
        .fly(throw)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Asserts `|actual − expected| ≤ tol`, printing both.
#[track_caller]
pub fn assert_close(what: &str, actual: f64, expected: f64, tol: f64) {
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: got {actual}, expected {expected} ± {tol}"
    );
}

/// The boomsim binary, ready for arguments (assert_cmd's `Command`).
pub fn boomsim() -> assert_cmd::Command {
    assert_cmd::Command::cargo_bin("boomsim").expect("the boomsim binary is built for the tests")
}
