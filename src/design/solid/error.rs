//! Why a design has no solid, and the limits of the grid and the mesh.

use thiserror::Error;

/// The grid's cell (m): 1 mm, finer than a printer's nozzle needs for the outline and a
/// rounded edge sampled every millimetre.
pub const CELL_M: f64 = 1e-3;

/// The most triangles a solid may have: 2,000,000 (a 100 MB binary STL; a 40 cm two-blader
/// has about 150,000). A larger one is refused before it is built.
pub const MAX_TRIANGLES: usize = 2_000_000;

/// Why a design has no solid.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolidError {
    /// An arm is a list of elements, which has no outline to carve.
    #[error(
        "arm `{arm}` is a list of elements, not a plan form: a solid is carved from the arms' \
         outlines, so every arm needs an [arm.plan] (see `boomsim design new`, or \
         designs/classic2d-plan.toml for classic2d as a plan form)"
    )]
    NotPlanForm {
        /// The arm's name.
        arm: String,
    },
    /// The mesh would be larger than [`MAX_TRIANGLES`].
    #[error(
        "the solid would have about {estimate} triangles (a 1 mm grid over {area_cm2:.0} cm² of \
         plan): at most {limit} are written; the arms are too large to print in one piece"
    )]
    TooLarge {
        /// The estimated count.
        estimate: usize,
        /// The plan's area (cm²).
        area_cm2: f64,
        /// [`MAX_TRIANGLES`].
        limit: usize,
    },
}
