//! Clicks and the wheel: the event loop finds what a click landed on through the view's layout
//! (a [`Target`]), and the model acts on that.

use crate::throw::ThrowParam;

use super::{App, Overlay, Panel};

/// What a click landed on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// A tab.
    Tab(Panel),
    /// A slider-panel row, and where along its gauge (0 to 1), if on the gauge.
    Row {
        /// The row (throw: [`ThrowParam::ALL`]; tuning: 0 the arm chooser, then the adjustments).
        row: usize,
        /// The fraction along the gauge.
        gauge: Option<f64>,
    },
}

impl App {
    /// A left click on `target`: a tab shows its panel, a row is selected, a gauge sets its
    /// slider.
    pub(super) fn click(&mut self, target: Target) {
        if self.overlay != Overlay::None {
            return;
        }
        match target {
            Target::Tab(panel) if panel != self.panel => self.switch_to(panel),
            Target::Tab(_) => {}
            Target::Row { row, gauge } => {
                self.select_row(row);
                if let Some(fraction) = gauge
                    && let Some((_, spec, _, _)) = self.selected_slider()
                {
                    self.set_selected(spec.at_fraction(fraction));
                }
            }
        }
    }

    /// A wheel turn over `target`: over a slider row, selects it and steps it; anywhere else
    /// (the plots, the field) it does nothing, so that scrolling past never changes the throw.
    pub(super) fn wheel(&mut self, target: Option<Target>, up: bool) {
        if self.overlay != Overlay::None {
            return;
        }
        if let Some(Target::Row { row, .. }) = target {
            self.select_row(row);
            self.adjust(if up { 1 } else { -1 }, false);
        }
    }

    fn select_row(&mut self, row: usize) {
        match self.panel {
            Panel::Throw | Panel::Map => self.throw_row = row.min(ThrowParam::ALL.len() - 1),
            Panel::Tuning => self.tuning_row = row.min(self.tuning_rows() - 1),
        }
    }
}
