//! What the model knows of the screen ([`Drawn`]): the view's answers about the screen as it
//! last drew it, handed in by the event loop after each draw ([`super::Message::Drawn`]), as
//! clicks are handed in as [`super::Target`]s. The model never imports the view and never asks
//! it anything: the room the Map tab's map has and the field plot's view of the flight (what `z`
//! locks) are values here, as of the last frame.

use ratatui::layout::Rect;

/// The screen as last drawn: what the view's layout answers for the model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Drawn {
    /// The terminal's area.
    pub screen: Rect,
    /// The Map tab's grid on this screen, cells across and up, as the Map tab lays it out
    /// whichever tab was drawn (`None`: no room for a map, or nothing drawn yet).
    pub map_room: Option<(usize, usize)>,
    /// The view (screen metres: x range, y range) that fits the flight on screen in the field
    /// plot, as the field plot fits it (what `z` locks); `None` without a flight.
    pub field_view: Option<([f64; 2], [f64; 2])>,
}
