//! A return map: cells over two axes around a throw, each flown alone (and, for
//! `forgiveness`, with a scatter around it), in parallel and collected in index order; shards
//! of a map split across machines.

use rayon::prelude::*;
use serde::Serialize;

use super::axes::Axis;
use super::control::Control;
use super::error::BatchError;
use super::limits::{DEFAULT_FORGIVENESS_THROWS, MAX_CELLS, MAX_FLIGHTS};
use super::scatter::{Draws, Forgiveness, SCATTER_CHUNK, Share, comes_back, fly_all};
use crate::design::{Adjustments, ArmTuning, Design, Param};
use crate::sim::{FlightSummary, SimConfig, SimError, Simulator, check_command_work};
use crate::throw::{Throw, ThrowParam};

/// What a map cell shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapValue {
    /// How far from the thrower it came back: the catch, or where it landed (m).
    Catch,
    /// The range (m).
    Range,
    /// Time from release to the stop (s).
    TimeAloft,
    /// The greatest height (m).
    Height,
    /// Where it came down, from the thrower (m).
    Landing,
    /// The share of scattered throws around the cell that come back (%).
    Forgiveness,
}

impl MapValue {
    /// All of them.
    pub const ALL: [MapValue; 6] = [
        MapValue::Catch,
        MapValue::Range,
        MapValue::TimeAloft,
        MapValue::Height,
        MapValue::Landing,
        MapValue::Forgiveness,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            MapValue::Catch => "catch",
            MapValue::Range => "range",
            MapValue::TimeAloft => "time-aloft",
            MapValue::Height => "height",
            MapValue::Landing => "landing",
            MapValue::Forgiveness => "forgiveness",
        }
    }

    /// The unit.
    pub fn unit(self) -> &'static str {
        match self {
            MapValue::TimeAloft => "s",
            MapValue::Forgiveness => "%",
            _ => "m",
        }
    }

    /// The CSV column name.
    pub fn column(self) -> &'static str {
        match self {
            MapValue::Catch => "value_catch_m",
            MapValue::Range => "value_range_m",
            MapValue::TimeAloft => "value_time_aloft_s",
            MapValue::Height => "value_height_m",
            MapValue::Landing => "value_landing_m",
            MapValue::Forgiveness => "value_forgiveness_pct",
        }
    }

    /// The value of a flight; `None` when it has none (for `catch`, a flight that fell short or
    /// never came down; for `landing`, one that did not land). `forgiveness` comes from the
    /// scatter, not from one flight.
    pub fn of(self, s: &FlightSummary) -> Option<f64> {
        match self {
            MapValue::Catch => s.outcome.distance_m(),
            MapValue::Range => Some(s.range_m),
            MapValue::TimeAloft => Some(s.flight_time_s),
            MapValue::Height => Some(s.max_height_m),
            MapValue::Landing => s.landing_distance_m,
            MapValue::Forgiveness => None,
        }
    }

    /// Whether smaller is better (colour keys run from good to bad).
    pub fn smaller_is_better(self) -> bool {
        matches!(self, MapValue::Catch | MapValue::Landing)
    }
}

impl std::str::FromStr for MapValue {
    type Err = BatchError;
    fn from_str(s: &str) -> Result<MapValue, BatchError> {
        MapValue::ALL
            .into_iter()
            .find(|v| v.name() == s)
            .ok_or_else(|| {
                BatchError::Spec(format!(
                    "unknown map value `{s}`: expected one of {}",
                    MapValue::ALL.map(MapValue::name).join(", ")
                ))
            })
    }
}

/// Every `count`-th cell, starting at cell `index − 1` (1-based `index`): one part of a map
/// split across machines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Shard {
    /// Which part, 1 to `count`.
    pub index: usize,
    /// How many parts.
    pub count: usize,
}

impl Default for Shard {
    fn default() -> Shard {
        Shard { index: 1, count: 1 }
    }
}

impl Shard {
    /// Whether cell `i` (0-based, row-major) is in this part.
    pub fn has(&self, i: usize) -> bool {
        i % self.count == self.index - 1
    }

    /// Whether this is the whole map.
    pub fn is_whole(&self) -> bool {
        self.count == 1
    }
}

/// A map to compute: two axes around a throw, the value shown, and (for `forgiveness`) the
/// scatter flown around every cell.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    /// Across.
    pub x: Axis,
    /// Up.
    pub y: Axis,
    /// What each cell shows.
    pub value: MapValue,
    /// The scatter of `forgiveness` (its `throws` per cell; unused for other values).
    pub forgiveness: Forgiveness,
}

impl MapSpec {
    /// The default axes: layover ± 25° × angle to the wind ± 45°, 41 × 41, centred on `throw`
    /// (kept inside the limits).
    pub fn around(throw: &Throw, value: MapValue) -> MapSpec {
        MapSpec {
            x: Axis::around(
                Param::Throw(ThrowParam::Layover),
                throw.layover_deg(),
                25.0,
                41,
            ),
            y: Axis::around(
                Param::Throw(ThrowParam::WindAngle),
                throw.wind_angle_deg,
                45.0,
                41,
            ),
            value,
            forgiveness: Forgiveness {
                throws: DEFAULT_FORGIVENESS_THROWS,
                ..Forgiveness::default()
            },
        }
    }

    /// Cells in the map.
    pub fn cells(&self) -> usize {
        self.x.count * self.y.count
    }

    /// Flights per cell.
    pub fn flights_per_cell(&self) -> usize {
        if self.value == MapValue::Forgiveness {
            1 + self.forgiveness.throws
        } else {
            1
        }
    }
}

/// A flown map cell.
#[derive(Debug, Clone, PartialEq)]
pub struct CellFlight {
    /// The cell's own flight.
    pub summary: FlightSummary,
    /// Its value (see [`MapValue::of`]); for `forgiveness`, the share in percent.
    pub value: Option<f64>,
    /// For `forgiveness`: how many of the scattered throws came back.
    pub forgiveness: Option<Share>,
}

/// One cell of a map.
#[derive(Debug, Clone, PartialEq)]
pub struct MapCell {
    /// Index in row-major order (`iy · nx + ix`), as in the CSV.
    pub index: usize,
    /// Column.
    pub ix: usize,
    /// Row.
    pub iy: usize,
    /// The x axis value.
    pub x: f64,
    /// The y axis value.
    pub y: f64,
    /// Its throw.
    pub throw: Throw,
    /// The flight, or why it failed.
    pub flight: Result<CellFlight, SimError>,
}

impl MapCell {
    /// The outcome in one word: the [`Return`](crate::sim::Return) kind, or `diverged` / `failed`.
    pub fn outcome(&self) -> &'static str {
        match &self.flight {
            Ok(f) => f.summary.outcome.kind(),
            Err(SimError::Diverged { .. }) => "diverged",
            Err(_) => "failed",
        }
    }

    /// The value, when the flight has one.
    pub fn value(&self) -> Option<f64> {
        self.flight.as_ref().ok().and_then(|f| f.value)
    }
}

/// A computed map (or one shard of it).
#[derive(Debug, Clone, PartialEq)]
pub struct ReturnMap {
    /// What was computed.
    pub spec: MapSpec,
    /// The throw the axes are around.
    pub throw: Throw,
    /// The tuning the axes start from.
    pub tuning: Adjustments,
    /// The part computed.
    pub shard: Shard,
    /// The cells of the shard, in index order.
    pub cells: Vec<MapCell>,
}

impl ReturnMap {
    /// The same map showing `value`. Every value but `forgiveness` is read from a cell's own
    /// flight, which a map of any value holds (a forgiveness cell flies its own throw first,
    /// the same flight), so one computed map gives the others without flying again, to the
    /// same bits. `None` for `forgiveness` from a map that did not fly the scatters.
    pub fn showing(&self, value: MapValue) -> Option<ReturnMap> {
        if value == self.spec.value {
            return Some(self.clone());
        }
        if value == MapValue::Forgiveness {
            return None;
        }
        let mut map = self.clone();
        map.spec.value = value;
        for cell in &mut map.cells {
            if let Ok(f) = &mut cell.flight {
                f.value = value.of(&f.summary);
                f.forgiveness = None;
            }
        }
        Some(map)
    }
}

/// Computes the map `spec` of `design` (tuned by `tuning`) around `throw`, flown with `config`:
/// the cells of `shard`, in parallel, in index order.
pub fn compute_map(
    design: &Design,
    tuning: &Adjustments,
    throw: &Throw,
    config: &SimConfig,
    spec: &MapSpec,
    shard: Shard,
    control: &Control<'_>,
) -> Result<ReturnMap, BatchError> {
    spec.x.validate(design)?;
    spec.y.validate(design)?;
    if spec.x.param.overlaps(&spec.y.param) {
        return Err(BatchError::Spec(format!(
            "both axes sweep `{}`{}: choose two different parameters",
            spec.x.param.name(design),
            if spec.x.param == spec.y.param {
                String::new()
            } else {
                format!(" (and `{}` changes it too)", spec.y.param.name(design))
            }
        )));
    }
    let cells = spec.cells();
    if cells > MAX_CELLS {
        return Err(BatchError::TooLarge {
            what: "map cells",
            count: cells,
            max: MAX_CELLS,
        });
    }
    let flights = cells.saturating_mul(spec.flights_per_cell());
    if flights > MAX_FLIGHTS {
        return Err(BatchError::TooLarge {
            what: "flights (cells × (1 + throws per cell))",
            count: flights,
            max: MAX_FLIGHTS,
        });
    }
    let mut tuning = tuning.clone();
    tuning.arms.resize(design.arms.len(), ArmTuning::default());

    // One simulator per tuned design the map needs: one in all when no axis is a tuning value.
    let nx = spec.x.count;
    let tuned_x = spec.x.param.is_tuning();
    let tuned_y = spec.y.param.is_tuning();
    let variant_of = |ix: usize, iy: usize| -> usize {
        match (tuned_x, tuned_y) {
            (false, false) => 0,
            (true, false) => ix,
            (false, true) => iy,
            (true, true) => iy * nx + ix,
        }
    };
    let variants = match (tuned_x, tuned_y) {
        (false, false) => 1,
        (true, false) => nx,
        (false, true) => spec.y.count,
        (true, true) => cells,
    };
    let cell_at = |i: usize| (i % nx, i / nx);
    let mut needed = vec![false; variants];
    for i in (0..cells).filter(|i| shard.has(*i)) {
        let (ix, iy) = cell_at(i);
        needed[variant_of(ix, iy)] = true;
    }
    let cell_tuning = |ix: usize, iy: usize| -> Adjustments {
        let mut t = tuning.clone();
        let mut throw = *throw;
        for (axis, i) in [(&spec.x, ix), (&spec.y, iy)] {
            if axis.param.is_tuning() {
                axis.param.set(design, &mut throw, &mut t, axis.value(i));
            }
        }
        t
    };
    // The simulator of variant `v` (a tuned design flown with `config`).
    let build = |v: usize| -> Result<Simulator, SimError> {
        // A representative cell of the variant gives its tuning.
        let (ix, iy) = match (tuned_x, tuned_y) {
            (false, false) => (0, 0),
            (true, false) => (v, 0),
            (false, true) => (0, v),
            (true, true) => cell_at(v),
        };
        let t = cell_tuning(ix, iy);
        if t.is_zero() {
            return Simulator::new(&design.boomerang(), config);
        }
        // A shape the design refuses (arms overlapping at the hub, …) fails its cells.
        match design.adjusted(&t) {
            Ok(tuned) => Simulator::new(&tuned.boomerang(), config),
            Err(e) => Err(SimError::Body {
                design: design.name.clone(),
                reason: e.to_string(),
            }),
        }
    };
    // When both axes tune the design, every cell is a variant of its own: a simulator is some
    // 60 KB, so holding one a cell would take tens of gigabytes at the largest map allowed
    // (MAX_CELLS). Then each variant's work is taken as it is built, the simulator dropped, and
    // each cell builds its own again when it flies (the same simulator: building is
    // deterministic), so memory stays at one simulator a thread. Otherwise the variants are at
    // most one an axis value and are kept.
    let kept = !(tuned_x && tuned_y);
    let simulators: Vec<Option<Result<Simulator, SimError>>> = if kept {
        (0..variants)
            .into_par_iter()
            .map(|v| needed[v].then(|| build(v)))
            .collect()
    } else {
        Vec::new()
    };
    let evaluations: Vec<Option<f64>> = if kept {
        simulators
            .iter()
            .map(|s| {
                s.as_ref()
                    .and_then(|r| r.as_ref().ok())
                    .map(Simulator::flight_evaluations)
            })
            .collect()
    } else {
        (0..variants)
            .into_par_iter()
            .map(|v| {
                needed[v]
                    .then(|| build(v).ok().map(|s| s.flight_evaluations()))
                    .flatten()
            })
            .collect()
    };
    // Settings refused for the design itself are an error of the whole map, not of a cell.
    if !tuned_x
        && !tuned_y
        && let Some(Some(Err(e))) = simulators.first()
    {
        return Err(BatchError::Sim(e.clone()));
    }

    let indices: Vec<usize> = (0..cells).filter(|i| shard.has(*i)).collect();
    let total = indices.len() * spec.flights_per_cell();
    // The whole map's work, each cell at the most its variant's flights may take.
    let (mut work, mut per_flight) = (0.0_f64, 0.0_f64);
    for &i in &indices {
        let (ix, iy) = cell_at(i);
        if let Some(evaluations) = evaluations[variant_of(ix, iy)] {
            work += spec.flights_per_cell() as f64 * evaluations;
            per_flight = per_flight.max(evaluations);
        }
    }
    check_command_work(
        work,
        total,
        per_flight,
        &format!(
            "the map's {} cells × {} flights each",
            indices.len(),
            spec.flights_per_cell()
        ),
        if spec.flights_per_cell() > 1 {
            "use fewer cells (the axes' counts, or --shard K/N to split the map) or fewer --throws"
        } else {
            "use fewer cells (the axes' counts, or --shard K/N to split the map)"
        },
        config,
    )
    .map_err(BatchError::Sim)?;
    let out: Option<Vec<MapCell>> = indices
        .par_iter()
        .map(|&i| {
            let (ix, iy) = cell_at(i);
            let (x, y) = (spec.x.value(ix), spec.y.value(iy));
            let mut t = *throw;
            for (axis, v) in [(&spec.x, x), (&spec.y, y)] {
                if let Param::Throw(p) = axis.param {
                    p.set(&mut t, v);
                }
            }
            let own;
            let sim = if kept {
                simulators[variant_of(ix, iy)]
                    .as_ref()
                    .expect("every variant a shard's cells use is built")
            } else {
                if control.cancelled() {
                    return None;
                }
                own = build(variant_of(ix, iy));
                &own
            };
            let flight = fly_cell(sim, &t, spec, control)?;
            Some(MapCell {
                index: i,
                ix,
                iy,
                x,
                y,
                throw: t,
                flight,
            })
        })
        .collect();
    let cells = out.ok_or(BatchError::Cancelled {
        done: control.done(),
        total,
    })?;
    Ok(ReturnMap {
        spec: spec.clone(),
        throw: *throw,
        tuning,
        shard,
        cells,
    })
}

/// Flies one cell (and its scatter, for `forgiveness`: the same draws for every cell, drawn a
/// chunk at a time); `None` if cancelled.
fn fly_cell(
    sim: &Result<Simulator, SimError>,
    throw: &Throw,
    spec: &MapSpec,
    control: &Control<'_>,
) -> Option<Result<CellFlight, SimError>> {
    if control.cancelled() {
        return None;
    }
    let sim = match sim {
        Ok(s) => s,
        Err(e) => {
            for _ in 0..spec.flights_per_cell() {
                control.tick();
            }
            return Some(Err(e.clone()));
        }
    };
    let summary = sim.fly_summary(throw);
    control.tick();
    let summary = match summary {
        Ok(s) => s,
        Err(e) => {
            for _ in 1..spec.flights_per_cell() {
                control.tick();
            }
            return Some(Err(e));
        }
    };
    if spec.value != MapValue::Forgiveness {
        return Some(Ok(CellFlight {
            summary,
            value: spec.value.of(&summary),
            forgiveness: None,
        }));
    }
    let f = &spec.forgiveness;
    let mut draws = Draws::new(f.seed);
    let mut count = 0;
    let mut first = 0;
    while first < f.throws {
        let n = SCATTER_CHUNK.min(f.throws - first);
        let throws: Vec<Throw> = (0..n)
            .map(|_| f.spread.apply(throw, &draws.next_throw()))
            .collect();
        let flights = fly_all(sim, &throws, control)?;
        count += flights.iter().filter(|r| comes_back(r, f.within_m)).count();
        first += n;
    }
    let share = Share {
        count,
        of: f.throws,
    };
    Some(Ok(CellFlight {
        summary,
        value: Some(share.percent()),
        forgiveness: Some(share),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A map read from another value's cells is the map computed for that value, bit for
    /// bit: from a forgiveness map (whose cells fly their own throw besides the scatter) and
    /// from a catch map, every other value; forgiveness only from a forgiveness map.
    #[test]
    fn a_map_shows_any_value_as_if_computed_for_it() {
        let design = Design::builtin("classic2d").expect("a built-in design");
        let throw = design.throw.expect("its sample throw");
        let config = SimConfig::default();
        let tuning = Adjustments::none(design.arms.len());
        let control = Control {
            cancel: None,
            done: None,
        };
        let map_of = |value: MapValue| {
            let mut spec = MapSpec::around(&throw, value);
            spec.x = Axis::around(Param::Throw(ThrowParam::Layover), 40.0, 10.0, 3);
            spec.y = Axis::around(Param::Throw(ThrowParam::WindAngle), 80.0, 20.0, 2);
            spec.forgiveness.throws = 4;
            compute_map(
                &design,
                &tuning,
                &throw,
                &config,
                &spec,
                Shard::default(),
                &control,
            )
            .expect("the map is computed")
        };
        let forgiveness = map_of(MapValue::Forgiveness);
        let catch = map_of(MapValue::Catch);
        assert!(catch.cells.iter().any(|c| c.value().is_some()));
        for value in MapValue::ALL {
            let computed = map_of(value);
            assert_eq!(
                forgiveness.showing(value).as_ref(),
                Some(&computed),
                "{value:?}"
            );
            if value != MapValue::Forgiveness {
                assert_eq!(catch.showing(value).as_ref(), Some(&computed), "{value:?}");
            }
        }
        assert_eq!(catch.showing(MapValue::Forgiveness), None);
    }

    #[test]
    fn shards_partition_the_cells() {
        let shards: Vec<Shard> = (1..=3).map(|k| Shard { index: k, count: 3 }).collect();
        for i in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.has(i)).count(), 1);
        }
    }
}
