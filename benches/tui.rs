//! The terminal UI's response to one key press: the update, the re-simulation of the sample
//! flight, the redraw of a 120×40 screen onto a `TestBackend`, and the screen as drawn handed
//! back to the model, as the event loop does. The issue asks for well under
//! a frame (16 ms) with the default (coarse) preset; the fine preset is measured for comparison.
//! The rigid-body model (`m`) is measured too: its key → frame is the time until the screen shows
//! the rigid flight (the UI flies it on a worker thread and keeps showing the last flight until
//! then). The idle-time preview (two more flights, and up to sixteen summary-only ones for the
//! best step over all sliders, skipped while keys are waiting) is measured separately, and so is a
//! key on the Tuning tab of a plan-form design (the elbow one step: the arms cut again, flown and
//! the plan redrawn).

use std::hint::black_box;

use boomsim::sim::{Preset, SimConfig};
use boomsim::tui::{App, Message, Panel};
use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

fn key_press(c: &mut Criterion) {
    let mut group = c.benchmark_group("tui");
    for (name, switch) in [
        ("key_press_update_simulate_draw_120x40", None),
        (
            "key_press_update_simulate_draw_120x40_fine",
            Some(Message::TogglePreset),
        ),
        (
            "key_press_update_simulate_draw_120x40_rigid",
            Some(Message::ToggleModel),
        ),
    ] {
        let mut app = App::sample();
        app.screen = ratatui::layout::Rect::new(0, 0, 120, 40);
        if let Some(m) = switch {
            app.update(m);
            app.settle();
        }
        let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test backend");
        let mut up = true;
        group.bench_function(name, |b| {
            b.iter(|| {
                // Alternate → and ← so the throw stays near the sample.
                let steps = if up { 1 } else { -1 };
                up = !up;
                app.update(black_box(Message::Adjust {
                    steps,
                    coarse: false,
                }));
                app.settle();
                terminal
                    .draw(|f| f.render_widget(&app, f.area()))
                    .expect("draw");
                // As the event loop does after each draw.
                app.hand_in_drawn();
            })
        });
    }
    // The Tuning tab of a plan-form design: a step of the elbow cuts the arms again, flies the
    // new boomerang and redraws the plan (issue 19 §4).
    let mut app = plan_form_app();
    app.screen = ratatui::layout::Rect::new(0, 0, 120, 40);
    app.update(Message::ShowPanel(Panel::Tuning));
    for _ in 0..6 {
        app.update(Message::SelectNext);
    }
    app.settle();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test backend");
    let mut up = true;
    group.bench_function("key_press_tuning_elbow_recut_simulate_draw_120x40", |b| {
        b.iter(|| {
            let steps = if up { 1 } else { -1 };
            up = !up;
            app.update(black_box(Message::Adjust {
                steps,
                coarse: false,
            }));
            app.settle();
            terminal
                .draw(|f| f.render_widget(&app, f.area()))
                .expect("draw");
            app.hand_in_drawn();
        })
    });
    let mut app = App::sample();
    let mut up = true;
    group.bench_function("idle_preview_and_best_step", |b| {
        b.iter(|| {
            let steps = if up { 1 } else { -1 };
            up = !up;
            app.update(Message::Adjust {
                steps,
                coarse: false,
            });
            app.settle();
            black_box(app.compute_preview());
        })
    });
    let app = App::sample();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test backend");
    group.bench_function("draw_only_120x40", |b| {
        b.iter(|| {
            terminal
                .draw(|f| f.render_widget(black_box(&app), f.area()))
                .expect("draw");
        })
    });
    group.finish();
}

/// The UI on `designs/classic2d-plan.toml` and its sample throw, coarse preset.
fn plan_form_app() -> App {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/designs/classic2d-plan.toml");
    let design = boomsim::files::load_design(path).expect("loads");
    let throw = design.throw.expect("a sample throw");
    App::new(
        boomsim::scenario::Scenario {
            design,
            design_source: path.to_string(),
            throw,
            config: SimConfig::preset(Preset::Coarse),
        },
        false,
    )
}

criterion_group!(benches, key_press);
criterion_main!(benches);
