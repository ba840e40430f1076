//! `solve`: the throw that brings the boomerang back to the thrower's feet.
//!
//! The question a thrower has on the field is the reverse of a simulation: how must I throw this
//! boomerang, in this wind, so that it comes back? Hubbard & Moore (*Exactly returning
//! boomerangs*, Sports Engineering, 2014) showed that a search on the release conditions finds
//! exact-return throws. This module searches the **free** throw parameters (by default layover,
//! aim and the angle to the wind — what a thrower changes between throws; spin and speed are the
//! thrower's strength and stay fixed unless named), each inside its bounds, for a [`Goal`].
//!
//! **Method.** In rounds over the free parameters scaled to [0, 1] over their bounds (points
//! outside the box projected onto it; the angle to the wind free over the whole circle goes round
//! instead, −180° and 180° being one throw). The given throw is flown first (moved inside the
//! bounds if it lies outside them); a throw that cannot fly scores as a failed flight and the
//! search goes on, so it does not depend on where it starts. Each round flies a Halton cover of
//! the box, side by side on the machine's threads (the first round 20 points per free parameter,
//! each later round as many new points as all before it, so the cover's spacing shrinks), then
//! Nelder–Mead from the best few (4) distinct points of the cover not refined from yet — in the
//! first round from the given throw first — each restarted from its best point with a fresh,
//! smaller simplex while it improves, within its share of the flights (at most 1/24 of the
//! budget: many short refinements between finer covers). Rounds go on until the goal is met or
//! the flights run out. It needs no derivatives (a flight's return jumps where it starts or stops
//! passing through the catch band) and is deterministic: the same input gives the same answer,
//! whatever the threads. Flights are summary-only ([`Simulator::fly_summary`](crate::sim::Simulator::fly_summary)); a throw already
//! flown is not flown again.
//!
//! **Scores** (smaller is better). Goal *catch*: a caught flight scores its catch distance. A
//! flight that came back but was not caught scores 1000 m plus how near its nearest pass came
//! plus twice how far that pass was outside the 0.5–2.5 m band, so the search still sees which way
//! is better (one through the catch band only past half its range, which is no catch, 1000 m plus
//! 100 times that distance over its range); one that fell short scores 2000 m plus what its range
//! lacked; one whose flight
//! failed (diverged) 3000 m. So a flight that fell short can never beat one that came back, and
//! any catch beats any miss. Goal *time aloft within d m*: a flight that comes back (caught or
//! landed) within d m scores minus its flight time; the others are scored as misses, as above.

mod nelder_mead;
mod score;
mod search;
mod space;
mod spec;
mod throws;

pub use score::{score, score_with};
pub use search::MAX_FREE;
pub(crate) use search::run_search;
pub(crate) use space::{SimRef, Space, first_step, scaled, throw_at};
pub use spec::{FreeParam, Goal, Pressed, Robust, Side, Solution, SolveError, SolveSpec};
pub use throws::{solve, solve_controlled, solve_counting};
