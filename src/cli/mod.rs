//! The command line: clap definitions, and the one place where raw arguments and files become a
//! validated [`Scenario`] (design, throw, simulation settings). This layer, and the terminal UI's
//! save, are the only code that touches the filesystem.

mod design_cmd;
mod render_cmd;
mod scenario;
mod simulate;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub use scenario::{Scenario, ScenarioArgs};

/// boomsim: a boomerang flight simulator.
#[derive(Debug, Parser)]
#[command(name = "boomsim", version, about, long_about = None, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

// Parsed once per run: the size of the variants does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Subcommand)]
enum Command {
    /// Simulate a flight and print its summary (text), or write it with its time series (json, csv).
    Simulate(simulate::SimulateArgs),
    /// Simulate a flight and write its figures as PNG (or SVG) files.
    Render(render_cmd::RenderArgs),
    /// List or inspect designs.
    #[command(subcommand)]
    Design(design_cmd::DesignCommand),
}

/// The options of a command as clap fills them in when none are given.
fn default_args<T: clap::Args + clap::FromArgMatches>() -> T {
    let cmd = T::augment_args(clap::Command::new("boomsim"));
    T::from_arg_matches(&cmd.get_matches_from(["boomsim"])).expect("defaults parse")
}

/// Parses the command line, runs the command, and prints the error chain on failure.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Design(cmd)) => design_cmd::run(&cmd),
        Some(Command::Render(args)) => render_cmd::run(&args),
        None => simulate::run(&default_args::<simulate::SimulateArgs>()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err}");
            for cause in err.chain().skip(1) {
                eprintln!("  caused by: {cause}");
            }
            ExitCode::FAILURE
        }
    }
}
