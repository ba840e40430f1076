//! The figures of a flight by name ([`Figure`]): what `render --figure` takes, what each is
//! headed, and the error for a name that is none of them.

use std::fmt;
use std::str::FromStr;

use thiserror::Error;

/// The figures `render` can draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Figure {
    /// The flight in 3-D over the field, coloured by time, with its shadow.
    Trajectory3d,
    /// Stand-up, direction, elevation and incidence against time.
    Angles,
    /// Spin and speed against time.
    SpinSpeed,
    /// The path seen from above, with the field.
    Top,
    /// The flight seen from the side: height against the distance downrange (towards the range
    /// point), with the catch band, the release height and the marks.
    Side,
    /// Height against time, with the catch band, the release height and the marks.
    Height,
    /// The boomerang's plan form as a maker sees it.
    Plan,
    /// One throw flown on two sides (Hess's model and the rigid body unless told otherwise):
    /// both paths from above and in 3-D, stand-up, incidence and spin against time (a side
    /// sampled less often than it steps as a band). Drawn from a
    /// [`CompareReport`](crate::render::CompareReport) (its [`Render`](crate::render::Render)),
    /// not one flight; not among [`Figure::ALL`].
    Compare,
    /// The plan form's solid as `boomsim solid` writes it, shaded. Drawn from a
    /// [`SolidReport`](crate::render::solid::SolidReport) (its [`Render`](crate::render::Render)),
    /// not a flight; not among [`Figure::ALL`].
    Solid,
}

impl Figure {
    /// Every figure, in the order they are written.
    pub const ALL: [Figure; 7] = [
        Figure::Trajectory3d,
        Figure::Angles,
        Figure::SpinSpeed,
        Figure::Top,
        Figure::Side,
        Figure::Height,
        Figure::Plan,
    ];

    /// The name used on the command line and in file names.
    pub fn name(self) -> &'static str {
        match self {
            Figure::Trajectory3d => "trajectory3d",
            Figure::Angles => "angles",
            Figure::SpinSpeed => "spin-speed",
            Figure::Top => "top",
            Figure::Side => "side",
            Figure::Height => "height",
            Figure::Plan => "plan",
            Figure::Compare => "compare",
            Figure::Solid => "solid",
        }
    }

    /// What the figure shows, for its header.
    pub fn heading(self) -> &'static str {
        match self {
            Figure::Trajectory3d => "flight in 3-D",
            Figure::Angles => "angles",
            Figure::SpinSpeed => "spin and speed",
            Figure::Top => "flight from above",
            Figure::Side => "from the side",
            Figure::Height => "height against time",
            Figure::Plan => "plan form",
            Figure::Compare => "Hess's model and the rigid body",
            Figure::Solid => "the solid to print",
        }
    }
}

impl fmt::Display for Figure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown figure name.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown figure `{name}`: expected one of {}", Figure::ALL.map(Figure::name).join(", "))]
pub struct UnknownFigure {
    /// The name given.
    pub name: String,
}

impl FromStr for Figure {
    type Err = UnknownFigure;

    fn from_str(s: &str) -> Result<Figure, UnknownFigure> {
        Figure::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| UnknownFigure {
                name: s.to_string(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_names_round_trip() {
        for f in Figure::ALL {
            assert_eq!(f.name().parse::<Figure>(), Ok(f));
        }
        let err = "trajectory".parse::<Figure>().unwrap_err();
        assert!(
            err.to_string()
                .contains("trajectory3d, angles, spin-speed, top, side, height, plan"),
            "{err}"
        );
    }
}
