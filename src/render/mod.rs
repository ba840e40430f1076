//! Figures of a flight, drawn with plotters into in-memory images (PNG pixels, SVG text, PDF).
//!
//! Seven figures of a flight ([`Figure`](crate::render::Figure)): the flight in 3-D over the competition field, the
//! reported angles, spin and speed, the top-down path, the side view (height against downrange
//! distance), height against time, and the boomerang's plan form; besides them the compare
//! figure, the map, the scatter and the solid. Each carries a header naming the design and the
//! throw and a line with the flight summary.
//!
//! Everything that decides what a figure looks like is in [`FigureOptions`](crate::render::FigureOptions): size, the 3-D view,
//! the colours ([`Palette`](crate::render::Palette), from [`crate::theme`] by default) and the field marks
//! ([`FieldMarks`](crate::render::FieldMarks)). Text is drawn with DejaVu Sans compiled into the binary (registered once,
//! see [`font`](crate::render::font)), never a font of the machine, so the same input gives the same pixels
//! everywhere. This module does no file I/O: the caller writes the bytes.
//!
//! How the rooms fit: what a figure is drawn from (`report`: [`FlightReport`](crate::render::FlightReport),
//! [`CompareReport`](crate::render::CompareReport); the map, scatter and solid have their own), how it looks (`options`,
//! `size`, `palette`), and the one trait that draws it ([`Render`](crate::render::Render), in `output`: each figure
//! draws itself once as SVG, and `rgb`, `png`, `svg` and `pdf` come from that one drawing, made
//! by [`vector`](crate::render::vector)). A flight's figures are [`FlightReport::figure`](crate::render::FlightReport::figure) (`flight`). The drawing
//! helpers sit below the figures that use them: `context` (sizes and styles), `legend` (the
//! header, legend rows, the time key), `lines` (dashes), `marks`, `ticks`, `placement` (labels
//! clear of the path and of each other), `field` (the ground and its circles) and `charts`. This
//! face holds only `mod` lines and `pub use`.

pub mod colours;
pub mod font;
pub mod map;
pub mod plan_sheet;
pub mod scatter;
pub mod solid;
pub mod vector;

mod batch_figure;
mod charts;
mod compare;
mod context;
mod error;
mod field;
mod figure;
mod flight;
mod legend;
mod lines;
mod marks;
mod options;
mod output;
mod palette;
mod pdf;
mod placement;
mod plan;
mod report;
mod size;
mod ticks;
mod top;
mod trajectory3d;

pub use colours::Rgb;
pub use error::RenderError;
pub use figure::{Figure, UnknownFigure};
pub use flight::{FlightFigure, MAX_PLOTTED_VALUE};
pub use options::{
    ACCURACY_CIRCLES_M, AUSSIE_LINES_M, FieldMarks, FigureOptions, THROWER_HEIGHT_M, View,
};
pub use output::{Render, encode_png};
pub use palette::Palette;
pub use report::{CompareReport, FlightReport};
pub use size::{FigureSize, MAX_SIDE_PX, MIN_PRINTED_TEXT_PT, MIN_SIZE_PX, PrintedSize};
