//! The boomerang as a solid, for 3-D printing or milling: the plan form (every arm's outline
//! and the hub, as the cutting plan draws them) carved to its [`Profile`], as a closed triangle
//! mesh in the design file's plan coordinates (m). Geometry only: the STL file is written at the
//! application edge (`files::stl`).
//!
//! **How it is built.** The plan is sampled on a square grid of [`CELL_M`] (1 mm). A grid cell
//! wholly inside the plan is two triangles; a cell the outline crosses keeps the part inside,
//! its corners where the outline crosses the cell's sides found by bisection (marching squares),
//! so the outline is followed to within the grid's size at its corners and exactly along a
//! straight edge. Every point of that triangulated plan is raised to the profile's height there
//! ([`Profile::height_m`], from its distances to the nearest leading and trailing edge of the
//! plan's outline: the edges of the arms that are not inside another arm or the hub). The solid
//! is the flat bottom (the plan at z = 0), the carved top, and a wall round the outline, as tall
//! as the edge is thick: every edge of the mesh is shared by exactly two triangles, in opposite
//! directions, and the triangles face outward.
//!
//! **What it leaves out.** Dihedral and twist are not built in: the solid is printed flat and
//! bent or sanded afterwards, as makers do. Weights are not drawn into it.
//!
//! **Mass.** Its volume is exactly the sum of the prisms under the top's triangles, and each
//! prism belongs to the nearest strip (the hub's to the arms' first strips): with a profile, the
//! strips' masses are the solid's volume × the material's density, shared out that way.
//!
//! **Left-handed.** The right-handed solid is built; [`Solid::mirrored`] reflects it (y → −y,
//! the triangles' winding reversed so they still face outward).

mod error;
mod grid;
mod heightfield;
mod mass;
mod mesh;
mod plan;
pub mod profile;

pub use error::{CELL_M, MAX_TRIANGLES, SolidError};
pub use heightfield::Heightfield;
pub use mass::{CARVED_KEPT, SolidMass, strip_masses};
pub use mesh::Solid;
pub use plan::{EdgeKind, PlanShape, plan_shapes};
pub use profile::{Profile, ProfileSpec};
