//! The seven figures of one flight ([`Figure::ALL`]) as one [`Render`] figure
//! ([`FlightFigure`], from [`FlightReport::figure`]): the samples checked once, the header drawn,
//! then the chosen figure's own drawing.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::context::Context;
use super::error::{DrawResult, RenderError, draw_error};
use super::figure::Figure;
use super::options::FigureOptions;
use super::output::Render;
use super::report::FlightReport;
use super::size::FigureSize;
use super::{charts, font, legend, plan, top, trajectory3d, vector};

/// One figure of one flight, to draw with [`Render`].
#[derive(Debug, Clone, Copy)]
pub struct FlightFigure<'a> {
    /// Which figure (not [`Figure::Compare`] nor [`Figure::Solid`], which are drawn from their
    /// own reports).
    pub figure: Figure,
    /// What it shows.
    pub report: FlightReport<'a>,
}

impl<'a> FlightReport<'a> {
    /// `figure` of this flight, to draw ([`Render`]: `report.figure(Figure::Top).png(&options)`).
    pub fn figure(&self, figure: Figure) -> FlightFigure<'a> {
        FlightFigure {
            figure,
            report: *self,
        }
    }
}

impl Render for FlightFigure<'_> {
    type Options = FigureOptions;

    fn size(options: &FigureOptions) -> FigureSize {
        options.size()
    }

    fn draw_svg(&self, options: &FigureOptions) -> Result<String, RenderError> {
        let (figure, report) = (self.figure, &self.report);
        if figure == Figure::Compare {
            return Err(RenderError::NeedsTwoFlights);
        }
        if figure == Figure::Solid {
            return Err(RenderError::NeedsSolid);
        }
        let (w, h) = prepare(report, options)?;
        vector::draw_svg(w, h, |root| draw(figure, root, report, options))
    }
}

fn prepare(report: &FlightReport<'_>, options: &FigureOptions) -> Result<(u32, u32), RenderError> {
    FigureOptions::check_size(options.width_px, options.height_px)?;

    if report.flight.samples.is_empty() {
        return Err(RenderError::EmptyFlight);
    }
    check_plottable(&report.flight.samples)?;
    font::register();
    Ok((options.width_px, options.height_px))
}

/// Largest coordinate (m), speed (m/s), spin (Hz) or angle (degrees) a figure will draw.
pub const MAX_PLOTTED_VALUE: f64 = 1e5;

/// Refuses samples that plotters cannot draw in bounded time: non-finite or absurdly large.
pub(super) fn check_plottable(samples: &[crate::sim::Sample]) -> Result<(), RenderError> {
    for s in samples {
        let values = [
            ("X position (m)", s.position_m[0]),
            ("Y position (m)", s.position_m[1]),
            ("height (m)", s.position_m[2]),
            ("speed (m/s)", s.speed_m_s),
            ("spin (Hz)", s.spin_hz),
            ("stand-up angle (°)", s.stand_up_deg),
            ("direction (°)", s.direction_deg),
            ("elevation (°)", s.elevation_deg),
            ("incidence (°)", s.incidence_deg),
            ("time (s)", s.t_s),
        ];
        for (what, value) in values {
            if !(value.is_finite() && value.abs() <= MAX_PLOTTED_VALUE) {
                return Err(RenderError::Unplottable {
                    t_s: s.t_s,
                    what,
                    value,
                });
            }
        }
    }
    Ok(())
}

fn draw<DB: DrawingBackend>(
    figure: Figure,
    root: &DrawingArea<DB, Shift>,
    report: &FlightReport<'_>,
    options: &FigureOptions,
) -> Result<(), RenderError> {
    let ctx = Context::new(figure, report, options);
    let result = (|| -> DrawResult<DB> {
        root.fill(&ctx.colour(options.palette.paper))?;
        let body = legend::draw_header(root, &ctx)?;
        match figure {
            Figure::Trajectory3d => trajectory3d::draw(&body, &ctx),
            Figure::Angles => charts::draw_angles(&body, &ctx),
            Figure::SpinSpeed => charts::draw_spin_speed(&body, &ctx),
            Figure::Top => top::draw(&body, &ctx),
            Figure::Side => charts::draw_height(&body, &ctx, charts::Across::Downrange),
            Figure::Height => charts::draw_height(&body, &ctx, charts::Across::Time),
            Figure::Plan => plan::draw(&body, &ctx),
            // Refused before drawing, in draw_svg.
            Figure::Compare | Figure::Solid => Ok(()),
        }
    })();
    result.map_err(|e| draw_error(figure, e))
}
