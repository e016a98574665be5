//! Lesson `quat`: a rotation as a unit quaternion (cos ω/2, n sin ω/2), the
//! double cover (q and −q), conjugate, norm and inverse, the sandwich
//! q (0, v) q⁻¹ one product at a time, products in both orders, the
//! rotation as two reflections, and the plane's unit complex numbers.

mod complex;
pub mod reflections;

use super::{Label, Lesson, Live, View, Words, base_scene, basis_labels, color32};
use crate::link::state::State;
use crate::widgets::{error, named, rotation_spec_edit, secondary, vector_edit};
use crate::words::tr;
use gimbal_math::quaternion::{Sandwich, inverse};
use gimbal_math::spec::RotationSpec;
use gimbal_render::{Ghost, SceneArrow};
use glam::{DMat4, DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// The lesson's own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// q₂, the second rotation of the products.
    #[serde(with = "crate::link::values::spec_text")]
    pub second: RotationSpec,
    /// v, the vector the sandwich turns.
    pub vector: [f64; 3],
    /// q₁q₂ and q₂q₁ in two views.
    pub both_orders: bool,
    /// The rotation as two reflections: the mirrors and the first image.
    pub mirrors: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            second: RotationSpec::AxisAngle {
                axis: DVec3::X,
                angle_deg: 90.0,
            },
            vector: [1.0, 0.5, 0.0],
            both_orders: false,
            mirrors: false,
        }
    }
}

/// The lesson.
pub struct QuatLesson;

const VECTOR_COLOR: [f32; 4] = [0.75, 0.75, 0.75, 1.0];
const ROTATED_COLOR: [f32; 4] = [0.95, 0.80, 0.10, 1.0];

/// q₁ as written: an axis and an angle give (cos ω/2, n sin ω/2) for any ω,
/// so 360° gives −1 (the double cover), where the rotation's own quaternion
/// is the one with w ≥ 0; a quaternion keeps its sign (normalised).
#[must_use]
pub fn written_quat(state: &State) -> DQuat {
    match *state.rotation.spec() {
        RotationSpec::AxisAngle { axis, angle_deg } => {
            if let Some(n) = axis.try_normalize() {
                let (s, c) = (angle_deg.to_radians() / 2.0).sin_cos();
                return DQuat::from_xyzw(n.x * s, n.y * s, n.z * s, c);
            }
        }
        RotationSpec::Quat([w, x, y, z]) => {
            if let Some(q) = glam::DVec4::new(x, y, z, w).try_normalize() {
                return DQuat::from_vec4(q);
            }
        }
        _ => {}
    }
    state.rotation.rotation().quat()
}

/// The axis and the angle ω (degrees) of q₁ as written, where ω is in
/// 0…720° (ω = 0 and 360°, where q = ±1, keep the axis); else both from q,
/// with ω in 0…360° (a turn by −30° about n is 30° about −n).
#[must_use]
pub fn written_axis_angle(state: &State) -> (DVec3, f64) {
    let written = match *state.rotation.spec() {
        RotationSpec::AxisAngle { axis, angle_deg } if (0.0..=720.0).contains(&angle_deg) => {
            axis.try_normalize().map(|n| (n, angle_deg))
        }
        _ => None,
    };
    written.unwrap_or_else(|| {
        let q = written_quat(state);
        (
            q.xyz().try_normalize().unwrap_or(DVec3::Z),
            2.0 * q.xyz().length().atan2(q.w).to_degrees(),
        )
    })
}

/// q₂ as a unit quaternion (the identity while it names no rotation).
#[must_use]
pub fn second_quat(state: &State) -> DQuat {
    state
        .lessons
        .quat
        .second
        .rotation()
        .map_or(DQuat::IDENTITY, |(r, _)| r.quat())
}

/// `(w, x, y, z)` with the state's decimals.
fn quat_text(state: &State, q: DQuat) -> String {
    state.tuple(&[q.w, q.x, q.y, q.z])
}

impl Lesson for QuatLesson {
    fn words(&self) -> Words {
        let t = tr();
        Words {
            id: "quat",
            title: t.quat_title,
            short_title: t.quat_short_title,
            intro: t.quat_intro,
            try_this: t.quat_try,
        }
    }

    fn link_keys(&self, state: &State) -> Vec<(&'static str, String)> {
        let (s, d) = (&state.lessons.quat, Settings::default());
        let mut keys = Vec::new();
        if s.second != d.second {
            keys.push(("q2", s.second.to_string()));
        }
        if s.vector != d.vector {
            keys.push(("v", s.vector.map(|x| x.to_string()).join(",")));
        }
        if s.both_orders {
            keys.push(("orders", "1".to_owned()));
        }
        if s.mirrors {
            keys.push(("mirrors", "1".to_owned()));
        }
        keys
    }

    fn link_key_names(&self) -> &'static [&'static str] {
        &["q2", "v", "orders", "mirrors"]
    }

    fn apply_link_key(
        &self,
        state: &mut State,
        key: &str,
        value: &str,
    ) -> Option<Result<(), String>> {
        let s = &mut state.lessons.quat;
        Some(match key {
            "q2" => RotationSpec::parse_rotation(value)
                .map(|spec| s.second = spec)
                .map_err(|e| crate::words::math::spec_error(&e)),
            "v" => crate::link::values::vector_key(value).map(|v| s.vector = v),
            "orders" => crate::link::values::flag(value).map(|on| s.both_orders = on),
            "mirrors" => crate::link::values::flag(value).map(|on| s.mirrors = on),
            _ => return None,
        })
    }

    fn panel(&self, ui: &mut egui::Ui, state: &mut State, _live: &mut Live) {
        half_angle(ui, state);
        ui.separator();
        algebra(ui, state);
        ui.separator();
        sandwich(ui, state);
        ui.separator();
        products(ui, state);
        ui.separator();
        reflections::panel(ui, state);
        ui.separator();
        complex::panel(ui, state);
    }

    fn views(&self, state: &State, _live: &Live, dark_mode: bool) -> Vec<View> {
        let q1 = written_quat(state);
        if state.lessons.quat.both_orders {
            let q2 = second_quat(state);
            let t = tr();
            vec![
                product_view(state, q1 * q2, "quat-q1q2", t.quat_caption_q1q2, dark_mode),
                product_view(state, q2 * q1, "quat-q2q1", t.quat_caption_q2q1, dark_mode),
            ]
        } else {
            vec![sandwich_view(state, q1, dark_mode)]
        }
    }
}

/// The object at `q` with the sandwich's v and R v.
fn sandwich_view(state: &State, q: DQuat, dark_mode: bool) -> View {
    let m = DMat4::from_quat(q);
    let mut scene = base_scene(state, m, dark_mode);
    scene.ghosts.push(Ghost {
        world_from_object: DMat4::IDENTITY,
        tint: [1.0, 1.0, 1.0, 0.18],
    });
    let v = DVec3::from_array(state.lessons.quat.vector);
    let rotated = Sandwich::new(q, v).map_or(v, |s| s.rotated());
    let mut labels = basis_labels(&m, ["x′", "y′", "z′"]);
    if state.lessons.quat.mirrors {
        reflections::add_to_scene(&mut scene, &mut labels, state);
    }
    for (vector, color, thin, name) in [
        (v, VECTOR_COLOR, true, "v"),
        (rotated, ROTATED_COLOR, false, "q v q⁻¹"),
    ] {
        scene.arrows.push(SceneArrow {
            tail_world: DVec3::ZERO,
            vector_world: vector,
            color,
            thin,
        });
        labels.push(Label {
            position_world: vector * 1.12,
            text: name.to_owned(),
            color: color32(color),
            topmost_of: Vec::new(),
        });
    }
    View {
        id: "quat",
        caption: None,
        scene,
        labels,
        handle: None,
    }
}

/// The object at a product.
fn product_view(state: &State, q: DQuat, id: &'static str, caption: &str, dark_mode: bool) -> View {
    let m = DMat4::from_quat(q);
    View {
        id,
        // The numbers are in the panel: a caption must fit a narrow view.
        caption: Some(caption.to_owned()),
        scene: base_scene(state, m, dark_mode),
        labels: basis_labels(&m, ["x′", "y′", "z′"]),
        handle: None,
    }
}

/// The half-angle form, the 0–720° slider and the double cover.
fn half_angle(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.quat_half_angle_heading).strong());
    secondary(ui, state, t.quat_half_angle_note);
    let (axis, mut deg) = written_axis_angle(state);
    let unit = state.unit;
    let decimals = state.decimals();
    let mut shown = unit.from_deg(deg);
    let slider = ui.add(
        egui::Slider::new(&mut shown, 0.0..=unit.from_deg(720.0))
            .text("ω")
            .suffix(unit.suffix())
            .custom_formatter(move |v, _| crate::words::numbers::fixed(v, decimals))
            .custom_parser(crate::words::numbers::parse),
    );
    if named(slider, t.quat_angle_name).changed() {
        deg = unit.to_deg(shown);
        let _ = state.rotation.set(RotationSpec::AxisAngle {
            axis,
            angle_deg: deg,
        });
    }
    let q = written_quat(state);
    let half = (deg / 2.0).to_radians();
    egui::Grid::new("quat-half-angle")
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            let mono = |text: String| egui::RichText::new(text).monospace();
            ui.label("n");
            ui.label(mono(state.tuple(&axis.to_array())));
            ui.end_row();
            ui.label(format!(
                "cos ω/2{}sin ω/2",
                crate::words::numbers::separator()
            ));
            ui.label(mono(state.list(&[half.cos(), half.sin()])));
            ui.end_row();
            ui.label("q = (cos ω/2, n sin ω/2)");
            ui.label(mono(quat_text(state, q)));
            ui.end_row();
            ui.label("−q");
            ui.label(mono(quat_text(state, -q)));
            ui.end_row();
            ui.label("|q|");
            ui.label(mono(state.number(q.length())));
            ui.end_row();
        });
    ui.label(t.quat_double_cover);
    if q.w < 0.0 {
        ui.colored_label(ui.visuals().warn_fg_color, t.quat_negative);
    }
}

/// Conjugate, norm and inverse of q₁.
fn algebra(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    ui.label(egui::RichText::new(t.quat_algebra_heading).strong());
    let q = written_quat(state);
    egui::Grid::new("quat-algebra")
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            let mono = |text: String| egui::RichText::new(text).monospace();
            ui.label("q* = (w, −x, −y, −z)");
            ui.label(mono(quat_text(state, q.conjugate())));
            ui.end_row();
            ui.label("q q* = |q|²");
            ui.label(mono(quat_text(state, q * q.conjugate())));
            ui.end_row();
            ui.label("q⁻¹ = q* / |q|²");
            ui.label(mono(
                inverse(q).map_or_else(|| "—".to_owned(), |i| quat_text(state, i)),
            ));
            ui.end_row();
        });
    secondary(ui, state, t.quat_algebra_note);
}

/// q (0, v) q⁻¹, one product at a time.
fn sandwich(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.quat_sandwich_heading).strong());
    let mut v = state.lessons.quat.vector;
    vector_edit(ui, "v =", &mut v, state, "vector");
    state.lessons.quat.vector = v;
    let q = written_quat(state);
    let Some(s) = Sandwich::new(q, DVec3::from_array(v)) else {
        return;
    };
    let r = state.rotation.rotation().matrix() * DVec3::from_array(v);
    egui::Grid::new("quat-sandwich")
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            let mono = |text: String| egui::RichText::new(text).monospace();
            for (name, value) in [
                ("(0, v)", s.pure),
                ("q (0, v)", s.left_product),
                ("q (0, v) q⁻¹", s.result),
            ] {
                ui.label(name);
                ui.label(mono(quat_text(state, value)));
                ui.end_row();
            }
            ui.label("R v");
            ui.label(mono(state.tuple(&r.to_array())));
            ui.end_row();
        });
    secondary(ui, state, t.quat_sandwich_note);
}

/// q₂, and q₁q₂ against q₂q₁.
fn products(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.quat_products_heading).strong());
    let edit = ui
        .horizontal(|ui| {
            ui.label("q₂:");
            rotation_spec_edit(ui, &state.lessons.quat.second, 200.0, t.quat_second_name)
        })
        .inner;
    if let Some(second) = edit.changed_to {
        state.lessons.quat.second = second;
    }
    if let Some(problem) = &edit.problem {
        error(ui, &crate::words::math::spec_error(problem));
    }
    let (q1, q2) = (written_quat(state), second_quat(state));
    egui::Grid::new("quat-products")
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            let mono = |text: String| egui::RichText::new(text).monospace();
            for (name, value) in [
                ("q₁", q1),
                ("q₂", q2),
                ("q₁ q₂", q1 * q2),
                ("q₂ q₁", q2 * q1),
            ] {
                ui.label(name);
                ui.label(mono(quat_text(state, value)));
                ui.end_row();
            }
        });
    secondary(ui, state, t.quat_products_note);
    ui.checkbox(&mut state.lessons.quat.both_orders, t.quat_both_orders);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_turn_is_minus_one_and_home() {
        let mut state = State::default();
        state
            .rotation
            .set("axis:0,0,1,360".parse().expect("spec"))
            .expect("valid");
        let q = written_quat(&state);
        assert!((q - DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0)).length() < 1e-15);
        assert!(
            state
                .rotation
                .rotation()
                .matrix()
                .abs_diff_eq(glam::DMat3::IDENTITY, 1e-15)
        );
    }

    #[test]
    fn the_two_orders_differ_as_products_do() {
        let mut state = State::default();
        state
            .rotation
            .set("axis:0,0,1,90".parse().expect("spec"))
            .expect("valid");
        state.lessons.quat.both_orders = true;
        let views = QuatLesson.views(&state, &Live::default(), true);
        let (q1, q2) = (written_quat(&state), second_quat(&state));
        assert!(
            views[0]
                .scene
                .world_from_object
                .abs_diff_eq(DMat4::from_quat(q1 * q2), 1e-15)
        );
        assert!(
            views[1]
                .scene
                .world_from_object
                .abs_diff_eq(DMat4::from_quat(q2 * q1), 1e-15)
        );
        assert!(!(q1 * q2).abs_diff_eq(q2 * q1, 1e-6));
    }
}
