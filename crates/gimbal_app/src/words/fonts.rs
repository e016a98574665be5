//! Gimbal's fonts: DejaVu Sans and DejaVu Sans Mono, cut to what a
//! mathematics lab shows (Latin with German, Greek, super- and subscripts,
//! arrows, operators; `fonts/make_fonts.sh`), about 79 KB gzipped together.
//! egui's own fonts (0.78 MB with their emoji) are not shipped: they lack
//! much of the lecture's notation (ᵀ ‖ ′ ⱼ ∈ …), and egui refuses to draw
//! a glyph no font has.

use std::sync::Arc;

const SANS: &[u8] = include_bytes!("../../fonts/DejaVuSans-gimbal.ttf");
const MONO: &[u8] = include_bytes!("../../fonts/DejaVuSansMono-gimbal.ttf");

/// The two faces: proportional, and monospace falling back to proportional.
#[must_use]
pub fn definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::empty();
    for (name, bytes) in [("dejavu-sans", SANS), ("dejavu-sans-mono", MONO)] {
        fonts.font_data.insert(
            name.to_owned(),
            Arc::new(egui::FontData::from_static(bytes)),
        );
    }
    fonts.families.insert(
        egui::FontFamily::Proportional,
        vec!["dejavu-sans".to_owned()],
    );
    fonts.families.insert(
        egui::FontFamily::Monospace,
        vec!["dejavu-sans-mono".to_owned(), "dejavu-sans".to_owned()],
    );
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
            let catalogs = crate::words::Lang::ALL.map(|lang| lang.catalog().entries());
            for (_, text) in catalogs.into_iter().flatten() {
                ui.label(text);
                ui.label(egui::RichText::new(text).monospace());
            }
        });
        output.textures_delta.clear();
    }
}
