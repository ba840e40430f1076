//! The terminal UI's response to one key press: the update, the re-simulation of the sample
//! flight, and the redraw of a 120×40 screen onto a `TestBackend`. The issue asks for well under
//! a frame (16 ms) with the default (coarse) preset; the fine preset is measured for comparison.
//! The idle-time preview (two more simulations, skipped while keys are waiting) is measured
//! separately.

use std::hint::black_box;

use boomsim::tui::{App, Message};
use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

fn key_press(c: &mut Criterion) {
    let mut group = c.benchmark_group("tui");
    for fine in [false, true] {
        let mut app = App::sample();
        if fine {
            app.update(Message::TogglePreset);
            app.settle();
        }
        let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test backend");
        let name = if fine {
            "key_press_update_simulate_draw_120x40_fine"
        } else {
            "key_press_update_simulate_draw_120x40"
        };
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
            })
        });
    }
    let mut app = App::sample();
    let mut up = true;
    group.bench_function("idle_preview_two_flights", |b| {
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

criterion_group!(benches, key_press);
criterion_main!(benches);
