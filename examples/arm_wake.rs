//! The README's arm-wake figure: tri3 and hex6 (two tri3s joined at the centre) flying tri3's
//! sample throw with Hess's model and the momentum inflow (PHYSICS.md section 11), drawn by the
//! compare figure with the two designs as its sides. Without inflow the two paths are one.
//! Run with `cargo run --release --example arm_wake [OUT.png]` (default
//! `docs/arm-wake-tri3-hex6.png`). The figure tests include this file to check that the README's
//! image is what [`draw`] draws now.

use boomsim::design::Design;
use boomsim::render::{CompareReport, FigureOptions, Render, encode_png};
use boomsim::sim::{Inflow, SimConfig};
use boomsim::study::compare::{Side, compare_sides};

#[allow(dead_code)]
fn main() -> anyhow::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/arm-wake-tri3-hex6.png".to_string());
    std::fs::write(&out, encode_png(&draw()?)?)?;
    println!("{out}");
    Ok(())
}

/// The figure, as the README shows it.
pub fn draw() -> anyhow::Result<image::RgbImage> {
    let tri3 = Design::builtin("tri3").expect("a built-in design");
    let hex6 = Design::builtin("hex6").expect("a built-in design");
    let throw = tri3.throw.expect("tri3 carries its sample throw");
    let config = SimConfig {
        inflow: Inflow::Momentum,
        ..SimConfig::default()
    };
    let (a, b) = (tri3.boomerang(), hex6.boomerang());
    let comparison = compare_sides(
        &throw,
        [
            Side {
                label: "tri3",
                boomerang: &a,
                config,
            },
            Side {
                label: "hex6",
                boomerang: &b,
                config,
            },
        ],
    )?;
    let report = CompareReport {
        design_name: "In the arm wake (Hess's model, momentum inflow)",
        boomerang: &a,
        throw: &throw,
        comparison: &comparison,
    };
    Ok(report.rgb(&FigureOptions::default())?)
}
