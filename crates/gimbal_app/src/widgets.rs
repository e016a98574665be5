//! Small widgets every panel uses: numbers in the chosen decimals, angles in
//! the chosen unit, read-only matrices, and the copy menu.

use crate::link::state::{AngleUnit, State};
use crate::words::tr;
use gimbal_math::code::{CodeFrame, Library};
use gimbal_math::export::{Representation, latex, spec};
use gimbal_math::rotation::Rotation;

/// An editable number shown with the state's decimals (never `-0.000`);
/// arrow keys nudge it by `speed` when it has keyboard focus. `name` is its
/// label for screen readers (and the UI tests).
pub fn number_edit(
    ui: &mut egui::Ui,
    value: &mut f64,
    state: &State,
    speed: f64,
    name: &str,
) -> egui::Response {
    let decimals = state.decimals();
    let response = ui.add(
        egui::DragValue::new(value)
            .speed(speed)
            .custom_formatter(move |v, _| crate::words::numbers::fixed(v, decimals))
            .custom_parser(crate::words::numbers::parse),
    );
    named(response, name)
}

/// The room a button labelled `text` takes in a row of `ui`, spacing
/// included: what a field beside it leaves free, in any language.
#[must_use]
pub fn button_width(ui: &egui::Ui, text: &str) -> f32 {
    let galley = ui.painter().layout_no_wrap(
        text.to_owned(),
        egui::TextStyle::Button.resolve(ui.style()),
        egui::Color32::WHITE,
    );
    galley.size().x + 2.0 * ui.spacing().button_padding.x + 2.0 * ui.spacing().item_spacing.x
}

/// Gives `response`'s widget the accessible label `name`.
pub fn named(response: egui::Response, name: &str) -> egui::Response {
    response
        .ctx
        .accesskit_node_builder(response.id, |node| node.set_label(name));
    response
}

/// Three editable numbers after `symbol` (`v =`), named `{name} x`,
/// `{name} y` and `{name} z` for screen readers.
pub fn vector_edit(
    ui: &mut egui::Ui,
    symbol: &str,
    value: &mut [f64; 3],
    state: &State,
    name: &str,
) {
    ui.horizontal(|ui| {
        ui.label(symbol);
        for (x, axis) in value.iter_mut().zip(["x", "y", "z"]) {
            number_edit(ui, x, state, 0.01, &format!("{name} {axis}"));
        }
    });
}

/// An editable angle: `rad` is in radians, shown and typed in the state's unit.
pub fn angle_edit(ui: &mut egui::Ui, rad: &mut f64, state: &State, name: &str) -> egui::Response {
    let unit = state.unit;
    let mut shown = unit.from_rad(*rad);
    let speed = unit.from_deg(0.5);
    let response = number_edit(ui, &mut shown, state, speed, name);
    if response.changed() {
        *rad = unit.to_rad(shown);
    }
    response
}

/// A slider for an angle in degrees, shown in `unit` with `decimals`, from −180° to 180°.
pub fn angle_slider(
    ui: &mut egui::Ui,
    deg: &mut f64,
    label: &str,
    unit: AngleUnit,
    decimals: usize,
) -> egui::Response {
    let mut shown = unit.from_deg(*deg);
    let limit = unit.from_deg(180.0);
    let response = ui.add(
        egui::Slider::new(&mut shown, -limit..=limit)
            .text(label)
            .suffix(unit.suffix())
            .custom_formatter(move |v, _| crate::words::numbers::fixed(v, decimals))
            .custom_parser(crate::words::numbers::parse)
            .clamping(egui::SliderClamping::Never),
    );
    if response.changed() {
        *deg = unit.to_deg(shown);
    }
    response
}

/// Rows of read-only numbers, right-aligned in a monospace grid, read by a
/// screen reader as the table `name` with numbered rows and columns.
pub fn number_grid<const C: usize>(
    ui: &mut egui::Ui,
    id: &str,
    name: &str,
    rows: &[[f64; C]],
    state: &State,
) {
    use egui::accesskit::Role;
    egui::Grid::new(id).spacing([10.0, 2.0]).show(ui, |ui| {
        let mut table = crate::access::table::Table::new(ui, id, name);
        table.numbered_columns(ui, C);
        for (r, row) in rows.iter().enumerate() {
            table.numbered_row(ui, r + 1);
            for value in row {
                table.cell(ui, Role::Cell, |ui| {
                    ui.label(egui::RichText::new(state.number(*value)).monospace())
                });
            }
            ui.end_row();
        }
    });
}

/// What [`rotation_spec_edit`] read.
pub struct SpecEdit {
    /// A new rotation, once the text was changed to one.
    pub changed_to: Option<gimbal_math::spec::RotationSpec>,
    /// Why the text, as it stands, names no rotation.
    pub problem: Option<gimbal_math::spec::SpecError>,
}

/// A rotation spec as editable text, `width` points wide. What is typed is
/// kept while the field has focus or names no rotation, so a half-typed
/// spec is neither lost nor applied; `spec` is shown otherwise.
pub fn rotation_spec_edit(
    ui: &mut egui::Ui,
    spec: &gimbal_math::spec::RotationSpec,
    width: f32,
    name: &str,
) -> SpecEdit {
    let id = ui.scope_id().with(("spec-edit", name));
    let mut text = ui
        .data(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| spec.to_string());
    let response = named(
        ui.add(
            egui::TextEdit::singleline(&mut text)
                .desired_width(width)
                .font(egui::TextStyle::Monospace),
        ),
        name,
    );
    let parsed = gimbal_math::spec::RotationSpec::parse_rotation(&text);
    let keep = response.has_focus() || parsed.is_err();
    let edit = match parsed {
        Ok(new) => SpecEdit {
            changed_to: (response.changed() && new != *spec).then_some(new),
            problem: None,
        },
        Err(problem) => SpecEdit {
            changed_to: None,
            problem: Some(problem),
        },
    };
    if keep {
        ui.data_mut(|d| d.insert_temp(id, text));
    } else {
        ui.data_mut(|d| d.remove::<String>(id));
    }
    edit
}

/// A "Copy" menu for one representation: text spec, LaTeX, and code for
/// each library [`gimbal_math::code`] writes, in Gimbal's frame or y-up.
/// The spec as typed is used where it is this representation, so that its
/// angles are copied as typed.
pub fn copy_menu(
    ui: &mut egui::Ui,
    rotation: &Rotation,
    representation: Representation,
    state: &State,
) {
    let t = tr();
    ui.menu_button(t.copy, |ui| {
        let choices = [
            (t.copy_spec, spec(rotation, representation).to_string()),
            (
                t.copy_latex,
                latex(rotation, representation, state.decimals()),
            ),
        ];
        for (label, text) in choices {
            copy_button(ui, label, text);
        }
        // The y-up box keeps the submenu open; a library's button closes it.
        let keep_open = egui::containers::menu::MenuConfig::new()
            .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
        let code_menu = egui::containers::menu::SubMenuButton::new(t.copy_code).config(keep_open);
        code_menu.ui(ui, |ui| {
            let y_up_id = egui::Id::unique("copy-code-y-up");
            let mut y_up = ui.data(|d| d.get_temp::<bool>(y_up_id)).unwrap_or(false);
            if ui.checkbox(&mut y_up, t.copy_y_up).changed() {
                ui.data_mut(|d| d.insert_temp(y_up_id, y_up));
            }
            ui.separator();
            let typed = *state.rotation.spec();
            for library in Library::ALL {
                let frame = if y_up && !library.frame_is_fixed() {
                    CodeFrame::YUp
                } else {
                    CodeFrame::ZUp
                };
                // The comments in the reader's language.
                let words = crate::words::printing::fact;
                let text = if typed.representation() == representation {
                    gimbal_math::code::typed_snippet_in(library, &typed, frame, words)
                        .unwrap_or_default()
                } else {
                    gimbal_math::code::snippet_in(library, rotation, representation, frame, words)
                        .unwrap_or_default()
                };
                copy_button(ui, library.title(), text);
            }
        });
    });
}

/// A menu button that copies `text` (shown as its tooltip) and closes the menu.
fn copy_button(ui: &mut egui::Ui, label: &str, text: String) {
    if ui.button(label).on_hover_text(&text).clicked() {
        ui.ctx().copy_text(text);
        ui.close();
    }
}

/// A coloured note: warnings in the theme's warning colour, errors in red.
pub fn warning(ui: &mut egui::Ui, text: &str) {
    ui.colored_label(ui.visuals().warn_fg_color, format!("⚠ {text}"));
}

/// An error in the theme's error colour.
pub fn error(ui: &mut egui::Ui, text: &str) {
    ui.colored_label(ui.visuals().error_fg_color, text);
}

/// Text that presentation mode hides (explanations, not the numbers).
pub fn secondary(ui: &mut egui::Ui, state: &State, text: &str) {
    if !state.present {
        ui.weak(text);
    }
}

/// A tick's number, with as many decimals as its step needs (egui_plot's
/// rule), in the language's decimal mark.
pub fn plot_tick(mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let decimals = (-mark.step_size.log10().round()).max(0.0) as usize;
    crate::words::numbers::fixed(mark.value, decimals)
}
