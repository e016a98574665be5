//! Lesson `matrix`: a rotation matrix's columns are the images of e₁, e₂, e₃;
//! RᵀR = I; the elementary rotations about x, y and z.

use super::{Label, Lesson, Live, View, Words, axis_color, base_scene, basis_labels};
use crate::access::table::Table;
use crate::link::state::State;
use crate::widgets::{number_edit, number_grid, secondary, warning};
use crate::words::{fill, tr};
use egui::accesskit::Role;
use gimbal_math::euler::Axis;
use gimbal_math::matrix_check::{MAX_PROJECTED_ERROR, OrthonormalityReport, nearest_rotation};
use gimbal_math::spec::RotationSpec;
use gimbal_render::Ghost;
use glam::{DMat3, DMat4, DVec3};
use serde::{Deserialize, Serialize};

/// What the lesson keeps between frames beside its settings.
#[derive(Clone, Debug, Default)]
pub struct Transient {
    /// The matrix column under the pointer: its basis arrow is emphasised.
    pub hovered_column: Option<usize>,
}

/// The lesson's own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Apply Rᵀ after R: the object goes home, a ghost stays at R.
    pub apply_transpose: bool,
    /// The elementary rotation's axis: 0, 1, 2 for x, y, z.
    pub elementary_axis: usize,
    /// The elementary rotation's angle.
    pub elementary_deg: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            apply_transpose: false,
            elementary_axis: 2,
            elementary_deg: 30.0,
        }
    }
}

/// The lesson.
pub struct MatrixLesson;

/// How far off a diagnostic may be and still be shown as "exact".
const EXACT: f64 = 1e-9;

/// Green when exact, amber when a projection would fix it, red beyond.
fn severity_color(ui: &egui::Ui, error: f64) -> egui::Color32 {
    if error <= EXACT {
        if ui.visuals().dark_mode {
            egui::Color32::from_rgb(110, 200, 120)
        } else {
            egui::Color32::from_rgb(30, 130, 50)
        }
    } else if error <= MAX_PROJECTED_ERROR {
        ui.visuals().warn_fg_color
    } else {
        ui.visuals().error_fg_color
    }
}

impl Lesson for MatrixLesson {
    fn words(&self) -> Words {
        let t = tr();
        Words {
            id: "matrix",
            title: t.matrix_title,
            short_title: t.matrix_short_title,
            intro: t.matrix_intro,
            try_this: t.matrix_try,
        }
    }

    fn link_keys(&self, state: &State) -> Vec<(&'static str, String)> {
        let (settings, defaults) = (&state.lessons.matrix, Settings::default());
        let mut keys = Vec::new();
        if settings.apply_transpose != defaults.apply_transpose {
            keys.push(("transpose", u8::from(settings.apply_transpose).to_string()));
        }
        if (settings.elementary_axis, settings.elementary_deg)
            != (defaults.elementary_axis, defaults.elementary_deg)
        {
            let axis = Axis::ALL[settings.elementary_axis.min(2)].name();
            keys.push(("elementary", format!("{axis},{}", settings.elementary_deg)));
        }
        keys
    }

    fn link_key_names(&self) -> &'static [&'static str] {
        &["transpose", "elementary"]
    }

    fn apply_link_key(
        &self,
        state: &mut State,
        key: &str,
        value: &str,
    ) -> Option<Result<(), String>> {
        match key {
            "transpose" => Some(
                crate::link::values::flag(value)
                    .map(|on| state.lessons.matrix.apply_transpose = on),
            ),
            "elementary" => Some(elementary_key(value).map(|(axis, deg)| {
                state.lessons.matrix.elementary_axis = axis;
                state.lessons.matrix.elementary_deg = deg;
            })),
            _ => None,
        }
    }

    fn panel(&self, ui: &mut egui::Ui, state: &mut State, live: &mut Live) {
        let t = tr();
        ui.label(egui::RichText::new(t.matrix_columns_heading).strong());
        secondary(ui, state, t.matrix_columns_note);
        // Last frame's hover: its column's cells are outlined in its colour.
        let outlined = live.lessons.matrix.hovered_column.take();
        let mut m = state.rotation.written_matrix();
        let mut changed = false;
        egui::Grid::new("matrix-entries")
            .spacing([8.0, 4.0])
            .show(ui, |ui| {
                let mut table = Table::new(ui, "matrix-entries", t.rep_matrix);
                table.header_row(ui);
                for (c, name) in [t.image_e1, t.image_e2, t.image_e3].iter().enumerate() {
                    let header = table.cell(ui, Role::ColumnHeader, |ui| {
                        ui.colored_label(axis_color(c), egui::RichText::new(*name).strong())
                    });
                    if header.hovered() {
                        live.lessons.matrix.hovered_column = Some(c);
                    }
                }
                ui.end_row();
                for r in 0..3 {
                    table.numbered_row(ui, r + 1);
                    for c in 0..3 {
                        let mut value = m.col(c)[r];
                        let name = fill(
                            t.matrix_entry_hint,
                            &[&(r + 1).to_string(), &(c + 1).to_string()],
                        );
                        let response = table
                            .cell(ui, Role::Cell, |ui| {
                                number_edit(ui, &mut value, state, 0.005, &name)
                            })
                            .on_hover_text(&name);
                        if response.hovered() || response.has_focus() {
                            live.lessons.matrix.hovered_column = Some(c);
                        }
                        if outlined == Some(c) {
                            ui.painter().rect_stroke(
                                response.rect.expand(1.5),
                                3.0,
                                egui::Stroke::new(2.0, axis_color(c)),
                                egui::StrokeKind::Outside,
                            );
                        }
                        if response.changed() {
                            m.col_mut(c)[r] = value;
                            changed = true;
                        }
                    }
                    ui.end_row();
                }
            });
        if changed {
            let entries: [f64; 9] = m.transpose().to_cols_array();
            // A matrix is always kept (drawn as it is), so this cannot fail.
            let _ = state.rotation.set(RotationSpec::Matrix(entries));
        }

        ui.add_space(6.0);
        orthonormality(ui, state, &m);

        ui.add_space(6.0);
        ui.separator();
        ui.label(egui::RichText::new(t.matrix_transpose_heading).strong());
        ui.checkbox(
            &mut state.lessons.matrix.apply_transpose,
            t.matrix_apply_transpose,
        );
        if state.lessons.matrix.apply_transpose {
            let product = m.transpose() * m;
            secondary(ui, state, t.matrix_transpose_note);
            ui.label(t.matrix_product_label);
            number_grid(
                ui,
                "rt-r",
                t.matrix_product_label,
                &gimbal_math::format::rows3(&product),
                state,
            );
        }

        ui.add_space(6.0);
        ui.separator();
        elementary(ui, state);
    }

    fn views(&self, state: &State, live: &Live, dark_mode: bool) -> Vec<View> {
        let t = tr();
        let m = state.rotation.written_matrix();
        let at_r = DMat4::from_mat3(m);
        let (object, ghosts) = if state.lessons.matrix.apply_transpose {
            (
                DMat4::from_mat3(m.transpose() * m),
                vec![Ghost {
                    world_from_object: at_r,
                    tint: [1.0, 1.0, 1.0, 0.3],
                }],
            )
        } else {
            (at_r, Vec::new())
        };
        let mut scene = base_scene(state, object, dark_mode);
        scene.ghosts = ghosts;
        scene.emphasised_basis = live.lessons.matrix.hovered_column;
        let mut labels = basis_labels(&object, [t.image_e1, t.image_e2, t.image_e3]);
        if state.lessons.matrix.apply_transpose {
            labels.push(Label {
                position_world: at_r.transform_point3(DVec3::new(0.0, 0.0, 1.2)),
                text: t.matrix_ghost_label.to_owned(),
                color: egui::Color32::GRAY,
                topmost_of: Vec::new(),
            });
        }
        vec![View {
            id: "matrix",
            caption: None,
            scene,
            labels,
            handle: None,
        }]
    }
}

/// `x,30`: the elementary rotation's axis letter and angle in degrees.
fn elementary_key(value: &str) -> Result<(usize, f64), String> {
    let t = tr();
    let (axis, angle) = value
        .split_once(',')
        .ok_or_else(|| fill(t.link_elementary, &[value]))?;
    let axis = ["x", "y", "z"]
        .iter()
        .position(|a| *a == axis.trim())
        .ok_or_else(|| fill(t.link_elementary, &[value]))?;
    let deg = angle
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|d: &f64| d.is_finite())
        .ok_or_else(|| fill(t.link_elementary, &[value]))?;
    Ok((axis, deg))
}

/// Column norms, dot products, det and ‖RᵀR − I‖, each coloured by how far
/// it is from a rotation's; a warning and the projection when it is off.
fn orthonormality(ui: &mut egui::Ui, state: &mut State, m: &DMat3) {
    let t = tr();
    let report = OrthonormalityReport::of(m);
    ui.label(egui::RichText::new(t.matrix_report_heading).strong());
    let items = [
        (t.report_norm_1, report.column_norms[0], 1.0),
        (t.report_norm_2, report.column_norms[1], 1.0),
        (t.report_norm_3, report.column_norms[2], 1.0),
        (t.report_dot_12, report.column_dots[0], 0.0),
        (t.report_dot_23, report.column_dots[1], 0.0),
        (t.report_dot_31, report.column_dots[2], 0.0),
        (t.report_det, report.det, 1.0),
        (t.report_error, report.orthogonality_error, 0.0),
    ];
    egui::Grid::new("orthonormality")
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            for (name, value, ideal) in items {
                ui.label(name);
                let color = severity_color(ui, (value - ideal).abs());
                ui.colored_label(color, egui::RichText::new(state.number(value)).monospace());
                ui.end_row();
            }
        });
    if let Some(problem) = state.rotation.problem() {
        warning(
            ui,
            &fill(
                t.matrix_not_rotation,
                &[&crate::words::math::spec_error(problem)],
            ),
        );
    } else if let Some(projected) = state.rotation.warnings().first() {
        warning(ui, projected);
    }
    if !report.is_orthonormal() {
        match nearest_rotation(*m) {
            Ok(nearest) => {
                if ui
                    .button(t.matrix_nearest)
                    .on_hover_text(t.matrix_nearest_hint)
                    .clicked()
                {
                    let entries: [f64; 9] = nearest.transpose().to_cols_array();
                    let _ = state.rotation.set(RotationSpec::Matrix(entries));
                }
            }
            Err(why) => {
                ui.add_enabled(false, egui::Button::new(t.matrix_nearest))
                    .on_disabled_hover_text(crate::words::math::matrix_error(&why));
            }
        }
    }
}

/// Rx, Ry, Rz with their cos/sin entries beside the numbers.
fn elementary(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.matrix_elementary_heading).strong());
    let (unit, decimals) = (state.unit, state.decimals());
    let settings = &mut state.lessons.matrix;
    ui.horizontal(|ui| {
        for (i, name) in ["Rx", "Ry", "Rz"].iter().enumerate() {
            ui.selectable_value(&mut settings.elementary_axis, i, *name);
        }
    });
    crate::widgets::angle_slider(
        ui,
        &mut settings.elementary_deg,
        t.matrix_elementary_angle,
        unit,
        decimals,
    );
    let deg = settings.elementary_deg;
    let axis = Axis::ALL[state.lessons.matrix.elementary_axis.min(2)];
    let symbolic = elementary_symbols(axis);
    let numeric = axis.rotation(deg.to_radians());
    egui::Grid::new("elementary")
        .spacing([14.0, 2.0])
        .show(ui, |ui| {
            for (r, row) in symbolic.iter().enumerate() {
                for symbol in row {
                    ui.label(egui::RichText::new(*symbol).monospace());
                }
                ui.label("   ");
                for value in numeric.row(r).to_array() {
                    ui.label(egui::RichText::new(state.number(value)).monospace());
                }
                ui.end_row();
            }
        });
    if ui.button(t.matrix_use_elementary).clicked() {
        let unit = axis.unit();
        let _ = state.rotation.set(RotationSpec::AxisAngle {
            axis: unit,
            angle_deg: deg,
        });
    }
}

/// The lecture's Rot_x(φ), Rot_y(φ), Rot_z(φ), entry by entry.
fn elementary_symbols(axis: Axis) -> [[&'static str; 3]; 3] {
    match axis {
        Axis::X => [
            ["1", "0", "0"],
            ["0", "cos φ", "−sin φ"],
            ["0", "sin φ", "cos φ"],
        ],
        Axis::Y => [
            ["cos φ", "0", "sin φ"],
            ["0", "1", "0"],
            ["−sin φ", "0", "cos φ"],
        ],
        Axis::Z => [
            ["cos φ", "−sin φ", "0"],
            ["sin φ", "cos φ", "0"],
            ["0", "0", "1"],
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_symbols_are_the_numbers() {
        let phi = 0.7_f64;
        for axis in Axis::ALL {
            let numeric = axis.rotation(phi);
            for (r, row) in elementary_symbols(axis).iter().enumerate() {
                for (c, symbol) in row.iter().enumerate() {
                    let value = match *symbol {
                        "1" => 1.0,
                        "0" => 0.0,
                        "cos φ" => phi.cos(),
                        "sin φ" => phi.sin(),
                        "−sin φ" => -phi.sin(),
                        other => panic!("unexpected symbol {other}"),
                    };
                    assert!(
                        (value - numeric.row(r)[c]).abs() < 1e-15,
                        "{axis:?} ({r}, {c})"
                    );
                }
            }
        }
    }

    #[test]
    fn transpose_sends_the_object_home_and_leaves_a_ghost() {
        let mut state = State::default();
        state
            .rotation
            .set("axis:1,2,3,70".parse().expect("spec"))
            .expect("valid");
        state.lessons.matrix.apply_transpose = true;
        let views = MatrixLesson.views(&state, &Live::default(), true);
        let scene = &views[0].scene;
        assert!(
            scene
                .world_from_object
                .abs_diff_eq(glam::DMat4::IDENTITY, 1e-12)
        );
        assert_eq!(scene.ghosts.len(), 1);
    }
}
