//! What can go wrong drawing a figure ([`RenderError`]), and plotters' errors turned into it.

use plotters::prelude::*;
use thiserror::Error;

use super::figure::Figure;
use super::size::{MAX_SIDE_PX, MIN_SIZE_PX};

/// What went wrong drawing a figure.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RenderError {
    /// The image is too small for the header, axes and labels.
    #[error(
        "image size {width}x{height} is too small to draw in: at least {}x{} pixels",
        MIN_SIZE_PX.0,
        MIN_SIZE_PX.1
    )]
    TooSmall {
        /// Width asked for (pixels).
        width: u32,
        /// Height asked for (pixels).
        height: u32,
    },
    /// The image is larger than [`MAX_SIDE_PX`] on a side.
    #[error("image size {width}x{height} is too large: at most {MAX_SIDE_PX} pixels a side")]
    TooLarge {
        /// Width asked for (pixels).
        width: u32,
        /// Height asked for (pixels).
        height: u32,
    },
    /// The flight has no samples to draw.
    #[error("the flight has no samples to draw")]
    EmptyFlight,
    /// A sample holds a non-finite or absurd value: such a flight has diverged and is not drawn
    /// (plotters' line drawing does not end on such coordinates).
    #[error(
        "the flight cannot be drawn: at t = {t_s} s its {what} is {value}, beyond anything a flight reaches (it has diverged: use a smaller --dt, or --preset fine)"
    )]
    Unplottable {
        /// When.
        t_s: f64,
        /// Which value.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// plotters failed while drawing.
    #[error("cannot draw the {figure} figure: {message}")]
    Draw {
        /// The figure.
        figure: Figure,
        /// plotters' message.
        message: String,
    },
    /// plotters failed while drawing a batch figure (`map`, `scatter`).
    #[error("cannot draw the {figure} figure: {message}")]
    DrawBatch {
        /// The figure.
        figure: &'static str,
        /// plotters' message.
        message: String,
    },
    /// The compare figure needs two flights: it is drawn from a
    /// [`CompareReport`](crate::render::CompareReport).
    #[error("the compare figure needs a flight of each model: draw it from a CompareReport")]
    NeedsTwoFlights,
    /// The solid figure is drawn from a design's solid
    /// ([`SolidReport`](crate::render::solid::SolidReport)).
    #[error("the solid figure shows a design's solid, not a flight: draw it from a SolidReport")]
    NeedsSolid,
    /// The vector document could not be parsed, rasterised or converted to PDF (a defect: the
    /// figures write the document themselves).
    #[error("cannot turn the figure's vector drawing into pixels or PDF: {0}")]
    Vector(String),
    /// The PNG encoder failed.
    #[error("cannot encode the PNG: {0}")]
    Encode(String),
}

pub(super) fn draw_error<E: std::error::Error + Send + Sync>(
    figure: Figure,
    e: DrawingAreaErrorKind<E>,
) -> RenderError {
    RenderError::Draw {
        figure,
        message: e.to_string(),
    }
}

/// The drawing result of a figure on backend `DB`.
pub(super) type DrawResult<DB> =
    Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;
