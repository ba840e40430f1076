//! Rendering the seven figures of the classic2d sample flight, at the default 1200×900 and at the
//! golden tests' 640×480, through the one vector path (plotters' SVG at 4×, rasterised by resvg):
//! pixels only, pixels plus PNG encoding (what `boomsim render` does before writing), and the
//! PDF.

use std::hint::black_box;

use boomsim::design::Design;
use boomsim::render::{Figure, FigureOptions, FlightReport, Render, encode_png};
use boomsim::sim::{SimConfig, Simulator};
use criterion::{Criterion, criterion_group, criterion_main};

fn figures(c: &mut Criterion) {
    let design = Design::builtin("classic2d").expect("built-in design");
    let boomerang = design.boomerang();
    let throw = design.throw.expect("the sample throw");
    let config = SimConfig::default();
    let flight = Simulator::new(&boomerang, &config)
        .unwrap()
        .fly(&throw)
        .unwrap();
    let report = FlightReport {
        design_name: &design.name,
        boomerang: &boomerang,
        throw: &throw,
        flight: &flight,
        config: &config,
    };
    let mut group = c.benchmark_group("render");
    group.sample_size(10);
    for (w, h) in [(1200, 900), (640, 480)] {
        let options = FigureOptions {
            width_px: w,
            height_px: h,
            ..FigureOptions::default()
        };
        group.bench_function(format!("seven figures {w}x{h}, pixels"), |b| {
            b.iter(|| {
                for f in Figure::ALL {
                    black_box(black_box(&report).figure(f).rgb(&options).expect("renders"));
                }
            })
        });
        group.bench_function(format!("seven figures {w}x{h}, pixels + PNG"), |b| {
            b.iter(|| {
                for f in Figure::ALL {
                    let img = black_box(&report).figure(f).rgb(&options).expect("renders");
                    black_box(encode_png(&img).expect("encodes"));
                }
            })
        });
        group.bench_function(format!("seven figures {w}x{h}, PDF"), |b| {
            b.iter(|| {
                for f in Figure::ALL {
                    black_box(black_box(&report).figure(f).pdf(&options).expect("renders"));
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, figures);
criterion_main!(benches);
