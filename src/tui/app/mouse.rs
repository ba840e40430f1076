//! Clicks and the wheel: the event loop finds what a click landed on through the view's layout
//! (a [`Target`]), and the model acts on that.

use crate::design::Param;

use super::message::Target;
use super::model::App;
use super::overlay::Overlay;
use super::state::Panel;

impl App {
    /// A left click on `target`: a tab shows its panel, a row is selected, a gauge sets its
    /// slider, a map cell takes the throw there (undoable).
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
            Target::MapCell { values } => self.take_map_cell(values),
        }
    }

    /// Takes the throw (and tuning) of a map cell: both axes set to the cell's values, recorded
    /// for undo. The map stays (the cell is one of its own), only its mark moves.
    fn take_map_cell(&mut self, values: [(Param, f64); 2]) {
        if self.panel != Panel::Map || values.map(|(p, _)| p) != self.map_tab.axes {
            return;
        }
        let mut throw = self.throw;
        let mut tuning = self.tuning.clone();
        for (p, v) in values {
            let spec = self.axis_spec(p);
            p.set(
                &self.design,
                &mut throw,
                &mut tuning,
                v.clamp(spec.min, spec.max),
            );
        }
        if throw == self.throw && tuning == self.tuning {
            self.info("the throw is on that cell already".to_string());
            return;
        }
        let what = format!(
            "map cell {}",
            self.axes_words(values.map(|(p, _)| p), &throw, &tuning)
        );
        self.take_axes(what, throw, tuning);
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
            Panel::Throw | Panel::Map => self.throw_tab.select_row(row),
            Panel::Tuning => self.tuning_tab.select_row(&self.design, row),
        }
    }
}

#[cfg(test)]
mod tests {
    use ratatui::layout::Rect;

    use crate::design::Param;
    use crate::throw::ThrowParam;
    use crate::tui::app::{App, Message, Panel, Target};
    use crate::tui::catch_map;
    use crate::tui::view::layout::ScreenLayout;
    use crate::tui::view::target_at;

    /// A left click at a screen cell through the screen's layout and the map, as the event loop
    /// sends it; the flight of the new state flown.
    fn click(app: &mut App, column: u16, row: u16) -> Option<Target> {
        let target = target_at(app, &ScreenLayout::new(app, app.screen), column, row);
        if let Some(t) = target {
            app.update(Message::Click(t));
            app.settle();
        }
        target
    }

    /// Issue 18 §5: a click on a map cell takes that cell's throw, recorded for undo; the map
    /// stays (the cell is its own) and the throw's mark moves there.
    #[test]
    fn a_click_on_a_map_cell_takes_its_throw_and_undo_gives_it_back() {
        let mut app = App::sample();
        app.screen = Rect::new(0, 0, 80, 24);
        app.update(Message::ShowPanel(Panel::Map));
        app.settle_map();
        let map = app.map().expect("the refined map").clone();
        assert!(map.refined());
        let field = ScreenLayout::new(&app, app.screen).field;
        // Every screen cell of the map's box: the cells are the map's own values, and off the
        // cells nothing is hit.
        let mut hits = 0;
        for row in field.y..field.bottom() {
            for column in field.x..field.right() {
                let hit = target_at(&app, &ScreenLayout::new(&app, app.screen), column, row);
                if let Some(Target::MapCell { values }) = hit {
                    hits += 1;
                    for (a, (p, v)) in values.iter().enumerate() {
                        assert_eq!(*p, app.map_tab.axes[a]);
                        assert!(catch_map::node(&map.key.axes[a], *v).is_some(), "{v}");
                    }
                }
            }
        }
        let (nx, ny) = (map.axes[0].count, map.axes[1].count);
        assert_eq!(
            hits,
            nx * ny.div_ceil(2),
            "one hit a screen cell of the map"
        );
        // The map's top-left screen cell: the lowest layover, the highest angle to the wind.
        let (x0, y0) = (0..field.height)
            .flat_map(|r| (0..field.width).map(move |c| (field.x + c, field.y + r)))
            .find(|&(c, r)| {
                matches!(
                    target_at(&app, &ScreenLayout::new(&app, app.screen), c, r),
                    Some(Target::MapCell { .. })
                )
            })
            .unwrap();
        let before = app.throw;
        let Some(Target::MapCell { values }) = click(&mut app, x0, y0) else {
            panic!("no map cell at the map's corner");
        };
        let lay = Param::Throw(ThrowParam::Layover);
        let wind = Param::Throw(ThrowParam::WindAngle);
        assert_eq!(values[0], (lay, map.key.axes[0].low));
        assert_eq!(values[1], (wind, map.key.axes[1].high));
        assert!((lay.get(&app.design, &app.throw, &app.tuning) - map.key.axes[0].low).abs() < 1e-9);
        assert_eq!(app.throw.wind_angle_deg, map.key.axes[1].high);
        assert!(app.status.starts_with("map cell layover"), "{}", app.status);
        assert_eq!(app.map().map(|m| &m.key), Some(&map.key), "the map stays");
        // Its flight is that cell's.
        let cell = map.cell(0, map.axes[1].count - 1).clone();
        assert_eq!(app.flight().map(|f| f.summary.outcome), cell.ok());
        // A second click on the same screen cell takes the map cell under it (half-blocks hold
        // two).
        click(&mut app, x0, y0);
        assert_eq!(
            app.throw.wind_angle_deg,
            map.key.axes[1].value(map.key.axes[1].count - 2)
        );
        app.update(Message::Undo);
        app.update(Message::Undo);
        app.settle();
        assert_eq!(app.throw, before, "undo gives the throw back");
        // Off the Map tab the field is not a map.
        app.update(Message::ShowPanel(Panel::Throw));
        assert!(!matches!(
            target_at(&app, &ScreenLayout::new(&app, app.screen), x0, y0),
            Some(Target::MapCell { .. })
        ));
    }
}
