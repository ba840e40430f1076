//! The studies: many flights of one design and throw, a floor above the flight ([`crate::sim`]),
//! which none of them is part of. Each flies through [`crate::sim::Simulator`] and reads only
//! the flight's reports. The rooms, from the bottom up: [`batch`](crate::study::batch) (catch
//! maps over two axes and scatters of throws) and [`compare`](crate::study::compare) (one throw
//! on two sides, and how far the paths part) → [`events`](crate::study::events) (the
//! competition events' rules and scores, from a flight's summary or a scatter) →
//! [`solve`](crate::study::solve) (the throw that best meets a goal) →
//! [`solve_design`](crate::study::solve_design) (the design values that do, the throw held).
//! Each imports only rooms below it. This file is the face: `mod` lines only.

pub mod batch;
pub mod compare;
pub mod events;
pub mod solve;
pub mod solve_design;
