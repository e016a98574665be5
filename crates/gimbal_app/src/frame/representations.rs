//! The representations panel: the current rotation at once as matrix,
//! quaternion, axis–angle, rotation vector and Euler angles. Each one is
//! editable; an edit becomes the new spec, and everything else follows.

use crate::access::table::Table;
use crate::link::state::State;
use crate::widgets::{angle_edit, copy_menu, error, number_edit, number_grid, secondary, warning};
use crate::words::{fill, tr};
use egui::accesskit::Role;
use gimbal_math::code::read::{From, ReadError, ReadNote, read};
use gimbal_math::code::{CodeFrame, Library};
use gimbal_math::euler::EulerSequence;
use gimbal_math::export::Representation;
use gimbal_math::spec::{RotationSpec, SpecError};
use glam::{DMat3, DVec3};

/// The panel's rows, to show an edit's error beside the row it came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Row {
    /// The 3×3 matrix.
    Matrix,
    /// The quaternion.
    Quaternion,
    /// Axis and angle.
    AxisAngle,
    /// The rotation vector.
    RotationVector,
    /// The Euler angles.
    Euler,
    /// The paste box.
    Paste,
}

/// What the panel keeps between frames: the paste box, and why the last
/// edit was refused.
#[derive(Clone, Debug)]
pub struct PasteBox {
    /// The text being typed.
    pub text: String,
    /// Whose printing the text is: Automatic (Gimbal's text format, or a
    /// printing recognised by its shape) or one library's.
    pub from: From,
    /// The row whose edit was refused, and why.
    pub error: Option<(Row, SpecError)>,
    /// How the last pasted printing was read, or why it could not be.
    pub read: Option<Result<ReadNote, ReadError>>,
    /// "Compare with what my code gives…".
    pub compare: super::compare::CompareBox,
}

impl Default for PasteBox {
    fn default() -> Self {
        Self {
            text: String::new(),
            from: From::Automatic,
            error: None,
            read: None,
            compare: super::compare::CompareBox::default(),
        }
    }
}

/// Makes `spec` the rotation; on an error (a typed zero quaternion or zero
/// axis) the last rotation stays and the row says why.
fn apply_edit(state: &mut State, paste: &mut PasteBox, row: Row, spec: RotationSpec) {
    paste.error = state.rotation.set(spec).err().map(|e| (row, e));
}

/// The refused edit's message, under its row.
fn row_error(ui: &mut egui::Ui, paste: &PasteBox, row: Row) {
    if let Some((_, problem)) = paste.error.as_ref().filter(|(r, _)| *r == row) {
        error(ui, &crate::words::math::spec_error(problem));
    }
}

/// The whole panel.
pub fn representations_panel(ui: &mut egui::Ui, state: &mut State, paste: &mut PasteBox) {
    let t = tr();
    for note in state.rotation.warnings() {
        warning(ui, &note);
    }
    let rotation = *state.rotation.rotation();
    let spec = *state.rotation.spec();

    heading(ui, t.rep_matrix, |ui| {
        copy_menu(ui, &rotation, Representation::Matrix, state);
    });
    let m = match spec {
        RotationSpec::Matrix(_) => state.rotation.written_matrix(),
        _ => rotation.matrix(),
    };
    let mut entries = row_major(&m);
    let mut changed = false;
    egui::Grid::new("rep-matrix")
        .spacing([6.0, 3.0])
        .show(ui, |ui| {
            let mut table = Table::new(ui, "rep-matrix", t.rep_matrix);
            table.numbered_columns(ui, 3);
            for r in 0..3 {
                table.numbered_row(ui, r + 1);
                for c in 0..3 {
                    let name = format!("{} r{}{}", t.rep_matrix, r + 1, c + 1);
                    let entry = &mut entries[3 * r + c];
                    changed |= table
                        .cell(ui, Role::Cell, |ui| {
                            number_edit(ui, entry, state, 0.005, &name)
                        })
                        .changed();
                }
                ui.end_row();
            }
        });
    if changed {
        apply_edit(state, paste, Row::Matrix, RotationSpec::Matrix(entries));
    }
    row_error(ui, paste, Row::Matrix);
    egui::CollapsingHeader::new(t.rep_matrix4)
        .id_salt("rep-matrix4")
        .show(ui, |ui| {
            let h = glam::DMat4::from_mat3(m);
            let rows: Vec<[f64; 4]> = (0..4).map(|r| h.row(r).to_array()).collect();
            number_grid(ui, "rep-matrix4-grid", t.rep_matrix4, &rows, state);
            ui.horizontal(|ui| {
                copy_menu(ui, &rotation, Representation::Matrix4, state);
            });
        });

    ui.add_space(4.0);
    let q = rotation.quat();
    heading(ui, t.rep_quat, |ui| {
        copy_menu(ui, &rotation, Representation::Quaternion, state);
    });
    let mut wxyz = match spec {
        RotationSpec::Quat(written) => written,
        _ => [q.w, q.x, q.y, q.z],
    };
    if edit_row(ui, t.rep_quat, &["w", "x", "y", "z"], &mut wxyz, state) {
        apply_edit(state, paste, Row::Quaternion, RotationSpec::Quat(wxyz));
    }
    row_error(ui, paste, Row::Quaternion);
    secondary(ui, state, t.rep_quat_note);

    ui.add_space(4.0);
    let aa = rotation.axis_angle();
    heading(ui, t.rep_axis_angle, |ui| {
        copy_menu(ui, &rotation, Representation::AxisAngle, state);
    });
    let (mut axis, mut angle_rad) = match spec {
        RotationSpec::AxisAngle { axis, angle_deg } => (axis.to_array(), angle_deg.to_radians()),
        _ => (aa.axis.to_array(), aa.angle_rad),
    };
    let mut changed = edit_row(ui, t.rep_axis_angle, &["nx", "ny", "nz"], &mut axis, state);
    ui.horizontal(|ui| {
        ui.label(t.rep_angle);
        let name = format!("{} {}", t.rep_axis_angle, t.rep_angle);
        changed |= angle_edit(ui, &mut angle_rad, state, &name).changed();
    });
    if changed {
        let spec = RotationSpec::AxisAngle {
            axis: DVec3::from_array(axis),
            angle_deg: angle_rad.to_degrees(),
        };
        apply_edit(state, paste, Row::AxisAngle, spec);
    }
    row_error(ui, paste, Row::AxisAngle);

    ui.add_space(4.0);
    let v = rotation.rotvec();
    heading(ui, t.rep_rotvec, |ui| {
        copy_menu(ui, &rotation, Representation::RotationVector, state);
    });
    let mut xyz = match spec {
        RotationSpec::RotVec(written) => written.to_array(),
        _ => v.to_array(),
    };
    if edit_row(ui, t.rep_rotvec, &["x", "y", "z"], &mut xyz, state) {
        apply_edit(
            state,
            paste,
            Row::RotationVector,
            RotationSpec::RotVec(DVec3::from_array(xyz)),
        );
    }
    row_error(ui, paste, Row::RotationVector);
    secondary(ui, state, t.rep_rotvec_note);

    ui.add_space(4.0);
    let sequence = state.convention;
    let euler = rotation.euler(sequence);
    heading(ui, &fill(t.rep_euler, &[&sequence.name()]), |ui| {
        copy_menu(ui, &rotation, Representation::Euler(sequence), state);
    });
    let mut angles = match spec {
        RotationSpec::Euler {
            sequence: written,
            angles_deg,
        } if written == sequence => angles_deg.map(f64::to_radians),
        _ => euler.angles_rad,
    };
    let mut changed = false;
    ui.horizontal(|ui| {
        for (i, angle) in angles.iter_mut().enumerate() {
            let symbol = format!("θ{}", ['₁', '₂', '₃'][i]);
            ui.label(&symbol);
            let name = format!("{} {symbol}", t.rep_euler_short);
            changed |= angle_edit(ui, angle, state, &name).changed();
        }
    });
    if changed {
        let spec = RotationSpec::Euler {
            sequence,
            angles_deg: angles.map(f64::to_degrees),
        };
        apply_edit(state, paste, Row::Euler, spec);
    }
    row_error(ui, paste, Row::Euler);
    if euler.gimbal_lock {
        warning(ui, &fill(t.warn_gimbal_lock, &[&sequence.name()]));
    }
    sequence_picker(ui, &mut state.convention);
    let twin = gimbal_math::gimbal::equivalent(sequence);
    secondary(
        ui,
        state,
        &fill(t.euler_equivalence, &[&sequence.name(), &twin.name()]),
    );

    ui.add_space(6.0);
    ui.separator();
    paste_box(ui, state, paste);
    ui.add_space(4.0);
    super::compare::compare_box(ui, state, &mut paste.compare);
}

/// A row of labelled numbers (accessible names "`what` `name`"); true when one changed.
fn edit_row<const N: usize>(
    ui: &mut egui::Ui,
    what: &str,
    names: &[&str; N],
    values: &mut [f64; N],
    state: &State,
) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        for (name, value) in names.iter().zip(values.iter_mut()) {
            ui.label(*name);
            let full = format!("{what} {name}");
            changed |= number_edit(ui, value, state, 0.005, &full).changed();
        }
    });
    changed
}

/// A heading with its copy menu on the same line.
fn heading(ui: &mut egui::Ui, title: &str, copy: impl FnOnce(&mut egui::Ui)) {
    ui.horizontal(|ui| {
        ui.label(egui::RichText::new(title).strong());
        copy(ui);
    });
}

/// The convention of the Euler row.
fn sequence_picker(ui: &mut egui::Ui, sequence: &mut EulerSequence) {
    let picker = egui::ComboBox::from_id_salt("rep-convention")
        .selected_text(sequence.name())
        .height(600.0)
        .show_ui(ui, |ui| {
            for s in EulerSequence::ALL {
                ui.selectable_value(sequence, s, s.name());
            }
        });
    crate::widgets::named(picker.response, tr().rep_convention);
}

/// A one-line field named `name` with `button` beside it; whether Enter
/// in the field or the button asked to apply it.
pub(super) fn field_and_button(
    ui: &mut egui::Ui,
    text: &mut String,
    hint: &str,
    name: &str,
    button: &str,
) -> bool {
    ui.horizontal(|ui| {
        // The field takes what the button leaves, in any language: a field
        // that overflowed would widen the panel, and so itself, every frame.
        let width = crate::widgets::button_width(ui, button);
        let response = crate::widgets::named(
            ui.add(
                egui::TextEdit::singleline(text)
                    .hint_text(hint)
                    .desired_width((ui.available_width() - width).max(120.0)),
            ),
            name,
        );
        let entered = response.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        ui.button(button).clicked() || entered
    })
    .inner
}

/// Type or paste any text-format spec, or what a library printed.
fn paste_box(ui: &mut egui::Ui, state: &mut State, paste: &mut PasteBox) {
    let t = tr();
    ui.label(egui::RichText::new(t.paste_heading).strong());
    let apply = field_and_button(
        ui,
        &mut paste.text,
        t.paste_hint,
        t.paste_heading,
        t.paste_apply,
    );
    from_choice(ui, &mut paste.from, "paste-from", t.paste_from);
    if apply {
        apply_paste(state, paste);
    }
    row_error(ui, paste, Row::Paste);
    match &paste.read {
        Some(Ok(note)) => secondary(ui, state, &crate::words::printing::read_note(note)),
        Some(Err(problem)) => error(ui, &crate::words::printing::read_error(problem)),
        None => {}
    }
    secondary(ui, state, t.paste_note);
}

/// A paste box's "From" choice: Automatic, or a library.
/// `name` is its name for screen readers (two boxes have one each).
pub(super) fn from_choice(ui: &mut egui::Ui, from: &mut From, id: &str, name_for_readers: &str) {
    let t = tr();
    let name = |from: From| match from {
        From::Automatic => t.paste_from_automatic,
        From::Library(library) => library.title(),
    };
    ui.horizontal(|ui| {
        ui.label(t.paste_from);
        let picker = egui::ComboBox::from_id_salt(id)
            .selected_text(name(*from))
            .height(600.0)
            .show_ui(ui, |ui| {
                for choice in
                    std::iter::once(From::Automatic).chain(Library::ALL.map(From::Library))
                {
                    ui.selectable_value(from, choice, name(choice));
                }
            });
        crate::widgets::named(picker.response, name_for_readers);
    });
}

/// Reads the paste box: Gimbal's text format first where From is
/// Automatic (its reader stays strict), then a library's printing.
fn apply_paste(state: &mut State, paste: &mut PasteBox) {
    let text = paste.text.trim();
    paste.read = None;
    let spec = match paste.from {
        From::Automatic => text.parse::<RotationSpec>(),
        From::Library(_) => Err(SpecError::Empty),
    };
    let spec = match (spec, paste.from) {
        (Ok(spec), _) => Ok(spec),
        // A spec's `kind:` that went wrong: its own message says how.
        (Err(problem), From::Automatic) if text.contains(':') || text.is_empty() => Err(problem),
        (Err(_), from) => match read(text, from, CodeFrame::ZUp) {
            Ok((spec, note)) => {
                paste.read = Some(Ok(note));
                Ok(spec)
            }
            Err(problem) => {
                paste.read = Some(Err(problem));
                paste.error = None;
                return;
            }
        },
    };
    let result = spec.and_then(|spec| state.rotation.set(spec));
    paste.error = result.err().map(|e| (Row::Paste, e));
}

/// The row-major entries of `m`.
fn row_major(m: &DMat3) -> [f64; 9] {
    m.transpose().to_cols_array()
}
