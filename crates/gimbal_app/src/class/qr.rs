//! The students' link as a QR code (the `qrcode` crate encodes it), drawn
//! with egui's rectangles, black on white whatever the theme, with the
//! quiet zone of four modules that scanners need.

use qrcode::{Color, EcLevel, QrCode};

/// The modules of `text`'s QR code, row by row, `true` for dark, and the
/// side's length; `None` if it is too long for a QR code.
#[must_use]
pub fn modules(text: &str) -> Option<(Vec<bool>, usize)> {
    // Level M survives a smudged projector; a room link fits version 4.
    let code = QrCode::with_error_correction_level(text, EcLevel::M).ok()?;
    let side = code.width();
    let dark = code
        .to_colors()
        .into_iter()
        .map(|c| c == Color::Dark)
        .collect();
    Some((dark, side))
}

/// Modules of white around the code.
const QUIET_ZONE: usize = 4;

/// Draws `text`'s code `size` points wide (rounded down to whole pixels
/// per module, so that no module blurs).
pub fn show(ui: &mut egui::Ui, text: &str, size: f32) -> egui::Response {
    let Some((dark, side)) = modules(text) else {
        return ui.label(text);
    };
    let pixels = ui.ctx().pixels_per_point();
    let total = side + 2 * QUIET_ZONE;
    let module_px = ((size * pixels) / total as f32).floor().max(1.0);
    let module = module_px / pixels;
    let extent = module * total as f32;
    let (rect, response) = ui.allocate_exact_size(egui::vec2(extent, extent), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, egui::Color32::WHITE);
    let origin = rect.min + egui::vec2(module, module) * QUIET_ZONE as f32;
    for (index, _) in dark.iter().enumerate().filter(|(_, d)| **d) {
        let (row, column) = (index / side, index % side);
        let min = origin + egui::vec2(column as f32, row as f32) * module;
        painter.rect_filled(
            egui::Rect::from_min_size(min, egui::vec2(module, module)),
            0.0,
            egui::Color32::BLACK,
        );
    }
    response
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_room_link_is_a_small_code() {
        let (dark, side) =
            modules("http://192.168.178.20:8080/index.html#room=K7Q2XZ").expect("a code");
        assert_eq!(dark.len(), side * side);
        // Version 4 (33 modules) at most: scannable from the back of a hall.
        assert!(side <= 33, "{side}");
        // The finder pattern's corner is dark.
        assert!(dark[0]);
    }
}
