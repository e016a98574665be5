//! The lessons: one file each, behind the small [`Lesson`] trait, listed in
//! [`LESSONS`] (the lesson bar and the keys 1–6 follow that order).
//!
//! Adding a lesson: a file here with a unit struct implementing [`Lesson`]
//! (its kittest tests in `tests/LESSON.rs`), its line in
//! [`LESSONS`], its words in `text.rs`, and, if it keeps settings, a field
//! in [`State`].

pub mod affine;
pub mod euler;
pub mod interp;
pub mod matrix;
pub mod quat;
pub mod rodrigues;

use crate::state::State;
use gimbal_render::Scene;
use glam::{DMat4, DVec3};

/// What the app keeps between frames that is not part of the state: hover,
/// animation clocks, the paste box.
#[derive(Clone, Debug, Default)]
pub struct Live {
    /// Seconds since the app started (egui's clock), set every frame.
    pub now: f64,
    /// The matrix column under the pointer: its basis arrow is emphasised.
    pub hovered_column: Option<usize>,
    /// When "play the sequence" started, while it plays.
    pub playing_since: Option<f64>,
    /// The rails of the angle sliders drawn this frame, for the browser tests.
    pub slider_rails: Vec<egui::Rect>,
    /// While the interpolation lesson plays t.
    pub interp_play: Option<interp::Play>,
    /// The interpolation lesson's plot data as last drawn, for the tests.
    pub interp_plots: Vec<interp::plots::Series>,
    /// What those plots were computed for: they are computed again only
    /// when it changes, not on every frame that plays or scrubs t.
    pub interp_plots_of: Option<interp::plots::PlotKey>,
}

/// A text drawn over the 3D view at a point of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Where, in world space.
    pub position_world: DVec3,
    /// What.
    pub text: String,
    /// In which colour.
    pub color: egui::Color32,
    /// If not empty: other places, of which the one highest on screen is
    /// used (a ring's label sits on its top, whatever the view).
    pub topmost_of: Vec<DVec3>,
}

/// One 3D viewport of a lesson.
#[derive(Clone, Debug)]
pub struct View {
    /// Stable per lesson, so the view keeps its GPU target between frames.
    pub id: &'static str,
    /// A caption over the view, when a lesson shows several.
    pub caption: Option<String>,
    /// What is drawn.
    pub scene: Scene,
    /// Texts placed at 3D points.
    pub labels: Vec<Label>,
    /// A handle the user drags over the sphere about the origin through it
    /// (the lesson hears of it in [`Lesson::drag_handle`]).
    pub handle: Option<DVec3>,
}

/// What a lesson is called and says of itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Words {
    /// The id in links (`lesson=…`).
    pub id: &'static str,
    /// The name in the lesson bar.
    pub title: &'static str,
    /// Two lines that say what the lesson shows.
    pub intro: &'static str,
    /// Something to try, in Gimbal's own words.
    pub try_this: &'static str,
}

/// A lesson: its words, its panel, and what it draws.
pub trait Lesson: Sync {
    /// Its id, title, intro and something to try (the words from `text.rs`).
    fn words(&self) -> Words;
    /// The id in links (`lesson=…`).
    fn id(&self) -> &'static str {
        self.words().id
    }
    /// The name in the lesson bar.
    fn title(&self) -> &'static str {
        self.words().title
    }
    /// Two lines that say what the lesson shows.
    fn intro(&self) -> &'static str {
        self.words().intro
    }
    /// Something to try, in Gimbal's own words.
    fn try_this(&self) -> &'static str {
        self.words().try_this
    }
    /// The lesson's controls.
    fn panel(&self, ui: &mut egui::Ui, state: &mut State, live: &mut Live);
    /// The viewports, left to right.
    fn views(&self, state: &State, live: &Live, dark_mode: bool) -> Vec<View>;
    /// True while an animation plays: the app then keeps drawing.
    fn is_animating(&self, _state: &State, _live: &Live) -> bool {
        false
    }
    /// Called every frame before drawing: ends animations that are over.
    fn advance(&self, _live: &mut Live) {}
    /// The lesson's own link keys that differ from their defaults, with
    /// their values (`compare=1`), so that a link reproduces its view.
    fn link_keys(&self, _state: &State) -> Vec<(&'static str, String)> {
        Vec::new()
    }
    /// The names of the lesson's own link keys.
    fn link_key_names(&self) -> &'static [&'static str] {
        &[]
    }
    /// The view's handle was dragged: it now points along `direction` (unit).
    fn drag_handle(&self, _state: &mut State, _view_id: &str, _direction: DVec3) {}
    /// Applies one of the lesson's own link keys; `None` if `key` is not one.
    fn apply_link_key(
        &self,
        _state: &mut State,
        _key: &str,
        _value: &str,
    ) -> Option<Result<(), String>> {
        None
    }
}

/// Every lesson, in the lesson bar's order, which is the lecture's: homogeneous 4 × 4 transforms first, then the
/// rotation matrix, Euler angles, axis and angle, quaternions and
/// interpolation.
pub static LESSONS: &[&dyn Lesson] = &[
    &affine::AffineLesson,
    &matrix::MatrixLesson,
    &euler::EulerLesson,
    &rodrigues::RodriguesLesson,
    &quat::QuatLesson,
    &interp::InterpLesson,
];

/// The lesson a first visit opens: the rotation matrix with its three
/// sliders, the quickest to touch (a link always names its lesson).
pub const DEFAULT_LESSON: &str = "matrix";

/// The lesson with `id`, or the default one.
#[must_use]
pub fn by_id(id: &str) -> &'static dyn Lesson {
    let find = |id: &str| LESSONS.iter().copied().find(|lesson| lesson.id() == id);
    find(id)
        .or_else(|| find(DEFAULT_LESSON))
        .unwrap_or(LESSONS[0])
}

/// The scene every lesson starts from: grid, world axes, the object at
/// `world_from_object` with its basis, in the theme's colours, bold when
/// presenting.
#[must_use]
pub fn base_scene(state: &State, world_from_object: DMat4, dark_mode: bool) -> Scene {
    Scene {
        world_from_object,
        style: if dark_mode {
            gimbal_render::SceneStyle::DARK
        } else {
            gimbal_render::SceneStyle::LIGHT
        },
        bold: state.present,
        ..Scene::default()
    }
}

/// Labels at the tips of the object's basis arrows: `names[i]` at column i.
#[must_use]
pub fn basis_labels(world_from_object: &DMat4, names: [&str; 3]) -> Vec<Label> {
    let origin = world_from_object.w_axis.truncate();
    (0..3)
        .map(|i| Label {
            position_world: origin + world_from_object.col(i).truncate() * 1.42,
            text: names[i].to_owned(),
            color: axis_color(i),
            topmost_of: Vec::new(),
        })
        .collect()
}

/// The UI colour of axis `i` (x red, y green, z blue), as the 3D arrows.
#[must_use]
pub fn axis_color(i: usize) -> egui::Color32 {
    color32(gimbal_render::gizmo::AXIS_COLORS[i.min(2)])
}

/// Three finite numbers `x,y,z`, for the link keys of points and directions.
///
/// # Errors
/// Anything else, named in the message.
pub fn vector_key(value: &str) -> Result<[f64; 3], String> {
    let numbers: Option<Vec<f64>> = value
        .split(',')
        .map(|p| p.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    match numbers.as_deref() {
        Some(&[x, y, z]) => Ok([x, y, z]),
        _ => Err(crate::text::fill(crate::text::tr().link_vector, &[value])),
    }
}

/// A scene colour (RGBA 0..1) as a UI colour, opaque.
#[must_use]
pub fn color32([r, g, b, _]: [f32; 4]) -> egui::Color32 {
    egui::Color32::from_rgb((r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8)
}

/// A rotation spec is stored as its text (`axis:1,0,0,90`).
pub(crate) mod spec_text {
    use gimbal_math::spec::RotationSpec;
    use serde::{Deserialize, Deserializer, Serializer};

    /// The spec's text.
    pub fn serialize<S: Serializer>(spec: &RotationSpec, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&spec.to_string())
    }

    /// A spec from its text.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<RotationSpec, D::Error> {
        let text = String::deserialize(d)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}
