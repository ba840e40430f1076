//! What the model must know of the screen ([`Geometry`]): the room the Map tab's map has, and the
//! field plot's view of a flight (what `z` locks). The view's layout answers; the model never
//! imports the view, and the UI's entry point hands the view's answers over. The questions are
//! asked about a model `M` (the UI's [`App`](super::model::App)), so that this room sits below
//! the model that holds it.

use ratatui::layout::Rect;

use crate::sim::Flight;

/// What the model must know of the screen, answered by the view's layout for the model `M` as
/// it is now. `screen` is the terminal's area.
pub trait Geometry<M>: std::fmt::Debug + Send + Sync {
    /// The Map tab's grid, cells across and up, on `screen` (`None`: no room for a map).
    fn map_room(&self, app: &M, screen: Rect) -> Option<(usize, usize)>;
    /// The view (screen metres: x range, y range) that fits `flight` in the field plot on
    /// `screen`, as the field plot draws it (what `z` locks).
    fn field_view(&self, app: &M, flight: &Flight, screen: Rect) -> ([f64; 2], [f64; 2]);
}
