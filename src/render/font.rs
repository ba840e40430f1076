//! The bundled font: DejaVu Sans (Bitstream Vera licence, from the `dejavu` crate, compiled into
//! the binary), registered with plotters as "sans-serif" once per process. Every figure's text,
//! axis labels included, is drawn with it, so no machine font ever enters a figure.

use std::sync::Once;

use plotters::style::{FontStyle, register_font};

/// The family name the figures ask for.
pub const FAMILY: &str = "sans-serif";

/// The bundled font's own family name, which resvg and svg2pdf map [`FAMILY`] to.
pub const DEJAVU: &str = "DejaVu Sans";

static REGISTER: Once = Once::new();

/// Registers DejaVu Sans (regular and bold) as [`FAMILY`]; later calls do nothing.
pub fn register() {
    REGISTER.call_once(|| {
        // The bytes are a fixed, valid TrueType file compiled in: a failure is a build defect.
        let ok = register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular()).is_ok()
            && register_font(FAMILY, FontStyle::Bold, dejavu::sans::bold()).is_ok();
        assert!(ok, "the bundled DejaVu Sans font is valid");
    });
}
