//! The Map tab's state: its axes, the map of the current state (coarse, then refined, kept while
//! the throw moves on its cells), and the arrow keys that move the throw one cell.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use crate::design::{Adjustments, Param};
use crate::study::batch::{Axis, MapSpec, MapValue};
use crate::throw::Throw;

use super::super::catch_map::{self, CatchMap, MapKey};
use super::super::sliders::{SliderSpec, param_spec};
use super::jobs::{BatchTask, Job, JobKind, forgiveness_spec};
use super::model::App;
use super::slots::{Awaited, Out, Slot};
use super::state::Panel;

impl App {
    /// The slider of a map axis (a throw slider, widened to the starting throw, or a tuning
    /// slider).
    pub fn axis_spec(&self, p: Param) -> SliderSpec {
        match p {
            Param::Throw(t) => self.throw_spec(t),
            p => param_spec(p),
        }
    }

    /// The value of a map axis now.
    pub fn axis_value(&self, p: Param) -> f64 {
        p.get(&self.design, &self.throw, &self.tuning)
    }

    /// An axis's name on screen: `layover`, `lift arm twist`.
    pub fn axis_label(&self, p: Param) -> String {
        match p {
            Param::Throw(t) => t.label().to_string(),
            Param::AllArms(value) => format!("all {}", value.label()),
            Param::Shape(_) => p.label(&self.design),
            Param::Arm { arm, value } => format!(
                "{} {}",
                self.design.arms.get(arm).map_or("?", |a| a.name.as_str()),
                value.label()
            ),
        }
    }

    /// What the Map tab's map is of now: the state without the axes' values, and the axes
    /// (those of the map computed or being computed while the throw sits on one of their cells,
    /// else new ones around the throw, sized to the screen). `None` off the Map tab, or where
    /// the screen has no room for a map.
    pub fn map_key(&self) -> Option<MapKey> {
        if self.panel != Panel::Map {
            return None;
        }
        let room = self.drawn.map_room?;
        let mut throw = self.throw;
        let mut tuning = self.tuning.clone();
        for p in self.map_tab.axes {
            catch_map::set_axis(p, &self.design, &mut throw, &mut tuning, 0.0);
        }
        let same = |k: &MapKey| {
            k.throw == throw
                && k.tuning == tuning
                && k.config == self.config
                && k.room == room
                && (0..2).all(|a| {
                    k.axes[a].param == self.map_tab.axes[a]
                        && catch_map::node(&k.axes[a], self.axis_value(self.map_tab.axes[a]))
                            .is_some()
                })
        };
        let out = match self.jobs.get(Slot::Map) {
            Some(Out {
                awaited: Awaited::Map { key, .. },
                ..
            }) => Some(key),
            _ => None,
        };
        let known = out
            .into_iter()
            .chain(self.map_tab.last().map(|m| &m.key))
            .find(|k| same(k));
        if let Some(k) = known {
            return Some(k.clone());
        }
        let axes = [0, 1].map(|a| {
            let p = self.map_tab.axes[a];
            let spec = self.axis_spec(p);
            let count = if a == 0 { room.0 } else { room.1 };
            let step = catch_map::cell_step(p, &spec, count);
            catch_map::window(p, self.axis_value(p), step, count, &spec)
        });
        Some(MapKey {
            throw,
            tuning,
            config: self.config,
            axes,
            room,
        })
    }

    /// The map job the Map tab needs next: coarse for a new map, then refined.
    pub(super) fn map_job(&mut self) -> Option<Job> {
        if self.boomerang_stale || self.jobs.is_out(Slot::Map) {
            return None;
        }
        let key = self.map_key()?;
        let axes = match self.map_tab.last() {
            Some(m) if m.key == key && m.refined() => return None,
            Some(m) if m.key == key => key.axes,
            _ => key.axes.map(|a| Axis {
                count: a.count.min(catch_map::COARSE),
                ..a
            }),
        };
        let id = self.jobs.new_id();
        let cancel = Arc::new(AtomicBool::new(false));
        let done = Arc::new(AtomicUsize::new(0));
        let total = axes[0].count * axes[1].count;
        self.jobs.put(
            Slot::Map,
            id,
            Some(Arc::clone(&cancel)),
            Awaited::Map {
                key: key.clone(),
                done: Arc::clone(&done),
                total,
            },
        );
        let spec = MapSpec {
            x: axes[0],
            y: axes[1],
            value: MapValue::Catch,
            forgiveness: forgiveness_spec(),
        };
        Some(Job {
            id,
            kind: JobKind::Map { key: Box::new(key) },
            flights: Vec::new(),
            summaries: Vec::new(),
            search: None,
            batch: Some(BatchTask::Map {
                design: Arc::new(self.design.clone()),
                tuning: self.tuning.clone(),
                throw: self.throw,
                config: self.config,
                spec: Box::new(spec),
                done,
            }),
            cancel: Some(cancel),
        })
    }

    /// The map being flown: its cells flown so far, of how many (the coarse map's, then the
    /// refined one's), for the Map tab's title.
    pub fn map_progress(&self) -> Option<(usize, usize)> {
        match self.jobs.get(Slot::Map) {
            Some(Out {
                awaited: Awaited::Map { done, total, .. },
                ..
            }) => Some((done.load(Ordering::Relaxed).min(*total), *total)),
            _ => None,
        }
    }

    /// The map of the current state, if one is computed (coarse or refined).
    pub fn map(&self) -> Option<&CatchMap> {
        let key = self.map_key()?;
        self.map_tab.map_of(&key)
    }

    /// The last map computed, even of a state left behind (drawn while the new one is computed).
    pub fn last_map(&self) -> Option<&CatchMap> {
        self.map_tab.last()
    }

    /// Computes the Map tab's maps here and now (coarse, then refined), and the flight box's
    /// share of returning throws, on the screen as last handed in ([`App::settle_map`] hands
    /// it in first).
    pub fn settle_map_on_drawn(&mut self) {
        self.settle();
        self.settle_forgiveness();
        self.jobs.forget(Slot::Map);
        while let Some(job) = self.map_job() {
            let result = job.run();
            self.accept(result);
        }
    }

    /// Computes the flight box's "comes back in P% of throws" here and now.
    pub fn settle_forgiveness(&mut self) {
        self.settle();
        self.jobs.forget(Slot::Forgiveness);
        if let Some(job) = self.forgiveness_job() {
            let result = job.run();
            self.accept(result);
        }
    }

    /// The Map tab's `x` / `y` keys: the next or previous slider along an axis.
    pub(super) fn change_map_axis(&mut self, axis: usize, forward: bool) {
        if self.panel != Panel::Map {
            self.info("x and y choose the Map tab's axes (Tab to the map)".to_string());
            return;
        }
        let arm = (!self.all_arms()).then_some(self.tuning_tab.arm);
        let now = self.map_tab.cycle_axis(axis, arm, forward);
        let name = self.axis_label(now);
        self.info(format!(
            "map {}: {name} · {}",
            ["across", "up"][axis.min(1)],
            self.map_keys_hint()
        ));
    }

    /// The Map tab's arrow keys in words.
    pub(super) fn map_keys_hint(&self) -> String {
        format!(
            "←/→ {}, ↑/↓ {}",
            self.axis_label(self.map_tab.axes[0]),
            self.axis_label(self.map_tab.axes[1])
        )
    }

    /// inside the sliders; onto the map's own cell values while it stays on the map.
    pub(super) fn map_move(&mut self, dx: i32, dy: i32) {
        let Some(key) = self.map_key() else {
            self.info("the window is too small for a map".to_string());
            return;
        };
        let mut throw = self.throw;
        let mut tuning = self.tuning.clone();
        for (a, d) in [dx, dy].into_iter().enumerate() {
            if d == 0 {
                continue;
            }
            let axis = key.axes[a];
            let p = axis.param;
            let spec = self.axis_spec(p);
            let now = self.axis_value(p);
            let v = match catch_map::node(&axis, now) {
                Some(i) if (0..axis.count as i64).contains(&(i as i64 + i64::from(d))) => {
                    axis.value((i as i64 + i64::from(d)) as usize)
                }
                _ => now + f64::from(d) * axis.step(),
            };
            catch_map::set_axis(
                p,
                &self.design,
                &mut throw,
                &mut tuning,
                v.clamp(spec.min, spec.max),
            );
        }
        if throw == self.throw && tuning == self.tuning {
            self.info("the throw is at the sliders' end".to_string());
            return;
        }
        // Only the axes that moved, so that the status line stays one row.
        let moved = self
            .map_tab
            .axes
            .into_iter()
            .zip([dx, dy])
            .filter(|(_, d)| *d != 0)
            .map(|(p, _)| p);
        let what = self.axes_words(moved, &throw, &tuning);
        self.take_axes(what, throw, tuning);
    }

    /// The axes `params` as `throw` and `tuning` set them, in the status line's words: `layover
    /// 30 °, angle to wind 95 °`.
    pub(super) fn axes_words(
        &self,
        params: impl IntoIterator<Item = Param>,
        throw: &Throw,
        tuning: &Adjustments,
    ) -> String {
        params
            .into_iter()
            .map(|p| {
                crate::present::set_words(
                    &self.axis_label(p),
                    &self.axis_spec(p).format(p.get(&self.design, throw, tuning)),
                    p.unit(),
                )
            })
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Takes a throw and tuning moved on the map's axes as one change named `what`, recorded for
    /// undo, and flies it.
    pub(super) fn take_axes(&mut self, what: String, throw: Throw, tuning: Adjustments) {
        if !self.take_tuning(tuning, &what, "not taken") {
            return;
        }
        self.throw = throw;
        self.changed(what);
        self.flight_stale = true;
    }
}
