//! A 4×4 matrix as a grid of aligned, monospace numbers.

use gimbal_math::DMat4;
use gimbal_math::format::matrix_rows;
use gimbal_render::gizmo::AXIS_COLORS;

/// Decimals shown: four, enough to see cos 30° = 0.8660.
const DECIMALS: usize = 4;

/// Shows `m` row by row; the first three columns are tinted with the colour
/// of the axis they are the image of.
pub fn matrix_view(ui: &mut egui::Ui, m: &DMat4) {
    let rows = matrix_rows(m, DECIMALS);
    egui::Frame::group(ui.style()).show(ui, |ui| {
        egui::Grid::new("matrix")
            .spacing([10.0, 2.0])
            .show(ui, |ui| {
                for row in rows {
                    for (column, cell) in row.into_iter().enumerate() {
                        let mut text = egui::RichText::new(cell).monospace();
                        if let Some([r, g, b, _]) = AXIS_COLORS.get(column) {
                            let tint = egui::Color32::from_rgb(
                                (r * 255.0) as u8,
                                (g * 255.0) as u8,
                                (b * 255.0) as u8,
                            );
                            text = text.color(ui.visuals().text_color().lerp_to_gamma(tint, 0.55));
                        }
                        ui.label(text);
                    }
                    ui.end_row();
                }
            });
    });
}
