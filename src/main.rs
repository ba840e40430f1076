//! The `boomsim` binary: everything is in the library's `cli` module, but for one check that
//! must run before Rust's runtime starts: whether standard output was open at all.

use std::process::ExitCode;

fn main() -> ExitCode {
    if stdout_was_closed::at_start() {
        boomsim::cli::refuse_closed_stdout()
    } else {
        boomsim::cli::main()
    }
}

/// A command started with standard output closed (`boomsim simulate >&-`) would lose its report
/// without a word: Rust's runtime opens `/dev/null` on a closed descriptor 0, 1 or 2 before
/// `main`, so every write then succeeds. A constructor in `.init_array` runs before that and
/// records whether descriptor 1 was open. (A pipe whose reader leaves early, `| head`, is open
/// at the start; it is handled where the write fails.)
#[cfg(target_os = "linux")]
mod stdout_was_closed {
    use std::sync::atomic::{AtomicBool, Ordering};

    static CLOSED: AtomicBool = AtomicBool::new(false);

    extern "C" fn record() {
        // SAFETY: F_GETFD only reads the descriptor's flags; -1 with EBADF means it is not open.
        let open = unsafe { libc::fcntl(libc::STDOUT_FILENO, libc::F_GETFD) } != -1;
        CLOSED.store(!open, Ordering::Relaxed);
    }

    #[used]
    #[unsafe(link_section = ".init_array")]
    static RECORD: extern "C" fn() = record;

    pub fn at_start() -> bool {
        CLOSED.load(Ordering::Relaxed)
    }
}

/// Elsewhere standard output is taken as open at the start.
#[cfg(not(target_os = "linux"))]
mod stdout_was_closed {
    pub fn at_start() -> bool {
        false
    }
}
