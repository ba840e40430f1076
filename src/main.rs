//! The `boomsim` binary: everything is in the library's `cli` module.

use std::process::ExitCode;

fn main() -> ExitCode {
    boomsim::cli::main()
}
