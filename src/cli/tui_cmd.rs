//! `boomsim` / `boomsim tui`: open the terminal UI on a scenario, or print the flight summary
//! when standard output is not a terminal. Sets the terminal up and always restores it: on quit,
//! on an error, on a panic (ratatui's hook), on Ctrl-C (a key in raw mode) and on SIGTERM, SIGHUP
//! or SIGINT (a flag the event loop watches).

use std::io::IsTerminal;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result};
use clap::Args;

use super::scenario::ScenarioArgs;
use super::simulate::text_report;
use crate::sim::simulate;
use crate::tui::{self, App, TerminalEvents};

/// Options of the terminal UI.
#[derive(Debug, Clone, Default, Args)]
pub struct TuiArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Plain ASCII plots and borders, for terminals or fonts without Braille or box drawing.
    #[arg(long)]
    pub ascii: bool,
}

/// Sets `stop` when the process is asked to end, so that the terminal is restored first.
fn watch_signals(stop: &Arc<AtomicBool>) -> Result<()> {
    #[cfg(unix)]
    for signal in [
        signal_hook::consts::SIGTERM,
        signal_hook::consts::SIGHUP,
        signal_hook::consts::SIGINT,
    ] {
        signal_hook::flag::register(signal, Arc::clone(stop))
            .context("cannot watch for signals")?;
    }
    #[cfg(not(unix))]
    let _ = stop;
    Ok(())
}

/// Runs the terminal UI.
pub fn run(args: &TuiArgs) -> Result<()> {
    let scenario = args.scenario.resolve()?;
    if !std::io::stdout().is_terminal() {
        let boomerang = scenario.design.boomerang();
        let flight = simulate(&boomerang, &scenario.throw, &scenario.config);
        print!("{}", text_report(&scenario, &boomerang, &flight));
        eprintln!(
            "boomsim: standard output is not a terminal, so here is the flight summary. \
             Run `boomsim` in a terminal (80x24 or larger) to open the interactive UI; \
             `boomsim simulate --help` lists the reports."
        );
        return Ok(());
    }
    let mut app = App::new(scenario, args.ascii);
    let stop = Arc::new(AtomicBool::new(false));
    watch_signals(&stop)?;
    // Installs the panic hook that restores the terminal.
    let mut terminal = match ratatui::try_init() {
        Ok(t) => t,
        Err(e) => {
            ratatui::restore();
            return Err(e).context("cannot open the terminal UI");
        }
    };
    let result = tui::run(
        &mut terminal,
        &mut app,
        &mut TerminalEvents,
        Path::new("."),
        &stop,
    );
    let restored = ratatui::try_restore().context("cannot restore the terminal");
    result.and(restored)
}
