//! The lessons: one file each, behind the small [`Lesson`] trait, listed in
//! [`LESSONS`] (the lesson bar and the keys 1–7 follow that order).
//!
//! Adding a lesson: a file (or folder) here with a unit struct implementing
//! [`Lesson`] and its `Settings` (and, if it keeps any, its transient
//! state), its line in the `lessons!` list below, its words in the
//! catalogs (`words/en.rs`, `words/de.rs`), and its kittest tests in
//! `tests/LESSON.rs`. Nothing in the frame changes.
//!
//! A large lesson keeps its parts in a folder of the same name:
//! `euler/scene.rs`, `affine/stack.rs` and `panel.rs`, `rodrigues/scene.rs`
//! and `inverse.rs`, `quat/reflections.rs` and `complex.rs`,
//! `interp/paths.rs`, `panel.rs` and `plots.rs`, `view/scene.rs`,
//! `panel.rs` and `depth_plot.rs`. Each lesson owns its
//! `Settings` (in the state and the link) and, if it keeps any, its
//! `Transient` state (hover, animation clocks, cached plots); the `lessons!`
//! list declares `LESSONS` and both per-lesson structs from one line per
//! lesson. A view may carry a handle that the user drags over a sphere
//! (`View::handle`, `Lesson::drag_handle`).

pub mod affine;
pub mod euler;
pub mod interp;
pub mod matrix;
pub mod quat;
pub mod rodrigues;
pub mod view;

use crate::link::state::State;
use gimbal_render::Scene;
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

/// What the app keeps between frames that is not part of the state: the
/// clock, the slider rails drawn, and each lesson's own transient state
/// (hover, animation clocks, cached plots) in [`Transients`].
#[derive(Clone, Debug, Default)]
pub struct Live {
    /// Seconds since the app started (egui's clock), set every frame.
    pub now: f64,
    /// The rails of the angle sliders drawn this frame, for the browser tests.
    pub slider_rails: Vec<egui::Rect>,
    /// Each lesson's transient state, a field per lesson that keeps any.
    pub lessons: Transients,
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
    /// The name in the lesson bar and the lesson's heading.
    pub title: &'static str,
    /// A word for the lesson bar where the titles do not fit.
    pub short_title: &'static str,
    /// Two lines that say what the lesson shows.
    pub intro: &'static str,
    /// Something to try, in Gimbal's own words.
    pub try_this: &'static str,
}

/// A lesson: its words, its panel, and what it draws.
pub trait Lesson: Sync {
    /// Its id, title, intro and something to try (the words from the catalog, `words/`).
    fn words(&self) -> Words;
    /// The id in links (`lesson=…`).
    fn id(&self) -> &'static str {
        self.words().id
    }
    /// The name in the lesson bar.
    fn title(&self) -> &'static str {
        self.words().title
    }
    /// A word for the lesson bar where the titles do not fit.
    fn short_title(&self) -> &'static str {
        self.words().short_title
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
    /// Stops the lesson's animations: the user switched lessons or reset.
    fn stop(&self, _live: &mut Live) {}
    /// The lesson's own link keys that differ from their defaults, with
    /// their values (`compare=1`), so that a link reproduces its view.
    fn link_keys(&self, _state: &State) -> Vec<(&'static str, String)> {
        Vec::new()
    }
    /// The names of the lesson's own link keys.
    fn link_key_names(&self) -> &'static [&'static str] {
        &[]
    }
    /// What the view `view_id` shows that its scene does not say, for its
    /// text alternative ([`crate::access::describe`]): the Euler angles and
    /// their lock, the interpolation's t.
    fn view_notes(&self, _state: &State, _view_id: &str) -> Vec<String> {
        Vec::new()
    }
    /// Called once a link's keys are all applied: what the lesson's keys,
    /// each good alone, do not give together, by key, with the lesson's
    /// settings put back to what it can keep (defaults, where it must).
    fn settle_link_keys(&self, _state: &mut State) -> Vec<(&'static str, String)> {
        Vec::new()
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

/// Declares the lessons in the lesson bar's order: [`LESSONS`], each
/// lesson's settings as a field of [`Settings`] (its module's `Settings`,
/// which the state keeps and a link carries), and, for a lesson that names
/// one, its transient state as a field of [`Transients`]. Adding a lesson is
/// one line here; the frame names none of them.
macro_rules! lessons {
    ($($id:ident: $lesson:expr $(, transient $transient:ty)?;)*) => {
        /// Every lesson, in the lesson bar's order, which is the lecture's:
        /// homogeneous 4 × 4 transforms first, then the rotation matrix,
        /// Euler angles, axis and angle, quaternions and interpolation, and
        /// the next lecture's viewing and perspective.
        pub static LESSONS: &[&dyn Lesson] = &[$(&$lesson,)*];

        /// Every lesson's own settings, one field each, named as its module.
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        #[serde(default)]
        pub struct Settings {
            $(
                #[doc = concat!("The `", stringify!($id), "` lesson's settings.")]
                pub $id: $id::Settings,
            )*
        }

        /// The transient state of each lesson that keeps any: what is not
        /// in a link (hover, animation clocks, cached plots).
        #[derive(Clone, Debug, Default)]
        pub struct Transients {
            $($(
                #[doc = concat!("The `", stringify!($id), "` lesson's.")]
                pub $id: $transient,
            )?)*
        }
    };
}

lessons! {
    affine: affine::AffineLesson;
    matrix: matrix::MatrixLesson, transient matrix::Transient;
    euler: euler::EulerLesson, transient euler::Transient;
    rodrigues: rodrigues::RodriguesLesson;
    quat: quat::QuatLesson;
    interp: interp::InterpLesson, transient interp::Transient;
    view: view::ViewLesson;
}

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

/// A label of `text` at a point, in a scene colour.
#[must_use]
pub fn label(position_world: DVec3, text: &str, color: [f32; 4]) -> Label {
    Label {
        position_world,
        text: text.to_owned(),
        color: color32(color),
        topmost_of: Vec::new(),
    }
}

/// The UI colour of axis `i` (x red, y green, z blue), as the 3D arrows.
#[must_use]
pub fn axis_color(i: usize) -> egui::Color32 {
    color32(gimbal_render::gizmo::AXIS_COLORS[i.min(2)])
}

/// A scene colour (RGBA 0..1) as a UI colour, opaque.
#[must_use]
pub fn color32([r, g, b, _]: [f32; 4]) -> egui::Color32 {
    egui::Color32::from_rgb((r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8)
}
