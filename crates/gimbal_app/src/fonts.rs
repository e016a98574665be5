//! Fonts: egui's defaults (Ubuntu Light, Hack) lack many of the lecture's
//! symbols (subscripts, primes, ᵀ, ‖, arrows, ∈, ⚠), and egui refuses to draw
//! a glyph it has no font for. Two small subsets of DejaVu Sans and DejaVu
//! Sans Mono (`fonts/make_symbol_fonts.sh`, about 56 KB gzipped together)
//! are added behind them as fallbacks.

use std::sync::Arc;

const SANS_SYMBOLS: &[u8] = include_bytes!("../fonts/DejaVuSans-symbols.ttf");
const MONO_SYMBOLS: &[u8] = include_bytes!("../fonts/DejaVuSansMono-symbols.ttf");

/// egui's default fonts, each family with its symbol fallback.
#[must_use]
pub fn definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::default();
    for (name, bytes, family) in [
        (
            "dejavu-sans-symbols",
            SANS_SYMBOLS,
            egui::FontFamily::Proportional,
        ),
        (
            "dejavu-mono-symbols",
            MONO_SYMBOLS,
            egui::FontFamily::Monospace,
        ),
    ] {
        fonts.font_data.insert(
            name.to_owned(),
            Arc::new(egui::FontData::from_static(bytes)),
        );
        fonts
            .families
            .entry(family)
            .or_default()
            .push(name.to_owned());
    }
    // The monospace numbers sit next to proportional symbols in formulas.
    fonts
        .families
        .entry(egui::FontFamily::Monospace)
        .or_default()
        .push("dejavu-sans-symbols".to_owned());
    fonts
}

/// Installs [`definitions`] on `ctx`.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_catalog_string_can_be_drawn() {
        let ctx = egui::Context::default();
        super::install(&ctx);
        let mut output = ctx.run_ui(Default::default(), |ui| {
            for (_, text) in crate::text::EN.entries() {
                ui.label(text);
                ui.label(egui::RichText::new(text).monospace());
            }
        });
        output.textures_delta.clear();
    }
}
