//! The designs shipped in `designs/`, compiled into the binary so that `--design classic2d`
//! works from any folder.

/// Names of the built-in designs, the default first.
pub const NAMES: [&str; 3] = ["classic2d", "tri3", "hex6"];

/// The default design.
pub const DEFAULT: &str = "classic2d";

/// The TOML text of a built-in design.
pub fn text(name: &str) -> Option<&'static str> {
    match name {
        "classic2d" => Some(include_str!("../../designs/classic2d.toml")),
        "tri3" => Some(include_str!("../../designs/tri3.toml")),
        "hex6" => Some(include_str!("../../designs/hex6.toml")),
        _ => None,
    }
}
