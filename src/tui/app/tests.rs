//! The model driven with messages: every change, job and overlay.

use std::sync::Arc;
use std::sync::atomic::Ordering;

use ratatui::layout::Rect;

use super::*;
use crate::design::{Design, Param, TuningParam};
use crate::sim::{Model, Preset, SimConfig, Simulator};
use crate::study::batch::{self, BatchError, Control, MapSpec, MapValue, Shard};
use crate::throw::ThrowParam;
use crate::tui::catch_map;
use crate::tui::view::layout::ScreenLayout;

/// A left click at a screen cell, turned into a message through the layout as the event loop
/// does.
fn click(app: &mut App, column: u16, row: u16) {
    if let Some(target) = ScreenLayout::new(app, app.screen).target(column, row) {
        app.update(Message::Click(target));
    }
}

/// A wheel turn at a screen cell, as the event loop sends it.
fn wheel(app: &mut App, column: u16, row: u16, up: bool) {
    let target = ScreenLayout::new(app, app.screen).target(column, row);
    app.update(Message::Wheel { target, up });
}

fn settled(app: &mut App, messages: &[Message]) {
    for m in messages {
        app.update(m.clone());
    }
    app.settle();
}

#[test]
fn tab_cycles_throw_tuning_map() {
    let mut app = App::sample();
    for want in [Panel::Tuning, Panel::Map, Panel::Throw] {
        settled(&mut app, &[Message::SwitchPanel]);
        assert_eq!(app.panel, want);
    }
}

/// Jobs handed out until one of the kind `want` (the others are dropped unrun).
fn job_of(app: &mut App, want: fn(&JobKind) -> bool) -> Job {
    for _ in 0..10 {
        match app.next_job() {
            Some(job) if want(&job.kind) => return job,
            Some(_) => {}
            None => break,
        }
    }
    panic!("no such job");
}

fn on_map_tab() -> App {
    let mut app = App::sample();
    settled(&mut app, &[Message::SwitchPanel, Message::SwitchPanel]);
    assert_eq!(app.panel, Panel::Map);
    // The screen drawn, as the event loop hands it in after each draw.
    app.hand_in_drawn();
    app
}

#[test]
fn the_map_tab_computes_its_map_with_the_library_and_the_throw_on_a_cell() {
    let mut app = on_map_tab();
    assert!(app.map().is_none());
    app.settle_map();
    let map = app.map().expect("a map of the current throw").clone();
    assert!(map.refined());
    let room = super::super::view::map::grid_room(&app, app.screen).unwrap();
    assert_eq!((map.axes[0].count, map.axes[1].count), room);
    assert_eq!(map.cells.len(), room.0 * room.1);
    // The same cells as the library's map over the same axes.
    let spec = MapSpec {
        x: map.axes[0],
        y: map.axes[1],
        value: MapValue::Catch,
        forgiveness: forgiveness_spec(),
    };
    let lib = batch::compute_map(
        &app.design,
        &app.tuning,
        &app.throw,
        &app.config,
        &spec,
        Shard::default(),
        &Control::default(),
    )
    .unwrap();
    let outcomes: Vec<_> = lib
        .cells
        .iter()
        .map(|c| {
            c.flight
                .as_ref()
                .map(|f| f.summary.outcome)
                .map_err(|e| e.to_string())
        })
        .collect();
    assert_eq!(map.cells, outcomes);
    // The throw is on a cell, and that cell's flight is the throw's own.
    let at = |a: usize| {
        catch_map::node(&map.axes[a], app.axis_value(app.map_tab.axes[a])).expect("on a cell")
    };
    let single = FlightJob {
        simulator: Arc::clone(&app.simulator.0),
        throw: app.throw,
    }
    .fly_summary()
    .unwrap();
    assert_eq!(map.cell(at(0), at(1)), &Ok(single.outcome));
    // The other tabs compute no map.
    let mut other = App::sample();
    for _ in 0..5 {
        assert!(
            other
                .next_job()
                .is_none_or(|j| !matches!(j.kind, JobKind::Map { .. }))
        );
    }
}

#[test]
fn a_map_job_stays_while_the_throw_moves_on_the_map_and_stops_once_left_behind() {
    let mut app = on_map_tab();
    let job = job_of(&mut app, |k| matches!(k, JobKind::Map { .. }));
    let cancel = Arc::clone(job.cancel.as_ref().unwrap());
    // Along the map's axes the map stays what it is.
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: false,
        }],
    );
    app.next_job();
    assert!(!cancel.load(Ordering::Relaxed), "moving on the map kept it");
    // Another preset is another map.
    app.update(Message::TogglePreset);
    app.next_job();
    assert!(
        cancel.load(Ordering::Relaxed),
        "the map left behind was stopped"
    );
    let result = job.run();
    assert!(matches!(
        result.batch,
        Some(BatchOutcome::Map(Err(BatchError::Cancelled { .. })))
    ));
    app.accept(result);
    assert!(app.last_map().is_none());
    app.settle_map();
    assert_eq!(app.map().unwrap().key.config, app.config);
}

#[test]
fn arrows_on_the_map_move_the_throw_one_cell_keep_the_map_and_undo_restores_it() {
    let mut app = on_map_tab();
    app.settle_map();
    let key = app.map().unwrap().key.clone();
    let start = app.throw;
    let (lay, wind) = (ThrowParam::Layover, ThrowParam::WindAngle);
    app.update(Message::Adjust {
        steps: 1,
        coarse: false,
    });
    let moved = lay.get(&app.throw) - lay.get(&start);
    assert!((moved - key.axes[0].step()).abs() < 1e-9, "{moved}");
    assert_eq!(wind.get(&app.throw), wind.get(&start));
    app.update(Message::SelectPrevious);
    let moved = wind.get(&app.throw) - wind.get(&start);
    assert!((moved - key.axes[1].step()).abs() < 1e-9, "{moved}");
    // The map is still the map of the moved throw: nothing to fly again.
    assert_eq!(app.map().map(|m| &m.key), Some(&key));
    settled(&mut app, &[Message::Undo, Message::Undo]);
    assert_eq!(app.throw, start);
    assert_eq!(app.map().map(|m| &m.key), Some(&key));
}

#[test]
fn changing_the_axes_moves_the_arrow_keys_along_the_new_ones() {
    let mut app = on_map_tab();
    // x: layover → aim (the next slider); y: angle to the wind → release height.
    app.update(Message::MapAxis {
        axis: 0,
        forward: true,
    });
    app.update(Message::MapAxis {
        axis: 1,
        forward: true,
    });
    assert_eq!(
        app.map_tab.axes,
        [
            Param::Throw(ThrowParam::Aim),
            Param::Throw(ThrowParam::Height)
        ]
    );
    app.settle_map();
    let key = app.map().unwrap().key.clone();
    assert_eq!(key.axes.map(|a| a.param), app.map_tab.axes);
    let start = app.throw;
    settled(
        &mut app,
        &[
            Message::Adjust {
                steps: 1,
                coarse: false,
            },
            Message::SelectPrevious,
        ],
    );
    let mut want = start;
    want.aim_deg = key.axes[0].value(catch_map::node(&key.axes[0], start.aim_deg).unwrap() + 1);
    want.height_m = key.axes[1].value(catch_map::node(&key.axes[1], start.height_m).unwrap() + 1);
    assert_eq!(app.throw, want, "aim and height moved, nothing else");
    // An axis can be a tuning value of all arms at once, or of the arm being tuned: x
    // backwards from aim passes layover, speed, spin, then wraps round to all arms' tape flaps,
    // and four more back to the arm's own.
    let back = |app: &mut App, n: usize| {
        for _ in 0..n {
            app.update(Message::MapAxis {
                axis: 0,
                forward: false,
            });
        }
    };
    back(&mut app, 4);
    assert_eq!(app.map_tab.axes[0], Param::AllArms(TuningParam::TapeDrag));
    back(&mut app, 4);
    let tape = Param::Arm {
        arm: 0,
        value: TuningParam::TapeDrag,
    };
    assert_eq!(app.map_tab.axes[0], tape);
    let key = app.map_key().unwrap();
    let throw = app.throw;
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: false,
        }],
    );
    assert_eq!(app.throw, throw);
    assert!((app.tuning.arms[0].tape_drag - key.axes[0].step()).abs() < 1e-12);
    assert!(app.boomerang().mass.mass_kg > 0.0);
    settled(&mut app, &[Message::Undo]);
    assert!(app.tuning.is_zero());
}

#[test]
fn the_forgiveness_is_the_librarys_and_never_that_of_a_throw_left_behind() {
    let mut app = App::sample();
    assert!(app.forgiveness().is_none(), "computing at first");
    app.settle_forgiveness();
    let sim = Simulator::new(app.boomerang(), &app.config).unwrap();
    let want =
        batch::forgiveness(&sim, &app.throw, &forgiveness_spec(), &Control::default()).unwrap();
    assert_eq!(app.forgiveness(), Some(&Ok(want)));
    assert_eq!(want.throws, FORGIVENESS_THROWS);
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: false,
        }],
    );
    assert!(
        app.forgiveness().is_none(),
        "the old share is not this throw's"
    );
    // A job out for the old throw is stopped once the throw moves on.
    let job = job_of(&mut app, |k| matches!(k, JobKind::Forgiveness { .. }));
    let cancel = Arc::clone(job.cancel.as_ref().unwrap());
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: false,
        }],
    );
    app.next_job();
    assert!(cancel.load(Ordering::Relaxed));
}

#[test]
fn the_sample_opens_on_the_first_throw_slider_with_its_flight() {
    let app = App::sample();
    assert_eq!(app.selected_param(), ThrowParam::Spin);
    assert_eq!(app.throw, app.design.throw.unwrap());
    assert!(app.flight().unwrap().samples.len() > 100);
    assert!(!app.is_stale());
}

#[test]
fn selection_wraps_around_both_panels() {
    let mut app = App::sample();
    app.update(Message::SelectPrevious);
    assert_eq!(app.selected_param(), ThrowParam::Incidence);
    app.update(Message::SelectNext);
    assert_eq!(app.selected_param(), ThrowParam::Spin);
    app.update(Message::SwitchPanel);
    assert_eq!(app.panel, Panel::Tuning);
    assert_eq!(app.selected_tuning(), Some(TuningParam::Twist));
    for _ in 0..TUNING_ROWS {
        app.update(Message::SelectNext);
    }
    assert_eq!(app.selected_tuning(), Some(TuningParam::Twist));
}

#[test]
fn a_change_marks_stale_and_settle_resimulates_once() {
    let mut app = App::sample();
    let before = app.flight().unwrap().summary;
    app.update(Message::Adjust {
        steps: 1,
        coarse: true,
    });
    assert!(app.is_stale());
    assert_eq!(app.throw.spin_hz, 23.0);
    app.settle();
    assert!(!app.is_stale());
    assert_ne!(app.flight().unwrap().summary, before);
    assert!(
        app.status.starts_with("spin 23.0 Hz: caught"),
        "{}",
        app.status
    );
}

#[test]
fn throw_sliders_clamp_at_their_range_and_the_throw_stays_valid() {
    let mut app = App::sample();
    for row in 0..ThrowParam::ALL.len() {
        app.throw_tab.row = row;
        let p = app.selected_param();
        for _ in 0..200 {
            app.update(Message::Adjust {
                steps: 1,
                coarse: true,
            });
        }
        assert_eq!(p.get(&app.throw), app.throw_spec(p).max, "{p:?}");
        app.throw
            .validate()
            .expect("the slider's top is a valid throw");
        for _ in 0..400 {
            app.update(Message::Adjust {
                steps: -1,
                coarse: true,
            });
        }
        assert_eq!(p.get(&app.throw), app.throw_spec(p).min, "{p:?}");
        app.throw
            .validate()
            .expect("the slider's bottom is a valid throw");
        app.update(Message::ResetThrow);
    }
    app.update(Message::Adjust {
        steps: -1,
        coarse: false,
    });
    assert!(app.status.contains("lowest"), "{}", app.status);
}

#[test]
fn tuning_changes_the_design_and_the_flight() {
    let mut app = App::sample();
    let before = app.flight().unwrap().summary;
    settled(
        &mut app,
        &[
            Message::SwitchPanel,
            Message::SelectNext,
            Message::SelectNext,
        ],
    );
    assert_eq!(app.selected_tuning(), Some(TuningParam::AddedMass));
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: true,
        }],
    );
    assert_eq!(app.tuning.arms[0].added_mass_g, 5.0);
    assert!(app.tuning.arms[1].is_zero());
    let tuned = app.tuned_design().clone();
    assert_ne!(tuned, app.design);
    let mass = |d: &Design| d.elements.iter().map(|e| e.mass_kg).sum::<f64>();
    assert!((mass(&tuned) - mass(&app.design) - 0.005).abs() < 1e-12);
    assert!((app.boomerang().mass.mass_kg - mass(&tuned)).abs() < 1e-12);
    assert_ne!(app.flight().unwrap().summary, before);
    settled(&mut app, &[Message::ResetTuning]);
    assert!(!app.tuning.is_zero(), "R asks first");
    assert_eq!(app.overlay, Overlay::Confirm(Question::RemoveTuning));
    settled(&mut app, &[Message::Yes]);
    assert!(app.tuning.is_zero());
    assert_eq!(app.flight().unwrap().summary, before);
}

#[test]
fn the_arm_chooser_moves_between_arms() {
    let mut app = App::sample();
    app.update(Message::SwitchPanel);
    app.update(Message::SelectPrevious);
    assert_eq!(app.selected_tuning(), None);
    app.update(Message::Adjust {
        steps: 1,
        coarse: false,
    });
    assert_eq!(app.arm_name(), "dingle");
    // After the last arm, all arms at once; then the first again.
    app.update(Message::NextArm);
    assert_eq!(app.arm_name(), "all arms");
    app.update(Message::NextArm);
    assert_eq!(app.arm_name(), "lift");
    app.update(Message::PreviousArm);
    assert!(app.all_arms());
    app.update(Message::PreviousArm);
    assert_eq!(app.tuning_tab.arm, 1);
}

#[test]
fn reset_brings_back_the_starting_throw_and_its_flight() {
    let mut app = App::sample();
    let start = app.flight().unwrap().summary;
    settled(
        &mut app,
        &[
            Message::SelectNext,
            Message::Adjust {
                steps: 3,
                coarse: true,
            },
        ],
    );
    assert_ne!(app.throw, app.start_throw);
    settled(&mut app, &[Message::ResetThrow]);
    assert_eq!(app.throw, app.start_throw);
    assert_eq!(app.flight().unwrap().summary, start);
}

#[test]
fn the_preset_toggles_and_keeps_the_environment() {
    let mut app = App::sample();
    app.config.gravity_m_s2 = 9.7;
    settled(&mut app, &[Message::TogglePreset]);
    assert_eq!(app.preset(), Some(Preset::Fine));
    assert_eq!(app.config.gravity_m_s2, 9.7);
    settled(&mut app, &[Message::TogglePreset]);
    assert_eq!(app.preset(), Some(Preset::Coarse));
}

#[test]
fn m_switches_to_the_rigid_body_and_back_to_the_same_hess_steps() {
    let mut app = App::sample();
    settled(&mut app, &[Message::TogglePreset]);
    let hess = app.flight().unwrap().summary;
    settled(&mut app, &[Message::ToggleModel]);
    assert_eq!(app.config.model, Model::Rigid);
    assert_eq!(app.config.dt_s, crate::sim::rigid::DEFAULT_DT_S);
    let rigid = app.flight().unwrap();
    assert_eq!(rigid.model, Model::Rigid);
    assert_ne!(rigid.summary, hess, "the rigid body flies its own flight");
    settled(&mut app, &[Message::ToggleModel]);
    assert_eq!(app.config.model, Model::Hess);
    assert_eq!(
        app.preset(),
        Some(Preset::Fine),
        "Hess's fine steps come back"
    );
    assert_eq!(app.flight().unwrap().summary, hess);
    // Undo goes back to the rigid body, and again to Hess's model.
    settled(&mut app, &[Message::Undo]);
    assert_eq!(app.config.model, Model::Rigid);
}

#[test]
fn the_preview_flies_one_step_each_way_and_follows_the_selection() {
    let mut app = App::sample();
    let p = app.preview().expect("the sample computes its preview");
    assert_eq!(p.down.unwrap().value, 20.5);
    assert_eq!(p.up.unwrap().value, 21.5);
    let predicted = p.up.unwrap().comes_back_m();
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: false,
        }],
    );
    assert_eq!(
        app.flight().unwrap().summary.outcome.distance_m(),
        predicted
    );
    assert!(app.preview().is_none(), "a change invalidates the preview");
    assert!(app.compute_preview());
    assert!(!app.compute_preview(), "computed once");
    app.update(Message::SelectNext);
    assert!(app.preview().is_none());
    // At the top of a slider there is no step up.
    app.throw_tab.row = 0;
    for _ in 0..100 {
        app.update(Message::Adjust {
            steps: 1,
            coarse: true,
        });
    }
    app.settle();
    app.compute_preview();
    assert_eq!(app.preview().unwrap().up, None);
    // The arm chooser has nothing to preview.
    settled(&mut app, &[Message::SwitchPanel, Message::SelectPrevious]);
    app.compute_preview();
    assert_eq!(
        app.preview(),
        Some(Preview {
            down: None,
            up: None,
            best: app.preview().and_then(|p| p.best),
        })
    );
}

fn files(throw: &str, design: Option<&str>) -> SavedFiles {
    SavedFiles {
        throw: throw.to_string(),
        design: design.map(str::to_string),
    }
}

#[test]
fn save_is_left_to_the_event_loop_and_a_second_save_says_already_saved() {
    let mut app = App::sample();
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: false,
        }],
    );
    assert_eq!(app.update(Message::Save), Some(Effect::Save));
    app.update(Message::Saved(Ok(files("x.toml", None))));
    assert_eq!(app.status_kind, StatusKind::Done);
    assert_eq!(
        app.status,
        "saved x.toml · fly again: boomsim --design classic2d --throw x.toml"
    );
    assert!(!app.unsaved());
    // Nothing changed: no second copy.
    assert_eq!(app.update(Message::Save), None);
    assert!(
        app.status.starts_with("already saved as x.toml"),
        "{}",
        app.status
    );
    app.update(Message::Saved(Err("disk full".into())));
    assert_eq!(app.status, "not saved: disk full");
}

#[test]
fn the_refly_command_carries_the_model_flags() {
    let mut app = App::sample();
    settled(&mut app, &[Message::TogglePreset]);
    app.config.gravity_m_s2 = 9.7;
    app.config.t_max_s = 20.0;
    assert_eq!(
        app.refly_command(&files("t.toml", Some("d.toml"))),
        "boomsim --design d.toml --throw t.toml --preset fine --gravity 9.7 --t-max 20"
    );
    let mut rigid = App::sample();
    rigid.config = SimConfig::rigid();
    rigid.config.min_range_m = 20.0;
    assert_eq!(
        rigid.refly_command(&files("t.toml", None)),
        "boomsim --design classic2d --throw t.toml --model rigid --min-range 20"
    );
    app.config.dt_s = 0.002;
    assert!(
        app.refly_command(&files("t.toml", None))
            .contains("--dt 0.002 --phases 32 --refresh 3"),
    );
}

#[test]
fn every_change_undoes_and_redoes() {
    let mut app = App::sample();
    let start = app.state();
    let step = Message::Adjust {
        steps: 1,
        coarse: true,
    };
    settled(&mut app, &[step.clone(), Message::SelectNext, step.clone()]);
    settled(&mut app, &[Message::SwitchPanel, step.clone()]);
    settled(&mut app, &[Message::TogglePreset, Message::ResetThrow]);
    let end = app.state();
    assert_eq!(app.history(), (5, 0));
    for _ in 0..5 {
        settled(&mut app, &[Message::Undo]);
    }
    assert_eq!(app.state(), start);
    assert!(
        app.status.starts_with("undid spin 23.0 Hz: caught"),
        "{}",
        app.status
    );
    settled(&mut app, &[Message::Undo]);
    assert_eq!(app.status, "nothing to undo");
    for _ in 0..5 {
        settled(&mut app, &[Message::Redo]);
    }
    assert_eq!(app.state(), end);
    assert_eq!(app.flight().unwrap().summary, {
        let mut fresh = App::sample();
        fresh.throw = end.throw;
        fresh.set_tuning(end.tuning.clone()).expect("cuts");
        fresh.config = end.config;
        fresh.settle();
        fresh.flight().unwrap().summary
    });
    // A new change after an undo drops the redo list.
    settled(&mut app, &[Message::Undo, step]);
    assert_eq!(app.history().1, 0);
}

#[test]
fn quitting_with_unsaved_changes_asks_and_esc_never_quits() {
    let mut app = App::sample();
    app.update(Message::Quit);
    assert!(app.quit, "nothing changed: q quits at once");
    let mut app = App::sample();
    settled(
        &mut app,
        &[Message::Adjust {
            steps: 1,
            coarse: false,
        }],
    );
    app.update(Message::Quit);
    assert!(!app.quit);
    assert_eq!(app.overlay, Overlay::Confirm(Question::Quit));
    app.update(Message::Close);
    assert_eq!(app.overlay, Overlay::None);
    app.update(Message::Close);
    assert!(!app.quit);
    assert!(app.status.contains("q quits"), "{}", app.status);
    app.update(Message::Quit);
    // A second Ctrl-C (or q) at the question quits.
    app.update(Message::Quit);
    assert!(app.quit);
    // s at the question saves, then quits once the save worked.
    let mut app = App::sample();
    settled(
        &mut app,
        &[
            Message::Adjust {
                steps: 1,
                coarse: false,
            },
            Message::Quit,
        ],
    );
    assert_eq!(app.update(Message::SaveAndQuit), Some(Effect::Save));
    assert!(!app.quit);
    app.update(Message::Saved(Ok(files("a.toml", None))));
    assert!(app.quit);
}

#[test]
fn a_typed_value_is_checked_against_the_slider_range() {
    let mut app = App::sample();
    app.update(Message::OpenPrompt);
    for c in "55".chars() {
        app.update(Message::PromptChar(c));
    }
    app.update(Message::PromptSubmit);
    match &app.overlay {
        Overlay::Prompt(p) => assert_eq!(
            p.error.as_deref(),
            Some("55 is outside the slider's range: 2.0 to 40.0 Hz")
        ),
        o => panic!("{o:?}"),
    }
    assert_eq!(app.throw.spin_hz, 21.0);
    app.update(Message::PromptBackspace);
    app.update(Message::PromptBackspace);
    for c in "23.3".chars() {
        app.update(Message::PromptChar(c));
    }
    app.update(Message::PromptSubmit);
    assert_eq!(app.overlay, Overlay::None);
    assert_eq!(app.throw.spin_hz, 23.3);
    app.settle();
    assert!(
        app.status.starts_with("spin 23.3 Hz: caught"),
        "{}",
        app.status
    );
    // Esc cancels.
    app.update(Message::OpenPrompt);
    app.update(Message::PromptChar('9'));
    app.update(Message::Close);
    assert_eq!(app.throw.spin_hz, 23.3);
    app.update(Message::OpenPrompt);
    app.update(Message::PromptChar('-'));
    app.update(Message::PromptSubmit);
    assert!(
        matches!(&app.overlay, Overlay::Prompt(p) if p.error.as_deref() == Some("\"-\" is not a number"))
    );
}

#[test]
fn clicks_select_rows_and_set_gauges_and_the_wheel_steps() {
    let mut app = App::sample();
    app.screen = Rect::new(0, 0, 80, 24);
    let layout = ScreenLayout::new(&app, app.screen);
    let inner = layout.panel_inner();
    // The layout: the aim row, at the left of its label.
    click(&mut app, inner.x + 2, inner.y + 3);
    assert_eq!(app.selected_param(), ThrowParam::Aim);
    assert_eq!(
        app.throw, app.start_throw,
        "a click on a label only selects"
    );
    // The right end of the layover gauge sets 90.
    let (start, len) = super::super::view::gauges::gauge_span(inner.width, layout.wide);
    click(&mut app, inner.x + start + len - 1, inner.y + 2);
    assert_eq!(app.selected_param(), ThrowParam::Layover);
    assert_eq!(app.throw.layover_deg(), 90.0);
    // The wheel over the spin row steps spin.
    wheel(&mut app, inner.x + 2, inner.y, true);
    assert_eq!(app.throw.spin_hz, 21.5);
    // The tuning tab.
    let tabs = super::super::view::panels::tab_spans(&layout.look, app.panel, layout.panel);
    click(&mut app, tabs[1].0 + 1, layout.panel.y);
    assert_eq!(app.panel, Panel::Tuning);
}

#[test]
fn a_job_left_behind_is_dropped() {
    let mut app = App::sample();
    app.update(Message::Adjust {
        steps: 1,
        coarse: false,
    });
    let old = app.next_job().expect("the new state's flight");
    app.update(Message::Adjust {
        steps: 1,
        coarse: false,
    });
    let new = app.next_job().expect("the newer state's flight");
    app.accept(old.run());
    assert!(app.is_stale(), "the old flight does not count");
    app.accept(new.run());
    assert!(!app.is_stale());
    assert_eq!(app.throw.spin_hz, 22.0);
    // Then the preview.
    let preview = app.next_job().expect("the preview");
    assert!(matches!(preview.kind, JobKind::Preview { .. }));
    // Then the flight box's share of returning throws, and nothing more.
    let share = app.next_job().expect("the forgiveness");
    assert!(matches!(share.kind, JobKind::Forgiveness { .. }));
    assert!(app.next_job().is_none(), "each handed out once");
    app.accept(preview.run());
    assert!(app.preview().is_some());
    app.accept(share.run());
    assert!(app.forgiveness().is_some());
    assert!(app.next_job().is_none());
}

/// Runs every job the app hands out, here, until it needs none.
fn run_all(app: &mut App) {
    while let Some(job) = app.next_job() {
        let r = job.run();
        app.accept(r);
    }
}

#[test]
fn a_running_search_shows_how_many_flights_it_has_flown() {
    let mut app = App::sample();
    app.update(Message::Find);
    // Run the jobs but hold back the search's answer: the search is still "running".
    let mut search = None;
    while let Some(job) = app.next_job() {
        let r = job.run();
        if r.solution.is_some() {
            search = Some(r);
            break;
        }
        app.accept(r);
    }
    let result = search.expect("a search job");
    let flights = result.solution.as_ref().unwrap().as_ref().unwrap().flights;
    assert!(app.show_search_progress());
    assert_eq!(
        app.status,
        format!("searching… {flights} flights (Esc cancels)")
    );
    assert!(!app.show_search_progress(), "no change, no redraw");
    app.accept(result);
    assert!(!app.searching() && !app.show_search_progress());
}

#[test]
fn f_finds_a_throw_that_enter_takes_and_u_undoes() {
    let mut app = App::sample();
    let start = app.throw;
    app.update(Message::Find);
    assert!(app.searching());
    assert!(app.status.starts_with("searching…"), "{}", app.status);
    run_all(&mut app);
    let Overlay::Found(found) = app.overlay.clone() else {
        panic!("no found throw: {}", app.status);
    };
    assert!(found.solution.found, "{:?}", found.solution.summary.outcome);
    assert!(found.solution.summary.outcome.caught_within(0.5));
    // Only layover, aim and the angle to the wind moved, each inside its slider.
    let t = found.solution.throw;
    assert_eq!(
        (t.spin_hz, t.speed_m_s, t.wind_m_s, t.height_m),
        (
            start.spin_hz,
            start.speed_m_s,
            start.wind_m_s,
            start.height_m
        )
    );
    for p in [ThrowParam::Layover, ThrowParam::Aim, ThrowParam::WindAngle] {
        let spec = app.throw_spec(p);
        assert!((spec.min..=spec.max).contains(&p.get(&t)), "{p:?}");
    }
    // Esc discards it.
    app.update(Message::Close);
    assert_eq!(app.throw, start);
    // Again, and Enter takes it; u undoes it.
    app.update(Message::Find);
    run_all(&mut app);
    assert!(matches!(app.overlay, Overlay::Found(_)));
    app.update(Message::Yes);
    app.settle();
    assert_eq!(app.throw, t);
    assert!(
        app.status
            .starts_with("found throw taken (u undoes it): caught"),
        "{}",
        app.status
    );
    assert!(app.flight().unwrap().summary.outcome.caught_within(0.5));
    app.update(Message::Undo);
    app.settle();
    assert_eq!(app.throw, start);
}

#[test]
fn the_best_step_is_the_best_of_every_throw_slider() {
    let mut app = App::sample();
    let best = app.preview().and_then(|p| p.best).expect("a best step");
    // Check it against every one-step flight.
    let sim = Simulator::new(app.boomerang(), &app.config).unwrap();
    for p in ThrowParam::ALL {
        for dir in [-1, 1] {
            let mut t = app.throw;
            let v = app.throw_spec(p).step(p.get(&t), dir, false);
            p.set(&mut t, v);
            let r = sim.fly_summary(&t).unwrap().outcome;
            assert!(
                !r.is_better_than(&best.outcome),
                "{p:?} {dir}: {r:?} beats {best:?}"
            );
        }
    }
    // It follows the state.
    app.update(Message::Adjust {
        steps: 1,
        coarse: true,
    });
    assert!(app.preview().is_none());
    app.compute_preview();
    assert!(app.preview().unwrap().best.is_some());
}

#[test]
fn esc_cancels_a_search() {
    let mut app = App::sample();
    app.update(Message::Find);
    let job = app.next_job().expect("the search");
    app.update(Message::Close);
    assert!(!app.searching());
    assert_eq!(app.status, "search cancelled (Esc)");
    app.accept(job.run());
    assert_eq!(
        app.overlay,
        Overlay::None,
        "a cancelled search shows nothing"
    );
}

#[test]
fn a_decimal_comma_is_a_point_and_letters_are_refused_in_words() {
    let mut app = App::sample();
    app.update(Message::SelectNext); // speed
    app.update(Message::OpenPrompt);
    for c in "2,5x".chars() {
        app.update(Message::PromptChar(c));
    }
    assert!(matches!(&app.overlay, Overlay::Prompt(p) if p.text == "2.5x"));
    // The letter is refused in words on Enter, not dropped (2.5 would be flown unseen).
    app.update(Message::PromptSubmit);
    assert!(
        matches!(&app.overlay, Overlay::Prompt(p) if p.error.as_deref() == Some("\"2.5x\" is not a number")),
        "{:?}",
        app.overlay
    );
    assert_eq!(app.throw, app.start_throw);
    for _ in 0..4 {
        app.update(Message::PromptBackspace);
    }
    for c in "17,5".chars() {
        app.update(Message::PromptChar(c));
    }
    app.update(Message::PromptSubmit);
    assert_eq!(app.throw.speed_m_s, 17.5, "17,5 is seventeen and a half");
}

#[test]
fn shift_tab_goes_back_and_digits_jump_to_a_tab() {
    let mut app = App::sample();
    app.update(Message::PreviousPanel);
    assert_eq!(app.panel, Panel::Map);
    app.update(Message::PreviousPanel);
    assert_eq!(app.panel, Panel::Tuning);
    app.update(Message::ShowPanel(Panel::Throw));
    assert_eq!(app.panel, Panel::Throw);
}

#[test]
fn the_best_step_never_names_what_a_thrower_does_not_choose() {
    // Whatever the wind and release height, the best step names neither (nor the incidence).
    for (row, steps) in [(4, 0), (4, 15), (4, 40), (6, -8), (6, 10)] {
        let mut app = App::sample();
        app.throw_tab.row = row;
        app.update(Message::Adjust {
            steps,
            coarse: false,
        });
        app.compute_preview();
        let best = app.preview().and_then(|p| p.best).expect("a best step");
        assert!(
            matches!(best.param, Param::Throw(p) if THROWER_CONTROLS.contains(&p)),
            "best step names {:?}",
            best.param
        );
    }
}

/// Issue 18 §7: the Tuning tab's `f` does not run inside `update`: it is a job for the search
/// thread. While it is out, a key still changes the tuning and the new boomerang is flown.
#[test]
fn a_tuning_search_is_a_job_and_keys_answer_while_it_runs() {
    let mut app = App::sample();
    settled(&mut app, &[Message::SwitchPanel]);
    assert_eq!(app.panel, Panel::Tuning);
    app.update(Message::Find);
    assert!(app.searching());
    let search = app.next_job().expect("the tuning search, handed out");
    assert!(
        search.search.as_ref().is_some_and(|s| s.tuning.is_some()),
        "a search over the tuning values"
    );
    let outcome = |app: &App| app.flight.as_ref().map(|f| f.summary.outcome).ok();
    let before = (app.tuning.clone(), outcome(&app));
    app.update(Message::Adjust {
        steps: 4,
        coarse: false,
    });
    // The key's flight is its own job, handed out while the search is still out.
    while let Some(job) = app.next_job() {
        assert!(job.search.is_none(), "only one search at a time");
        let result = job.run();
        app.accept(result);
    }
    assert_ne!(app.tuning, before.0, "the key changed the tuning");
    assert_ne!(outcome(&app), before.1, "and the new boomerang flew");
    // The search's answer still comes back and is taken.
    app.accept(search.run());
}
