//! The tabs' own state. [`MapTab`]: the Map tab's axes and the last map computed, with its
//! own update (an axis cycled, a map kept) that needs nothing else of the model.

use crate::design::Param;
use crate::throw::ThrowParam;

use super::super::catch_map::{self, CatchMap, MapKey};

/// The Map tab: what it maps against what, and the last map computed.
#[derive(Debug, Clone)]
pub struct MapTab {
    /// The axes: across, then up (never the same).
    pub axes: [Param; 2],
    /// The last map computed (of the current state or not).
    map: Option<CatchMap>,
}

impl Default for MapTab {
    /// Layover across, the angle to the wind up; no map yet.
    fn default() -> MapTab {
        MapTab {
            axes: [
                Param::Throw(ThrowParam::Layover),
                Param::Throw(ThrowParam::WindAngle),
            ],
            map: None,
        }
    }
}

impl MapTab {
    /// `x` / `y`: the next (or previous) slider along `axis` (0 across, 1 up), never the other
    /// axis's; tuning sliders of arm `arm` (`None`: of all arms). Returns the new axis.
    pub fn cycle_axis(&mut self, axis: usize, arm: Option<usize>, forward: bool) -> Param {
        let axis = axis.min(1);
        let other = self.axes[1 - axis];
        self.axes[axis] = catch_map::cycle(self.axes[axis], other, arm, forward);
        self.axes[axis]
    }

    /// The map computed, if it is of `key`.
    pub fn map_of(&self, key: &MapKey) -> Option<&CatchMap> {
        self.map.as_ref().filter(|m| m.key == *key)
    }

    /// The last map computed, of whatever state (drawn while the new one is computed).
    pub fn last(&self) -> Option<&CatchMap> {
        self.map.as_ref()
    }

    /// Keeps a map just computed.
    pub fn keep(&mut self, map: CatchMap) {
        self.map = Some(map);
    }
}
