//! The students' link as a QR code, drawn with egui's rectangles, black on
//! white whatever the theme, with the quiet zone of four modules that
//! scanners need. The encoding is a maintained library's: the `qrcode`
//! crate natively ([`encode`]), lean-qr in the browser (loaded with the
//! class's other modules, so that the web bundle carries no QR encoder).

/// A QR code's modules.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct QrModules {
    /// Modules per side.
    pub side: usize,
    /// Row by row, `true` for dark.
    pub dark: Vec<bool>,
}

/// The modules of `text`'s QR code at error correction level M (it
/// survives a smudged projector); `None` if it is too long for one.
#[cfg(not(target_arch = "wasm32"))]
#[must_use]
pub fn encode(text: &str) -> Option<QrModules> {
    use qrcode::{Color, EcLevel, QrCode};
    let code = QrCode::with_error_correction_level(text, EcLevel::M).ok()?;
    Some(QrModules {
        side: code.width(),
        dark: code
            .to_colors()
            .into_iter()
            .map(|c| c == Color::Dark)
            .collect(),
    })
}

/// Modules of white around the code.
const QUIET_ZONE: usize = 4;

/// Draws `code` `size` points wide (rounded down to whole pixels per
/// module, so that no module blurs).
pub fn show(ui: &mut egui::Ui, code: &QrModules, size: f32) -> egui::Response {
    let pixels = ui.ctx().pixels_per_point();
    let total = code.side + 2 * QUIET_ZONE;
    let module_px = ((size * pixels) / total as f32).floor().max(1.0);
    let module = module_px / pixels;
    let extent = module * total as f32;
    let (rect, response) = ui.allocate_exact_size(egui::vec2(extent, extent), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, egui::Color32::WHITE);
    let origin = rect.min + egui::vec2(module, module) * QUIET_ZONE as f32;
    for (index, _) in code.dark.iter().enumerate().filter(|(_, d)| **d) {
        let (row, column) = (index / code.side, index % code.side);
        let min = origin + egui::vec2(column as f32, row as f32) * module;
        painter.rect_filled(
            egui::Rect::from_min_size(min, egui::vec2(module, module)),
            0.0,
            egui::Color32::BLACK,
        );
    }
    response
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn a_room_link_is_a_small_code() {
        let code = encode("http://192.168.178.20:8080/index.html#room=K7Q2XZ").expect("a code");
        assert_eq!(code.dark.len(), code.side * code.side);
        // Version 4 (33 modules) at most: scannable from the back of a hall.
        assert!(code.side <= 33, "{}", code.side);
        // The finder pattern's corner is dark.
        assert!(code.dark[0]);
    }
}
