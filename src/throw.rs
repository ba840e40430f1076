//! The throw: what the thrower chooses at release (PHYSICS.md section 6), its file format and its
//! allowed ranges. It sits below [`crate::design`] (a design file may carry a recommended throw)
//! and [`crate::sim`] (which turns it into the initial state, [`crate::sim::initial_state`]), so
//! neither imports the other.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::input::{FieldPath, InputError, Limits, Source, fixed};

/// A throw, in the thrower's units (validated: every value inside its [`ThrowParam`] range).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Throw {
    /// Spin f at release (Hz).
    pub spin_hz: f64,
    /// Speed of the COM at release, Vc (m/s).
    pub speed_m_s: f64,
    /// Launch angle to the wind θ_w: degrees to the right of straight into the wind.
    pub wind_angle_deg: f64,
    /// Stand-up angle φ0: the disc's angle from horizontal (degrees); layover is 90° − φ0.
    pub stand_up_deg: f64,
    /// Aim e above the horizon (degrees).
    pub aim_deg: f64,
    /// Angle of incidence α0 at release (degrees).
    pub incidence_deg: f64,
    /// Release height h (m).
    pub height_m: f64,
    /// Wind speed w (m/s), blowing from +X towards −X.
    pub wind_m_s: f64,
    /// Release phase β0 (degrees): the body turned about ẑ at release, counter-clockwise seen
    /// from the upper side. Only the rigid-body model (PHYSICS.md section 10) sees it: Hess's
    /// averaged loads do not depend on the phase. Default 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub release_phase_deg: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// Allowed release phase β0 (degrees).
pub const RELEASE_PHASE_DEG: Limits = Limits::closed(-180.0, 180.0);

/// The parameters of a throw, for flags, sliders and errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ThrowParam {
    /// Spin (Hz).
    Spin,
    /// Speed (m/s).
    Speed,
    /// Layover (degrees), 90° − stand-up.
    Layover,
    /// Aim (degrees).
    Aim,
    /// Wind speed (m/s).
    Wind,
    /// Launch angle to the wind (degrees).
    WindAngle,
    /// Release height (m).
    Height,
    /// Incidence (degrees).
    Incidence,
}

impl ThrowParam {
    /// All parameters, in the order a thrower thinks of them.
    pub const ALL: [ThrowParam; 8] = [
        ThrowParam::Spin,
        ThrowParam::Speed,
        ThrowParam::Layover,
        ThrowParam::Aim,
        ThrowParam::Wind,
        ThrowParam::WindAngle,
        ThrowParam::Height,
        ThrowParam::Incidence,
    ];

    /// The short name used on the command line (`--free`, `--bound`), as the flags say it.
    pub fn name(self) -> &'static str {
        match self {
            ThrowParam::Spin => "spin",
            ThrowParam::Speed => "speed",
            ThrowParam::Layover => "layover",
            ThrowParam::Aim => "aim",
            ThrowParam::Wind => "wind",
            ThrowParam::WindAngle => "wind-angle",
            ThrowParam::Height => "height",
            ThrowParam::Incidence => "incidence",
        }
    }

    /// The parameter of a command-line name: [`ThrowParam::name`], or the flag's own spelling
    /// (`spin-hz`) or the file's field (`layover_deg`).
    pub fn from_name(name: &str) -> Option<ThrowParam> {
        let name = name.trim();
        ThrowParam::ALL.into_iter().find(|p| {
            p.name() == name || p.field() == name || (*p == ThrowParam::Spin && name == "spin-hz")
        })
    }

    /// The name used in throw files.
    pub fn field(self) -> &'static str {
        match self {
            ThrowParam::Spin => "spin_hz",
            ThrowParam::Speed => "speed_m_s",
            ThrowParam::Layover => "layover_deg",
            ThrowParam::Aim => "aim_deg",
            ThrowParam::Wind => "wind_m_s",
            ThrowParam::WindAngle => "wind_angle_deg",
            ThrowParam::Height => "height_m",
            ThrowParam::Incidence => "incidence_deg",
        }
    }

    /// A label for screens.
    pub fn label(self) -> &'static str {
        match self {
            ThrowParam::Spin => "spin",
            ThrowParam::Speed => "speed",
            ThrowParam::Layover => "layover",
            ThrowParam::Aim => "aim",
            ThrowParam::Wind => "wind",
            ThrowParam::WindAngle => "angle to wind",
            ThrowParam::Height => "release height",
            ThrowParam::Incidence => "incidence",
        }
    }

    /// The unit for screens.
    pub fn unit(self) -> &'static str {
        match self {
            ThrowParam::Spin => "Hz",
            ThrowParam::Speed | ThrowParam::Wind => "m/s",
            ThrowParam::Height => "m",
            _ => "°",
        }
    }

    /// The allowed range.
    pub fn limits(self) -> Limits {
        match self {
            // Above the 1 Hz at which the gyroscopic model stops.
            ThrowParam::Spin => Limits::above(1.0, 100.0),
            // Above the 0.1 m/s at which the flight stops.
            ThrowParam::Speed => Limits::above(0.1, 60.0),
            ThrowParam::Layover => Limits::closed(0.0, 90.0),
            ThrowParam::Aim => Limits::closed(-45.0, 80.0),
            ThrowParam::Wind => Limits::closed(0.0, 20.0),
            ThrowParam::WindAngle => Limits::closed(-180.0, 180.0),
            ThrowParam::Height => Limits::above(0.0, 20.0),
            ThrowParam::Incidence => Limits::closed(-45.0, 45.0),
        }
    }

    /// The parameter's value in `throw`.
    pub fn get(self, throw: &Throw) -> f64 {
        match self {
            ThrowParam::Spin => throw.spin_hz,
            ThrowParam::Speed => throw.speed_m_s,
            ThrowParam::Layover => throw.layover_deg(),
            ThrowParam::Aim => throw.aim_deg,
            ThrowParam::Wind => throw.wind_m_s,
            ThrowParam::WindAngle => throw.wind_angle_deg,
            ThrowParam::Height => throw.height_m,
            ThrowParam::Incidence => throw.incidence_deg,
        }
    }

    /// Sets the parameter's value in `throw` (unchecked: see [`Throw::validate`]).
    pub fn set(self, throw: &mut Throw, v: f64) {
        match self {
            ThrowParam::Spin => throw.spin_hz = v,
            ThrowParam::Speed => throw.speed_m_s = v,
            ThrowParam::Layover => throw.stand_up_deg = 90.0 - v,
            ThrowParam::Aim => throw.aim_deg = v,
            ThrowParam::Wind => throw.wind_m_s = v,
            ThrowParam::WindAngle => throw.wind_angle_deg = v,
            ThrowParam::Height => throw.height_m = v,
            ThrowParam::Incidence => throw.incidence_deg = v,
        }
    }
}

/// Allowed stand-up angle (degrees): the layover range seen from the other side.
pub const STAND_UP_DEG: Limits = Limits::closed(0.0, 90.0);

impl Throw {
    /// Layover, 90° − stand-up (degrees).
    pub fn layover_deg(&self) -> f64 {
        90.0 - self.stand_up_deg
    }

    /// Checks every value against its range; the error names the field as in throw files.
    pub fn validate(&self) -> Result<(), crate::input::RangeError> {
        for p in ThrowParam::ALL {
            p.limits().check(p.field(), p.unit(), p.get(self))?;
        }
        RELEASE_PHASE_DEG.check("release_phase_deg", "°", self.release_phase_deg)?;
        Ok(())
    }

    /// The throw in one line, as throwers say it.
    pub fn describe(&self) -> String {
        format!(
            "spin {:.1} Hz, speed {:.1} m/s, layover {}° (stand-up {}°), aim {}°, {}° to the wind, wind {:.1} m/s, incidence {}°, released at {:.2} m",
            self.spin_hz,
            self.speed_m_s,
            fixed(self.layover_deg(), 0),
            fixed(self.stand_up_deg, 0),
            fixed(self.aim_deg, 0),
            fixed(self.wind_angle_deg, 0),
            self.wind_m_s,
            fixed(self.incidence_deg, 0),
            self.height_m
        ) + &if self.release_phase_deg != 0.0 {
            format!(", release phase {}°", fixed(self.release_phase_deg, 0))
        } else {
            String::new()
        }
    }

    /// The wind velocity in the field frame, W = (−w, 0, 0).
    pub fn wind_velocity(&self) -> Vector3<f64> {
        Vector3::new(-self.wind_m_s, 0.0, 0.0)
    }
}

/// A throw as written in a file (or a design's `[throw]` table): stand-up or layover, optional
/// incidence (default 0°), height (default 1.8 m) and wind (default calm).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrowSpec {
    /// Spin (Hz).
    pub spin_hz: Option<f64>,
    /// Speed (m/s).
    pub speed_m_s: Option<f64>,
    /// Launch angle to the wind (degrees to the right of straight into the wind).
    pub wind_angle_deg: Option<f64>,
    /// Stand-up angle (degrees); give this or `layover_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stand_up_deg: Option<f64>,
    /// Layover (degrees), 90° − stand-up; give this or `stand_up_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layover_deg: Option<f64>,
    /// Aim above the horizon (degrees).
    pub aim_deg: Option<f64>,
    /// Incidence at release (degrees), default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub incidence_deg: Option<f64>,
    /// Release height (m), default 1.8.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_m: Option<f64>,
    /// Wind speed (m/s), default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_m_s: Option<f64>,
    /// Release phase β0 (degrees, −180 … 180), default 0: the rigid-body model's only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub release_phase_deg: Option<f64>,
}

/// Default release height (m): a thrower's shoulder.
pub const DEFAULT_HEIGHT_M: f64 = 1.8;

impl ThrowSpec {
    /// The file form of a throw (layover written, as throwers say it).
    pub fn from_throw(t: &Throw) -> ThrowSpec {
        ThrowSpec {
            spin_hz: Some(t.spin_hz),
            speed_m_s: Some(t.speed_m_s),
            wind_angle_deg: Some(t.wind_angle_deg),
            stand_up_deg: None,
            layover_deg: Some(t.layover_deg()),
            aim_deg: Some(t.aim_deg),
            incidence_deg: Some(t.incidence_deg),
            height_m: Some(t.height_m),
            wind_m_s: Some(t.wind_m_s),
            release_phase_deg: (t.release_phase_deg != 0.0).then_some(t.release_phase_deg),
        }
    }

    /// Parses a throw file's text.
    pub fn parse(source: Source<'_>) -> Result<ThrowSpec, InputError> {
        source.parse()
    }

    /// Validates the throw, reporting fields under `path` (empty for a throw file, `throw` for a
    /// design's table).
    pub fn to_throw(&self, source: Source<'_>, path: &FieldPath) -> Result<Throw, InputError> {
        let stand_up = match (self.stand_up_deg, self.layover_deg) {
            (Some(_), Some(_)) => {
                return Err(source.invalid(
                    &path.key("layover_deg"),
                    "give `stand_up_deg` or `layover_deg`, not both",
                ));
            }
            (Some(s), None) => STAND_UP_DEG
                .check("stand_up_deg", "°", s)
                .map_err(|e| source.out_of_range(&path.key("stand_up_deg"), e))?,
            (None, Some(l)) => 90.0 - checked(source, path, ThrowParam::Layover, l)?,
            (None, None) => {
                return Err(source.invalid(
                    &path.key("layover_deg"),
                    "missing: give `layover_deg` (or `stand_up_deg`)",
                ));
            }
        };
        let need = |p: ThrowParam, v: Option<f64>| match v {
            Some(v) => checked(source, path, p, v),
            None => Err(source.invalid(&path.key(p.field()), "missing: every throw needs it")),
        };
        let or = |p: ThrowParam, v: Option<f64>, d: f64| checked(source, path, p, v.unwrap_or(d));
        Ok(Throw {
            spin_hz: need(ThrowParam::Spin, self.spin_hz)?,
            speed_m_s: need(ThrowParam::Speed, self.speed_m_s)?,
            wind_angle_deg: need(ThrowParam::WindAngle, self.wind_angle_deg)?,
            stand_up_deg: stand_up,
            aim_deg: need(ThrowParam::Aim, self.aim_deg)?,
            incidence_deg: or(ThrowParam::Incidence, self.incidence_deg, 0.0)?,
            height_m: or(ThrowParam::Height, self.height_m, DEFAULT_HEIGHT_M)?,
            wind_m_s: or(ThrowParam::Wind, self.wind_m_s, 0.0)?,
            release_phase_deg: RELEASE_PHASE_DEG
                .check(
                    "release_phase_deg",
                    "°",
                    self.release_phase_deg.unwrap_or(0.0),
                )
                .map_err(|e| source.out_of_range(&path.key("release_phase_deg"), e))?,
        })
    }
}

fn checked(source: Source<'_>, path: &FieldPath, p: ThrowParam, v: f64) -> Result<f64, InputError> {
    p.limits()
        .check(p.field(), p.unit(), v)
        .map_err(|e| source.out_of_range(&path.key(p.field()), e))
}

impl Throw {
    /// Parses and validates a throw file's text; `name` is used in error messages.
    pub fn from_toml(name: &str, text: &str) -> Result<Throw, InputError> {
        let source = Source { name, text };
        ThrowSpec::parse(source)?.to_throw(source, &FieldPath::default())
    }

    /// The throw as a TOML file's text.
    pub fn to_toml(&self) -> String {
        toml::to_string(&ThrowSpec::from_throw(self)).expect("a throw always serializes")
    }
}
