//! The rigid model's loads at the instant four elements at a time ([`BodyLanes`]): the section
//! law branch-free over a block of elements in fused multiply–adds (`lane_law_fused`, the
//! adaptive step's arithmetic), in AVX2 and FMA intrinsics where the processor has them
//! (`body_simd`) and otherwise in the portable code here, the same IEEE operations in the same
//! order (`mul_add` is the same fused operation): the same numbers on every machine. It is the
//! adaptive step's kernel: it rounds differently from [`super::BodyTable::loads`] element by
//! element (the force as `a n̂ + b u`), so the fixed step, which must stay bit for bit, keeps the
//! scalar one.

use nalgebra::Vector3;

use super::block::{BodyBlock, BodyFlow, LANES, lane};
use super::inflow::InducedFlow;
use super::loads::Loads;
use super::section::{PhaseElement, lane_law_fused};

/// The body's elements in blocks of four, for the adaptive step's loads.
#[derive(Debug, Clone, PartialEq, Default)]
pub(super) struct BodyLanes {
    blocks: Vec<BodyBlock>,
}

impl BodyLanes {
    pub(super) fn new(elements: &[PhaseElement]) -> BodyLanes {
        let blocks = elements
            .chunks(LANES)
            .map(|chunk| {
                let mut b = BodyBlock::default();
                for (j, e) in chunk.iter().enumerate() {
                    let set = |dst: &mut [[f64; LANES]; 3], v: Vector3<f64>| {
                        for (d, x) in dst.iter_mut().zip(v.iter()) {
                            d[j] = *x;
                        }
                    };
                    set(&mut b.r, e.position);
                    set(&mut b.n, e.normal);
                    set(&mut b.c, e.chord_axis);
                    set(&mut b.s, e.span_axis);
                    set(&mut b.ac, e.aero_centre);
                    b.sections.set(j, e);
                }
                b
            })
            .collect();
        BodyLanes { blocks }
    }

    /// The loads of [`super::BodyTable::loads`] (with `induced`, of `loads_in_wake`), up to
    /// rounding.
    pub(super) fn loads(
        &self,
        relative: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        air_density_kg_m3: f64,
        induced: Option<&InducedFlow>,
    ) -> Loads {
        let flow = BodyFlow {
            v: [relative.x, relative.y, relative.z],
            w: [angular_velocity.x, angular_velocity.y, angular_velocity.z],
            rho: air_density_kg_m3,
            nu: induced.map_or(0.0, |i| i.axial_m_s),
            g: induced.map_or([0.0; 2], |i| i.gradient_per_s),
        };
        let wake = induced.is_some();
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the processor has just been seen to support AVX2 and FMA.
            let [fx, fy, fz, tx, ty, tz] = unsafe {
                if wake {
                    super::body_simd::loads_avx2::<true>(&self.blocks, &flow)
                } else {
                    super::body_simd::loads_avx2::<false>(&self.blocks, &flow)
                }
            };
            return Loads {
                force: Vector3::new(fx, fy, fz),
                torque: Vector3::new(tx, ty, tz),
            };
        }
        finish(&if wake {
            sums::<true>(&self.blocks, &flow)
        } else {
            sums::<false>(&self.blocks, &flow)
        })
    }
}

/// Σ f and Σ r_ac × f lane by lane (force x, y, z, torque x, y, z), over the blocks in order.
#[inline(always)]
fn sums<const WAKE: bool>(blocks: &[BodyBlock], flow: &BodyFlow) -> [[f64; LANES]; 6] {
    let mut acc = [[0.0; LANES]; 6];
    for b in blocks {
        let f = forces::<WAKE>(b, flow);
        for j in 0..LANES {
            let (fx, fy, fz) = (f[0][j], f[1][j], f[2][j]);
            let (ax, ay, az) = (b.ac[0][j], b.ac[1][j], b.ac[2][j]);
            acc[0][j] += fx;
            acc[1][j] += fy;
            acc[2][j] += fz;
            acc[3][j] += ay.mul_add(fz, -(az * fy));
            acc[4][j] += az.mul_add(fx, -(ax * fz));
            acc[5][j] += ax.mul_add(fy, -(ay * fx));
        }
    }
    acc
}

/// The lanes added in a fixed order.
#[inline(always)]
fn finish(acc: &[[f64; LANES]; 6]) -> Loads {
    let sum = |x: &[f64; LANES]| (x[0] + x[1]) + (x[2] + x[3]);
    Loads {
        force: Vector3::new(sum(&acc[0]), sum(&acc[1]), sum(&acc[2])),
        torque: Vector3::new(sum(&acc[3]), sum(&acc[4]), sum(&acc[5])),
    }
}

/// The element forces of one block, `a n̂ + b u` (see `Block::coefficients`, the same law with
/// u = v + Ω × r, and with `WAKE` u_z + ν + g·r).
// The lane index addresses a dozen fields of the block: the loop the compiler vectorises.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn forces<const WAKE: bool>(b: &BodyBlock, flow: &BodyFlow) -> [[f64; LANES]; 3] {
    let [vx, vy, vz] = flow.v;
    let [wx, wy, wz] = flow.w;
    let mut out = [[0.0; LANES]; 3];
    for j in 0..LANES {
        let (rx, ry, rz) = (b.r[0][j], b.r[1][j], b.r[2][j]);
        let ux = vx + wy.mul_add(rz, -(wz * ry));
        let uy = vy + wz.mul_add(rx, -(wx * rz));
        let uz = vz + wx.mul_add(ry, -(wy * rx));
        let uz = if WAKE {
            uz + (flow.nu + flow.g[0].mul_add(rx, flow.g[1] * ry))
        } else {
            uz
        };
        let (a, bb) = lane_law_fused(
            [ux, uy, uz],
            [lane(&b.n, j), lane(&b.c, j), lane(&b.s, j)],
            b.sections.at(j),
            flow.rho,
        );
        out[0][j] = bb.mul_add(ux, a * b.n[0][j]);
        out[1][j] = bb.mul_add(uy, a * b.n[1][j]);
        out[2][j] = bb.mul_add(uz, a * b.n[2][j]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::BodyTable;

    /// Flows at the instant: still air, along the spin axis, forward flight with a wobble, a
    /// negative spin and a violent one, with and without a wake.
    fn flows() -> Vec<(Vector3<f64>, Vector3<f64>, Option<InducedFlow>)> {
        let mut out = vec![
            (Vector3::zeros(), Vector3::zeros(), None),
            (Vector3::zeros(), Vector3::new(0.0, 0.0, 50.0), None),
            (Vector3::new(0.0, 0.0, -3.0), Vector3::zeros(), None),
            (
                Vector3::new(-15.0, 0.0, 0.0),
                Vector3::new(0.0, 0.0, -120.0),
                None,
            ),
            (
                Vector3::new(3e3, -2e3, 1e3),
                Vector3::new(40.0, -30.0, 4e3),
                None,
            ),
        ];
        for k in 0..60 {
            let t = k as f64 * 0.37;
            let v = Vector3::new(-12.0 * t.cos(), 3.0 * t.sin(), -2.0 + 0.1 * k as f64);
            let w = Vector3::new(3.0 * t.sin(), -2.0 * t.cos(), 100.0 + k as f64);
            let induced = (k % 2 == 1).then(|| InducedFlow {
                axial_m_s: 0.8 * t.cos(),
                gradient_per_s: [9.0 * t.sin(), -4.0 * t.cos()],
            });
            out.push((v, w, induced));
        }
        out
    }

    /// Four elements at a time, the loads are those of the element-by-element sums (with and
    /// without the wake) to rounding, for designs whose last block is full and part empty.
    #[test]
    fn loads_in_lanes_are_the_element_loads_to_rounding() {
        for name in ["classic2d", "tri3", "hex6"] {
            let design = crate::design::Design::builtin(name).unwrap();
            let table = BodyTable::new(&design.boomerang());
            for (v, w, induced) in flows() {
                let lanes = table.loads_in_lanes(&v, &w, 1.2, induced.as_ref());
                let one_by_one = match &induced {
                    Some(i) => table.loads_in_wake(&v, &w, 1.2, i),
                    None => table.loads(&v, &w, 1.2),
                };
                let scale = one_by_one.force.norm() + one_by_one.torque.norm() + 1e-12;
                assert!(
                    (lanes.force - one_by_one.force).norm() <= 1e-12 * scale
                        && (lanes.torque - one_by_one.torque).norm() <= 1e-12 * scale,
                    "{name}, v {v:?}, Ω {w:?}: {lanes:?} vs {one_by_one:?}"
                );
            }
        }
    }

    /// The AVX2 intrinsics and the portable code give the same bits.
    #[test]
    fn the_avx2_kernel_gives_the_portable_bits() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            for name in ["classic2d", "tri3", "hex6"] {
                let design = crate::design::Design::builtin(name).unwrap();
                let elements: Vec<PhaseElement> = design
                    .boomerang()
                    .elements
                    .iter()
                    .map(|e| PhaseElement::new(e, 0.0))
                    .collect();
                let lanes = BodyLanes::new(&elements);
                for (v, w, induced) in flows() {
                    let flow = BodyFlow {
                        v: [v.x, v.y, v.z],
                        w: [w.x, w.y, w.z],
                        rho: 1.2,
                        nu: induced.map_or(0.0, |i| i.axial_m_s),
                        g: induced.map_or([0.0; 2], |i| i.gradient_per_s),
                    };
                    let portable = finish(&if induced.is_some() {
                        sums::<true>(&lanes.blocks, &flow)
                    } else {
                        sums::<false>(&lanes.blocks, &flow)
                    });
                    let (f, t) = (portable.force, portable.torque);
                    let portable = [f.x, f.y, f.z, t.x, t.y, t.z].map(f64::to_bits);
                    // SAFETY: just checked.
                    let avx2 = unsafe {
                        if induced.is_some() {
                            crate::aero::body_simd::loads_avx2::<true>(&lanes.blocks, &flow)
                        } else {
                            crate::aero::body_simd::loads_avx2::<false>(&lanes.blocks, &flow)
                        }
                    };
                    assert_eq!(portable, avx2.map(f64::to_bits), "{name}, v {v:?}, Ω {w:?}");
                }
            }
        }
    }
}
