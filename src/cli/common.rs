//! What the commands share, in one place so that they import it and never each other: the
//! batch runner (progress bar), the summary columns of the map's and the scatter's CSV,
//! the scatter options (`SpreadArgs`, shared by `scatter`, `map --value forgiveness` and
//! `simulate --scatter`) and the event options (`EventArgs`, `simulate` and `scatter`), the
//! flags typed (`Given`), the image size and file-name helpers, the mass JSON and `simulate`'s
//! text report (laid out from [`crate::present`]'s words).

use std::fmt::Write as _;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use anyhow::{Result, anyhow, bail};
use clap::Args;
use clap::parser::ValueSource;

use super::params::{SigmaFlags, sigma_flag};
use crate::input::Limits;
use crate::render::{self, FigureOptions, FigureSize, PrintedSize};
use crate::sim::{FlightSummary, SimError, Simulator};
use crate::study::batch::{
    self, BatchError, Control, Forgiveness, Scatter, ScatterStats, Spread, fly_scatter,
};
use crate::study::events::EventOptions;
use crate::throw::Throw;
use crate::units::fmt_num;

/// The CPU time this process has used so far (user and system, all threads), where the system
/// tells it (`getrusage`); for `solve --timing`.
pub fn process_cpu_time() -> Option<Duration> {
    #[cfg(unix)]
    {
        let mut usage = std::mem::MaybeUninit::<libc::rusage>::zeroed();
        // SAFETY: getrusage fills the struct it is given, and says when it did not.
        if unsafe { libc::getrusage(libc::RUSAGE_SELF, usage.as_mut_ptr()) } != 0 {
            return None;
        }
        // SAFETY: filled above (and all zeros is a valid rusage in any case).
        let usage = unsafe { usage.assume_init() };
        let time = |t: libc::timeval| {
            Duration::from_secs(t.tv_sec.max(0) as u64)
                + Duration::from_micros(t.tv_usec.max(0) as u64)
        };
        Some(time(usage.ru_utime) + time(usage.ru_stime))
    }
    #[cfg(not(unix))]
    {
        None
    }
}

/// Runs `work` with a progress bar on stderr when stderr is a terminal and the work takes more
/// than a second. `total` is the number of flights. Ctrl-C and SIGTERM need nothing here: every
/// command but the terminal UI ends at the first one, whatever it is doing (see [`super::main`]).
pub fn run_batch<T>(
    total: usize,
    work: impl FnOnce(&Control<'_>) -> Result<T, BatchError>,
) -> Result<T> {
    let done = AtomicUsize::new(0);
    let result = std::thread::scope(|scope| {
        let (finished, wait) = mpsc::channel::<()>();
        if std::io::stderr().is_terminal() {
            let done = &done;
            scope.spawn(move || progress(total, done, &wait));
        }
        let control = Control {
            cancel: None,
            done: Some(&done),
        };
        let r = work(&control);
        drop(finished);
        r
    });
    match result {
        Ok(v) => Ok(v),
        Err(BatchError::Cancelled { done, total }) => Err(anyhow!(
            "interrupted after {done} of {total} flights: nothing written"
        )),
        Err(e) => Err(e.into()),
    }
}

/// Shows a progress bar once a second has passed, until `wait` is closed.
pub fn progress(total: usize, done: &AtomicUsize, wait: &mpsc::Receiver<()>) {
    let start = Instant::now();
    if wait.recv_timeout(Duration::from_secs(1)) != Err(mpsc::RecvTimeoutError::Timeout) {
        return;
    }
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(total as u64),
        indicatif::ProgressDrawTarget::stderr(),
    )
    .with_elapsed(start.elapsed());
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:30} {pos}/{len} flights · about {eta} left · Ctrl-C stops",
    ) {
        bar.set_style(style);
    }
    loop {
        bar.set_position(done.load(Ordering::Relaxed) as u64);
        if wait.recv_timeout(Duration::from_millis(100)) != Err(mpsc::RecvTimeoutError::Timeout) {
            break;
        }
    }
    bar.finish_and_clear();
}

/// The summary columns shared by the map's and the scatter's CSV.
pub fn summary_header() -> &'static str {
    "outcome,return_m,range_m,max_height_m,flight_time_s,stop,landing_x_m,landing_y_m,landing_m,catch_m,catch_t_s,final_spin_hz,final_speed_m_s,min_stand_up_deg"
}

/// A number, or nothing.
pub fn fmt_opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| v.to_string())
}

/// The summary cells of a flight (empty numbers when it failed). Numbers are written in full
/// (Rust's shortest round-trip form), so they read back to the same bits.
pub fn summary_cells(f: &Result<FlightSummary, SimError>) -> String {
    let outcome = outcome_word(f);
    match f {
        Ok(s) => format!(
            "{outcome},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            fmt_opt(s.outcome.distance_m()),
            s.range_m,
            s.max_height_m,
            s.flight_time_s,
            serde_json::to_value(s.stop)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default(),
            fmt_opt(s.landing_point_m.map(|p| p[0])),
            fmt_opt(s.landing_point_m.map(|p| p[1])),
            fmt_opt(s.landing_distance_m),
            fmt_opt(s.catch.map(|c| c.distance_m)),
            fmt_opt(s.catch.map(|c| c.t_s)),
            s.final_spin_hz,
            s.final_speed_m_s,
            s.min_stand_up_deg
        ),
        Err(_) => format!("{outcome},,,,,,,,,,,,,"),
    }
}

/// The outcome word of a flight that may have failed.
pub fn outcome_word(f: &Result<crate::sim::FlightSummary, SimError>) -> &'static str {
    match f {
        Ok(s) => s.outcome.kind(),
        Err(SimError::Diverged { .. }) => "diverged",
        Err(_) => "failed",
    }
}

/// The flags typed on the command line itself, by clap's id (`seed`, `sigma-spin`), not those
/// filled in from their defaults: what lets a command refuse a flag that would change nothing,
/// rather than ignore it.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Given(std::collections::BTreeSet<String>);

impl Given {
    /// The flags typed in `m` (one subcommand's matches, its flattened options included).
    pub fn of(m: &clap::ArgMatches) -> Given {
        Given(
            m.ids()
                .filter(|id| m.value_source(id.as_str()) == Some(ValueSource::CommandLine))
                .map(|id| id.as_str().to_string())
                .collect(),
        )
    }

    /// Whether the flag of id `id` was typed.
    pub fn has(&self, id: &str) -> bool {
        self.0.contains(id)
    }

    /// The first typed flag of the scatter's options ([`SpreadArgs`]: `--seed`, `--within`, a
    /// `--sigma-NAME`), as typed.
    pub fn spread_flag(&self) -> Option<String> {
        ["seed", "within"]
            .into_iter()
            .chain(crate::throw::ThrowParam::ALL.into_iter().map(sigma_flag))
            .find(|id| self.has(id))
            .map(|id| format!("--{id}"))
    }
}

/// How a thrower scatters throws, and what counts as coming back.
#[derive(Debug, Clone, Default, Args)]
pub struct SpreadArgs {
    /// One `--sigma-NAME` per parameter a thrower varies, made from the registry.
    #[command(flatten)]
    pub sigma: SigmaFlags,
    /// Seed of the random draws: the same seed gives the same throws.
    #[arg(long, value_name = "N", default_value_t = batch::DEFAULT_SEED,
        allow_negative_numbers = true, value_parser = super::counts::count(0, u64::MAX))]
    pub seed: u64,
    /// A throw comes back when it is caught within this distance of the thrower (m).
    #[arg(long, value_name = "M", default_value_t = batch::DEFAULT_WITHIN_M, allow_negative_numbers = true)]
    pub within: f64,
}

/// Allowed `--within` (m).
const WITHIN_M: Limits = Limits::closed(0.0, 100.0);

impl SpreadArgs {
    /// The validated spread with `throws` throws.
    pub fn forgiveness(&self, throws: u64) -> Result<Forgiveness> {
        // The count flags' parsers stop at batch::MAX_FLIGHTS, far inside usize.
        let throws = usize::try_from(throws)?;
        let mut spread = Spread::default();
        for &(p, v) in &self.sigma.given {
            let limits = Spread::limits(p);
            if !limits.contains(v) {
                bail!(
                    "command line: `--{}` = {} is out of range: allowed {}",
                    sigma_flag(p),
                    fmt_num(v),
                    limits.describe(p.unit())
                );
            }
            spread.set(p, v);
        }
        if !WITHIN_M.contains(self.within) {
            bail!(
                "command line: `--within` = {} is out of range: allowed {}",
                fmt_num(self.within),
                WITHIN_M.describe("m")
            );
        }
        Ok(Forgiveness {
            spread,
            throws,
            seed: self.seed,
            within_m: self.within,
        })
    }
}

/// Flies the scatter `spec` around `throw` keeping every throw (for a figure or JSON; at most
/// [`batch::MAX_KEPT_THROWS`]), with a progress bar.
pub fn fly_with_progress(sim: &Simulator, throw: &Throw, spec: &Forgiveness) -> Result<Scatter> {
    let scatter = run_batch(spec.throws, |control| {
        fly_scatter(sim, throw, spec, control)
    })?;
    Ok(scatter)
}

/// The counts and the landing spread of the scatter `spec` around `throw`, drawn and flown a
/// chunk at a time (memory bounded whatever the count), with a progress bar.
pub fn stats_with_progress(
    sim: &Simulator,
    throw: &Throw,
    spec: &Forgiveness,
) -> Result<ScatterStats> {
    run_batch(spec.throws, |control| {
        batch::forgiveness(sim, throw, spec, control)
    })
}

/// The thrower's part of the event scores (Fast Catch, Endurance), shared by `simulate` and
/// `scatter`.
#[derive(Debug, Clone, Default, Args)]
pub struct EventArgs {
    /// Fast Catch and Endurance: the time to throw again once back in the bullseye (s); default
    /// 1.5.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub rethrow: Option<f64>,
}

impl EventArgs {
    /// The options, checked.
    pub fn options(&self) -> Result<EventOptions> {
        event_options(self.rethrow)
    }
}

/// The allowed `--rethrow` (s).
const RETHROW_S: Limits = Limits::closed(0.0, 60.0);

/// The event options of a `--rethrow` as given (`simulate`, `scatter` and `solve` read it),
/// checked against `RETHROW_S`.
pub fn event_options(rethrow: Option<f64>) -> Result<EventOptions> {
    let mut o = EventOptions::default();
    if let Some(r) = rethrow {
        if !RETHROW_S.contains(r) {
            bail!(
                "command line: `--rethrow` = {} is out of range: allowed {}",
                fmt_num(r),
                RETHROW_S.describe("s")
            );
        }
        o.rethrow_s = r;
    }
    Ok(o)
}

/// Parses `WIDTHxHEIGHT` and checks it against the sizes the figures can be drawn at.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WIDTHxHEIGHT in pixels, e.g. 1200x900, not `{s}`"))?;
    let num = |v: &str| {
        let n: i64 = v
            .trim()
            .parse()
            .map_err(|_| format!("`{v}` is not a whole number of pixels"))?;
        u32::try_from(n).map_err(|_| {
            format!(
                "{n} pixels is out of range: allowed at least {}x{} and at most {m}x{m}",
                crate::render::MIN_SIZE_PX.0,
                crate::render::MIN_SIZE_PX.1,
                m = crate::render::MAX_SIDE_PX
            )
        })
    };
    let (w, h) = (num(w)?, num(h)?);
    FigureOptions::check_size(w, h).map_err(|e| e.to_string())?;
    Ok((w, h))
}

/// Units of a printed size, in inches each.
const PRINTED_UNITS: [(&str, f64); 3] = [("in", 1.0), ("cm", 1.0 / 2.54), ("mm", 1.0 / 25.4)];

/// Parses `--size`: `WxH` in pixels (as [`parse_size`]), or `WxHin`, `WxHcm`, `WxHmm` (the unit
/// after the height, or after both numbers) for a printed size, checked so that it is laid out
/// in at least the least pixel size.
pub fn parse_figure_size(s: &str) -> Result<FigureSize, String> {
    let t = s.trim();
    let Some((unit, per)) = PRINTED_UNITS
        .iter()
        .find(|(u, _)| t.to_ascii_lowercase().ends_with(u))
        .copied()
    else {
        return parse_size(s).map(|(w, h)| FigureSize::Pixels(w, h));
    };
    let body = &t[..t.len() - unit.len()];
    let (w, h) = body.split_once(['x', 'X']).ok_or_else(|| {
        format!(
            "expected WIDTHxHEIGHT with a unit, e.g. 3.4x2.55in, 8.6x6.5cm or 86x65mm, not `{s}`"
        )
    })?;
    let w = w.trim();
    let w = w
        .strip_suffix(unit)
        .or_else(|| w.strip_suffix(&unit.to_ascii_uppercase()))
        .unwrap_or(w);
    let num = |v: &str| -> Result<f64, String> {
        let n: f64 = v
            .trim()
            .parse()
            .map_err(|_| format!("`{}` is not a number of {unit}", v.trim()))?;
        if n.is_finite() && n > 0.0 {
            Ok(n)
        } else {
            Err(format!("`{}` is not a positive number of {unit}", v.trim()))
        }
    };
    let size = PrintedSize {
        width_in: num(w)? * per,
        height_in: num(h)? * per,
    };
    let (min_w, min_h) = PrintedSize::min_in();
    let (px_w, px_h) = size.pixels();
    let shown = |inches: f64| crate::units::trimmed(inches / per, 2);
    if px_w < render::MIN_SIZE_PX.0 || px_h < render::MIN_SIZE_PX.1 {
        return Err(format!(
            "a printed size of {}x{}{unit} is too small to draw in: at least {}x{}{unit}",
            shown(size.width_in),
            shown(size.height_in),
            crate::units::trimmed((min_w / per * 100.0).ceil() / 100.0, 2),
            crate::units::trimmed((min_h / per * 100.0).ceil() / 100.0, 2),
        ));
    }
    if px_w > render::MAX_SIDE_PX || px_h > render::MAX_SIDE_PX {
        let max = render::MAX_SIDE_PX as f64 / render::vector::PDF_DPI as f64;
        return Err(format!(
            "a printed size of {}x{}{unit} is too large: at most {} {unit} a side",
            shown(size.width_in),
            shown(size.height_in),
            crate::units::trimmed((max / per * 100.0).floor() / 100.0, 2),
        ));
    }
    Ok(FigureSize::Printed(size))
}

/// A design name made safe for a file name: letters, digits, `-`, `_` and `.` kept.
pub fn file_stem(name: &str) -> String {
    let stem: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    let stem = stem.trim_matches('.').to_string();
    if stem.is_empty() {
        return "design".to_string();
    }
    if stem.len() <= MAX_STEM {
        return stem;
    }
    // A long name is cut (the stem is ASCII: any byte is a boundary) and told apart from others
    // cut the same way by a hash of the whole name (FNV-1a), so that with the longest suffix
    // (`-map-forgiveness.png`) a file name stays far inside the 255 bytes file systems allow.
    let hash = name.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    });
    format!("{}-{:08x}", &stem[..MAX_STEM - 9], hash as u32)
}

/// The longest file stem made from a design's name (bytes).
pub const MAX_STEM: usize = 64;

/// Mass properties in file units.
#[derive(Debug, serde::Serialize)]
pub struct MassJson {
    mass_g: f64,
    i1_g_cm2: f64,
    i2_g_cm2: f64,
    i3_g_cm2: f64,
    area_cm2: f64,
    radius_of_gyration_cm: f64,
    radius_cm: f64,
}

impl MassJson {
    /// `m` in g, cm and g·cm².
    pub fn new(m: &crate::design::MassProperties) -> MassJson {
        MassJson {
            mass_g: crate::units::kg_to_g(m.mass_kg),
            i1_g_cm2: crate::units::kg_m2_to_g_cm2(m.i1_kg_m2),
            i2_g_cm2: crate::units::kg_m2_to_g_cm2(m.i2_kg_m2),
            i3_g_cm2: crate::units::kg_m2_to_g_cm2(m.i3_kg_m2),
            area_cm2: crate::units::m2_to_cm2(m.area_m2),
            radius_of_gyration_cm: crate::units::m_to_cm(m.radius_of_gyration_m),
            radius_cm: crate::units::m_to_cm(m.radius_m),
        }
    }
}

/// `simulate`'s text report of one flight: the design and its mass, the throw, the model's
/// settings and the summary rows (also what the terminal UI prints after save-then-quit).
pub fn text_report(
    s: &super::scenario::Scenario,
    b: &crate::design::Boomerang,
    f: &crate::sim::Flight,
) -> String {
    let m = &b.mass;
    let sum = &f.summary;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "design   {} ({})",
        crate::present::named_for_hand(&s.design.name, s.design.hand),
        s.design_source
    );
    let _ = writeln!(
        out,
        "         M {:.1} g, I3 {:.0} g·cm², area {:.0} cm², Rg {:.2} cm, R {:.2} cm",
        crate::units::kg_to_g(m.mass_kg),
        crate::units::kg_m2_to_g_cm2(m.i3_kg_m2),
        crate::units::m2_to_cm2(m.area_m2),
        crate::units::m_to_cm(m.radius_of_gyration_m),
        crate::units::m_to_cm(m.radius_m)
    );
    let _ = writeln!(out, "throw    {}", crate::present::throw_words(&s.throw));
    let _ = writeln!(out, "         ωR/Vc at release {:.2}", sum.tip_speed_ratio);
    let _ = writeln!(
        out,
        "model    {}",
        crate::present::settings_words(&s.config)
    );
    let _ = writeln!(out);
    for row in crate::present::summary_rows(f) {
        let _ = writeln!(out, "{:<17}{}", row.label, row.value);
    }
    out
}

/// A command stopped by a signal after it reported what it had (a search's best so far): ends
/// with the signal's status, 128 + the signal (130 for Ctrl-C), saying what was kept.
#[derive(Debug)]
pub struct Interrupted {
    /// The signal.
    pub signal: i32,
    /// What was reported or written before stopping.
    pub what: String,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "interrupted: {}", self.what)
    }
}

impl std::error::Error for Interrupted {}
