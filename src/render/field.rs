//! Geometry of the field figures, in field metres (X into the wind, Y the thrower's left, Z up):
//! the ground area a flight needs, the circles clipped to it, the thrower's stick figure, and a
//! clear corner for the wind arrow. Pure functions; the figures turn them into pixels.

use crate::sim::Sample;

/// A rectangle on the ground (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Ground {
    /// Least X.
    pub x_min: f64,
    /// Greatest X.
    pub x_max: f64,
    /// Least Y.
    pub y_min: f64,
    /// Greatest Y.
    pub y_max: f64,
}

impl Ground {
    /// The ground a flight needs: its path, the thrower and the accuracy circles out to
    /// `keep_radius_m`, widened by `pad` of the larger side and rounded out to multiples of
    /// `step_m`.
    pub fn around(samples: &[Sample], keep_radius_m: f64, pad: f64, step_m: f64) -> Ground {
        let (mut x0, mut x1, mut y0, mut y1) =
            (-keep_radius_m, keep_radius_m, -keep_radius_m, keep_radius_m);
        for s in samples {
            let [x, y, _] = s.position_m;
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
        let p = pad * (x1 - x0).max(y1 - y0);
        let down = |v: f64| (v / step_m).floor() * step_m;
        let up = |v: f64| (v / step_m).ceil() * step_m;
        Ground {
            x_min: down(x0 - p),
            x_max: up(x1 + p),
            y_min: down(y0 - p),
            y_max: up(y1 + p),
        }
    }

    /// The ground a 3-D view needs: the flight's own extent (its path, the thrower and the 2 m
    /// ring about them, `keep_radius_m`), with a margin of `pad` of the larger side (at least
    /// 1 m) and not rounded out to the grid, so the box follows the flight rather than the
    /// field: a short flight is not drawn small in a box of mostly empty ground.
    pub fn fitted(samples: &[Sample], keep_radius_m: f64, pad: f64) -> Ground {
        let r = keep_radius_m;
        let (mut x0, mut x1, mut y0, mut y1) = (-r, r, -r, r);
        for s in samples {
            let [x, y, _] = s.position_m;
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
        let p = (pad * (x1 - x0).max(y1 - y0)).max(1.0);
        Ground {
            x_min: x0 - p,
            x_max: x1 + p,
            y_min: y0 - p,
            y_max: y1 + p,
        }
    }

    /// Widens the shorter side about its middle so that the sides are exactly in the ratio
    /// `x_over_y`: a figure with equal scales on both axes.
    pub fn with_aspect(self, x_over_y: f64) -> Ground {
        let (w, h) = self.size();
        let mut g = self;
        if w / h < x_over_y {
            let extra = (h * x_over_y - w) / 2.0;
            g.x_min -= extra;
            g.x_max += extra;
        } else {
            let extra = (w / x_over_y - h) / 2.0;
            g.y_min -= extra;
            g.y_max += extra;
        }
        g
    }

    /// Whether (x, y) is on this ground.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        (self.x_min..=self.x_max).contains(&x) && (self.y_min..=self.y_max).contains(&y)
    }

    /// Side lengths (m).
    pub fn size(&self) -> (f64, f64) {
        (self.x_max - self.x_min, self.y_max - self.y_min)
    }

    /// The corner, set in by `inset_m`, farthest from every path point: where an annotation
    /// covers the least of the flight.
    pub fn clearest_corner(&self, samples: &[Sample], inset_m: f64) -> (f64, f64) {
        let corners = [
            (self.x_max - inset_m, self.y_max - inset_m),
            (self.x_max - inset_m, self.y_min + inset_m),
            (self.x_min + inset_m, self.y_max - inset_m),
            (self.x_min + inset_m, self.y_min + inset_m),
        ];
        let clearance = |(cx, cy): (f64, f64)| {
            samples
                .iter()
                .map(|s| (s.position_m[0] - cx).hypot(s.position_m[1] - cy))
                .fold(f64::INFINITY, f64::min)
        };
        corners
            .into_iter()
            .map(|c| (c, clearance(c)))
            .fold((corners[0], f64::NEG_INFINITY), |best, (c, d)| {
                if d > best.1 { (c, d) } else { best }
            })
            .0
    }
}

/// A grid step (m) giving 4 to 10 lines over `span_m`: the nice step of a tenth of it, between
/// 1 m and 200 m.
pub(super) fn ground_step(span_m: f64) -> f64 {
    crate::units::nice_step(span_m / 10.0).clamp(1.0, 200.0)
}

/// The parts of the circle of `radius_m` about the thrower that lie on `ground`, as runs of
/// points (m), sampled every half degree.
pub(super) fn circle_runs(radius_m: f64, ground: &Ground) -> Vec<Vec<(f64, f64)>> {
    const N: usize = 720;
    let mut runs = Vec::new();
    let mut run: Vec<(f64, f64)> = Vec::new();
    for i in 0..=N {
        let a = std::f64::consts::TAU * i as f64 / N as f64;
        let p = (radius_m * a.cos(), radius_m * a.sin());
        if ground.contains(p.0, p.1) {
            run.push(p);
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        // The circle closes at angle 0: join the last run to the first when both touch it.
        if runs
            .first()
            .is_some_and(|r: &Vec<(f64, f64)>| r.first() == Some(&(radius_m, 0.0)))
        {
            let first = runs.remove(0);
            run.extend(first.into_iter().skip(1));
        }
        runs.push(run);
    }
    runs.retain(|r| r.len() > 1);
    runs
}

/// A point on the circle of `radius_m` that lies on `ground`, for its label: the first visible
/// one going round from `start_rad` (counter-clockwise from +X) where `taken` says nothing is
/// yet (another ring's label, the wind's arrow and its words): the one rule by which every
/// field figure labels its rings. `None` when the ring shows nowhere free: it goes unlabelled.
pub(super) fn circle_label_point(
    radius_m: f64,
    ground: &Ground,
    start_rad: f64,
    taken: &dyn Fn(f64, f64) -> bool,
) -> Option<(f64, f64)> {
    (0..360).find_map(|i| {
        let a = start_rad + (i as f64).to_radians();
        let p = (radius_m * a.cos(), radius_m * a.sin());
        let inset = 0.03 * ground.size().0.min(ground.size().1);
        let inner = Ground {
            x_min: ground.x_min + inset,
            x_max: ground.x_max - inset,
            y_min: ground.y_min + inset,
            y_max: ground.y_max - inset,
        };
        (inner.contains(p.0, p.1) && !taken(p.0, p.1)).then_some(p)
    })
}

/// The thrower's stick figure, `height_m` tall, standing at the origin and facing +X: line
/// segments (X, Y, Z) in metres, and the head as a closed outline.
pub(super) fn thrower_figure(height_m: f64) -> (Vec<[[f64; 3]; 2]>, Vec<[f64; 3]>) {
    let h = height_m;
    let p = |y: f64, z: f64| [0.0, y * h, z * h];
    let segments = vec![
        [p(0.11, 0.0), p(0.0, 0.48)],    // left leg
        [p(-0.11, 0.0), p(0.0, 0.48)],   // right leg
        [p(0.0, 0.48), p(0.0, 0.84)],    // body
        [p(0.13, 0.82), p(-0.13, 0.82)], // shoulders
        [p(0.13, 0.82), p(0.2, 0.5)],    // left arm
        [p(-0.13, 0.82), p(-0.2, 0.5)],  // right arm
    ];
    let (cz, r) = (0.925, 0.075);
    let head = (0..=24)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 24.0;
            p(r * a.cos(), cz + r * a.sin())
        })
        .collect();
    (segments, head)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(x: f64, y: f64) -> Sample {
        Sample {
            t_s: 0.0,
            position_m: [x, y, 1.0],
            speed_m_s: 0.0,
            spin_hz: 0.0,
            stand_up_deg: 0.0,
            direction_deg: 0.0,
            elevation_deg: 0.0,
            incidence_deg: 0.0,
            inflow_m_s: 0.0,
        }
    }

    #[test]
    fn ground_covers_path_and_circles_on_the_step() {
        let g = Ground::around(&[sample(17.0, -21.0), sample(3.0, 2.0)], 10.5, 0.05, 5.0);
        assert_eq!(
            g,
            Ground {
                x_min: -15.0,
                x_max: 20.0,
                y_min: -25.0,
                y_max: 15.0
            }
        );
        let (w, h) = g.with_aspect(2.0).size();
        assert!((w / h - 2.0).abs() < 1e-12 && h == 40.0, "{w} x {h}");
        let (w, h) = g.with_aspect(0.5).size();
        assert!((w / h - 0.5).abs() < 1e-12 && w == 35.0, "{w} x {h}");
    }

    #[test]
    fn a_fitted_ground_follows_the_flight_with_a_small_margin() {
        // A flight from the thrower to 17 m out and 21 m right: the ground is its extent (with
        // the thrower's 2.5 m about the origin) and 5% of its larger side (23.5 m) on every edge,
        // not rounded out to a 5 m grid as the field view's is.
        let g = Ground::fitted(&[sample(17.0, -21.0), sample(3.0, 2.0)], 2.5, 0.05);
        let p = 0.05 * 23.5;
        let want = Ground {
            x_min: -2.5 - p,
            x_max: 17.0 + p,
            y_min: -21.0 - p,
            y_max: 2.5 + p,
        };
        for (a, b) in [
            (g.x_min, want.x_min),
            (g.x_max, want.x_max),
            (g.y_min, want.y_min),
            (g.y_max, want.y_max),
        ] {
            assert!((a - b).abs() < 1e-12, "{g:?} against {want:?}");
        }
        // A flight that stays near the thrower keeps at least a metre of margin.
        let g = Ground::fitted(&[sample(1.0, 1.0)], 2.5, 0.05);
        assert_eq!(g.x_min, -3.5);
        assert_eq!(g.x_max, 3.5);
    }

    #[test]
    fn a_circle_inside_is_one_closed_run() {
        let g = Ground {
            x_min: -20.0,
            x_max: 20.0,
            y_min: -20.0,
            y_max: 20.0,
        };
        let runs = circle_runs(10.0, &g);
        assert_eq!(runs.len(), 1);
        let (a, b) = (runs[0][0], *runs[0].last().expect("points"));
        assert!(
            (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9,
            "closed: {a:?} {b:?}"
        );
    }

    #[test]
    fn a_clipped_circle_keeps_only_what_is_on_the_ground() {
        let g = Ground {
            x_min: -5.0,
            x_max: 25.0,
            y_min: -25.0,
            y_max: 5.0,
        };
        let runs = circle_runs(20.0, &g);
        assert_eq!(
            runs.len(),
            1,
            "only the quarter in x > 0, y < 0 and a bit more"
        );
        assert!(runs.iter().flatten().all(|p| g.contains(p.0, p.1)));
        assert!(circle_runs(60.0, &g).is_empty());
        assert!(circle_label_point(60.0, &g, 0.0, &|_, _| false).is_none());
    }

    #[test]
    fn a_ring_label_goes_round_its_ring_past_what_is_taken() {
        let g = Ground {
            x_min: -20.0,
            x_max: 20.0,
            y_min: -20.0,
            y_max: 20.0,
        };
        let free = circle_label_point(10.0, &g, 0.0, &|_, _| false).expect("on the ground");
        assert!(
            (free.0 - 10.0).abs() < 1e-9 && free.1.abs() < 1e-9,
            "{free:?}"
        );
        // Another label over the ring's first quarter: the label goes on round, past it.
        let (x, y) = circle_label_point(10.0, &g, 0.0, &|x, y| x > 0.0 && y >= 0.0)
            .expect("a free point further round");
        assert!(x <= 0.0 && y > 0.0, "({x}, {y})");
        assert!((x.hypot(y) - 10.0).abs() < 1e-9, "on the ring");
        // Nowhere free: unlabelled.
        assert_eq!(circle_label_point(10.0, &g, 0.0, &|_, _| true), None);
    }

    #[test]
    fn the_thrower_is_as_tall_as_asked() {
        let (segments, head) = thrower_figure(1.8);
        let top = head.iter().map(|p| p[2]).fold(0.0, f64::max);
        assert!((top - 1.8).abs() < 1e-9, "{top}");
        assert!(
            segments
                .iter()
                .flatten()
                .all(|p| p[2] >= 0.0 && p[0] == 0.0)
        );
    }

    #[test]
    fn the_clearest_corner_is_away_from_the_path() {
        let g = Ground {
            x_min: -10.0,
            x_max: 10.0,
            y_min: -10.0,
            y_max: 10.0,
        };
        let c = g.clearest_corner(
            &[sample(8.0, 8.0), sample(8.0, -8.0), sample(-8.0, 8.0)],
            1.0,
        );
        assert_eq!(c, (-9.0, -9.0));
    }
}
