//! The search's local refinement: Nelder–Mead from one point of the box, restarted with smaller
//! simplices while it improves (see [`super`]'s method). It works in the box's unwrapped
//! coordinates; each point it flies is put into the box by [`Search::eval`].

use super::search::Search;

impl Search<'_> {
    /// One Nelder–Mead run from `x0` with initial steps `steps` (scaled units).
    pub(super) fn nelder_mead(&mut self, x0: &[f64], steps: &[f64]) {
        let n = x0.len();
        let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
        let f0 = self.eval(x0);
        simplex.push((x0.to_vec(), f0));
        for i in 0..n {
            let mut x = x0.to_vec();
            x[i] = if x0[i] + steps[i] <= 1.0 {
                x0[i] + steps[i]
            } else {
                x0[i] - steps[i]
            };
            let f = self.eval(&x);
            simplex.push((x, f));
        }
        let at = |c: &[f64], d: &[f64], t: f64| -> Vec<f64> {
            c.iter().zip(d).map(|(a, b)| a + t * (b - a)).collect()
        };
        while !self.done() {
            simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
            let size = simplex[1..]
                .iter()
                .map(|(x, _)| {
                    x.iter()
                        .zip(&simplex[0].0)
                        .map(|(a, b)| (a - b).abs())
                        .fold(0.0, f64::max)
                })
                .fold(0.0, f64::max);
            if size < 1e-5 {
                break;
            }
            let worst = simplex[n].clone();
            let mut centroid = vec![0.0; n];
            for (x, _) in &simplex[..n] {
                for (c, v) in centroid.iter_mut().zip(x) {
                    *c += v / n as f64;
                }
            }
            let reflected = at(&centroid, &worst.0, -1.0);
            let fr = self.eval(&reflected);
            if fr < simplex[0].1 {
                let expanded = at(&centroid, &worst.0, -2.0);
                let fe = self.eval(&expanded);
                simplex[n] = if fe < fr {
                    (expanded, fe)
                } else {
                    (reflected, fr)
                };
                continue;
            }
            if fr < simplex[n - 1].1 {
                simplex[n] = (reflected, fr);
                continue;
            }
            let (contracted, fc) = if fr < worst.1 {
                let c = at(&centroid, &reflected, 0.5);
                let f = self.eval(&c);
                (c, f)
            } else {
                let c = at(&centroid, &worst.0, 0.5);
                let f = self.eval(&c);
                (c, f)
            };
            if fc < worst.1.min(fr) {
                simplex[n] = (contracted, fc);
                continue;
            }
            let best = simplex[0].0.clone();
            for v in simplex.iter_mut().skip(1) {
                if self.done() {
                    return;
                }
                let x = at(&best, &v.0, 0.5);
                let f = self.eval(&x);
                *v = (x, f);
            }
        }
    }

    /// Nelder–Mead from `x0`, restarted from the best point it reached with a fresh simplex of
    /// smaller and smaller steps while the stage's flights last (a collapsed simplex is the
    /// usual way Nelder–Mead stalls).
    pub(super) fn refine(&mut self, x0: &[f64], steps: &[f64]) {
        let mut from = x0.to_vec();
        let mut best = f64::INFINITY;
        let mut shrink = 1.0;
        for _ in 0..4 {
            if self.done() {
                return;
            }
            let before = self.flown.len();
            let s: Vec<f64> = steps.iter().map(|v| v * shrink).collect();
            self.nelder_mead(&from, &s);
            // The best point reached from this start (not the search's overall best).
            let Some((x, c, _)) = self.flown[before..]
                .iter()
                .chain(self.flown.iter().filter(|f| f.0 == from))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .cloned()
            else {
                return;
            };
            if self.flown.len() == before || c >= best {
                return;
            }
            best = c;
            from = x;
            shrink *= 0.5;
        }
    }
}
