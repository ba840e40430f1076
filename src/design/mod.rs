//! Boomerang designs: foil elements grouped into arms, their mass properties, and the
//! principal-axis alignment that places them in the body plan frame.
//!
//! The pipeline is [`DesignSpec`](crate::design::DesignSpec) (the TOML file, in maker's units, with defaults) →
//! [`Design`](crate::design::Design) (validated, SI, the file's own plan coordinates) → [`Boomerang`](crate::design::Boomerang) (COM at the
//! origin, aligned with the principal axes, element axes with dihedral and twist worked out),
//! which is what the aerodynamics and the flight use. A [`Tuning`](crate::design::Tuning) (the field adjustments a thrower
//! makes per arm) turns one [`Design`](crate::design::Design) into another and cannot fail; [`ShapeSettings`](crate::design::ShapeSettings) (plan-form
//! and weight values) are set in the design's blueprint, which is cut again, and can; an
//! [`Adjustments`](crate::design::Adjustments) holds both, as `--tune` and the Tuning tab set them. [`params`](crate::design::params) is the registry of
//! every value a user can change ([`Param`](crate::design::Param): the throw's parameters, the tuning of one arm or of all,
//! and the [`shape`](crate::design::shape) of the design file).
//!
//! The rooms, from the bottom up: [`file`](crate::design::file) (the format) and [`element`](crate::design::element) (arms and foil
//! elements) → [`shape`](crate::design::shape) (the shape registry over a file) and `tuning` (the arm adjustments) →
//! [`blueprint`](crate::design::blueprint) (the file as read, with its shape values set) → [`validated`](crate::design::validated) (the [`Design`](crate::design::Design))
//! → `mass` and [`cut`](crate::design::cut) (a blueprint cut into a design) → `tuned` (the arm adjustments applied)
//! → `reshape` (shape values set and the arms cut again) → `adjustments` (both, shape first) →
//! [`params`](crate::design::params) (every parameter as users type it), `writer` and [`starter`](crate::design::starter). Each imports only
//! rooms below it; this face holds only `mod` lines and `pub use`.

mod adjustments;
pub mod blueprint;
pub mod builtin;
pub mod cut;
pub mod element;
pub mod file;
mod mass;
pub mod material;
pub mod params;
pub mod plan_checks;
pub mod plan_form;
mod reshape;
pub mod shape;
pub mod solid;
pub mod starter;
mod tuned;
mod tuning;
pub mod validated;
pub mod weights;
mod writer;

pub use adjustments::Adjustments;
pub use blueprint::DesignOrigin;
pub use element::{ALL_ARMS, Arm, FoilElement, Section};
pub use file::{ArmSpec, DesignSpec, ElementProps, ElementSpec};
pub use mass::{BodyElement, Boomerang, MassProperties};
pub use material::Material;
pub use params::{Param, ParamError, TuningParam};
pub use plan_form::ArmPlan;
pub use reshape::ShapeSettings;
pub use shape::{ShapeParam, ShapeTarget, ShapeValue};
pub use tuning::{ArmTuning, Tuning};
pub use validated::Design;
pub use weights::{MassSources, PointMass};
