//! The inverse problem: the axis and the angle of the current matrix, with
//! every quantity the answer is made of and the route it took.

use crate::link::state::State;
use crate::widgets::{number_grid, secondary, warning};
use crate::words::{fill, tr};
use gimbal_math::rodrigues::{AxisMethod, axis_angle_of_matrix};
use gimbal_math::spec::RotationSpec;
use glam::{DMat3, DVec3};

/// The axis of the presets: (2, −1, 2)/3, exact in every digit shown.
pub const PRESET_AXIS: DVec3 = DVec3::new(2.0, -1.0, 2.0);

/// The lecture's hard cases: the identity, a tiny angle, a quarter turn,
/// nearly a half turn, and a half turn.
pub const PRESET_ANGLES_DEG: [f64; 5] = [0.0, 1e-7, 90.0, 179.9999, 180.0];

/// The presets as buttons; a click sets the rotation about [`PRESET_AXIS`].
fn presets(ui: &mut egui::Ui, state: &mut State) {
    ui.horizontal_wrapped(|ui| {
        for deg in PRESET_ANGLES_DEG {
            let label = if deg == 1e-7 {
                "1e-7°".to_owned()
            } else {
                crate::words::numbers::localized(format!("{deg}°"))
            };
            if ui.button(label).clicked() {
                // The matrix of the rotation, as a matrix spec: the inverse
                // problem starts from numbers, as it would from a slide.
                if let Ok(rotation) =
                    gimbal_math::rotation::Rotation::from_axis_angle(PRESET_AXIS, deg.to_radians())
                {
                    let entries: [f64; 9] = rotation.matrix().transpose().to_cols_array();
                    let _ = state.rotation.set(RotationSpec::Matrix(entries));
                }
            }
        }
    });
}

/// The route's name and why it was taken.
fn route_text(method: AxisMethod) -> &'static str {
    let t = tr();
    match method {
        AxisMethod::Identity => t.rodrigues_route_identity,
        AxisMethod::SkewPart => t.rodrigues_route_skew,
        AxisMethod::SymmetricPart => t.rodrigues_route_symmetric,
    }
}

/// The whole section.
pub fn show(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.rodrigues_inverse_heading).strong());
    secondary(ui, state, t.rodrigues_inverse_note);
    presets(ui, state);
    let r = state.rotation.written_matrix();
    if let Some(problem) = state.rotation.problem() {
        warning(
            ui,
            &fill(
                t.rodrigues_not_rotation,
                &[&crate::words::math::spec_error(problem)],
            ),
        );
        return;
    }
    let found = axis_angle_of_matrix(&r);
    let skew = (r - r.transpose()) * 0.5;
    let vee = DVec3::new(skew.col(1).z, skew.col(2).x, skew.col(0).y);
    let rows = gimbal_math::format::rows3;
    egui::Grid::new("rodrigues-inverse")
        .spacing([12.0, 4.0])
        .show(ui, |ui| {
            let mono = |text: String| egui::RichText::new(text).monospace();
            ui.label("R");
            number_grid(ui, "rodrigues-inverse-r", "R", &rows(&r), state);
            ui.end_row();
            ui.label("tr R");
            ui.label(mono(state.number(found.trace)));
            ui.end_row();
            ui.label("cos ω = (tr R − 1)/2");
            ui.label(mono(state.number((found.trace - 1.0) / 2.0)));
            ui.end_row();
            ui.label("(R − Rᵀ)/2 = sin ω [n]×");
            number_grid(
                ui,
                "rodrigues-inverse-skew",
                "(R − Rᵀ)/2",
                &rows(&skew),
                state,
            );
            ui.end_row();
            ui.label("sin ω = ‖vee‖");
            ui.label(mono(state.number(vee.length())));
            ui.end_row();
            ui.label("ω = atan2(sin ω, cos ω)");
            ui.label(mono(state.angle(found.angle_rad)));
            ui.end_row();
            ui.label("n");
            ui.label(mono(state.tuple(&found.axis.to_array())));
            ui.end_row();
        });
    ui.label(egui::RichText::new(fill(t.rodrigues_route, &[route_text(found.method)])).strong());
    if found.method == AxisMethod::SymmetricPart {
        let b = (r + r.transpose()) * 0.5 - DMat3::IDENTITY * ((found.trace - 1.0) / 2.0);
        ui.label("(R + Rᵀ)/2 − cos ω I = (1 − cos ω) n nᵀ");
        number_grid(
            ui,
            "rodrigues-inverse-sym",
            "(R + Rᵀ)/2 − cos ω I",
            &rows(&b),
            state,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_preset_takes_the_expected_route() {
        let expected = [
            AxisMethod::Identity,
            AxisMethod::SkewPart,
            AxisMethod::SkewPart,
            AxisMethod::SymmetricPart,
            AxisMethod::SymmetricPart,
        ];
        for (deg, method) in PRESET_ANGLES_DEG.into_iter().zip(expected) {
            let rotation =
                gimbal_math::rotation::Rotation::from_axis_angle(PRESET_AXIS, deg.to_radians())
                    .expect("valid");
            let found = axis_angle_of_matrix(&rotation.matrix());
            assert_eq!(found.method, method, "{deg}°");
            assert!(
                (found.angle_rad.to_degrees() - deg).abs() < 1e-9,
                "{deg}°: {}",
                found.angle_rad.to_degrees()
            );
        }
    }
}
