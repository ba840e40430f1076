//! `boomsim completions SHELL` and `boomsim man`: what an installed binary wants beside it, the
//! shell's tab completion and the manual pages, both made from the clap definitions of every
//! command, so they can never disagree with `--help`.

use std::path::PathBuf;

use anyhow::Result;
use clap::{Args, Command, CommandFactory};
use clap_complete::Shell;

use super::output::{print, write_stdout};
use crate::files::{prepare_folder, write_set_atomically};

/// Options of `boomsim completions`.
#[derive(Debug, Clone, Args)]
pub struct CompletionsArgs {
    /// The shell to complete in: the script goes to standard output (see the README's Install).
    #[arg(value_enum)]
    pub shell: Shell,
}

/// Options of `boomsim man`.
#[derive(Debug, Clone, Args)]
pub struct ManArgs {
    /// A folder to write the pages into: boomsim.1 and one page a command (boomsim-simulate.1,
    /// boomsim-design-new.1, …), the folder created as needed, each path printed on a line.
    /// Without it, boomsim(1) goes to standard output (read it with `man -l FILE`).
    #[arg(long, short = 'o', value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Runs `completions`: the script for `args.shell` on standard output.
pub fn run_completions(args: &CompletionsArgs) -> Result<()> {
    let mut cmd = super::Cli::command();
    // Made in memory first: clap_complete panics on a failed write (a closed pipe, a full disk),
    // and standard output's failures are reported as every command reports them.
    let mut script = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "boomsim", &mut script);
    write_stdout(|w| w.write_all(&script))
}

/// Runs `man`: boomsim(1) on standard output, or every page into `--out`.
pub fn run_man(args: &ManArgs) -> Result<()> {
    let pages = man_pages();
    let Some(dir) = &args.out else {
        let (_, top) = &pages[0];
        return write_stdout(|w| w.write_all(top));
    };
    prepare_folder(dir, "the manual pages")?;
    let written = write_set_atomically(dir, &pages)?;
    // One path a line, as `render` and `map` list the files they write.
    let list: String = written
        .iter()
        .map(|p| format!("{}\n", p.display()))
        .collect();
    print(&list)
}

/// Every manual page, as (file name, roff): boomsim.1 first, then one a command and
/// sub-command, named as git names its own (`boomsim-design-new.1`). No date is written, so the
/// pages are the same bytes on every machine.
pub fn man_pages() -> Vec<(String, Vec<u8>)> {
    let mut cmd = super::Cli::command();
    cmd.build();
    let mut pages = Vec::new();
    add_pages(&cmd, "boomsim", &mut pages);
    pages
}

fn add_pages(cmd: &Command, name: &str, pages: &mut Vec<(String, Vec<u8>)>) {
    let mut roff = Vec::new();
    let page = cmd
        .clone()
        .name(name.to_string())
        .bin_name(name.replace('-', " "));
    clap_mangen::Man::new(page)
        .render(&mut roff)
        .expect("rendering into memory cannot fail");
    pages.push((format!("{name}.1"), roff));
    for sub in cmd.get_subcommands().filter(|s| s.get_name() != "help") {
        add_pages(sub, &format!("{name}-{}", sub.get_name()), pages);
    }
}
