//! Aerodynamic loads on the foil elements, averaged over a spin revolution (PHYSICS.md section 3).
//!
//! For each of N spin phases β_k = 2πk/N every element is rotated by β_k about ẑ; its velocity
//! relative to the air gives an angle of approach Λ and an angle of attack α, from which lift
//! (thin-aerofoil C_L = 2πα with a sawtooth stall) and drag follow. Force and torque about the COM
//! are summed over the elements and averaged over the phases, in flight-frame components.
//!
//! The rotated element geometry depends only on the design and N, never on the flight state, so
//! it is worked out once in a [`PhaseTable`](crate::aero::PhaseTable); the flight only evaluates the flow.
//!
//! The rigid-body model (section 10) takes the loads at the instant instead, summed over the
//! elements in their body-frame place: [`BodyTable`](crate::aero::BodyTable). Both models use one section law,
//! [`PhaseElement::load`](crate::aero::PhaseElement::load) (the phase-averaged kernel is that law rearranged for speed, and tested
//! against it).

use std::f64::consts::PI;

use nalgebra::Vector3;

use crate::design::{BodyElement, Boomerang, Section};

pub mod inflow;
#[cfg(target_arch = "x86_64")]
mod simd;

pub use inflow::InducedFlow;

/// Below this U² or u_p an element has no flow and no load.
const NO_FLOW: f64 = 1e-12;

/// Aerodynamic force and torque about the COM: in flight-frame (xyz) components for Hess's model
/// ([`PhaseTable`]), in body components for the rigid-body model ([`BodyTable`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Loads {
    /// Force (N).
    pub force: Vector3<f64>,
    /// Torque about the COM (N·m).
    pub torque: Vector3<f64>,
}

/// The flow the boomerang meets, in flight-frame components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flow {
    /// COM velocity in xyz, `Vc (−cos α, 0, −sin α)` (m/s).
    pub velocity: Vector3<f64>,
    /// Wind velocity in xyz (m/s).
    pub wind: Vector3<f64>,
    /// Spin rate ω (rad/s).
    pub spin_rad_s: f64,
    /// Air density ρ (kg/m³).
    pub air_density_kg_m3: f64,
}

/// The sawtooth lift curve: `a` up to the stall angle `s`, falling linearly to zero at `2s`, zero
/// beyond; odd in `a`.
pub fn saw(a: f64, s: f64) -> f64 {
    let m = a.abs();
    if m <= s {
        a
    } else if m <= 2.0 * s {
        a.signum() * (2.0 * s - m)
    } else {
        0.0
    }
}

/// The geometry and section data of one element at one spin phase, everything in xyz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseElement {
    /// r, the element centre.
    pub position: Vector3<f64>,
    /// ẑ × r: the spin velocity per unit ω of the element centre.
    pub spin_velocity: Vector3<f64>,
    /// n̂.
    pub normal: Vector3<f64>,
    /// ĉ (trailing → leading edge).
    pub chord_axis: Vector3<f64>,
    /// ŝ.
    pub span_axis: Vector3<f64>,
    /// r_ac, where the load acts.
    pub aero_centre: Vector3<f64>,
    /// Area (m²).
    pub area_m2: f64,
    /// The section's aerodynamic data.
    pub section: Section,
}

impl PhaseElement {
    /// `el` rotated by `phase_rad` about ẑ.
    pub fn new(el: &BodyElement, phase_rad: f64) -> PhaseElement {
        let (c, s) = (phase_rad.cos(), phase_rad.sin());
        let rot = |v: &Vector3<f64>| Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z);
        let r = rot(&el.position);
        let spin_velocity = Vector3::z().cross(&r);
        let normal = rot(&el.normal);
        let aero_centre = rot(&el.aero_centre_position());
        PhaseElement {
            position: r,
            spin_velocity,
            normal,
            chord_axis: rot(&el.chord_axis),
            span_axis: rot(&el.span_axis),
            aero_centre,
            area_m2: el.area_m2,
            section: el.section,
        }
    }

    /// The load on this element moving at `u` relative to the air (PHYSICS.md section 3, steps
    /// 2–7), or `None` where there is no flow.
    #[inline]
    pub fn load(&self, u: &Vector3<f64>, air_density_kg_m3: f64) -> Option<ElementLoad> {
        let u_n = u.dot(&self.normal);
        let u_c = u.dot(&self.chord_axis);
        let u_s = u.dot(&self.span_axis);
        let u2 = u.norm_squared();
        let u_p = (u_c * u_c + u_s * u_s).sqrt();
        if u2 < NO_FLOW || u_p < NO_FLOW {
            return None;
        }
        let cos_l = u_c / u_p;
        let sin_l = u_s / u_p;
        let sec = &self.section;
        let alpha_s = if u_c >= 0.0 {
            sec.alpha_s_forward_rad
        } else {
            sec.alpha_s_backward_rad
        };
        // α_m = atan2(−u_n, u_p) with u_p > 0: the kernel's arctangent, within 2 ulp of the
        // platform's and the same on every machine.
        let alpha = atan2_right_half(-u_n, u_p) + alpha_s * cos_l.abs();
        let (cos2, sin2) = (cos_l * cos_l, sin_l * sin_l);
        let q = air_density_kg_m3 * u2 * self.area_m2;
        let lift = PI * q * saw(alpha, sec.stall_rad) * (cos2 + sec.spanwise_lift * sin2);
        let drag = q * (sec.drag_chordwise * cos2 + sec.drag_spanwise * sin2);
        // û = u/U; l̂ = normalize(n̂ − (n̂·û)û). The element axes are orthonormal, so
        // |n̂ − (n̂·û)û| = u_p/U and l̂ = (U² n̂ − u_n u)/(U u_p).
        let speed = u2.sqrt();
        let lift_dir = (u2 * self.normal - u_n * u) / (speed * u_p);
        let force = lift * lift_dir - (drag / speed) * u;
        Some(ElementLoad {
            cos_approach: cos_l,
            sin_approach: sin_l,
            attack_rad: alpha,
            lift,
            drag,
            lift_dir,
            force,
        })
    }
}

/// The load on one element, with the angles it came from (for tests and inspection).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementLoad {
    /// cos Λ = u_c/u_p: positive when the leading edge goes first.
    pub cos_approach: f64,
    /// sin Λ = u_s/u_p: positive when the element moves towards its tip.
    pub sin_approach: f64,
    /// Angle of attack α = α_m + α_s|cos Λ| (rad).
    pub attack_rad: f64,
    /// Signed lift L (N).
    pub lift: f64,
    /// Drag D (N).
    pub drag: f64,
    /// l̂: the lift direction, perpendicular to the motion on the n̂ side.
    pub lift_dir: Vector3<f64>,
    /// The element force `L l̂ − D û` (N).
    pub force: Vector3<f64>,
}

impl ElementLoad {
    /// The angle of approach Λ (rad).
    pub fn approach_rad(&self) -> f64 {
        self.sin_approach.atan2(self.cos_approach)
    }
}

/// Every element at every spin phase of one revolution, phase-major.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseTable {
    phases: usize,
    elements: Vec<PhaseElement>,
    lanes: Lanes,
}

impl PhaseTable {
    /// The table for `boomerang` with `phases` (N ≥ 1) spin phases per revolution.
    pub fn new(boomerang: &Boomerang, phases: usize) -> PhaseTable {
        assert!(phases >= 1, "at least one spin phase");
        let elements = (0..phases)
            .flat_map(|k| {
                let beta = 2.0 * PI * k as f64 / phases as f64;
                boomerang
                    .elements
                    .iter()
                    .map(move |e| PhaseElement::new(e, beta))
            })
            .collect::<Vec<_>>();
        let lanes = Lanes::new(&elements);
        PhaseTable {
            phases,
            elements,
            lanes,
        }
    }

    /// N, the number of spin phases.
    pub fn phases(&self) -> usize {
        self.phases
    }

    /// The mean force and torque over the phases (flight-frame components).
    pub fn loads(&self, flow: &Flow) -> Loads {
        let v = flow.velocity - flow.wind;
        let (force, torque) = self.lanes.sums(&v, flow.spin_rad_s, flow.air_density_kg_m3);
        let n = self.phases as f64;
        Loads {
            force: force / n,
            torque: torque / n,
        }
    }

    /// The mean loads with the arm wake's induced flow (PHYSICS.md section 11): every element's
    /// velocity relative to the air gains `induced.at(r) ẑ`. The same kernel as
    /// [`PhaseTable::loads`] with the wake's terms added; [`PhaseTable::loads`] itself is left
    /// exactly as it was, so that flights without inflow keep every bit.
    pub fn loads_in_wake(&self, flow: &Flow, induced: &InducedFlow) -> Loads {
        let mut v = flow.velocity - flow.wind;
        v.z += induced.axial_m_s;
        let (force, torque) =
            self.lanes
                .sums_in_wake(&v, flow.spin_rad_s, flow.air_density_kg_m3, induced);
        let n = self.phases as f64;
        Loads {
            force: force / n,
            torque: torque / n,
        }
    }

    /// The same mean loads summed term by term as PHYSICS.md writes them (element force
    /// `L l̂ − D û`, torque `r_ac × f`): slower, kept to check [`PhaseTable::loads`] against.
    pub fn loads_by_element(&self, flow: &Flow) -> Loads {
        self.loads_by_element_in_wake(flow, &InducedFlow::default())
    }

    /// [`PhaseTable::loads_by_element`] with the arm wake's induced flow: `u = V − W + ω ẑ × r
    /// + induced.at(r) ẑ`, term by term (to check [`PhaseTable::loads_in_wake`] against).
    pub fn loads_by_element_in_wake(&self, flow: &Flow, induced: &InducedFlow) -> Loads {
        let relative = flow.velocity - flow.wind;
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for el in &self.elements {
            let mut u = relative + flow.spin_rad_s * el.spin_velocity;
            u.z += induced.at(&el.position);
            if let Some(load) = el.load(&u, flow.air_density_kg_m3) {
                force += load.force;
                torque += el.aero_centre.cross(&load.force);
            }
        }
        let n = self.phases as f64;
        Loads {
            force: force / n,
            torque: torque / n,
        }
    }
}

/// The elements where the body frame puts them (spin phase 0), for the rigid-body model's loads
/// at the instant (PHYSICS.md section 10).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyTable {
    elements: Vec<PhaseElement>,
}

impl BodyTable {
    /// The elements of `boomerang` in its body frame.
    pub fn new(boomerang: &Boomerang) -> BodyTable {
        BodyTable {
            elements: boomerang
                .elements
                .iter()
                .map(|e| PhaseElement::new(e, 0.0))
                .collect(),
        }
    }

    /// The elements, in the body frame.
    pub fn elements(&self) -> &[PhaseElement] {
        &self.elements
    }

    /// The force and torque about the COM, **summed** over the elements, in body components:
    /// `relative` is the COM velocity relative to the air (V − W) and `angular_velocity` is Ω,
    /// both in body components.
    ///
    /// PHYSICS.md section 10 writes this in XYZ: `r_w = R r` (likewise ĉ, ŝ, n̂, r_ac),
    /// `u = V − W + (R Ω) × r_w`, then section 3's steps 2–7. A rotation keeps dot and cross
    /// products, so `u·n̂_w = (Rᵀu)·n̂` with `Rᵀu = Rᵀ(V − W) + Ω × r`, and `r_ac,w × f_w =
    /// R (r_ac × f)`: the same loads, seen in the body frame, where the geometry is fixed and
    /// only one vector a stage has to be rotated. `tests/it/rigid.rs` checks it against the XYZ form.
    pub fn loads(
        &self,
        relative: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        air_density_kg_m3: f64,
    ) -> Loads {
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for el in &self.elements {
            let u = relative + angular_velocity.cross(&el.position);
            if let Some(load) = el.load(&u, air_density_kg_m3) {
                force += load.force;
                torque += el.aero_centre.cross(&load.force);
            }
        }
        Loads { force, torque }
    }

    /// [`BodyTable::loads`] with the arm wake's induced flow (PHYSICS.md section 11), in body
    /// components (ẑ = z_b): every element's velocity gains `induced.at(r) ẑ`, r its body-frame
    /// centre (`r_w · d̂ = r · Rᵀd̂`).
    pub fn loads_in_wake(
        &self,
        relative: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        air_density_kg_m3: f64,
        induced: &InducedFlow,
    ) -> Loads {
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for el in &self.elements {
            let mut u = relative + angular_velocity.cross(&el.position);
            u.z += induced.at(&el.position);
            if let Some(load) = el.load(&u, air_density_kg_m3) {
                force += load.force;
                torque += el.aero_centre.cross(&load.force);
            }
        }
        Loads { force, torque }
    }
}

/// Elements per block of the hot loop.
const LANES: usize = 4;

/// Four elements' data, field by field: the layout the compiler vectorizes (one AVX2 register a field).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Block {
    n: [[f64; LANES]; 3],
    c: [[f64; LANES]; 3],
    s: [[f64; LANES]; 3],
    q: [[f64; LANES]; 3],
    ac: [[f64; LANES]; 3],
    ac_x_n: [[f64; LANES]; 3],
    ac_x_q: [[f64; LANES]; 3],
    area: [f64; LANES],
    alpha_fwd: [f64; LANES],
    alpha_bwd: [f64; LANES],
    stall: [f64; LANES],
    drag_c: [f64; LANES],
    drag_s: [f64; LANES],
    k: [f64; LANES],
}

/// The phase table in blocks of four elements, for a hot loop the compiler can vectorize. The
/// last block is padded with empty elements (zero axes: no flow, no load).
///
/// Each element force is written as `a·n̂ + b·u` (PHYSICS.md section 3 rearranged, the same
/// arithmetic up to rounding): with û = u/U and l̂ = (U² n̂ − u_n u)/(U u_p) (the element axes are
/// orthonormal, so |n̂ − (n̂·û)û| = u_p/U), `L l̂ − D û = (L U/u_p) n̂ − (L u_n/(U u_p) + D/U) u`.
/// With u = v + ω q (v the COM velocity relative to the air, q = ẑ × r) the torque is
/// `r_ac × f = a (r_ac × n̂) + b (r_ac × v) + bω (r_ac × q)`, and `Σ b (r_ac × v) = (Σ b r_ac) × v`,
/// so the per-element work has no cross product.
#[derive(Debug, Clone, PartialEq, Default)]
struct Lanes {
    blocks: Vec<Block>,
}

impl Lanes {
    fn new(elements: &[PhaseElement]) -> Lanes {
        let blocks = elements
            .chunks(LANES)
            .map(|chunk| {
                let mut b = Block::default();
                for (j, e) in chunk.iter().enumerate() {
                    let set = |dst: &mut [[f64; LANES]; 3], v: Vector3<f64>| {
                        for (d, x) in dst.iter_mut().zip(v.iter()) {
                            d[j] = *x;
                        }
                    };
                    set(&mut b.n, e.normal);
                    set(&mut b.c, e.chord_axis);
                    set(&mut b.s, e.span_axis);
                    set(&mut b.q, e.spin_velocity);
                    set(&mut b.ac, e.aero_centre);
                    set(&mut b.ac_x_n, e.aero_centre.cross(&e.normal));
                    set(&mut b.ac_x_q, e.aero_centre.cross(&e.spin_velocity));
                    b.area[j] = e.area_m2;
                    b.alpha_fwd[j] = e.section.alpha_s_forward_rad;
                    b.alpha_bwd[j] = e.section.alpha_s_backward_rad;
                    b.stall[j] = e.section.stall_rad;
                    b.drag_c[j] = e.section.drag_chordwise;
                    b.drag_s[j] = e.section.drag_spanwise;
                    b.k[j] = e.section.spanwise_lift;
                }
                b
            })
            .collect();
        Lanes { blocks }
    }

    /// Σ f and Σ r_ac × f over all elements and phases: with the kernel written out in
    /// intrinsics ([`simd`]) where the processor has AVX-512VL or AVX2, else the portable code.
    /// Every path does the same IEEE operations in the same order, with no fused multiply-add: the
    /// same numbers (tested).
    fn sums(&self, v: &Vector3<f64>, w: f64, rho: f64) -> (Vector3<f64>, Vector3<f64>) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
        {
            // SAFETY: the processor has just been seen to support AVX2, AVX-512F and VL.
            return unsafe { self.sums_avx512(v, w, rho) };
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has just been seen to support AVX2.
            return unsafe { self.sums_avx2(v, w, rho) };
        }
        self.sums_portable(v, w, rho)
    }

    /// [`Lanes::sums`] with the wake's term `t = g·r` added to every element's u_z (`v` already
    /// carries ν in its z component). With q = ẑ × r = (−r_y, r_x, 0), `g·r = g_x q_y − g_y q_x`,
    /// so the kernel needs no new element data; the force gains `ẑ Σ b t` and the torque
    /// `Σ b t (r_ac × ẑ) = (Σ b t r_ac,y, −Σ b t r_ac,x, 0)`.
    fn sums_in_wake(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
        induced: &InducedFlow,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let g = [induced.gradient_per_s[0], -induced.gradient_per_s[1]];
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
        {
            // SAFETY: the processor has just been seen to support AVX2, AVX-512F and VL.
            let sums = unsafe { simd::sums_avx512_wake(&self.blocks, [v.x, v.y, v.z], w, rho, g) };
            return finish_in_wake(&sums, v, w);
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has just been seen to support AVX2.
            let sums = unsafe { simd::sums_avx2_wake(&self.blocks, [v.x, v.y, v.z], w, rho, g) };
            return finish_in_wake(&sums, v, w);
        }
        finish_in_wake(&self.running_sums::<true>(v, w, rho, g), v, w)
    }

    /// The kernel in AVX2 intrinsics ([`simd`]), for processors without AVX-512.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn sums_avx2(&self, v: &Vector3<f64>, w: f64, rho: f64) -> (Vector3<f64>, Vector3<f64>) {
        // SAFETY: this function is only entered where the processor has AVX2.
        let sums = unsafe { simd::sums_avx2(&self.blocks, [v.x, v.y, v.z], w, rho) };
        finish(&sums, v, w)
    }

    /// The kernel written out in AVX-512VL intrinsics on 256-bit registers ([`simd`]): the
    /// same operations in the same order.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    fn sums_avx512(&self, v: &Vector3<f64>, w: f64, rho: f64) -> (Vector3<f64>, Vector3<f64>) {
        // SAFETY: this function is only entered where the processor has these features.
        let sums = unsafe { simd::sums_avx512(&self.blocks, [v.x, v.y, v.z], w, rho) };
        finish(&sums, v, w)
    }

    #[inline(always)]
    fn sums_portable(&self, v: &Vector3<f64>, w: f64, rho: f64) -> (Vector3<f64>, Vector3<f64>) {
        finish(&self.running_sums::<false>(v, w, rho, [0.0; 2]), v, w)
    }

    /// The running sums of the portable kernel; with `WAKE`, the wake's term `t = g·r` (`g` is
    /// `(g_x, −g_y)`) in every u_z and its three sums.
    #[inline(always)]
    fn running_sums<const WAKE: bool>(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
        g: [f64; 2],
    ) -> Sums {
        let mut sums = Sums::default();
        let Sums {
            a_n: sum_a_n,
            a_acn: sum_a_acn,
            b: sum_b,
            b_q: sum_b_q,
            b_ac: sum_b_ac,
            b_acq: sum_b_acq,
            bt: sum_bt,
            bt_ac: sum_bt_ac,
        } = &mut sums;
        for block in &self.blocks {
            let (a, b, t) = block.coefficients::<WAKE>(v, w, rho, g);
            for j in 0..LANES {
                sum_b[j] += b[j];
                for d in 0..3 {
                    sum_a_n[d][j] += a[j] * block.n[d][j];
                    sum_a_acn[d][j] += a[j] * block.ac_x_n[d][j];
                    sum_b_q[d][j] += b[j] * block.q[d][j];
                    sum_b_ac[d][j] += b[j] * block.ac[d][j];
                    sum_b_acq[d][j] += b[j] * block.ac_x_q[d][j];
                }
                if WAKE {
                    let bt = b[j] * t[j];
                    sum_bt[j] += bt;
                    sum_bt_ac[0][j] += bt * block.ac[0][j];
                    sum_bt_ac[1][j] += bt * block.ac[1][j];
                }
            }
        }
        sums
    }
}

/// The sixteen four-lane running sums of the element loop, before their lanes are added.
#[derive(Debug, Clone, Copy, Default)]
struct Sums {
    a_n: [[f64; LANES]; 3],
    a_acn: [[f64; LANES]; 3],
    b: [f64; LANES],
    b_q: [[f64; LANES]; 3],
    b_ac: [[f64; LANES]; 3],
    b_acq: [[f64; LANES]; 3],
    /// The wake's Σ b t (zero without it).
    bt: [f64; LANES],
    /// The wake's Σ b t r_ac,x and Σ b t r_ac,y.
    bt_ac: [[f64; LANES]; 2],
}

/// [`finish`] with the wake's terms: the force gains `ẑ Σ b t`, the torque `(Σ b t r_ac,y,
/// −Σ b t r_ac,x, 0)`.
#[inline(always)]
fn finish_in_wake(s: &Sums, v: &Vector3<f64>, w: f64) -> (Vector3<f64>, Vector3<f64>) {
    let (mut force, mut torque) = finish(s, v, w);
    let sum = |x: &[f64; LANES]| -> f64 { x.iter().sum() };
    force.z += sum(&s.bt);
    torque.x += sum(&s.bt_ac[1]);
    torque.y -= sum(&s.bt_ac[0]);
    (force, torque)
}

/// Σ f and Σ r_ac × f from the running sums: lanes are added in a fixed order, so the same inputs
/// give the same numbers.
#[inline(always)]
fn finish(s: &Sums, v: &Vector3<f64>, w: f64) -> (Vector3<f64>, Vector3<f64>) {
    let total = |x: &[[f64; LANES]; 3]| {
        Vector3::new(x[0].iter().sum(), x[1].iter().sum(), x[2].iter().sum())
    };
    let sum_b: f64 = s.b.iter().sum();
    let force = total(&s.a_n) + sum_b * v + w * total(&s.b_q);
    let torque = total(&s.a_acn) + total(&s.b_ac).cross(v) + w * total(&s.b_acq);
    (force, torque)
}

impl Block {
    /// The coefficients a, b of the block's elements, branch-free so that it vectorizes; with
    /// `WAKE`, also the wake's term `t = g_x q_y + (−g_y) q_x` added to u_z (`g` = (g_x, −g_y)).
    #[inline(always)]
    fn coefficients<const WAKE: bool>(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
        g: [f64; 2],
    ) -> ([f64; LANES], [f64; LANES], [f64; LANES]) {
        let mut a_out = [0.0; LANES];
        let mut b_out = [0.0; LANES];
        let mut t_out = [0.0; LANES];
        for j in 0..LANES {
            let ux = v.x + w * self.q[0][j];
            let uy = v.y + w * self.q[1][j];
            let uz = v.z + w * self.q[2][j];
            let uz = if WAKE {
                let t = g[0] * self.q[1][j] + g[1] * self.q[0][j];
                t_out[j] = t;
                uz + t
            } else {
                uz
            };
            let dot = |e: &[[f64; LANES]; 3]| ux * e[0][j] + uy * e[1][j] + uz * e[2][j];
            let u_n = dot(&self.n);
            let u_c = dot(&self.c);
            let u_s = dot(&self.s);
            let u2 = ux * ux + uy * uy + uz * uz;
            let up2 = u_c * u_c + u_s * u_s;
            // No flow, no load: substitute harmless values and zero the result.
            let flowing = u2 >= NO_FLOW && up2 >= NO_FLOW * NO_FLOW;
            let u2 = if flowing { u2 } else { 1.0 };
            let up2 = if flowing { up2 } else { 1.0 };
            let u_p = up2.sqrt();
            let speed = u2.sqrt();
            // One division for both 1/u_p and 1/U.
            let inv = 1.0 / (u_p * speed);
            let (inv_up, inv_speed) = (speed * inv, u_p * inv);
            // α_s by the edge that goes first, selected bitwise from both values (a branch-free
            // blend: a plain `if` here compiles to a per-lane choice of address, not a blend).
            let forward_mask = if u_c >= 0.0 { u64::MAX } else { 0 };
            let alpha_s = f64::from_bits(
                (self.alpha_fwd[j].to_bits() & forward_mask)
                    | (self.alpha_bwd[j].to_bits() & !forward_mask),
            );
            // α_m = atan2(−u_n, u_p), u_p > 0.
            let alpha = atan2_right_half(-u_n, u_p) + alpha_s * (u_c.abs() * inv_up);
            let inv_up2 = inv_up * inv_up;
            let (cos2, sin2) = (u_c * u_c * inv_up2, u_s * u_s * inv_up2);
            let q = rho * u2 * self.area[j];
            let lift = PI * q * saw_branchless(alpha, self.stall[j]) * (cos2 + self.k[j] * sin2);
            let drag = q * (self.drag_c[j] * cos2 + self.drag_s[j] * sin2);
            let a = lift * speed * inv_up;
            let b = -(lift * u_n * inv_up + drag) * inv_speed;
            a_out[j] = if flowing { a } else { 0.0 };
            b_out[j] = if flowing { b } else { 0.0 };
        }
        (a_out, b_out, t_out)
    }
}

/// [`saw`] without branches: `sign(a)·min(|a|, max(2s − |a|, 0))`, the same values.
#[inline(always)]
fn saw_branchless(a: f64, s: f64) -> f64 {
    let m = a.abs();
    let t = 2.0 * s - m;
    let t = if t > 0.0 { t } else { 0.0 };
    let v = if m < t { m } else { t };
    if a < 0.0 { -v } else { v }
}

/// Coefficients of atan(z)/z as a polynomial in z² on |z| ≤ tan(π/8): a near-minimax fit at
/// Chebyshev nodes made for this crate, error below 1e-16.
const ATAN_POLY: [f64; 11] = [
    0.9999999999999999,
    -0.33333333333325643,
    0.19999999998350315,
    -0.14285714146049389,
    0.11111104904439731,
    -0.09090745416029132,
    0.07689582164045268,
    -0.06637126692214745,
    0.05672608149469574,
    -0.04303922769818982,
    0.02061024855919267,
];

/// atan2(y, x) for x > 0, without branches (so the hot loop vectorizes) and with a single
/// division, within 2 ulp of the platform's: with m = min(|y|, x) and M = max(|y|, x), the angle
/// of m/M ≤ 1 is folded by atan(t) = π/4 + atan((t−1)/(t+1)) when t > tan(π/8), and by
/// atan(|y|/x) = π/2 − atan(x/|y|) when |y| > x.
#[inline(always)]
pub fn atan2_right_half(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
    let ay = y.abs();
    let inverted = ay > x;
    let (m, big) = if inverted { (x, ay) } else { (ay, x) };
    let shifted = m > (std::f64::consts::SQRT_2 - 1.0) * big;
    // One division of the chosen operands (selecting the operands, not two quotients, keeps
    // the divider to one pass a lane: the same quotient either way).
    let (num, den) = if shifted {
        (m - big, m + big)
    } else {
        (m, big)
    };
    let z = num / den;
    let w = z * z;
    let c = &ATAN_POLY;
    let p = c[9] + w * c[10];
    let p = c[8] + w * p;
    let p = c[7] + w * p;
    let p = c[6] + w * p;
    let p = c[5] + w * p;
    let p = c[4] + w * p;
    let p = c[3] + w * p;
    let p = c[2] + w * p;
    let p = c[1] + w * p;
    let p = c[0] + w * p;
    let r = z * p + if shifted { FRAC_PI_4 } else { 0.0 };
    let r = if inverted { FRAC_PI_2 - r } else { r };
    if y < 0.0 { -r } else { r }
}

#[cfg(test)]
mod tests {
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
}
