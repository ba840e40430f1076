//! The throw: what the thrower chooses at release (PHYSICS.md section 6), its file format and its
//! allowed ranges. It sits below [`crate::design`] (a design file may carry a recommended throw)
//! and [`crate::sim`] (which turns it into the initial state, [`crate::sim::initial_state`]), so
//! neither imports the other.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::input::{FieldPath, InputError, Limits, ParamMeta, Source};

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
    /// The hand that throws it ([`Hand`]): a left-handed throw is flown as the mirror image of
    /// the right-handed throw with these same numbers. Right by default.
    #[serde(default, skip_serializing_if = "Hand::is_right")]
    pub hand: Hand,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// The hand that throws, and so which way the boomerang spins.
///
/// A left-handed boomerang is the mirror image of a right-handed one; it spins clockwise seen
/// from its upper side and is thrown to the left of the wind. The model of PHYSICS.md is written
/// for the right hand (ω > 0 about ẑ, θ_w to the right of the wind), and it is not given a
/// second code path: reflect the whole throw through the vertical plane of the wind (Y → −Y).
/// A polar vector v becomes Mv with M = diag(1, −1, 1); an axial one (the spin) becomes −Mv,
/// because det M = −1. So the mirror of a right-handed design thrown with (spin f, speed Vc,
/// angle θ_w right of the wind, layover, aim, incidence, height, wind) is a boomerang with the
/// mirrored plan spinning the other way at the same f, thrown θ_w *left* of the wind with the
/// same layover (to the left), aim, incidence, height and wind: every number the thrower gives
/// stays the same, only its side changes. The mirrored flight is the right-handed one with Y
/// negated at every sample, and with the direction of travel ψ (an azimuth in the field)
/// negated; the stand-up φ, elevation, incidence, speed, spin rate (as a rate in the thrower's
/// own sense, f > 0) and the wake's ν (thrust along the upper normal) are the same numbers. The
/// release phase β0 turns the body in the sense of its spin for either hand.
///
/// A design file gives the right-handed form's numbers (its plan, elements and weights);
/// `hand = "left"` makes the design its mirror image, drawn mirrored on the plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Hand {
    /// Thrown with the right hand, to the right of the wind; counter-clockwise spin seen from
    /// above (PHYSICS.md as written).
    #[default]
    Right,
    /// Thrown with the left hand, to the left of the wind; clockwise spin seen from above.
    Left,
}

impl Hand {
    /// Both hands, right first.
    pub const ALL: [Hand; 2] = [Hand::Right, Hand::Left];

    /// The name as typed (`--hand left`, `hand = "left"`).
    pub fn name(self) -> &'static str {
        match self {
            Hand::Right => "right",
            Hand::Left => "left",
        }
    }

    /// The hand named `name` (`left` or `right`).
    pub fn from_name(name: &str) -> Option<Hand> {
        Hand::ALL.into_iter().find(|h| h.name() == name)
    }

    /// Whether it is the right hand (the default, written nowhere).
    pub fn is_right(&self) -> bool {
        *self == Hand::Right
    }

    /// The other hand: what a toggle turns it into.
    pub fn toggled(self) -> Hand {
        match self {
            Hand::Right => Hand::Left,
            Hand::Left => Hand::Right,
        }
    }

    /// The field's Y (the thrower's left) of the right-handed flight's `y`, for this hand:
    /// `y` for the right hand, `−y` for the left (exact: a sign flip).
    pub fn field_y(self, y: f64) -> f64 {
        match self {
            Hand::Right => y,
            Hand::Left => -y,
        }
    }
}

/// Allowed release phase β0 (degrees).
pub const RELEASE_PHASE_DEG: Limits = Limits::closed(-180.0, 180.0);

/// The parameters of a throw a user can name: the keys of the registry [`THROW_PARAMS`], which
/// holds everything else about each (its name as typed, label, unit, limits, steps, get and set).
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
    /// Stand-up (degrees): the layover seen from the other side, 90° − layover. An alias: it
    /// names the same quantity as [`ThrowParam::Layover`], so it is not in [`ThrowParam::ALL`].
    StandUp,
    /// Release phase β0 (degrees): only the rigid-body model sees it, so it is not among the
    /// parameters a thrower varies ([`ThrowParam::ALL`]: sliders, scatter).
    ReleasePhase,
}

/// One parameter of a throw, as every consumer sees it: flags, map axes, `solve --free` and
/// `--bound`, scatter spreads, the terminal UI's sliders and typed values, file fields and the
/// CSV/JSON columns. Adding a parameter is one entry of [`THROW_PARAMS`] (and its key).
#[derive(Debug, Clone, Copy)]
pub struct ThrowParamInfo {
    /// The key.
    pub param: ThrowParam,
    /// What every registry says of it: name as typed (the flag `--wind-angle`, the map's axes,
    /// `solve --free`/`--bound`, the scatter flag `--sigma-…`), field (`wind_angle_deg`), label,
    /// hint, unit, limits, steps.
    pub meta: ParamMeta,
    /// Older spellings still accepted, each with a note naming [`ParamMeta::name`].
    pub old_names: &'static [&'static str],
    /// The label on narrow screens (`to wind`). The release height is never just "height": the
    /// flight box's "highest" is the greatest height of the flight.
    pub short_label: &'static str,
    /// The flag's value name (`DEG`).
    pub value_name: &'static str,
    /// The part of the range a thrower uses (the UI's slider), inside [`ParamMeta::limits`].
    pub typical: (f64, f64),
    /// Whether it is one of the parameters a thrower varies ([`ThrowParam::ALL`]: the UI's
    /// sliders, one scatter draw each), not an alias (stand-up) or the rigid model's only
    /// (the release phase).
    pub varied: bool,
    /// How the throw's line in reports writes it ([`crate::present::throw_words`]).
    pub phrase: Phrase,
    /// A club thrower's scatter, one standard deviation (`scatter`'s default; 0: exact).
    pub scatter_sigma: f64,
    /// The value in a throw.
    pub get: fn(&Throw) -> f64,
    /// Sets the value in a throw (unchecked: see [`Throw::validate`]).
    pub set: fn(&mut Throw, f64),
}

/// How a throw parameter is written in the throw's line of a report: `spin 23.0 Hz, speed
/// 25.0 m/s, layover 45° (stand-up 45°), …` ([`crate::present::throw_words`]).
#[derive(Debug, Clone, Copy)]
pub struct Phrase {
    /// The words, `{}` standing for the value.
    pub text: &'static str,
    /// The value's decimals (never written `-0`: [`crate::units::fixed`]).
    pub decimals: usize,
    /// Its place in the line: the line goes in this order, not the registry's.
    pub place: u8,
    /// When it is written, and how it joins the phrase before.
    pub when: Written,
}

/// When a [`Phrase`] is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Written {
    /// Always, after `, `.
    Always,
    /// Always, after a space: part of the phrase before (the stand-up in brackets after the
    /// layover).
    Joined,
    /// Only when the value is not 0 (the release phase, which only the rigid model sees).
    UnlessZero,
}

/// The registry of throw parameters, in [`ThrowParam`] order: those a thrower varies
/// ([`ThrowParam::ALL`]), then stand-up (the layover's alias) and the release phase.
pub static THROW_PARAMS: [ThrowParamInfo; REGISTRY.len()] = REGISTRY;

/// [`THROW_PARAMS`]' entries, as a constant so that [`ThrowParam::VARIED`] and
/// [`ThrowParam::ALL`] are worked out from them when the crate is compiled.
const REGISTRY: [ThrowParamInfo; 10] = [
    ThrowParamInfo {
        param: ThrowParam::Spin,
        meta: ParamMeta {
            name: "spin",
            field: "spin_hz",
            label: "spin",
            hint: "spin at release",
            unit: "Hz",
            // Above the 1 Hz at which the gyroscopic model stops.
            limits: Limits::above(1.0, 100.0),
            step: 0.5,
            big_step: 2.0,
            decimals: 1,
            map_half_span: 5.0,
            search_step: 2.0,
        },
        old_names: &["spin-hz"],
        short_label: "spin",
        value_name: "HZ",
        typical: (2.0, 40.0),
        varied: true,
        phrase: Phrase {
            text: "spin {} Hz",
            decimals: 1,
            place: 0,
            when: Written::Always,
        },
        scatter_sigma: 1.0,
        get: |t| t.spin_hz,
        set: |t, v| t.spin_hz = v,
    },
    ThrowParamInfo {
        param: ThrowParam::Speed,
        meta: ParamMeta {
            name: "speed",
            field: "speed_m_s",
            label: "speed",
            hint: "how hard you throw",
            unit: "m/s",
            // Above the 0.1 m/s at which the flight stops.
            limits: Limits::above(0.1, 60.0),
            step: 0.5,
            big_step: 2.0,
            decimals: 1,
            map_half_span: 5.0,
            search_step: 1.5,
        },
        old_names: &[],
        short_label: "speed",
        value_name: "M_S",
        typical: (3.0, 35.0),
        varied: true,
        phrase: Phrase {
            text: "speed {} m/s",
            decimals: 1,
            place: 1,
            when: Written::Always,
        },
        scatter_sigma: 0.5,
        get: |t| t.speed_m_s,
        set: |t, v| t.speed_m_s = v,
    },
    ThrowParamInfo {
        param: ThrowParam::Layover,
        meta: ParamMeta {
            name: "layover",
            field: "layover_deg",
            label: "layover",
            hint: "tilt from vertical: 0 upright, 90 flat",
            unit: "°",
            limits: Limits::closed(0.0, 90.0),
            step: 1.0,
            big_step: 5.0,
            decimals: 0,
            map_half_span: 15.0,
            search_step: 4.0,
        },
        old_names: &[],
        short_label: "layover",
        value_name: "DEG",
        typical: (0.0, 90.0),
        varied: true,
        phrase: Phrase {
            text: "layover {}°",
            decimals: 0,
            place: 2,
            when: Written::Always,
        },
        scatter_sigma: 3.0,
        get: |t| t.layover_deg(),
        set: |t, v| t.stand_up_deg = 90.0 - v,
    },
    ThrowParamInfo {
        param: ThrowParam::Aim,
        meta: ParamMeta {
            name: "aim",
            field: "aim_deg",
            label: "aim",
            hint: "aim above the horizon",
            unit: "°",
            limits: Limits::closed(-45.0, 80.0),
            step: 1.0,
            big_step: 5.0,
            decimals: 0,
            map_half_span: 10.0,
            search_step: 3.0,
        },
        old_names: &[],
        short_label: "aim",
        value_name: "DEG",
        typical: (-15.0, 45.0),
        varied: true,
        phrase: Phrase {
            text: "aim {}°",
            decimals: 0,
            place: 4,
            when: Written::Always,
        },
        scatter_sigma: 2.0,
        get: |t| t.aim_deg,
        set: |t, v| t.aim_deg = v,
    },
    ThrowParamInfo {
        param: ThrowParam::Wind,
        meta: ParamMeta {
            name: "wind",
            field: "wind_m_s",
            label: "wind",
            hint: "wind speed, blowing in your face",
            unit: "m/s",
            limits: Limits::closed(0.0, 20.0),
            step: 0.1,
            big_step: 1.0,
            decimals: 1,
            map_half_span: 2.0,
            search_step: 0.5,
        },
        old_names: &[],
        short_label: "wind",
        value_name: "M_S",
        typical: (0.0, 10.0),
        varied: true,
        phrase: Phrase {
            text: "wind {} m/s",
            decimals: 1,
            place: 6,
            when: Written::Always,
        },
        scatter_sigma: 0.3,
        get: |t| t.wind_m_s,
        set: |t, v| t.wind_m_s = v,
    },
    ThrowParamInfo {
        param: ThrowParam::WindAngle,
        meta: ParamMeta {
            name: "wind-angle",
            field: "wind_angle_deg",
            label: "angle to wind",
            hint: "throw this far right of the wind",
            unit: "°",
            limits: Limits::closed(-180.0, 180.0),
            step: 1.0,
            big_step: 10.0,
            decimals: 0,
            map_half_span: 30.0,
            search_step: 8.0,
        },
        old_names: &["to-wind"],
        short_label: "to wind",
        value_name: "DEG",
        typical: (-180.0, 180.0),
        varied: true,
        phrase: Phrase {
            text: "{}° to the wind",
            decimals: 0,
            place: 5,
            when: Written::Always,
        },
        scatter_sigma: 5.0,
        get: |t| t.wind_angle_deg,
        set: |t, v| t.wind_angle_deg = v,
    },
    ThrowParamInfo {
        param: ThrowParam::Height,
        meta: ParamMeta {
            name: "height",
            field: "height_m",
            label: "release height",
            hint: "hand height at release",
            unit: "m",
            limits: Limits::above(0.0, 20.0),
            step: 0.05,
            big_step: 0.25,
            decimals: 2,
            map_half_span: 1.0,
            search_step: 0.3,
        },
        old_names: &[],
        short_label: "release ht",
        value_name: "M",
        typical: (0.2, 4.0),
        varied: true,
        phrase: Phrase {
            text: "released at {} m",
            decimals: 2,
            place: 8,
            when: Written::Always,
        },
        scatter_sigma: 0.0,
        get: |t| t.height_m,
        set: |t, v| t.height_m = v,
    },
    ThrowParamInfo {
        param: ThrowParam::Incidence,
        meta: ParamMeta {
            name: "incidence",
            field: "incidence_deg",
            label: "incidence",
            hint: "nose up against the flight at release",
            unit: "°",
            limits: Limits::closed(-45.0, 45.0),
            step: 0.5,
            big_step: 2.0,
            decimals: 1,
            map_half_span: 5.0,
            search_step: 2.0,
        },
        old_names: &[],
        short_label: "incidence",
        value_name: "DEG",
        typical: (-15.0, 25.0),
        varied: true,
        phrase: Phrase {
            text: "incidence {}°",
            decimals: 0,
            place: 7,
            when: Written::Always,
        },
        scatter_sigma: 0.0,
        get: |t| t.incidence_deg,
        set: |t, v| t.incidence_deg = v,
    },
    ThrowParamInfo {
        param: ThrowParam::StandUp,
        meta: ParamMeta {
            name: "stand-up",
            field: "stand_up_deg",
            label: "stand-up",
            hint: "the disc's angle from horizontal, 90 − layover",
            unit: "°",
            limits: STAND_UP_DEG,
            step: 1.0,
            big_step: 5.0,
            decimals: 0,
            map_half_span: 15.0,
            search_step: 4.0,
        },
        old_names: &[],
        short_label: "stand-up",
        value_name: "DEG",
        typical: (0.0, 90.0),
        varied: false,
        phrase: Phrase {
            text: "(stand-up {}°)",
            decimals: 0,
            place: 3,
            when: Written::Joined,
        },
        scatter_sigma: 0.0,
        get: |t| t.stand_up_deg,
        set: |t, v| t.stand_up_deg = v,
    },
    ThrowParamInfo {
        param: ThrowParam::ReleasePhase,
        meta: ParamMeta {
            name: "release-phase",
            field: "release_phase_deg",
            label: "release phase",
            hint: "the body turned about its spin axis at release; only the rigid model sees it",
            unit: "°",
            limits: RELEASE_PHASE_DEG,
            step: 5.0,
            big_step: 30.0,
            decimals: 0,
            map_half_span: 90.0,
            search_step: 30.0,
        },
        old_names: &[],
        short_label: "phase",
        value_name: "DEG",
        typical: (-180.0, 180.0),
        varied: false,
        phrase: Phrase {
            text: "release phase {}°",
            decimals: 0,
            place: 9,
            when: Written::UnlessZero,
        },
        scatter_sigma: 0.0,
        get: |t| t.release_phase_deg,
        set: |t, v| t.release_phase_deg = v,
    },
];

impl ThrowParam {
    /// How many parameters a thrower varies: the registry's entries marked
    /// [`ThrowParamInfo::varied`], the length of [`ThrowParam::ALL`] (and of a scatter's draw).
    pub const VARIED: usize = {
        let (mut i, mut n) = (0, 0);
        while i < REGISTRY.len() {
            if REGISTRY[i].varied {
                n += 1;
            }
            i += 1;
        }
        n
    };

    /// The parameters a thrower varies, in registry order (the order a thrower thinks of
    /// them): the UI's sliders, the scatter's draws (one standard normal number each, in this
    /// order).
    pub const ALL: [ThrowParam; ThrowParam::VARIED] = {
        let mut all = [ThrowParam::Spin; ThrowParam::VARIED];
        let (mut i, mut n) = (0, 0);
        while i < REGISTRY.len() {
            if REGISTRY[i].varied {
                all[n] = REGISTRY[i].param;
                n += 1;
            }
            i += 1;
        }
        all
    };

    /// Every parameter a user can name: [`ThrowParam::ALL`], stand-up and the release phase.
    pub fn every() -> impl Iterator<Item = ThrowParam> {
        THROW_PARAMS.iter().map(|i| i.param)
    }

    /// Its entry in the registry.
    pub fn info(self) -> &'static ThrowParamInfo {
        &THROW_PARAMS[self as usize]
    }

    /// The name as users type it (see [`ParamMeta::name`]).
    pub fn name(self) -> &'static str {
        self.info().meta.name
    }

    /// The parameter of a typed name: [`ParamMeta::name`], an old spelling (`spin-hz`) or
    /// the file's field (`layover_deg`).
    pub fn from_name(name: &str) -> Option<ThrowParam> {
        let name = name.trim();
        THROW_PARAMS
            .iter()
            .find(|i| i.meta.name == name || i.meta.field == name || i.old_names.contains(&name))
            .map(|i| i.param)
    }

    /// Every typed name, for error messages: `spin, speed, …, release-phase`.
    pub fn names() -> String {
        THROW_PARAMS
            .iter()
            .map(|i| i.meta.name)
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The quantity it names: stand-up is the layover seen from the other side. Two parameters
    /// with the same quantity cannot both be map axes or both be free.
    pub fn quantity(self) -> ThrowParam {
        match self {
            ThrowParam::StandUp => ThrowParam::Layover,
            p => p,
        }
    }

    /// What it is in a thrower's words for `hand`: the registry's hint, but the angle to the
    /// wind of a left-handed throw is to the left of it (the same number, mirrored).
    pub fn hint_for(self, hand: Hand) -> &'static str {
        match (self, hand) {
            (ThrowParam::WindAngle, Hand::Left) => "throw this far left of the wind",
            _ => self.info().meta.hint,
        }
    }

    /// The name used in throw files (and the CSV/JSON column).
    pub fn field(self) -> &'static str {
        self.info().meta.field
    }

    /// A label for screens.
    pub fn label(self) -> &'static str {
        self.info().meta.label
    }

    /// The unit for screens.
    pub fn unit(self) -> &'static str {
        self.info().meta.unit
    }

    /// The allowed range.
    pub fn limits(self) -> Limits {
        self.info().meta.limits
    }

    /// The parameter's value in `throw`.
    pub fn get(self, throw: &Throw) -> f64 {
        (self.info().get)(throw)
    }

    /// Sets the parameter's value in `throw` (unchecked: see [`Throw::validate`]).
    pub fn set(self, throw: &mut Throw, v: f64) {
        (self.info().set)(throw, v)
    }

    /// The change from `from` to `to` a thrower makes: the difference, with the angle to the
    /// wind taken the short way round (from 89° to −172° is +99°, not −261°).
    pub fn change(self, from: &Throw, to: &Throw) -> f64 {
        let d = self.get(to) - self.get(from);
        if self == ThrowParam::WindAngle {
            (d + 180.0).rem_euclid(360.0) - 180.0
        } else {
            d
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
        for p in ThrowParam::ALL
            .into_iter()
            .chain([ThrowParam::ReleasePhase])
        {
            p.limits().check(p.field(), p.unit(), p.get(self))?;
        }
        Ok(())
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
    /// The throwing hand, `"right"` (the default) or `"left"` ([`Hand`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hand: Option<Hand>,
}

/// The layover a file gives for the stand-up `stand_up_deg`: the shortest decimal `L` with
/// 90 − `L` = `stand_up_deg` bit for bit, if there is one.
fn filed_layover(stand_up_deg: f64) -> Option<f64> {
    let exact = 90.0 - stand_up_deg;
    (0..=15)
        .filter_map(|decimals| format!("{exact:.decimals$}").parse::<f64>().ok())
        .chain([exact])
        .find(|&l| 90.0 - l == stand_up_deg)
}

/// Default release height (m): a thrower's shoulder.
pub const DEFAULT_HEIGHT_M: f64 = 1.8;

impl ThrowSpec {
    /// The file form of a throw (layover written, as throwers say it), reading back as the same
    /// throw bit for bit: the layover in the fewest digits that give the stand-up flown (a
    /// layover of 5.4 is `5.4`, never `5.400000000000006`, the 90° − stand-up it reads as), or,
    /// for the few stand-ups no layover reads as exactly, the stand-up.
    pub fn from_throw(t: &Throw) -> ThrowSpec {
        let layover = filed_layover(t.stand_up_deg);
        ThrowSpec {
            spin_hz: Some(t.spin_hz),
            speed_m_s: Some(t.speed_m_s),
            wind_angle_deg: Some(t.wind_angle_deg),
            stand_up_deg: layover.is_none().then_some(t.stand_up_deg),
            layover_deg: layover,
            aim_deg: Some(t.aim_deg),
            incidence_deg: Some(t.incidence_deg),
            height_m: Some(t.height_m),
            wind_m_s: Some(t.wind_m_s),
            release_phase_deg: (t.release_phase_deg != 0.0).then_some(t.release_phase_deg),
            hand: (!t.hand.is_right()).then_some(t.hand),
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
            hand: self.hand.unwrap_or_default(),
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The change a thrower makes goes the short way round the wind, and only for the angle to
    /// the wind: 89° → −172° is +99°, −170° → 170° is −20°; layover and aim are plain differences.
    /// Regression (issue 27): a layover of 5.4 was written `5.400000000000006`.
    #[test]
    fn a_filed_throw_gives_the_layover_as_typed_and_reads_back_bit_for_bit() {
        let mut t = crate::design::Design::builtin("classic2d")
            .and_then(|d| d.throw)
            .expect("classic2d's sample throw");
        for layover in [5.4, 40.9, 26.058436213991783, 0.0, 45.0, 89.9, 90.0, 1e-9] {
            ThrowParam::Layover.set(&mut t, layover);
            let text = t.to_toml();
            let back = Throw::from_toml("t", &text).expect("reads back");
            assert_eq!(
                back.stand_up_deg.to_bits(),
                t.stand_up_deg.to_bits(),
                "{text}"
            );
            assert_eq!(back, t);
            assert!(text.ends_with('\n'));
        }
        ThrowParam::Layover.set(&mut t, 5.4);
        assert!(
            t.to_toml().contains("layover_deg = 5.4\n"),
            "{}",
            t.to_toml()
        );
        // A stand-up no layover reads back as exactly is written as the stand-up.
        t.stand_up_deg = 0.1;
        let text = t.to_toml();
        assert!(
            text.contains("stand_up_deg = 0.1\n") && !text.contains("layover"),
            "{text}"
        );
        assert_eq!(Throw::from_toml("t", &text).expect("reads back"), t);
    }

    #[test]
    fn the_change_in_angle_to_the_wind_goes_the_short_way_round() {
        let from = crate::design::Design::builtin("classic2d")
            .and_then(|d| d.throw)
            .expect("classic2d's sample throw");
        let mut to = from;
        ThrowParam::WindAngle.set(&mut to, -172.0);
        let mut start = from;
        ThrowParam::WindAngle.set(&mut start, 89.0);
        assert!((ThrowParam::WindAngle.change(&start, &to) - 99.0).abs() < 1e-12);
        ThrowParam::WindAngle.set(&mut start, -170.0);
        ThrowParam::WindAngle.set(&mut to, 170.0);
        assert!((ThrowParam::WindAngle.change(&start, &to) + 20.0).abs() < 1e-12);
        ThrowParam::Aim.set(&mut start, -40.0);
        ThrowParam::Aim.set(&mut to, 170.0);
        assert_eq!(ThrowParam::Aim.change(&start, &to), 210.0);
    }
}
