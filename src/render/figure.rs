//! The figures of a flight by name ([`Figure`]): what `render --figure` takes, what each is
//! headed, and the error for a name that is none of them.

use std::fmt;
use std::str::FromStr;

use thiserror::Error;

use crate::sim::{Choice, Choices};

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
    /// Every flight figure, in the order they are written: the table's first seven (compare
    /// and solid are drawn from other reports).
    pub const ALL: [Figure; 7] = {
        let every = <Figure as Choices>::ALL;
        let mut out = [Figure::Trajectory3d; 7];
        let mut i = 0;
        while i < out.len() {
            out[i] = every[i];
            i += 1;
        }
        out
    };

    /// The name used on the command line and in file names.
    pub fn name(self) -> &'static str {
        self.choice().name
    }

    /// What the figure shows, for its header.
    pub fn heading(self) -> &'static str {
        self.choice().label
    }

    /// Its name, header words and `--figure` help ([`Choices::CHOICES`]).
    pub fn choice(self) -> &'static Choice {
        &<Figure as Choices>::CHOICES[self as usize]
    }
}

/// Every figure, `compare` and `solid` too, each named once: `render --figure` reads its values
/// and their help from here.
impl Choices for Figure {
    const ALL: &'static [Figure] = &[
        Figure::Trajectory3d,
        Figure::Angles,
        Figure::SpinSpeed,
        Figure::Top,
        Figure::Side,
        Figure::Height,
        Figure::Plan,
        Figure::Compare,
        Figure::Solid,
    ];
    const CHOICES: &'static [Choice] = &[
        Choice {
            name: "trajectory3d",
            label: "flight in 3-D",
            help: "The flight in 3-D over the field",
        },
        Choice {
            name: "angles",
            label: "angles",
            help: "Stand-up, direction, elevation and incidence against time",
        },
        Choice {
            name: "spin-speed",
            label: "spin and speed",
            help: "Spin and speed against time",
        },
        Choice {
            name: "top",
            label: "flight from above",
            help: "The path from above, with the field",
        },
        Choice {
            name: "side",
            label: "from the side",
            help: "The flight from the side: height against downrange distance",
        },
        Choice {
            name: "height",
            label: "height against time",
            help: "Height against time",
        },
        Choice {
            name: "plan",
            label: "plan form",
            help: "The boomerang's plan form",
        },
        Choice {
            name: "compare",
            label: "Hess's model and the rigid body",
            help: "The throw flown on two sides, Hess's model and the rigid body unless --sides \
                   says otherwise (not among the default seven)",
        },
        Choice {
            name: "solid",
            label: "the solid to print",
            help: "The plan form's solid as `boomsim solid` writes it, shaded (a plan-form \
                   design; not among the default seven)",
        },
    ];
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
