//! Hess's flight frame xyz (PHYSICS.md section 1) and the angles reported for charts (section
//! 7), worked out from a [`State`].

use nalgebra::Vector3;

use super::state::State;

/// Below this share of Vc the in-plane part of the velocity counts as vanished, and the previous
/// x̂ is kept (projected onto the plane).
const IN_PLANE_EPS: f64 = 1e-9;

/// Hess's flight frame xyz: ẑ the spin axis, x̂ in the plane opposite to the in-plane velocity,
/// ŷ = ẑ × x̂. Components of V in it are `Vc (−cos α, 0, −sin α)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightFrame {
    /// x̂ in XYZ.
    pub x: Vector3<f64>,
    /// ŷ in XYZ.
    pub y: Vector3<f64>,
    /// ẑ in XYZ.
    pub z: Vector3<f64>,
}

impl FlightFrame {
    /// The frame of `state`. Should the in-plane part of V vanish (below 1e-9·Vc), the previous
    /// x̂ is kept, projected onto the plane and renormalized; with no previous x̂ (or one along ẑ)
    /// any in-plane direction is taken.
    pub fn new(state: &State, previous_x: Option<Vector3<f64>>) -> FlightFrame {
        let z = state.spin_axis;
        let v = state.velocity;
        let in_plane = v - v.dot(&z) * z;
        let norm = in_plane.norm();
        let x = if norm > IN_PLANE_EPS * v.norm() && norm > 0.0 {
            -in_plane / norm
        } else {
            let fallback = previous_x
                .map(|p| p - p.dot(&z) * z)
                .filter(|p| p.norm() > IN_PLANE_EPS)
                .unwrap_or_else(|| any_perpendicular(&z));
            fallback.normalize()
        };
        FlightFrame {
            x,
            y: z.cross(&x),
            z,
        }
    }

    /// Whether the frame of a state whose spin axis is `z` (to within 1e-12) and velocity `v`
    /// is fixed by them alone, so that no previous x̂ can change it: V's part across ẑ is over
    /// twice the share below which [`FlightFrame::new`] keeps the previous x̂. A loop that
    /// passes points at which it needs no frame can then build the frame later, from the point
    /// alone, with the same bits.
    pub fn needs_no_previous(z: &Vector3<f64>, v: &Vector3<f64>) -> bool {
        let in_plane = v - v.dot(z) * z;
        in_plane.norm() > 2.0 * IN_PLANE_EPS * v.norm()
    }

    /// A field-frame vector's components in this frame.
    pub fn to_flight(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(v.dot(&self.x), v.dot(&self.y), v.dot(&self.z))
    }

    /// A flight-frame vector's field-frame components.
    pub fn to_field(&self, v: &Vector3<f64>) -> Vector3<f64> {
        v.x * self.x + v.y * self.y + v.z * self.z
    }
}

fn any_perpendicular(z: &Vector3<f64>) -> Vector3<f64> {
    let helper = if z.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    helper - helper.dot(z) * z
}

/// Angle of incidence α: `sin α = −V·ẑ / Vc` (rad). α > 0 when the air meets the underside.
pub fn incidence_rad(state: &State) -> f64 {
    let vc = state.speed_m_s();
    if vc == 0.0 {
        return 0.0;
    }
    (-state.velocity.dot(&state.spin_axis) / vc)
        .clamp(-1.0, 1.0)
        .asin()
}

/// The angles reported for charts (PHYSICS.md section 7), in radians, direction not yet unwrapped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Angles {
    /// Stand-up φ = atan2(ŷ·Ẑ, ẑ·Ẑ): 90° a vertical disc, 0° flat.
    pub stand_up_rad: f64,
    /// Elevation θ = asin(x̂·Ẑ), Hess's sign: aiming up gives θ < 0.
    pub elevation_rad: f64,
    /// Direction ψ = atan2(−x̂_Y, −x̂_X), in (−π, π].
    pub direction_rad: f64,
    /// Incidence α.
    pub incidence_rad: f64,
}

impl Angles {
    /// The angles of `state` seen in `frame`.
    pub fn new(state: &State, frame: &FlightFrame) -> Angles {
        Angles {
            stand_up_rad: frame.y.z.atan2(frame.z.z),
            elevation_rad: frame.x.z.clamp(-1.0, 1.0).asin(),
            direction_rad: (-frame.x.y).atan2(-frame.x.x),
            incidence_rad: incidence_rad(state),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(velocity: Vector3<f64>, spin_axis: Vector3<f64>) -> State {
        State {
            position: Vector3::zeros(),
            velocity,
            spin_axis,
            spin_rad_s: 60.0,
        }
    }

    /// Where the frame needs no previous x̂, no previous x̂ changes a bit of it; where V runs
    /// along ẑ (to within the fallback's share, or twice it), it is said to need one.
    #[test]
    fn a_frame_that_needs_no_previous_is_the_same_whatever_the_previous() {
        let z = Vector3::new(0.3, -0.2, 0.9).normalize();
        let hints = [
            None,
            Some(Vector3::x()),
            Some(Vector3::new(0.0, -1.0, 0.2)),
            Some(z),
        ];
        for v in [
            Vector3::new(-20.0, 3.0, 1.0),
            Vector3::new(0.1, 0.0, 0.0),
            z * 5.0 + Vector3::new(1e-6, 0.0, 0.0),
        ] {
            assert!(FlightFrame::needs_no_previous(&z, &v), "{v:?}");
            let frames = hints.map(|h| FlightFrame::new(&state(v, z), h));
            assert!(frames.iter().all(|f| *f == frames[0]), "{v:?}: {frames:?}");
        }
        let across = z.cross(&Vector3::x()).normalize();
        for v in [z * 5.0, z * 5.0 + across * 5.0 * 1.5e-9, Vector3::zeros()] {
            assert!(!FlightFrame::needs_no_previous(&z, &v), "{v:?}");
        }
        // Where it needs one, the previous x̂ decides.
        let (a, b) = (
            FlightFrame::new(&state(z * 5.0, z), Some(Vector3::x())),
            FlightFrame::new(&state(z * 5.0, z), Some(Vector3::y())),
        );
        assert!((a.x - b.x).norm() > 0.1);
    }
}
