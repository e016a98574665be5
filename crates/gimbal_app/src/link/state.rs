//! The app's whole state: what a link carries and what the desktop app keeps
//! between runs. Transient things (hover, animation clocks) are not here.

use crate::link::current_rotation::CurrentRotation;
use gimbal_math::euler::EulerSequence;
use gimbal_render::OrbitCamera;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Degrees or radians, for every angle shown.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AngleUnit {
    /// Degrees (the text format's unit).
    #[default]
    Degrees,
    /// Radians.
    Radians,
}

impl AngleUnit {
    /// An angle in radians, in this unit.
    #[must_use]
    pub fn from_rad(self, rad: f64) -> f64 {
        match self {
            Self::Degrees => rad.to_degrees(),
            Self::Radians => rad,
        }
    }

    /// An angle in this unit, in radians.
    #[must_use]
    pub fn to_rad(self, value: f64) -> f64 {
        match self {
            Self::Degrees => value.to_radians(),
            Self::Radians => value,
        }
    }

    /// An angle in this unit, in degrees (exactly `value` for degrees).
    #[must_use]
    pub fn to_deg(self, value: f64) -> f64 {
        match self {
            Self::Degrees => value,
            Self::Radians => value.to_degrees(),
        }
    }

    /// An angle in degrees, in this unit (exactly `deg` for degrees).
    #[must_use]
    pub fn from_deg(self, deg: f64) -> f64 {
        match self {
            Self::Degrees => deg,
            Self::Radians => deg.to_radians(),
        }
    }

    /// `°` or ` rad`.
    #[must_use]
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Degrees => "°",
            Self::Radians => " rad",
        }
    }
}

/// Light, dark, or as the system says.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ThemeChoice {
    /// Follow the system (the browser's or the desktop's preference).
    #[default]
    System,
    /// Light.
    Light,
    /// Dark.
    Dark,
}

impl ThemeChoice {
    /// egui's preference.
    #[must_use]
    pub fn preference(self) -> egui::ThemePreference {
        match self {
            Self::System => egui::ThemePreference::System,
            Self::Light => egui::ThemePreference::Light,
            Self::Dark => egui::ThemePreference::Dark,
        }
    }
}

/// The orbit camera as a link writes it: degrees and world units, so that
/// state → link → state gives back the very same numbers.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CameraState {
    /// Around world z, from +x towards +y.
    pub azimuth_deg: f64,
    /// Above the ground plane.
    pub elevation_deg: f64,
    /// From the target to the eye.
    pub distance: f64,
    /// The point looked at.
    pub target: [f64; 3],
}

impl CameraState {
    /// The home view.
    pub const HOME: Self = Self {
        azimuth_deg: -55.0,
        elevation_deg: 22.0,
        distance: 6.6,
        target: [0.0, 0.0, 0.35],
    };

    /// The renderer's camera.
    #[must_use]
    pub fn orbit(&self) -> OrbitCamera {
        if *self == Self::HOME {
            return OrbitCamera::HOME;
        }
        OrbitCamera {
            target_world: DVec3::from_array(self.target),
            azimuth_rad: self.azimuth_deg.to_radians(),
            elevation_rad: self.elevation_deg.to_radians(),
            distance: self.distance,
            ..OrbitCamera::HOME
        }
    }

    /// The state of `camera` after the user moved it.
    #[must_use]
    pub fn of(camera: &OrbitCamera) -> Self {
        if *camera == OrbitCamera::HOME {
            return Self::HOME;
        }
        Self {
            azimuth_deg: camera.azimuth_rad.to_degrees(),
            elevation_deg: camera.elevation_rad.to_degrees(),
            distance: camera.distance,
            target: camera.target_world.to_array(),
        }
    }
}

impl Default for CameraState {
    fn default() -> Self {
        Self::HOME
    }
}

/// Decimals shown unless a link or the user says otherwise.
pub const DEFAULT_DECIMALS: u8 = 4;
/// The most decimals a number is shown with.
pub const MAX_DECIMALS: u8 = 10;

/// Everything a link reproduces, and the desktop app remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct State {
    /// The lesson's id (`matrix`, `euler`, …).
    pub lesson: String,
    /// The rotation every lesson shows.
    pub rotation: CurrentRotation,
    /// The Euler convention of the Euler lesson and the representations panel.
    #[serde(with = "sequence_name")]
    pub convention: EulerSequence,
    /// The view.
    pub camera: CameraState,
    /// Degrees or radians.
    pub unit: AngleUnit,
    /// Digits after the decimal point, 0 to [`MAX_DECIMALS`].
    pub decimals: u8,
    /// Presentation mode: large type, thick lines, secondary text hidden.
    pub present: bool,
    /// The theme.
    pub theme: ThemeChoice,
    /// The size of everything but the 3D view, 1 = normal (not in links: it
    /// belongs to the screen, not to the view being shared).
    pub ui_scale: f32,
    /// The language chosen by a link or in Settings; `None`: the browser's
    /// or the desktop's, whichever Gimbal speaks (see `AppOptions::lang`).
    pub lang: Option<crate::words::Lang>,
    /// Each lesson's own settings, kept for it (see `lessons!`).
    pub lessons: crate::lessons::Settings,
    /// The exercise open, if one is.
    pub exercise: Option<ExerciseChoice>,
    /// The class room this Gimbal follows as a student's (`room=K7Q2XZ`);
    /// not kept by the desktop, whose next start is a lesson of its own.
    #[serde(skip)]
    pub room: Option<crate::class::room::RoomCode>,
    /// The page mirrors the UI for screen readers and the keyboard from the
    /// start (`a11y=1`), rather than once a reader asks for it.
    #[serde(default)]
    pub access: bool,
    /// What the student's code gives, compared with the rotation
    /// (`obtained=SPEC`; `compare` is the Euler lesson's key already).
    #[serde(default)]
    pub obtained: Option<CurrentRotation>,
}

/// An exercise as a link names it: `exercise=ID&seed=N`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ExerciseChoice {
    /// Which exercise.
    #[serde(with = "exercise_name")]
    pub id: gimbal_math::exercise::ExerciseId,
    /// Its seed; `None` until the app draws one (a link may leave it out).
    pub seed: Option<u32>,
}

impl Default for State {
    fn default() -> Self {
        Self {
            lesson: crate::lessons::DEFAULT_LESSON.to_owned(),
            rotation: CurrentRotation::default(),
            convention: EulerSequence::parse("ZYX").expect("a valid sequence"),
            camera: CameraState::HOME,
            unit: AngleUnit::Degrees,
            decimals: DEFAULT_DECIMALS,
            present: false,
            theme: ThemeChoice::System,
            ui_scale: 1.0,
            lang: None,
            lessons: crate::lessons::Settings::default(),
            exercise: None,
            room: None,
            access: false,
            obtained: None,
        }
    }
}

impl State {
    /// Decimals as a `usize`, clamped.
    #[must_use]
    pub fn decimals(&self) -> usize {
        usize::from(self.decimals.min(MAX_DECIMALS))
    }

    /// `value` with the decimals shown.
    #[must_use]
    pub fn number(&self, value: f64) -> String {
        crate::words::numbers::fixed(value, self.decimals())
    }

    /// `values` as `(a, b, c)` with the decimals shown: a vector, a point in
    /// homogeneous coordinates, a quaternion `(w, x, y, z)`; `(a; b; c)`
    /// where the decimal mark is a comma.
    #[must_use]
    pub fn tuple(&self, values: &[f64]) -> String {
        format!("({})", self.list(values))
    }

    /// `values` as `a, b` with the decimals shown (`a; b` where the decimal
    /// mark is a comma), for a row that names them `cos ω, sin ω`.
    #[must_use]
    pub fn list(&self, values: &[f64]) -> String {
        let numbers: Vec<String> = values.iter().map(|&v| self.number(v)).collect();
        numbers.join(crate::words::numbers::separator())
    }

    /// An angle (radians) in the unit shown, with its unit.
    #[must_use]
    pub fn angle(&self, rad: f64) -> String {
        format!(
            "{}{}",
            self.number(self.unit.from_rad(rad)),
            self.unit.suffix()
        )
    }
}

/// An Euler sequence is stored by its name (`ZYX`, `zxz`).
mod sequence_name {
    use gimbal_math::euler::EulerSequence;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(sequence: &EulerSequence, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&sequence.name())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<EulerSequence, D::Error> {
        let name = String::deserialize(d)?;
        EulerSequence::parse(&name).map_err(serde::de::Error::custom)
    }
}

mod exercise_name {
    use gimbal_math::exercise::ExerciseId;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(id: &ExerciseId, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(id.name())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<ExerciseId, D::Error> {
        let name = String::deserialize(d)?;
        ExerciseId::parse(&name).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_home_matches_the_renderer_home() {
        assert_eq!(CameraState::HOME.orbit(), OrbitCamera::HOME);
        let moved = CameraState {
            distance: 7.0,
            ..CameraState::HOME
        };
        assert!((moved.orbit().azimuth_rad - OrbitCamera::HOME.azimuth_rad).abs() < 1e-15);
        assert_eq!(CameraState::of(&OrbitCamera::HOME), CameraState::HOME);
    }

    #[test]
    fn the_whole_state_survives_serialisation() {
        // What the desktop app saves between runs (eframe writes RON; JSON
        // exercises the same derives).
        let mut state = State {
            lesson: "euler".into(),
            convention: EulerSequence::parse("zxz").expect("valid"),
            unit: AngleUnit::Radians,
            decimals: 7,
            present: true,
            theme: ThemeChoice::Dark,
            ui_scale: 1.25,
            lang: Some(crate::words::Lang::De),
            camera: CameraState {
                azimuth_deg: 12.5,
                ..CameraState::HOME
            },
            ..State::default()
        };
        state
            .rotation
            .set("euler:ZYX:30,20,10".parse().expect("spec"))
            .expect("valid");
        state.lessons.matrix.apply_transpose = true;
        state.lessons.euler.compare_frames = true;
        state.lessons.affine.stack[1].enabled = false;
        state.lessons.affine.point = [0.5, -1.0, 2.0];
        let text = serde_json::to_string(&state).expect("serialises");
        let back: State = serde_json::from_str(&text).expect("deserialises");
        assert_eq!(back, state);
        // A file from an older version, with fields missing, still loads.
        let partial: State =
            serde_json::from_str(r#"{"lesson":"matrix"}"#).expect("defaults fill in");
        assert_eq!(partial, State::default());
    }

    #[test]
    fn tuples_use_the_decimals_shown() {
        let state = State::default();
        assert_eq!(state.tuple(&[1.0, -0.0, 0.5]), "(1.0000, 0.0000, 0.5000)");
        assert_eq!(state.tuple(&[]), "()");
        let german = crate::words::speaking(crate::words::Lang::De, || state.tuple(&[1.0, -0.5]));
        assert_eq!(german, "(1,0000; -0,5000)");
    }

    #[test]
    fn units_convert_both_ways() {
        assert_eq!(AngleUnit::Degrees.from_rad(std::f64::consts::PI), 180.0);
        assert_eq!(AngleUnit::Radians.to_deg(std::f64::consts::PI), 180.0);
        assert_eq!(AngleUnit::Radians.from_deg(180.0), std::f64::consts::PI);
    }
}
