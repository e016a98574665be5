//! The keyboard: 1–7 switch lessons, `R` resets, `P` presents, `?` shows the
//! help (the arrow keys nudge a focused number, as egui's widgets do). No
//! shortcut fires while a text field has focus, so typing a spec is safe.

use crate::words::tr;

/// What a key asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyAction {
    /// The lesson at this index of the lesson bar.
    Lesson(usize),
    /// The identity rotation and the home view.
    Reset,
    /// Presentation mode on or off.
    TogglePresent,
    /// The help on or off.
    ToggleHelp,
    /// The help off.
    CloseHelp,
}

/// The shortcuts pressed this frame (consumed), none while typing.
#[must_use]
pub fn actions(ctx: &egui::Context) -> Vec<KeyAction> {
    use egui::{Key, Modifiers};
    if ctx.text_edit_focused() {
        return Vec::new();
    }
    let digits = [
        Key::Num1,
        Key::Num2,
        Key::Num3,
        Key::Num4,
        Key::Num5,
        Key::Num6,
        Key::Num7,
        Key::Num8,
        Key::Num9,
    ];
    // One key a lesson, as many as there are (up to nine).
    let digits = &digits[..crate::lessons::LESSONS.len().min(9)];
    let mut actions = Vec::new();
    ctx.input_mut(|input| {
        for (index, &key) in digits.iter().enumerate() {
            if input.consume_key(Modifiers::NONE, key) {
                actions.push(KeyAction::Lesson(index));
            }
        }
        if input.consume_key(Modifiers::NONE, Key::R) {
            actions.push(KeyAction::Reset);
        }
        if input.consume_key(Modifiers::NONE, Key::P) {
            actions.push(KeyAction::TogglePresent);
        }
        // `?` arrives as a key on some keyboards and only as text on others.
        let question = input.consume_key(Modifiers::SHIFT, Key::Questionmark)
            || input.consume_key(Modifiers::NONE, Key::Questionmark)
            || input
                .events
                .iter()
                .any(|e| matches!(e, egui::Event::Text(t) if t == "?"));
        if question {
            actions.push(KeyAction::ToggleHelp);
        }
        if input.consume_key(Modifiers::NONE, Key::Escape) {
            actions.push(KeyAction::CloseHelp);
        }
    });
    actions
}

/// The help: every key and what it does, in a modal window.
pub fn help_window(ctx: &egui::Context, open: &mut bool) {
    if !*open {
        return;
    }
    let t = tr();
    let modal = egui::Modal::new(egui::Id::unique("help")).show(ctx, |ui| {
        ui.heading(t.help_title);
        egui::Grid::new("keys").spacing([16.0, 4.0]).show(ui, |ui| {
            for (key, what) in crate::words::key_help() {
                ui.label(egui::RichText::new(key).monospace().strong());
                ui.label(what);
                ui.end_row();
            }
        });
        ui.add_space(6.0);
        if ui.button(t.close).clicked() {
            *open = false;
        }
    });
    if modal.should_close() {
        *open = false;
    }
}
