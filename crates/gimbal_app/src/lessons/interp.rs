//! Lesson `interp`: two key orientations and the ways to go between them:
//! matrix lerp (leaves the rotations: the object shrinks and shears), Euler
//! lerp (a detour), quaternion lerp (off the unit sphere), nlerp (uneven
//! speed) and slerp (constant speed on the shortest arc), as small
//! multiples or overlaid, with ghosts, trails and plots against t.

pub mod panel;
pub mod paths;
pub mod plots;

use super::{Label, Lesson, Live, View, Words, base_scene, color32};
use crate::link::state::State;
use crate::words::tr;
use gimbal_math::interpolate::Method;
use gimbal_math::spec::RotationSpec;
use gimbal_render::{Ghost, ScenePoint};
use glam::{DMat4, DQuat, DVec3};
use paths::{body_point, endpoints, method_color};
use serde::{Deserialize, Serialize};

/// The most methods shown at once (one viewport each).
pub const MAX_METHODS: usize = 8;
/// The most ghosts along each path.
pub const MAX_GHOSTS: usize = 10_000;
/// Seconds for t to run from 0 to 1 while playing.
pub const SECONDS_PER_SWEEP: f64 = 4.0;

/// What the lesson keeps between frames beside its settings.
#[derive(Clone, Debug, Default)]
pub struct Transient {
    /// While t plays.
    pub play: Option<Play>,
    /// The plot data as last drawn, for the tests.
    pub plots: Vec<plots::Series>,
    /// What those plots were computed for: they are computed again only
    /// when it changes, not on every frame that plays or scrubs t.
    pub plots_of: Option<plots::PlotKey>,
}

/// The lesson's own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The key at t = 0.
    #[serde(with = "crate::link::values::spec_text")]
    pub from: RotationSpec,
    /// The key at t = 1.
    #[serde(with = "crate::link::values::spec_text")]
    pub to: RotationSpec,
    /// Where between them, 0..1.
    pub t: f64,
    /// The methods compared, in order, none twice.
    #[serde(with = "method_list")]
    pub methods: Vec<Method>,
    /// Ghosts along each path: 0 (none) or 2 to [`MAX_GHOSTS`].
    pub ghosts: usize,
    /// All methods in one viewport instead of one each.
    pub overlay: bool,
    /// The handle turns the key at t = 0 (else the one at t = 1).
    pub drag_from: bool,
}

impl Default for Settings {
    fn default() -> Self {
        let parse = |text: &str| text.parse::<RotationSpec>().expect("a valid spec");
        Self {
            from: parse("euler:ZYX:0,0,0"),
            to: parse("euler:ZYX:150,60,120"),
            t: 0.5,
            methods: ["mlerp", "euler:ZYX", "slerp"]
                .map(|m| Method::parse(m).expect("a method"))
                .to_vec(),
            ghosts: 8,
            overlay: false,
            drag_from: false,
        }
    }
}

impl Settings {
    /// The 180° preset: from the identity to a half turn about z, where the
    /// linear methods break (half-way the matrix lerp is flat: det 0).
    #[must_use]
    pub fn half_turn() -> Self {
        let parse = |text: &str| text.parse::<RotationSpec>().expect("a valid spec");
        Self {
            from: parse("axis:0,0,1,0"),
            to: parse("axis:0,0,1,180"),
            ..Self::default()
        }
    }
}

/// Playing: t runs from `from_t` at `since` (egui's clock), to 1 and back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Play {
    /// When it started, seconds.
    pub since: f64,
    /// t then.
    pub from_t: f64,
}

/// The t shown: the state's, or while playing where the sweep is now (the
/// state's t is written when it pauses, so a link never changes mid-play).
/// Always in 0..1 (a saved state edited by hand may hold anything).
#[must_use]
pub fn shown_t(state: &State, live: &Live) -> f64 {
    let t = match live.lessons.interp.play {
        Some(play) => {
            let u = (play.from_t + (live.now - play.since) / SECONDS_PER_SWEEP).rem_euclid(2.0);
            if u <= 1.0 { u } else { 2.0 - u }
        }
        None => state.lessons.interp.t,
    };
    if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.5
    }
}

/// The lesson.
pub struct InterpLesson;

const VIEW_IDS: [&str; MAX_METHODS] = [
    "interp-0", "interp-1", "interp-2", "interp-3", "interp-4", "interp-5", "interp-6", "interp-7",
];
const FROM_COLOR: [f32; 4] = [0.55, 0.55, 0.58, 1.0];

/// The key at t = 1: the theme's strongest contrast, as its label must read.
fn to_color(dark: bool) -> [f32; 4] {
    if dark {
        [0.96, 0.96, 0.96, 1.0]
    } else {
        [0.12, 0.12, 0.14, 1.0]
    }
}

impl Lesson for InterpLesson {
    fn view_notes(&self, state: &State, _view_id: &str) -> Vec<String> {
        let t = crate::access::describe::spoken(state, state.lessons.interp.t);
        vec![crate::words::fill(tr().view_interp, &[&t])]
    }

    fn words(&self) -> Words {
        let t = tr();
        Words {
            id: "interp",
            title: t.interp_title,
            short_title: t.interp_short_title,
            intro: t.interp_intro,
            try_this: t.interp_try,
        }
    }

    fn is_animating(&self, _state: &State, live: &Live) -> bool {
        live.lessons.interp.play.is_some()
    }

    fn link_keys(&self, state: &State) -> Vec<(&'static str, String)> {
        let (s, d) = (&state.lessons.interp, Settings::default());
        let mut keys = Vec::new();
        if s.from != d.from {
            keys.push(("from", s.from.to_string()));
        }
        if s.to != d.to {
            keys.push(("to", s.to.to_string()));
        }
        if s.t != d.t {
            keys.push(("t", s.t.to_string()));
        }
        if s.methods != d.methods {
            keys.push(("method", method_list::text(&s.methods)));
        }
        if s.ghosts != d.ghosts {
            keys.push(("ghosts", s.ghosts.to_string()));
        }
        if s.overlay {
            keys.push(("overlay", "1".to_owned()));
        }
        keys
    }

    fn link_key_names(&self) -> &'static [&'static str] {
        &["from", "to", "t", "method", "ghosts", "overlay"]
    }

    fn apply_link_key(
        &self,
        state: &mut State,
        key: &str,
        value: &str,
    ) -> Option<Result<(), String>> {
        let s = &mut state.lessons.interp;
        Some(match key {
            "from" | "to" => RotationSpec::parse_rotation(value)
                .map(|spec| {
                    *if key == "from" {
                        &mut s.from
                    } else {
                        &mut s.to
                    } = spec
                })
                .map_err(|e| crate::words::math::spec_error(&e)),
            "t" => parameter(value).map(|t| s.t = t),
            "method" => method_list::parse(value).map(|m| s.methods = m),
            "ghosts" => ghost_count(value).map(|n| s.ghosts = n),
            "overlay" => crate::link::values::flag(value).map(|on| s.overlay = on),
            _ => return None,
        })
    }

    fn drag_handle(&self, state: &mut State, _view_id: &str, direction: DVec3) {
        let s = &mut state.lessons.interp;
        let key = if s.drag_from { &mut s.from } else { &mut s.to };
        let rotation = paths::endpoint(key).rotation;
        let turn = DQuat::from_rotation_arc(rotation.matrix() * body_point(), direction);
        if let Ok(turned) = gimbal_math::rotation::Rotation::from_quat(turn * rotation.quat()) {
            *key = panel::spec_like(key, &turned);
        }
    }

    fn panel(&self, ui: &mut egui::Ui, state: &mut State, live: &mut Live) {
        panel::show(ui, state, live);
    }

    fn views(&self, state: &State, live: &Live, dark_mode: bool) -> Vec<View> {
        let s = &state.lessons.interp;
        let t = shown_t(state, live);
        if s.overlay {
            vec![overlay_view(state, t, dark_mode)]
        } else {
            s.methods
                .iter()
                .zip(VIEW_IDS)
                .map(|(&method, id)| method_view(state, method, id, t, dark_mode))
                .collect()
        }
    }
}

/// One method's viewport: its object at t, its ghosts and trail, the keys.
fn method_view(state: &State, method: Method, id: &'static str, t: f64, dark: bool) -> View {
    let s = &state.lessons.interp;
    let keys = endpoints(s);
    let m = paths::world_from_object(method, &keys, t);
    let mut scene = base_scene(state, m, dark);
    let [r, g, b, _] = method_color(method);
    scene.ghosts = paths::ghosts(method, &keys, s.ghosts, [r, g, b]);
    scene
        .trails
        .push(paths::trail(method, &keys, method_color(method)));
    add_points(&mut scene, &[(method, m)], state, dark);
    View {
        id,
        // The name only: a caption must fit a small view; the panel explains it.
        caption: Some(method.to_string()),
        scene,
        labels: key_labels(state, dark),
        handle: Some(handle_position(state)),
    }
}

/// Every method in one viewport: the first one's object solid, the others'
/// translucent in their colours.
fn overlay_view(state: &State, t: f64, dark: bool) -> View {
    let s = &state.lessons.interp;
    let keys = endpoints(s);
    let at_t: Vec<(Method, DMat4)> = s
        .methods
        .iter()
        .map(|&method| (method, paths::world_from_object(method, &keys, t)))
        .collect();
    let solid = at_t.first().map_or(DMat4::IDENTITY, |(_, m)| *m);
    let mut scene = base_scene(state, solid, dark);
    scene.show_object_basis = at_t.len() < 2;
    for &(method, m) in &at_t {
        let [r, g, b, _] = method_color(method);
        scene
            .ghosts
            .extend(paths::ghosts(method, &keys, s.ghosts, [r, g, b]));
        scene
            .trails
            .push(paths::trail(method, &keys, method_color(method)));
        if m != solid {
            scene.moving_ghosts.push(Ghost {
                world_from_object: m,
                tint: [r, g, b, 0.55],
            });
        }
    }
    add_points(&mut scene, &at_t, state, dark);
    View {
        id: "interp-overlay",
        caption: None,
        scene,
        labels: key_labels(state, dark),
        handle: Some(handle_position(state)),
    }
}

/// The body point where each key puts it, and where each method has it at t.
fn add_points(
    scene: &mut gimbal_render::Scene,
    at_t: &[(Method, DMat4)],
    state: &State,
    dark: bool,
) {
    let keys = endpoints(&state.lessons.interp);
    for (rotation, color) in [
        (&keys.0.rotation, FROM_COLOR),
        (&keys.1.rotation, to_color(dark)),
    ] {
        scene.points.push(ScenePoint {
            position_world: rotation.matrix() * body_point(),
            color,
            radius: 0.06,
        });
    }
    for &(method, m) in at_t {
        scene.points.push(ScenePoint {
            position_world: m.transform_vector3(body_point()),
            color: method_color(method),
            radius: 0.045,
        });
    }
}

/// Where the handle sits: the body point of the key it turns.
fn handle_position(state: &State) -> DVec3 {
    let s = &state.lessons.interp;
    let key = if s.drag_from { &s.from } else { &s.to };
    paths::endpoint(key).rotation.matrix() * body_point()
}

/// "from" and "to" beside the keys' body points.
fn key_labels(state: &State, dark: bool) -> Vec<Label> {
    let keys = endpoints(&state.lessons.interp);
    let t = tr();
    [
        (&keys.0.rotation, t.interp_from, FROM_COLOR),
        (&keys.1.rotation, t.interp_to, to_color(dark)),
    ]
    .into_iter()
    .map(|(rotation, text, color)| Label {
        position_world: rotation.matrix() * body_point() * 1.18,
        text: text.to_owned(),
        color: color32(color),
        topmost_of: Vec::new(),
    })
    .collect()
}

/// A link's `t`: a number from 0 to 1.
fn parameter(value: &str) -> Result<f64, String> {
    value
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|t| (0.0..=1.0).contains(t))
        .ok_or_else(|| crate::words::fill(tr().interp_bad_t, &[value]))
}

/// A link's `ghosts`: 0, or a whole number from 2 to [`MAX_GHOSTS`].
fn ghost_count(value: &str) -> Result<usize, String> {
    value
        .trim()
        .parse::<usize>()
        .ok()
        .filter(|&n| n == 0 || (2..=MAX_GHOSTS).contains(&n))
        .ok_or_else(|| crate::words::fill(tr().interp_bad_ghosts, &[value]))
}

/// The methods as the link writes them: names joined by `,`.
pub mod method_list {
    use super::MAX_METHODS;
    use crate::words::{fill, tr};
    use gimbal_math::interpolate::Method;
    use serde::{Deserialize, Deserializer, Serializer};

    /// `mlerp,euler:ZYX,slerp`.
    #[must_use]
    pub fn text(methods: &[Method]) -> String {
        methods
            .iter()
            .map(Method::to_string)
            .collect::<Vec<_>>()
            .join(",")
    }

    /// One or more method names joined by `,`; a repeated one counts once.
    ///
    /// # Errors
    /// None at all, an unknown name, or more than [`MAX_METHODS`].
    pub fn parse(value: &str) -> Result<Vec<Method>, String> {
        let mut methods = Vec::new();
        for name in value.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            let method = Method::parse(name)?;
            if !methods.contains(&method) {
                methods.push(method);
            }
        }
        if methods.is_empty() {
            return Err(fill(tr().interp_no_method, &[value]));
        }
        if methods.len() > MAX_METHODS {
            return Err(fill(
                tr().interp_too_many_methods,
                &[&MAX_METHODS.to_string()],
            ));
        }
        Ok(methods)
    }

    /// Serde: as [`text`].
    pub fn serialize<S: Serializer>(methods: &[Method], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&text(methods))
    }

    /// Serde: as [`parse`].
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Method>, D::Error> {
        parse(&String::deserialize(d)?).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn play_sweeps_to_one_and_back() {
        let state = State::default();
        let live = |now| Live {
            now,
            lessons: crate::lessons::Transients {
                interp: Transient {
                    play: Some(Play {
                        since: 10.0,
                        from_t: 0.5,
                    }),
                    ..Transient::default()
                },
                ..Default::default()
            },
            ..Live::default()
        };
        let at = |now| shown_t(&state, &live(now));
        assert!((at(10.0) - 0.5).abs() < 1e-15);
        assert!((at(10.0 + SECONDS_PER_SWEEP / 2.0) - 1.0).abs() < 1e-15);
        assert!((at(10.0 + SECONDS_PER_SWEEP) - 0.5).abs() < 1e-15);
        assert!((at(10.0 + SECONDS_PER_SWEEP * 1.5) - 0.0).abs() < 1e-15);
    }

    #[test]
    fn one_view_per_method_or_one_overlay() {
        let mut state = State::default();
        let views = InterpLesson.views(&state, &Live::default(), true);
        assert_eq!(views.len(), state.lessons.interp.methods.len());
        state.lessons.interp.overlay = true;
        let overlay = InterpLesson.views(&state, &Live::default(), true);
        assert_eq!(overlay.len(), 1);
        let ghosts = state.lessons.interp.ghosts * state.lessons.interp.methods.len();
        assert_eq!(overlay[0].scene.ghosts.len(), ghosts);
        assert_eq!(
            overlay[0].scene.moving_ghosts.len(),
            state.lessons.interp.methods.len() - 1
        );
    }

    #[test]
    fn dragging_the_handle_turns_the_key_to_it() {
        let mut state = State::default();
        let target = DVec3::new(0.0, 0.6, 0.8);
        InterpLesson.drag_handle(&mut state, "interp-0", target);
        let moved = paths::endpoint(&state.lessons.interp.to).rotation.matrix() * body_point();
        assert!((moved - target).length() < 1e-3, "{moved}");
        assert!(
            matches!(state.lessons.interp.to, RotationSpec::Euler { .. }),
            "kept as Euler angles"
        );
    }
}
