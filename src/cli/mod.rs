//! The command line: clap definitions, and the one place where raw arguments and files become a
//! validated [`crate::scenario::Scenario`] (design, throw, simulation settings). Files are read
//! and written only through [`crate::files`] (the application edge: safe reads, atomic writes),
//! called from here and from the terminal UI's save (`tui::save`); the library below does no I/O.
//!
//! The rooms: one file per command (`simulate`, `render_cmd`, `compare_cmd`, `solve_cmd`,
//! `map_cmd`, `scatter_cmd`, `design_cmd`, `solid_cmd`, `tui_cmd`, and `install_cmd` for the shell
//! completions and manual pages); what several commands share in
//! [`common`](crate::cli::common) (the batch runner, the CSV summary columns, the scatter options, image sizes,
//! `simulate`'s text report laid out from [`crate::present`]'s words) and `sides` (the two sides of `compare` and of the compare figure), so
//! commands import them and not each other; `scenario`'s options, [`params`](crate::cli::params)'s throw flags and
//! [`settings`](crate::cli::settings)'s model-setting flags, both made from their registries;
//! [`syntax`](crate::cli::syntax), the small languages (`NAME=LO:HI:N`, `K/N`, `NAME=LO:HI`); `output`, standard
//! output and reports.

pub mod common;
mod compare_cmd;
mod counts;
mod design_cmd;
mod install_cmd;
mod map_cmd;
mod output;
pub mod params;
mod plan_cmd;
mod render_cmd;
mod scatter_cmd;
mod scenario;
pub mod settings;
mod sides;
mod simulate;
mod solid_cmd;
mod solve_cmd;
pub mod syntax;
mod tui_cmd;

use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

pub use output::StdoutClosed;
pub use scenario::ScenarioArgs;

/// boomsim: a boomerang flight simulator.
#[derive(Debug, Parser)]
#[command(name = "boomsim", version, about, long_about = None, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// With no subcommand, the terminal UI's options.
    #[command(flatten)]
    tui: tui_cmd::TuiArgs,
}

// Parsed once per run: the size of the variants does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Subcommand)]
enum Command {
    /// Simulate a flight and print its summary (text), or write it with its time series (json, csv).
    Simulate(simulate::SimulateArgs),
    /// Simulate a flight and write its figures as PNG, SVG or PDF files.
    Render(render_cmd::RenderArgs),
    /// Fly one throw on two sides (Hess's model and the rigid body, or one model with and
    /// without the arm wake, …), and say how far the paths part (text or JSON).
    Compare(compare_cmd::CompareArgs),
    /// Search the throw that brings the boomerang back to your feet (or the longest flight that
    /// comes back), changing only the free parameters: a report (text or JSON), and with --out
    /// the found throw (or tuned design) as a TOML file.
    Solve(solve_cmd::SolveArgs),
    /// List, inspect (text or JSON) or create designs (`design new` writes a TOML design file).
    #[command(subcommand)]
    Design(design_cmd::DesignCommand),
    /// Map how a boomerang comes back over two throw (or tuning) parameters: PNG, SVG, CSV or JSON.
    Map(map_cmd::MapArgs),
    /// Draw a design's 1:1 cutting plan (PDF tiled onto A4 or Letter pages, or SVG).
    Plan(plan_cmd::PlanArgs),
    /// Fly many throws scattered as a thrower scatters them: the share that comes back (text,
    /// CSV, JSON, or the landing points as PNG or SVG).
    Scatter(scatter_cmd::ScatterArgs),
    /// Write a plan-form design as a solid to 3-D print: binary STL in mm, carved to its profile.
    Solid(solid_cmd::SolidArgs),
    /// Open the terminal UI (the default): change the throw and the tuning, watch the flight;
    /// `s` saves the throw and the tuned design as TOML files.
    Tui(tui_cmd::TuiArgs),
    /// Print the shell's tab-completion script (bash, zsh, fish, powershell, elvish).
    Completions(install_cmd::CompletionsArgs),
    /// Print the manual page boomsim(1) as roff, or write every command's page into a folder.
    Man(install_cmd::ManArgs),
}

/// Parses the command line, runs the command, and prints the error chain on failure. A closed
/// standard output ([`StdoutClosed`]) ends quietly with status 0.
pub fn main() -> ExitCode {
    let cli = match parse() {
        Ok(cli) => cli,
        Err(e) => return clap_exit(&e),
    };
    if !matches!(cli.command, Some(Command::Tui(_)) | None) {
        // The first Ctrl-C or SIGTERM ends every command at once, in any phase (reading,
        // flying, drawing, writing), removing the temporaries it made, with the signal's status
        // (130, 143). The terminal UI watches for them itself, to restore the terminal first.
        if let Err(e) = crate::files::remove_temporaries_on_signals() {
            return finish(Err(
                anyhow::Error::new(e).context("cannot watch for Ctrl-C and SIGTERM")
            ));
        }
    }
    cap_threads();
    let result = match cli.command {
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Compare(args)) => compare_cmd::run(&args),
        Some(Command::Design(cmd)) => design_cmd::run(&cmd),
        Some(Command::Render(args)) => render_cmd::run(&args),
        Some(Command::Solve(args)) => solve_cmd::run(&args),
        Some(Command::Map(args)) => map_cmd::run(&args),
        Some(Command::Scatter(args)) => scatter_cmd::run(&args),
        Some(Command::Plan(args)) => plan_cmd::run(&args),
        Some(Command::Solid(args)) => solid_cmd::run(&args),
        Some(Command::Tui(args)) => tui_cmd::run(&args),
        Some(Command::Completions(args)) => install_cmd::run_completions(&args),
        Some(Command::Man(args)) => install_cmd::run_man(&args),
        None => tui_cmd::run(&cli.tui),
    };
    finish(result)
}

/// Parses the command line, and tells the commands that refuse a flag which would change
/// nothing which flags were typed ([`common::Given`]).
fn parse() -> Result<Cli, clap::Error> {
    let matches = Cli::command().try_get_matches()?;
    let mut cli = Cli::from_arg_matches(&matches).map_err(|e| e.format(&mut Cli::command()))?;
    if let Some((_, sub)) = matches.subcommand() {
        let given = common::Given::of(sub);
        match &mut cli.command {
            Some(Command::Simulate(a)) => a.given = given,
            Some(Command::Map(a)) => a.given = given,
            Some(Command::Solve(a)) => a.given = given,
            _ => {}
        }
    }
    Ok(cli)
}

/// The most worker threads per CPU `RAYON_NUM_THREADS` may ask for: more only adds switching.
const MAX_THREADS_PER_CPU: usize = 4;

/// Caps rayon's pool at [`MAX_THREADS_PER_CPU`] threads per CPU, with a warning, when
/// `RAYON_NUM_THREADS` asks for more (a typo of 99999999999 would otherwise start thousands).
fn cap_threads() {
    let Ok(value) = std::env::var("RAYON_NUM_THREADS") else {
        return;
    };
    let Ok(asked) = value.trim().parse::<u128>() else {
        // rayon ignores it: say so rather than run on a count the user did not ask for.
        output::eprint_line(&format!(
            "warning: RAYON_NUM_THREADS={value:?} is not a number of threads (a whole number, 0 or more): it is ignored, and one thread a CPU is used"
        ));
        return;
    };
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    let cap = cpus.saturating_mul(MAX_THREADS_PER_CPU);
    if asked > cap as u128 {
        output::eprint_line(&format!(
            "warning: RAYON_NUM_THREADS={asked} is more than {MAX_THREADS_PER_CPU} threads per CPU: using {cap} ({cpus} CPUs)"
        ));
        // Only fails when the pool exists already, which it cannot before the command runs.
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(cap)
            .build_global();
    }
}

/// Prints clap's message (help and version on stdout, errors on stderr) and gives its status
/// (0 for help, 2 for a refused flag), with stdout's write errors treated as everywhere else:
/// `boomsim --help > /dev/full` fails instead of passing silently.
fn clap_exit(e: &clap::Error) -> ExitCode {
    let status = ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2));
    match e.print() {
        Ok(()) => status,
        Err(_) if e.use_stderr() => status,
        Err(io) if io.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(io) => finish(Err(
            anyhow::Error::new(io).context("cannot write to standard output")
        )),
    }
}

/// The exit status when standard output was not open when the command started (`>&-`): the
/// report would be lost, so nothing is run; exit status 1, with the reason on standard error.
pub fn refuse_closed_stdout() -> ExitCode {
    finish(Err(anyhow::anyhow!(
        "standard output is not open (started with `>&-`?), so the report would be lost: send it to a file (`> report.txt`, or `--out FILE`), or to `/dev/null` to discard it"
    )))
}

/// The exit status of a command's result, printing the error chain of a failure.
fn finish(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) if err.chain().any(|e| e.is::<StdoutClosed>()) => ExitCode::SUCCESS,
        Err(ref err) if let Some(i) = err.downcast_ref::<common::Interrupted>() => {
            output::eprint_line(&i.to_string());
            ExitCode::from(u8::try_from(128 + i.signal).unwrap_or(1))
        }
        Err(err) => {
            output::eprint_line(&format!("error: {err}"));
            for cause in err.chain().skip(1) {
                output::eprint_line(&format!("  caused by: {cause}"));
            }
            ExitCode::FAILURE
        }
    }
}
