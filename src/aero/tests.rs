//! The loads' unit tests: the section law's pieces, and every build of the element loop against
//! the others and against the term-by-term sums.

use nalgebra::Vector3;

use super::lanes::finish_in_wake;
use super::section::saw_branchless;
use super::*;

#[test]
fn sawtooth() {
    let s = 0.2;
    assert_eq!(saw(0.1, s), 0.1);
    assert_eq!(saw(-0.1, s), -0.1);
    assert_eq!(saw(0.2, s), 0.2);
    assert!((saw(0.3, s) - 0.1).abs() < 1e-15);
    assert!((saw(-0.3, s) + 0.1).abs() < 1e-15);
    assert_eq!(saw(0.4, s), 0.0);
    assert_eq!(saw(0.5, s), 0.0);
    assert_eq!(saw(-0.9, s), 0.0);
}

/// Every build of the element loop (portable, AVX2, AVX-512VL intrinsics) gives the same
/// bits: over the built-in designs, phase counts whose last block is partly empty, odd and
/// even block counts (the intrinsics take six blocks at a time, then one by one), still air,
/// a flow straight along the spin axis, negative spin and violent flows.
#[test]
fn every_code_path_gives_the_same_bits() {
    for name in ["classic2d", "tri3", "hex6"] {
        let design = crate::design::Design::builtin(name).unwrap();
        for phases in [1, 2, 5, 7, 12, 32] {
            let table = PhaseTable::new(&design.boomerang(), phases);
            let mut flows = vec![
                (Vector3::zeros(), 0.0),
                (Vector3::zeros(), 50.0),
                (Vector3::new(0.0, 0.0, -3.0), 0.0),
                (Vector3::new(-15.0, 0.0, 0.0), -120.0),
                (Vector3::new(3e3, -2e3, 1e3), 4e3),
            ];
            for k in 0..50 {
                let t = k as f64 * 0.37;
                let v = Vector3::new(-12.0 * t.cos(), 3.0 * t.sin(), -2.0 + 0.1 * k as f64);
                flows.push((v, 100.0 + k as f64));
            }
            for (v, w) in flows {
                let portable = table.lanes.sums_portable(&v, w, 1.2);
                let same = |got: (Vector3<f64>, Vector3<f64>), path: &str| {
                    let bits = |x: &Vector3<f64>| x.map(f64::to_bits);
                    assert_eq!(
                        (bits(&got.0), bits(&got.1)),
                        (bits(&portable.0), bits(&portable.1)),
                        "{path}: {name}, {phases} phases, v {v:?}, w {w}"
                    );
                };
                same(table.lanes.sums(&v, w, 1.2), "dispatched");
                #[cfg(target_arch = "x86_64")]
                {
                    if std::arch::is_x86_feature_detected!("avx2") {
                        // SAFETY: just checked.
                        same(unsafe { table.lanes.sums_avx2(&v, w, 1.2) }, "AVX2");
                    }
                    if std::arch::is_x86_feature_detected!("avx2")
                        && std::arch::is_x86_feature_detected!("avx512f")
                        && std::arch::is_x86_feature_detected!("avx512vl")
                    {
                        // SAFETY: just checked.
                        same(unsafe { table.lanes.sums_avx512(&v, w, 1.2) }, "AVX-512VL");
                    }
                }
            }
        }
    }
}

/// The arm wake's kernel (`WAKE = true`) gives the same bits on every code path, and a
/// zero induced flow gives exactly the loads without it.
#[test]
fn the_wake_kernel_gives_the_same_bits_on_every_path() {
    for name in ["classic2d", "hex6"] {
        let design = crate::design::Design::builtin(name).unwrap();
        for phases in [1, 5, 12, 32] {
            let table = PhaseTable::new(&design.boomerang(), phases);
            for k in 0..40 {
                let t = k as f64 * 0.41;
                let v = Vector3::new(-12.0 * t.cos(), 2.0 * t.sin(), -1.0 + 0.1 * k as f64);
                let (w, g) = (90.0 + k as f64, [3.0 * t.sin(), -2.5 * t.cos()]);
                let portable = table.lanes.running_sums::<true>(&v, w, 1.2, g);
                let portable = finish_in_wake(&portable, &v, w);
                let bits = |x: &(Vector3<f64>, Vector3<f64>)| {
                    (x.0.map(f64::to_bits), x.1.map(f64::to_bits))
                };
                let induced = InducedFlow {
                    axial_m_s: 0.0,
                    gradient_per_s: [g[0], -g[1]],
                };
                let dispatched = table.lanes.sums_in_wake(&v, w, 1.2, &induced);
                assert_eq!(bits(&dispatched), bits(&portable), "{name} {phases} {k}");
            }
            let flow = Flow {
                velocity: Vector3::new(-14.0, 0.0, -1.0),
                wind: Vector3::new(1.0, -0.5, 0.1),
                spin_rad_s: 120.0,
                air_density_kg_m3: 1.2,
            };
            let (a, b) = (
                table.loads(&flow),
                table.loads_in_wake(&flow, &InducedFlow::default()),
            );
            assert_eq!(a, b, "{name} {phases}: zero induced flow");
        }
    }
}

/// With the wake, the regrouped kernel agrees with the term-by-term sums of section 3 with
/// section 11's `u = V − W + ω ẑ × r + ν (1 + κ (r·d̂)/R) ẑ` to rounding.
#[test]
fn wake_sums_equal_the_element_by_element_sums() {
    let design = crate::design::Design::builtin("tri3").unwrap();
    let table = PhaseTable::new(&design.boomerang(), 12);
    for k in 0..40 {
        let t = k as f64 * 0.53;
        let flow = Flow {
            velocity: Vector3::new(-(6.0 + k as f64) * t.cos(), 0.0, -3.0 * t.sin()),
            wind: Vector3::new(1.5 * t.sin(), -1.0, 0.3),
            spin_rad_s: 60.0 + 4.0 * k as f64,
            air_density_kg_m3: 1.2,
        };
        let induced = InducedFlow {
            axial_m_s: 0.8 * t.cos(),
            gradient_per_s: [9.0 * t.sin(), -4.0 * t.cos()],
        };
        let (a, b) = (
            table.loads_in_wake(&flow, &induced),
            table.loads_by_element_in_wake(&flow, &induced),
        );
        let scale = b.force.norm() + 1e-9;
        assert!(
            (a.force - b.force).norm() <= 1e-12 * scale,
            "{a:?} vs {b:?}"
        );
        assert!(
            (a.torque - b.torque).norm() <= 1e-12 * scale,
            "{a:?} vs {b:?}"
        );
    }
}

#[test]
fn regrouped_sums_equal_the_element_by_element_sums() {
    // The hot loop regroups PHYSICS.md's sums; the term-by-term form must agree to rounding.
    let design = crate::design::Design::builtin("classic2d").unwrap();
    let table = PhaseTable::new(&design.boomerang(), 12);
    for k in 0..50 {
        let t = k as f64 * 0.61;
        let flow = Flow {
            velocity: Vector3::new(
                -(5.0 + k as f64) * t.cos(),
                0.0,
                -(5.0 + k as f64) * t.sin(),
            ),
            wind: Vector3::new(1.5 * t.sin(), -1.0, 0.3),
            spin_rad_s: 30.0 + 5.0 * k as f64,
            air_density_kg_m3: 1.2,
        };
        let (a, b) = (table.loads(&flow), table.loads_by_element(&flow));
        let scale = b.force.norm() + 1e-9;
        assert!(
            (a.force - b.force).norm() <= 1e-12 * scale,
            "{:?} vs {:?}",
            a.force,
            b.force
        );
        let tscale = b.torque.norm() + 1e-12;
        assert!(
            (a.torque - b.torque).norm() <= 1e-12 * tscale.max(scale * 0.2),
            "{:?} vs {:?}",
            a.torque,
            b.torque
        );
    }
}

#[test]
fn branchless_saw_is_the_saw() {
    for i in -200..=200 {
        let a = i as f64 * 0.0037;
        assert_eq!(saw_branchless(a, 0.2), saw(a, 0.2), "a = {a}");
    }
}

#[test]
fn atan2_matches_the_platform_to_two_ulp() {
    let mut y = 1e-8;
    while y < 1e8 {
        for (y, x) in [
            (y, 1.0),
            (-y, 1.0),
            (y * 1.37, 3.1),
            (-2.0, y * 0.91),
            (y, y * 1.01),
        ] {
            let (ours, std) = (atan2_right_half(y, x), y.atan2(x));
            assert!(
                (ours - std).abs() <= 4.5e-16 * std.abs(),
                "atan2({y}, {x}): {ours} vs {std}"
            );
        }
        y *= 1.09;
    }
    assert_eq!(atan2_right_half(0.0, 2.0), 0.0);
    assert_eq!(atan2_right_half(3.0, 3.0), std::f64::consts::FRAC_PI_4);
}
