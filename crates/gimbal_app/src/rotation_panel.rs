//! Three sliders, one per axis, and the matrix they make.

use crate::matrix_view::matrix_view;
use gimbal_math::DMat4;
use gimbal_math::affine::rotation_zyx;

/// Angles about the world's x, y and z axes, in degrees, applied in that
/// order: `M = Rz(γ) · Ry(β) · Rx(α)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxisAngles {
    /// α, about x, applied first.
    pub x_deg: f64,
    /// β, about y, applied second.
    pub y_deg: f64,
    /// γ, about z, applied last.
    pub z_deg: f64,
}

impl AxisAngles {
    /// `Rz(γ) · Ry(β) · Rx(α)`.
    #[must_use]
    pub fn world_from_object(&self) -> DMat4 {
        rotation_zyx(
            self.x_deg.to_radians(),
            self.y_deg.to_radians(),
            self.z_deg.to_radians(),
        )
    }
}

/// Slider steps: the value is always a whole number of tenths, so the one
/// decimal shown is the value the matrix is computed from.
const STEP_DEG: f64 = 0.1;

/// The panel; returns the sliders' rails (x, y, z), for the browser tests.
pub fn rotation_panel(ui: &mut egui::Ui, angles: &mut AxisAngles) -> [egui::Rect; 3] {
    ui.label(egui::RichText::new("Rotation about the axes").strong());
    ui.label("Applied in order: first about x, then y, then z, each about the fixed world axis.");
    ui.label(egui::RichText::new("M = Rz(γ) · Ry(β) · Rx(α)").monospace());
    ui.add_space(4.0);
    ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 220.0);
    let mut rects = [egui::Rect::NOTHING; 3];
    let sliders = [
        ("α about x", &mut angles.x_deg),
        ("β about y", &mut angles.y_deg),
        ("γ about z", &mut angles.z_deg),
    ];
    for (rect, (label, value)) in rects.iter_mut().zip(sliders) {
        let response = ui.add(
            egui::Slider::new(value, -180.0..=180.0)
                .step_by(STEP_DEG)
                .fixed_decimals(1)
                .suffix("°")
                .text(label),
        );
        // The rail is the widget's first `slider_width` points.
        let rail_size = egui::vec2(ui.spacing().slider_width, response.rect.height());
        *rect = egui::Rect::from_min_size(response.rect.min, rail_size);
    }
    if ui.button("Reset angles").clicked() {
        *angles = AxisAngles::default();
    }
    ui.add_space(6.0);
    ui.label(egui::RichText::new("World from object, 4 × 4").strong());
    matrix_view(ui, &angles.world_from_object());
    ui.weak("Columns 1–3 are where x, y and z go: the object's basis arrows.");
    rects
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_is_x_then_y_then_z() {
        let angles = AxisAngles {
            x_deg: 90.0,
            y_deg: 0.0,
            z_deg: 90.0,
        };
        // Rx(90°) takes y to z; Rz(90°) then keeps z.
        let p = angles
            .world_from_object()
            .transform_point3(gimbal_math::DVec3::Y);
        assert!((p - gimbal_math::DVec3::Z).length() < 1e-15);
    }
}
