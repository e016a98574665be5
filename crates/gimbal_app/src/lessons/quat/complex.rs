//! Where the lecture starts: in the plane, multiplying by a unit complex
//! number z = cos ω + i sin ω turns every w by ω and keeps its length. A
//! small drawing with the numbers, for ω of the slider above.

use super::written_axis_angle;
use crate::link::state::State;
use crate::widgets::secondary;
use crate::words::tr;

/// The number the drawing turns: w = 1 + 0.5 i.
const W: (f64, f64) = (1.0, 0.5);

/// `a + b i`, or `a − b i`, in the state's decimals.
fn complex_text(state: &State, (a, b): (f64, f64)) -> String {
    let sign = if b < 0.0 { '−' } else { '+' };
    format!("{} {sign} {} i", state.number(a), state.number(b.abs()))
}

/// z w for z = (cos ω, sin ω).
#[must_use]
pub fn turned(omega_rad: f64) -> ((f64, f64), (f64, f64)) {
    let (s, c) = omega_rad.sin_cos();
    let (a, b) = W;
    ((c, s), (c * a - s * b, s * a + c * b))
}

/// The heading, the numbers and the drawing.
pub fn panel(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    ui.label(egui::RichText::new(t.quat_complex_heading).strong());
    let (_, deg) = written_axis_angle(state);
    let (z, zw) = turned(deg.to_radians());
    ui.horizontal(|ui| {
        egui::Grid::new("quat-complex")
            .spacing([12.0, 2.0])
            .show(ui, |ui| {
                let mono = |text: String| egui::RichText::new(text).monospace();
                for (name, value) in [("z = cos ω + i sin ω", z), ("w", W), ("z w", zw)] {
                    ui.label(name);
                    ui.label(mono(complex_text(state, value)));
                    ui.end_row();
                }
                ui.label(format!("|w|{}|z w|", crate::words::numbers::separator()));
                let length = |(a, b): (f64, f64)| a.hypot(b);
                ui.label(mono(state.list(&[length(W), length(zw)])));
                ui.end_row();
            });
        drawing(ui, z, zw);
    });
    secondary(ui, state, t.quat_complex_note);
}

/// The complex plane: unit circle, w, z w, and z on the circle.
fn drawing(ui: &mut egui::Ui, z: (f64, f64), zw: (f64, f64)) {
    let size = egui::vec2(120.0, 120.0);
    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    let center = rect.center();
    let scale = rect.width() / 2.0 / 1.35;
    let at = |(a, b): (f64, f64)| center + egui::vec2(a as f32, -(b as f32)) * scale;
    let faint = egui::Stroke::new(1.0, visuals.weak_text_color());
    painter.line_segment([rect.left_center(), rect.right_center()], faint);
    painter.line_segment([rect.center_top(), rect.center_bottom()], faint);
    painter.circle_stroke(center, scale, faint);
    let font = egui::FontId::proportional(11.0);
    painter.text(
        rect.right_center(),
        egui::Align2::RIGHT_BOTTOM,
        "Re",
        font.clone(),
        visuals.weak_text_color(),
    );
    painter.text(
        rect.center_top(),
        egui::Align2::LEFT_TOP,
        " Im",
        font,
        visuals.weak_text_color(),
    );
    let grey = egui::Color32::from_gray(150);
    let gold = egui::Color32::from_rgb(242, 204, 26);
    painter.arrow(center, at(W) - center, egui::Stroke::new(2.0, grey));
    painter.arrow(center, at(zw) - center, egui::Stroke::new(2.5, gold));
    painter.circle_filled(at(z), 3.5, visuals.strong_text_color());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiplying_by_a_unit_complex_number_turns_and_keeps_length() {
        let (z, zw) = turned(90_f64.to_radians());
        assert!((z.0).abs() < 1e-15 && (z.1 - 1.0).abs() < 1e-15);
        // i (1 + 0.5 i) = −0.5 + i
        assert!((zw.0 + 0.5).abs() < 1e-15 && (zw.1 - 1.0).abs() < 1e-15);
        let (_, zw) = turned(1.234);
        assert!((zw.0.hypot(zw.1) - W.0.hypot(W.1)).abs() < 1e-15);
    }
}
