//! Aerodynamic loads on the foil elements, averaged over a spin revolution (PHYSICS.md section 3).
//!
//! For each of N spin phases β_k = 2πk/N every element is rotated by β_k about ẑ; its velocity
//! relative to the air gives an angle of approach Λ and an angle of attack α, from which lift
//! (thin-aerofoil C_L = 2πα with a sawtooth stall) and drag follow. Force and torque about the COM
//! are summed over the elements and averaged over the phases, in flight-frame components.
//!
//! The rotated element geometry depends only on the design and N, never on the flight state, so
//! it is worked out once in a [`PhaseTable`](crate::aero::PhaseTable); the flight only evaluates the flow.
//!
//! The rigid-body model (section 10) takes the loads at the instant instead, summed over the
//! elements in their body-frame place: [`BodyTable`](crate::aero::BodyTable). Both models use one section law,
//! [`PhaseElement::load`](crate::aero::PhaseElement::load) (the phase-averaged kernel is that law rearranged for speed, and tested
//! against it).
//!
//! This file is the face: `mod` lines and `pub use`. The rooms run one way: `averaged` (the
//! phase table) → `lanes` (the element loop) → `simd` (its intrinsics) → `block` (four
//! elements' data, the law branch-free) → `section` (the law for one element, shared by both
//! models); `instant` (the rigid model's loads) → `body_lanes` (its kernel four elements at a time) →
//! `block`, `section`; `loads` and `inflow` (the arm wake)
//! below them.

mod averaged;
mod block;
mod body_lanes;
#[cfg(target_arch = "x86_64")]
mod body_simd;
pub mod inflow;
mod instant;
mod lanes;
mod loads;
mod section;
#[cfg(target_arch = "x86_64")]
mod simd;
#[cfg(test)]
mod tests;

pub use averaged::PhaseTable;
pub use inflow::InducedFlow;
pub use instant::BodyTable;
pub use loads::{Flow, Loads};
pub use section::{ElementLoad, PhaseElement, atan2_right_half, saw};
