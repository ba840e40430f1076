//! The loads of a single foil element in a known flow, worked out by hand from PHYSICS.md
//! section 3, and the spin-phase averaging.

use crate::common;

use std::f64::consts::PI;

use boomsim::aero::{Flow, PhaseElement, PhaseTable, saw};
use boomsim::design::{BodyElement, Boomerang, FoilElement, MassProperties, Section};
use common::assert_close;
use nalgebra::Vector3;

const RHO: f64 = 1.2;
const AREA: f64 = 0.0012; // 12 cm²
const CHORD: f64 = 0.04;

/// A flat element at `position` whose span points along +y: ĉ = ẑ × ŷ = −x̂, n̂ = ẑ.
fn element(position: Vector3<f64>) -> BodyElement {
    BodyElement {
        foil: FoilElement {
            arm: 0,
            position_m: [position.x, position.y],
            span_dir: [0.0, 1.0],
            span_m: 0.03,
            chord_m: CHORD,
            area_m2: AREA,
            mass_kg: 0.004,
            section: Section {
                alpha_s_forward_rad: 2f64.to_radians(),
                alpha_s_backward_rad: 1f64.to_radians(),
                stall_rad: 12f64.to_radians(),
                drag_chordwise: 0.05,
                drag_spanwise: 0.08,
                spanwise_lift: 0.4,
            },
            dihedral_rad: 0.0,
            twist_rad: 0.0,
            aero_centre: 0.25,
        },
        position,
        span_dir_plan: Vector3::y(),
        span_axis: Vector3::y(),
        chord_axis: -Vector3::x(),
        normal: Vector3::z(),
    }
}

fn assert_vec(what: &str, got: Vector3<f64>, want: Vector3<f64>, tol: f64) {
    assert!(
        (got - want).norm() <= tol,
        "{what}: got {got:?}, expected {want:?} ± {tol}"
    );
}

#[test]
fn leading_edge_first_at_five_degrees() {
    // The element moves leading edge first (along ĉ = −x) at U = 20 m/s, sinking at a = 5°
    // relative to its plane: the air meets the underside, α_m = a, α = a + α_s forward.
    let (u_mag, a) = (20.0, 5f64.to_radians());
    let el = PhaseElement::new(&element(Vector3::zeros()), 0.0);
    let u = u_mag * Vector3::new(-a.cos(), 0.0, -a.sin());
    let load = el.load(&u, RHO).unwrap();
    let alpha = a + 2f64.to_radians();
    assert_close("Λ", load.approach_rad(), 0.0, 1e-12);
    assert_close("α", load.attack_rad, alpha, 1e-12);
    assert_close(
        "L",
        load.lift,
        PI * RHO * u_mag * u_mag * AREA * alpha,
        1e-12,
    );
    assert_close("D", load.drag, RHO * u_mag * u_mag * AREA * 0.05, 1e-12);
    // Lift perpendicular to the motion on the n̂ side: (−sin a, 0, cos a); drag along −û.
    assert_vec(
        "l̂",
        load.lift_dir,
        Vector3::new(-a.sin(), 0.0, a.cos()),
        1e-12,
    );
    let want = load.lift * Vector3::new(-a.sin(), 0.0, a.cos())
        + load.drag * Vector3::new(a.cos(), 0.0, a.sin());
    assert_vec("f", load.force, want, 1e-12);
}

#[test]
fn trailing_edge_first_uses_the_backward_section_angle() {
    // Moving along +x: u_c = −U < 0, Λ = 180°, α = α_m + α_s backward·|cos Λ| = 1°.
    let el = PhaseElement::new(&element(Vector3::zeros()), 0.0);
    let load = el.load(&Vector3::new(10.0, 0.0, 0.0), RHO).unwrap();
    assert_close("|Λ|", load.approach_rad().abs(), PI, 1e-12);
    assert_close("α", load.attack_rad, 1f64.to_radians(), 1e-12);
    assert_close(
        "L",
        load.lift,
        PI * RHO * 100.0 * AREA * 1f64.to_radians(),
        1e-12,
    );
    assert_vec("l̂", load.lift_dir, Vector3::z(), 1e-12);
}

#[test]
fn spanwise_flow_gives_k_times_the_lift_and_spanwise_drag() {
    // Moving along the span and sinking at 4°: Λ = 90°, no α_s, lift × K, drag DF_s.
    let (u_mag, a) = (10.0, 4f64.to_radians());
    let el = PhaseElement::new(&element(Vector3::zeros()), 0.0);
    let load = el
        .load(&(u_mag * Vector3::new(0.0, a.cos(), -a.sin())), RHO)
        .unwrap();
    assert_close("Λ", load.approach_rad(), PI / 2.0, 1e-12);
    assert_close("α", load.attack_rad, a, 1e-12);
    assert_close(
        "L",
        load.lift,
        PI * RHO * u_mag * u_mag * AREA * a * 0.4,
        1e-12,
    );
    assert_close("D", load.drag, RHO * u_mag * u_mag * AREA * 0.08, 1e-12);
}

#[test]
fn stalled_element_has_only_drag() {
    // α = 30°, beyond twice the 12° stall angle: no lift at all.
    let el = PhaseElement::new(&element(Vector3::zeros()), 0.0);
    let a = 30f64.to_radians();
    let load = el
        .load(&(5.0 * Vector3::new(-a.cos(), 0.0, -a.sin())), RHO)
        .unwrap();
    assert_eq!(load.lift, 0.0);
    assert!(load.drag > 0.0);
    // Past the stall, lift falls on the sawtooth: at α = 18° it is as at 6°.
    assert_close(
        "saw",
        saw(18f64.to_radians(), 12f64.to_radians()),
        6f64.to_radians(),
        1e-15,
    );
}

#[test]
fn no_flow_no_load() {
    let el = PhaseElement::new(&element(Vector3::zeros()), 0.0);
    assert!(el.load(&Vector3::zeros(), RHO).is_none());
    // Flow straight along the normal: no in-plane speed, skipped.
    assert!(el.load(&Vector3::new(0.0, 0.0, -3.0), RHO).is_none());
}

#[test]
fn dihedral_and_twist_tilt_the_element_axes() {
    // PHYSICS.md section 2: ŝ = cos d ŝ0 + sin d ẑ, n1 = cos d ẑ − sin d ŝ0,
    // n̂ = cos τ n1 − sin τ ĉ0, ĉ = cos τ ĉ0 + sin τ n1, worked here for ŝ0 = x̂, ĉ0 = ŷ (span
    // longer than chord, so the principal alignment leaves the plan as it is).
    let text = "name = \"t\"\n[defaults]\nspan_cm = 5\nchord_cm = 3\nmass_g = 4\n\
        alpha_s_forward_deg = 2\nalpha_s_backward_deg = 1\nstall_deg = 12\ndrag_chordwise = 0.05\n\
        drag_spanwise = 0.05\ndihedral_deg = 10\ntwist_deg = 20\n[[arm]]\nname = \"a\"\n\
        elements = [{ x_cm = 0, y_cm = 0, span_dir_deg = 0 }]\n";
    let b = boomsim::design::Design::from_toml("t", text)
        .unwrap()
        .boomerang();
    let e = &b.elements[0];
    let (d, t) = (10f64.to_radians(), 20f64.to_radians());
    let n1 = Vector3::new(-d.sin(), 0.0, d.cos());
    assert_vec("ŝ", e.span_axis, Vector3::new(d.cos(), 0.0, d.sin()), 1e-12);
    assert_vec("n̂", e.normal, t.cos() * n1 - t.sin() * Vector3::y(), 1e-12);
    assert_vec(
        "ĉ",
        e.chord_axis,
        t.cos() * Vector3::y() + t.sin() * n1,
        1e-12,
    );
    // Twist raises the leading edge: ĉ gains a +z component.
    assert!(e.chord_axis.z > 0.0);
}

fn one_element_boomerang(position: Vector3<f64>) -> Boomerang {
    Boomerang {
        name: "one".into(),
        arms: vec![],
        elements: vec![element(position)],
        mass: MassProperties {
            mass_kg: 0.004,
            com_m: [0.0, 0.0],
            i1_kg_m2: 1e-6,
            i2_kg_m2: 1e-6,
            i3_kg_m2: 2e-6,
            area_m2: AREA,
            radius_of_gyration_m: 0.02,
            radius_m: 0.1,
            principal_angle_rad: 0.0,
        },
    }
}

#[test]
fn one_phase_is_the_element_load_with_its_torque_at_the_aerodynamic_centre() {
    // N = 1: the element stays at phase 0; u = V − W + ω ẑ × r; the force acts at
    // r_ac = r + (0.5 − 0.25)·chord·ĉ.
    let r = Vector3::new(0.0, 0.1, 0.0);
    let table = PhaseTable::new(&one_element_boomerang(r), 1);
    let flow = Flow {
        velocity: Vector3::new(-15.0, 0.0, -1.0),
        wind: Vector3::new(1.0, 0.5, 0.0),
        spin_rad_s: 100.0,
        air_density_kg_m3: RHO,
    };
    let loads = table.loads(&flow);
    let el = PhaseElement::new(&element(r), 0.0);
    let u = flow.velocity - flow.wind + 100.0 * Vector3::z().cross(&r);
    let f = el.load(&u, RHO).unwrap().force;
    let r_ac = r + 0.25 * CHORD * -Vector3::x();
    assert_vec("F", loads.force, f, 1e-12);
    assert_vec("T", loads.torque, r_ac.cross(&f), 1e-12);
}

#[test]
fn spinning_disc_lifts_more_on_the_advancing_side() {
    // An element at +y (the advancing side, where spin adds to the forward speed) and one at −y
    // in the same forward flow: the advancing one makes more lift, so the revolution-averaged
    // torque about x is positive (the main precession, PHYSICS.md section 4).
    let mut b = one_element_boomerang(Vector3::new(0.0, 0.1, 0.0));
    let mut other = element(Vector3::new(0.0, -0.1, 0.0));
    // Span outward along −y, so ĉ = ẑ × (−ŷ) = +x̂ faces the spin there too.
    other.span_dir_plan = -Vector3::y();
    other.span_axis = -Vector3::y();
    other.chord_axis = Vector3::x();
    b.elements.push(other);
    let table = PhaseTable::new(&b, 1);
    let flow = Flow {
        velocity: Vector3::new(-15.0, 0.0, 0.0),
        wind: Vector3::zeros(),
        spin_rad_s: 100.0,
        air_density_kg_m3: RHO,
    };
    let t = table.loads(&flow).torque;
    assert!(t.x > 0.0, "T_x = {}", t.x);
}

#[test]
fn phase_average_is_invariant_under_rotating_the_plan_by_one_phase_step() {
    // Rotating the whole plan by 2π/N only relabels the phases: same mean loads.
    let r = Vector3::new(0.05, 0.08, 0.0);
    let n = 12;
    let step = 2.0 * PI / n as f64;
    let base = one_element_boomerang(r);
    let mut rotated = base.clone();
    let rot = |v: Vector3<f64>| {
        Vector3::new(
            step.cos() * v.x - step.sin() * v.y,
            step.sin() * v.x + step.cos() * v.y,
            v.z,
        )
    };
    let e = &mut rotated.elements[0];
    e.position = rot(e.position);
    e.span_axis = rot(e.span_axis);
    e.chord_axis = rot(e.chord_axis);
    e.normal = rot(e.normal);
    let flow = Flow {
        velocity: Vector3::new(-12.0, 0.0, -0.5),
        wind: Vector3::new(1.0, 0.2, 0.0),
        spin_rad_s: 120.0,
        air_density_kg_m3: RHO,
    };
    let a = PhaseTable::new(&base, n).loads(&flow);
    let b = PhaseTable::new(&rotated, n).loads(&flow);
    assert_vec("F", a.force, b.force, 1e-12);
    assert_vec("T", a.torque, b.torque, 1e-12);
}
