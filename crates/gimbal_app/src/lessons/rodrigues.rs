//! Lesson `rodrigues`: a rotation as an axis and an angle, the Rodrigues
//! formula term by term, and the inverse problem (axis and angle of a
//! matrix), with the route the answer took.

pub mod inverse;
pub mod scene;

pub use scene::HANDLE_RADIUS;

use super::{Lesson, Live, View, Words};
use crate::link::state::State;
use crate::widgets::{angle_slider, error, named, number_edit, number_grid, secondary};
use crate::words::{fill, tr};
use gimbal_math::rodrigues::Rodrigues;
use gimbal_math::spec::RotationSpec;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// The lesson's own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The point p that the formula turns.
    pub point: [f64; 3],
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            point: [1.2, 0.3, 0.7],
        }
    }
}

/// The lesson.
pub struct RodriguesLesson;

/// The axis and the angle shown: as written when the rotation was set as an
/// axis and an angle (so 270° stays 270°, and the axis keeps its sign), else
/// the rotation's own (angle in 0…180°).
#[must_use]
pub fn axis_and_angle(state: &State) -> (DVec3, f64) {
    if let RotationSpec::AxisAngle { axis, angle_deg } = *state.rotation.spec()
        && let Some(n) = axis.try_normalize()
    {
        return (n, angle_deg.to_radians());
    }
    let found = state.rotation.rotation().axis_angle();
    (found.axis, found.angle_rad)
}

/// The axis as the user wrote it (any length), for its edit fields.
fn written_axis(state: &State) -> DVec3 {
    match *state.rotation.spec() {
        RotationSpec::AxisAngle { axis, .. } if axis.try_normalize().is_some() => axis,
        _ => axis_and_angle(state).0,
    }
}

/// The angle in degrees as the user wrote it, so that moving the axis does
/// not send it through radians and back (60° stays 60, not 60.00000000000001).
fn written_angle_deg(state: &State) -> f64 {
    match *state.rotation.spec() {
        RotationSpec::AxisAngle { axis, angle_deg } if axis.try_normalize().is_some() => angle_deg,
        _ => axis_and_angle(state).1.to_degrees(),
    }
}

/// The formula's pieces for the axis and angle shown.
#[must_use]
pub fn formula(state: &State) -> Rodrigues {
    let (axis, angle) = axis_and_angle(state);
    // The axis is unit and the angle finite: `new` cannot fail here.
    Rodrigues::new(axis, angle).unwrap_or_else(|_| {
        Rodrigues::new(DVec3::X, 0.0).unwrap_or_else(|_| unreachable!("+x and 0 are valid"))
    })
}

/// Sets the rotation to `axis` (any length but zero) and `angle_deg`.
fn set_axis_angle(state: &mut State, axis: DVec3, angle_deg: f64) -> Result<(), String> {
    state
        .rotation
        .set(RotationSpec::AxisAngle { axis, angle_deg })
        .map_err(|e| crate::words::math::spec_error(&e))
}

impl Lesson for RodriguesLesson {
    fn words(&self) -> Words {
        let t = tr();
        Words {
            id: "rodrigues",
            title: t.rodrigues_title,
            short_title: t.rodrigues_short_title,
            intro: t.rodrigues_intro,
            try_this: t.rodrigues_try,
        }
    }

    fn link_keys(&self, state: &State) -> Vec<(&'static str, String)> {
        if state.lessons.rodrigues == Settings::default() {
            Vec::new()
        } else {
            vec![(
                "point",
                state
                    .lessons
                    .rodrigues
                    .point
                    .map(|x| x.to_string())
                    .join(","),
            )]
        }
    }

    fn link_key_names(&self) -> &'static [&'static str] {
        &["point"]
    }

    fn apply_link_key(
        &self,
        state: &mut State,
        key: &str,
        value: &str,
    ) -> Option<Result<(), String>> {
        (key == "point").then(|| {
            crate::link::values::vector_key(value).map(|p| state.lessons.rodrigues.point = p)
        })
    }

    fn panel(&self, ui: &mut egui::Ui, state: &mut State, _live: &mut Live) {
        let t = tr();
        axis_and_angle_controls(ui, state);
        ui.separator();
        ui.label(egui::RichText::new(t.rodrigues_point_heading).strong());
        let mut point = state.lessons.rodrigues.point;
        crate::widgets::vector_edit(ui, "p =", &mut point, state, "point");
        state.lessons.rodrigues.point = point;
        split_table(ui, state);
        ui.separator();
        terms(ui, state);
        ui.separator();
        inverse::show(ui, state);
    }

    fn views(&self, state: &State, _live: &Live, dark_mode: bool) -> Vec<View> {
        vec![scene::view(state, dark_mode)]
    }

    fn drag_handle(&self, state: &mut State, _view_id: &str, direction: DVec3) {
        let deg = written_angle_deg(state);
        let _ = set_axis_angle(state, direction, deg);
    }
}

/// The axis as three numbers (any length; it is normalised) and the angle.
fn axis_and_angle_controls(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.rodrigues_axis_heading).strong());
    secondary(ui, state, t.rodrigues_axis_note);
    let (axis, angle) = axis_and_angle(state);
    let mut typed = written_axis(state).to_array();
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label("n =");
        for (i, name) in ["nx", "ny", "nz"].iter().enumerate() {
            changed |=
                number_edit(ui, &mut typed[i], state, 0.01, &format!("axis {name}")).changed();
        }
    });
    let mut deg = written_angle_deg(state);
    let (unit, decimals) = (state.unit, state.decimals());
    let slid = named(angle_slider(ui, &mut deg, "ω", unit, decimals), "angle ω").changed();
    let id = ui.scope_id().with("rodrigues-axis-error");
    if changed || slid {
        let result = set_axis_angle(state, DVec3::from_array(typed), deg);
        ui.data_mut(|d| match result {
            Ok(()) => d.remove::<String>(id),
            Err(message) => {
                d.insert_temp(id, message);
            }
        });
    }
    if let Some(message) = ui.data(|d| d.get_temp::<String>(id)) {
        error(ui, &fill(t.rodrigues_axis_refused, &[&message]));
    }
    ui.label(
        egui::RichText::new(format!("ω n = {}", state.tuple(&(axis * angle).to_array())))
            .monospace(),
    )
    .on_hover_text(t.rodrigues_rotvec_hint);
}

/// p∥, p⊥, n × p and the rotated point, with their numbers.
fn split_table(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    let r = formula(state);
    let split = r.split(DVec3::from_array(state.lessons.rodrigues.point));
    secondary(ui, state, t.rodrigues_split_note);
    let vector = |v: DVec3| state.tuple(&v.to_array());
    egui::Grid::new("rodrigues-split")
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for (name, value) in [
                ("p∥ = P p", split.parallel),
                ("p⊥ = (I − P) p", split.perpendicular),
                ("n × p = Q p", split.cross),
                ("p′ = p∥ + cos ω p⊥ + sin ω (n × p)", split.rotated),
                (
                    "R p",
                    r.rotation * DVec3::from_array(state.lessons.rodrigues.point),
                ),
            ] {
                ui.label(name);
                ui.label(egui::RichText::new(vector(value)).monospace());
                ui.end_row();
            }
        });
}

/// P, Q, I − P, cos ω, sin ω and their sum R, each with its numbers.
fn terms(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    let r = formula(state);
    ui.label(egui::RichText::new(t.rodrigues_terms_heading).strong());
    secondary(ui, state, t.rodrigues_terms_note);
    let (s, c) = r.angle_rad.sin_cos();
    let rows = gimbal_math::format::rows3;
    egui::Grid::new("rodrigues-terms")
        .spacing([12.0, 6.0])
        .show(ui, |ui| {
            for (name, m) in [
                ("P = n nᵀ", r.projection),
                ("Q = [n]×", r.skew),
                ("I − P", r.perpendicular_projection),
            ] {
                ui.label(name);
                number_grid(ui, name, name, &rows(&m), state);
                ui.end_row();
            }
            ui.label(format!("cos ω{}sin ω", crate::words::numbers::separator()));
            ui.label(egui::RichText::new(state.list(&[c, s])).monospace());
            ui.end_row();
            ui.label("R = P + cos ω (I − P) + sin ω Q");
            number_grid(ui, "rodrigues-r", "R", &rows(&r.rotation), state);
            ui.end_row();
        });
}
