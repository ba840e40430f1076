//! The README's arm-wake figure: tri3 and hex6 (two tri3s joined at the centre) flying tri3's
//! sample throw with Hess's model and the momentum inflow (PHYSICS.md section 11), drawn by the
//! compare figure with the two designs as its sides. Without inflow the two paths are one.
//! Run with `cargo run --release --example arm_wake [OUT.png]` (default
//! `docs/arm-wake-tri3-hex6.png`).

use boomsim::design::Design;
use boomsim::render::{CompareReport, FigureOptions, encode_png, render_compare_rgb};
use boomsim::sim::compare::{Comparison, separation};
use boomsim::sim::{Inflow, SimConfig, Simulator};

fn main() -> anyhow::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/arm-wake-tri3-hex6.png".to_string());
    let tri3 = Design::builtin("tri3").expect("a built-in design");
    let hex6 = Design::builtin("hex6").expect("a built-in design");
    let throw = tri3.throw.expect("tri3 carries its sample throw");
    let config = SimConfig {
        inflow: Inflow::Momentum,
        ..SimConfig::default()
    };
    let a = Simulator::new(&tri3.boomerang(), &config)?.fly(&throw)?;
    let b = Simulator::new(&hex6.boomerang(), &config)?.fly(&throw)?;
    let comparison = Comparison {
        hess_config: config,
        rigid_config: config,
        separation: separation(&a, &b),
        hess: a,
        rigid: b,
    };
    let boomerang = tri3.boomerang();
    let report = CompareReport {
        design_name: "tri3 against hex6 in the arm wake (Hess, momentum inflow)",
        boomerang: &boomerang,
        throw: &throw,
        comparison: &comparison,
        labels: Some(["tri3", "hex6"]),
    };
    let image = render_compare_rgb(&report, &FigureOptions::default())?;
    std::fs::write(&out, encode_png(&image)?)?;
    println!("{out}");
    Ok(())
}
