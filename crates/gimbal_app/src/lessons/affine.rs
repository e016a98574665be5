//! Lesson `affine`: homogeneous 4×4 matrices, a stack of elementary
//! transforms applied right to left, and why their order matters.

pub mod panel;
pub mod stack;

use super::{Label, Lesson, Live, View, Words, base_scene, basis_labels};
use crate::link::state::State;
use crate::words::{fill, tr};
use gimbal_render::{Ghost, SceneArrow, ScenePoint};
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};
use stack::{Entry, carry, off_list, parse_off, parse_stack, product_up_to, stack_text, steps};

/// The lesson's own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The factors in written order: the rightmost is applied first.
    pub stack: Vec<Entry>,
    /// Show the object after this many steps (`None`: all of them).
    pub shown_steps: Option<usize>,
    /// A point, carried with w = 1.
    pub point: [f64; 3],
    /// A direction, carried with w = 0.
    pub direction: [f64; 3],
    /// The same factors in reversed order, in a second view.
    pub compare: bool,
    /// Apply M⁻¹ after M: the object goes home.
    pub apply_inverse: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            stack: parse_stack(DEFAULT_STACK).unwrap_or_default(),
            shown_steps: None,
            point: [1.0, 0.0, 0.0],
            direction: [0.0, 1.0, 0.0],
            compare: false,
            apply_inverse: false,
        }
    }
}

/// The lecture's first example: a turn, then a translation (T · R).
pub const DEFAULT_STACK: &str = "translate:1.5,0,0 * rotz:90";

/// The lesson.
pub struct AffineLesson;

/// Colours of the point and the direction, apart from the axes' red,
/// green and blue.
const POINT_COLOR: [f32; 4] = [0.95, 0.55, 0.10, 1.0];
const DIRECTION_COLOR: [f32; 4] = [0.70, 0.35, 0.90, 1.0];
/// Where a ghost's number sits, in the object's own frame: beside the top
/// of the F, off its axis, so that turns about z move it too.
const GHOST_LABEL_LOCAL: DVec3 = DVec3::new(0.55, 0.0, 1.1);

impl Lesson for AffineLesson {
    fn words(&self) -> Words {
        let t = tr();
        Words {
            id: "affine",
            title: t.affine_title,
            short_title: t.affine_short_title,
            intro: t.affine_intro,
            try_this: t.affine_try,
        }
    }

    fn link_keys(&self, state: &State) -> Vec<(&'static str, String)> {
        let (s, d) = (&state.lessons.affine, Settings::default());
        let mut keys = Vec::new();
        if s.stack != d.stack {
            keys.push(("stack", stack_text(&s.stack)));
        }
        if let Some(off) = off_list(&s.stack) {
            keys.push(("off", off));
        }
        if let Some(k) = s.shown_steps {
            keys.push(("step", k.to_string()));
        }
        if s.point != d.point {
            keys.push(("p", vector_text(s.point)));
        }
        if s.direction != d.direction {
            keys.push(("d", vector_text(s.direction)));
        }
        if s.compare {
            keys.push(("reversed", "1".to_owned()));
        }
        if s.apply_inverse {
            keys.push(("inverse", "1".to_owned()));
        }
        keys
    }

    fn link_key_names(&self) -> &'static [&'static str] {
        &["stack", "off", "step", "p", "d", "reversed", "inverse"]
    }

    fn apply_link_key(
        &self,
        state: &mut State,
        key: &str,
        value: &str,
    ) -> Option<Result<(), String>> {
        let s = &mut state.lessons.affine;
        let t = tr();
        Some(match key {
            "stack" => parse_stack(value)
                .map(|stack| s.stack = stack)
                .map_err(|e| e.to_string()),
            // `off` names positions in the stack: links are applied in
            // the grammar's order, so `stack` comes first.
            "off" => parse_off(value, s.stack.len())
                .map(|off| {
                    for i in off {
                        s.stack[i].enabled = false;
                    }
                })
                .map_err(|bad| fill(t.affine_link_off, &[&bad, &s.stack.len().to_string()])),
            "step" => value
                .parse::<usize>()
                .ok()
                .filter(|k| *k <= s.stack.len())
                .map(|k| s.shown_steps = Some(k))
                .ok_or_else(|| fill(t.affine_link_step, &[value, &s.stack.len().to_string()])),
            "p" => crate::link::values::vector_key(value).map(|v| s.point = v),
            "d" => crate::link::values::vector_key(value).map(|v| s.direction = v),
            "reversed" => crate::link::values::flag(value).map(|on| s.compare = on),
            "inverse" => crate::link::values::flag(value).map(|on| s.apply_inverse = on),
            _ => return None,
        })
    }

    fn panel(&self, ui: &mut egui::Ui, state: &mut State, _live: &mut Live) {
        panel::show(ui, state);
    }

    fn views(&self, state: &State, _live: &Live, dark_mode: bool) -> Vec<View> {
        let s = &state.lessons.affine;
        if s.compare {
            let reversed: Vec<Entry> = s.stack.iter().rev().copied().collect();
            let caption = |stack: &[Entry]| Some(format!("M = {}", panel::product_text(stack)));
            vec![
                stack_view(state, &s.stack, "affine", caption(&s.stack), dark_mode),
                stack_view(
                    state,
                    &reversed,
                    "affine-reversed",
                    caption(&reversed),
                    dark_mode,
                ),
            ]
        } else {
            vec![stack_view(state, &s.stack, "affine", None, dark_mode)]
        }
    }
}

/// One view of `stack`: the object after the steps shown, numbered ghosts
/// after each earlier step, the point's path and the direction.
fn stack_view(
    state: &State,
    stack: &[Entry],
    id: &'static str,
    caption: Option<String>,
    dark_mode: bool,
) -> View {
    let s = &state.lessons.affine;
    let all = steps(stack);
    let shown = s.shown_steps.unwrap_or(all.len()).min(all.len());
    let m = product_up_to(stack, Some(shown));
    let inverse = s
        .apply_inverse
        .then(|| gimbal_math::affine::try_inverse(&m).ok())
        .flatten();
    let object = inverse.map_or(m, |inv| inv * m);
    let mut scene = base_scene(state, object, dark_mode);
    let mut labels = basis_labels(&object, ["x′", "y′", "z′"]);
    // Ghosts: home (step 0) and after each step before the last one shown.
    let mut products = vec![DMat4::IDENTITY];
    products.extend(all.iter().take(shown).map(|step| step.world_from_object));
    let ghost_count = if inverse.is_some() {
        products.len()
    } else {
        products.len() - 1
    };
    for (k, at) in products.iter().enumerate().take(ghost_count) {
        scene.ghosts.push(Ghost {
            world_from_object: *at,
            tint: [1.0, 1.0, 1.0, 0.22],
        });
        labels.push(Label {
            position_world: at.transform_point3(GHOST_LABEL_LOCAL),
            text: k.to_string(),
            color: egui::Color32::GRAY,
            topmost_of: Vec::new(),
        });
    }
    // The point after each step (w = 1), joined step to step, and the
    // direction (w = 0) drawn from where the point ends.
    let p = DVec3::from_array(s.point);
    let d = DVec3::from_array(s.direction);
    let path: Vec<DVec3> = products
        .iter()
        .map(|m| carry(m, p, 1.0).truncate())
        .collect();
    for pair in path.windows(2) {
        scene.arrows.push(SceneArrow {
            tail_world: pair[0],
            vector_world: pair[1] - pair[0],
            color: [POINT_COLOR[0], POINT_COLOR[1], POINT_COLOR[2], 0.8],
            thin: true,
        });
    }
    let end = *path.last().unwrap_or(&p);
    let end = inverse.map_or(end, |inv| inv.transform_point3(end));
    scene.points.push(ScenePoint {
        position_world: end,
        color: POINT_COLOR,
        radius: 0.07,
    });
    let direction = carry(&object, d, 0.0).truncate();
    scene.arrows.push(SceneArrow {
        tail_world: end,
        vector_world: direction,
        color: DIRECTION_COLOR,
        thin: false,
    });
    let t = tr();
    labels.push(Label {
        position_world: end + DVec3::new(0.0, 0.0, 0.22),
        text: t.affine_point_label.to_owned(),
        color: crate::lessons::color32(POINT_COLOR),
        topmost_of: Vec::new(),
    });
    labels.push(Label {
        position_world: end + direction,
        text: t.affine_direction_label.to_owned(),
        color: crate::lessons::color32(DIRECTION_COLOR),
        topmost_of: Vec::new(),
    });
    View {
        id,
        caption,
        scene,
        labels,
        handle: None,
    }
}

/// `1,0,0`.
fn vector_text(v: [f64; 3]) -> String {
    v.map(|x| x.to_string()).join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_view_shows_numbered_ghosts_and_the_point_path() {
        let state = State::default();
        let views = AffineLesson.views(&state, &Live::default(), true);
        assert_eq!(views.len(), 1);
        let scene = &views[0].scene;
        // Home and after rotz: two ghosts; the object after both steps.
        assert_eq!(scene.ghosts.len(), 2);
        let expected = gimbal_math::affine::translation(DVec3::new(1.5, 0.0, 0.0))
            * gimbal_math::affine::rotation_z(90f64.to_radians());
        assert!(scene.world_from_object.abs_diff_eq(expected, 1e-15));
        // The point (1, 0, 0) goes to (0, 1, 0), then to (1.5, 1, 0).
        let end = scene.points[0].position_world;
        assert!((end - DVec3::new(1.5, 1.0, 0.0)).length() < 1e-12);
        // The direction (0, 1, 0) turns to (−1, 0, 0) and is not moved.
        let direction = scene.arrows.last().expect("direction").vector_world;
        assert!((direction - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn the_inverse_brings_the_object_home() {
        let mut state = State::default();
        state.lessons.affine.apply_inverse = true;
        let views = AffineLesson.views(&state, &Live::default(), true);
        assert!(
            views[0]
                .scene
                .world_from_object
                .abs_diff_eq(DMat4::IDENTITY, 1e-12)
        );
    }

    #[test]
    fn compare_reverses_the_order() {
        let mut state = State::default();
        state.lessons.affine.compare = true;
        let views = AffineLesson.views(&state, &Live::default(), true);
        assert_eq!(views.len(), 2);
        let rt = gimbal_math::affine::rotation_z(90f64.to_radians())
            * gimbal_math::affine::translation(DVec3::new(1.5, 0.0, 0.0));
        assert!(views[1].scene.world_from_object.abs_diff_eq(rt, 1e-15));
        assert_ne!(
            views[0].scene.world_from_object,
            views[1].scene.world_from_object
        );
    }

    #[test]
    fn vectors_in_links_are_three_finite_numbers() {
        use crate::link::values::vector_key;
        assert_eq!(vector_key("1,2.5,-3"), Ok([1.0, 2.5, -3.0]));
        for bad in ["1,2", "1,2,3,4", "1,x,3", "NaN,0,0", "inf,0,0", ""] {
            assert!(vector_key(bad).is_err(), "{bad}");
        }
    }
}
