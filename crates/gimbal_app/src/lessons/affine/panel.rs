//! The affine lesson's panel: presets, the stack editor (add, edit, drag to
//! reorder, switch off, delete), the matrices step by step, the inverse,
//! and a point and a direction carried through every step.

use super::stack::{Entry, carry, parse_stack, product_up_to, steps};
use crate::link::state::State;
use crate::widgets::{
    error, named, number_edit, number_grid, rotation_spec_edit, secondary, vector_edit,
};
use crate::words::{fill, tr};
use gimbal_math::spec::{RotationSpec, TransformFactor};
use glam::{DMat4, DVec3};

/// The presets: label and stack.
fn presets() -> [(&'static str, &'static str, bool); 5] {
    let t = tr();
    [
        (t.affine_preset_tr, "translate:1.5,0,0 * rotz:90", true),
        (t.affine_preset_sr, "rotz:45 * scale:2,1,1", true),
        (t.affine_preset_shear, "shearz:0.5,0", false),
        (
            t.affine_preset_about_point,
            "translate:1,1,0 * rotz:90 * translate:-1,-1,0",
            false,
        ),
        (
            t.affine_preset_scale_rotate,
            "rotx:30 * scale:1,2,0.5",
            false,
        ),
    ]
}

/// The factor kinds offered by "Add a factor", each with its starting values.
fn new_factors(state: &State) -> Vec<(&'static str, TransformFactor)> {
    let t = tr();
    vec![
        (
            t.affine_add_translate,
            TransformFactor::Translate(DVec3::new(1.0, 0.0, 0.0)),
        ),
        (
            t.affine_add_scale,
            TransformFactor::Scale(DVec3::new(2.0, 1.0, 1.0)),
        ),
        (t.affine_add_shearz, TransformFactor::ShearZ(0.5, 0.0)),
        (t.affine_add_shearx, TransformFactor::ShearX(0.5, 0.0)),
        (t.affine_add_sheary, TransformFactor::ShearY(0.5, 0.0)),
        (t.affine_add_rotx, TransformFactor::RotX(30.0)),
        (t.affine_add_roty, TransformFactor::RotY(30.0)),
        (t.affine_add_rotz, TransformFactor::RotZ(30.0)),
        (
            t.affine_add_rotation,
            TransformFactor::Rotation(shared_rotation(state)),
        ),
    ]
}

/// The shared rotation as a spec that is a rotation: as written, unless the
/// matrix lesson holds a matrix that is none (then the last rotation, as a
/// quaternion), so the stack never carries a factor it cannot apply.
fn shared_rotation(state: &State) -> RotationSpec {
    if state.rotation.problem().is_none() {
        *state.rotation.spec()
    } else {
        let q = state.rotation.rotation().quat();
        RotationSpec::Quat([q.w, q.x, q.y, q.z])
    }
}

/// `T(2, 0, 0) · Rz(90°)`: the product as the lecture writes it, in written
/// order; factors that are off are left out.
#[must_use]
pub fn product_text(stack: &[Entry]) -> String {
    let names: Vec<String> = stack
        .iter()
        .filter(|e| e.enabled)
        .map(|e| factor_symbol(&e.factor))
        .collect();
    if names.is_empty() {
        "I".to_owned()
    } else {
        names.join(" · ")
    }
}

/// The lecture's symbol for a factor: `T(1, 2, 3)`, `S(…)`, `Rz(90°)`, `R`.
fn factor_symbol(factor: &TransformFactor) -> String {
    let n = |v: f64| {
        let text = gimbal_math::format::fixed(v, 2);
        crate::words::numbers::localized(
            text.trim_end_matches('0').trim_end_matches('.').to_owned(),
        )
    };
    // `T(0,5; 1; 2)` where the decimal mark is a comma.
    let sep = crate::words::numbers::separator();
    match *factor {
        TransformFactor::Translate(v) => format!("T({}{sep}{}{sep}{})", n(v.x), n(v.y), n(v.z)),
        TransformFactor::Scale(v) => format!("S({}{sep}{}{sep}{})", n(v.x), n(v.y), n(v.z)),
        TransformFactor::ShearX(a, b) => format!("Hx({}{sep}{})", n(a), n(b)),
        TransformFactor::ShearY(a, b) => format!("Hy({}{sep}{})", n(a), n(b)),
        TransformFactor::ShearZ(a, b) => format!("Hz({}{sep}{})", n(a), n(b)),
        TransformFactor::RotX(d) => format!("Rx({}°)", n(d)),
        TransformFactor::RotY(d) => format!("Ry({}°)", n(d)),
        TransformFactor::RotZ(d) => format!("Rz({}°)", n(d)),
        TransformFactor::Rotation(_) => "R".to_owned(),
    }
}

/// The whole panel.
pub fn show(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.affine_presets).strong());
    ui.horizontal_wrapped(|ui| {
        for (label, text, compare) in presets() {
            if ui.button(label).clicked()
                && let Ok(stack) = parse_stack(text)
            {
                let s = &mut state.lessons.affine;
                s.stack = stack;
                s.shown_steps = None;
                s.compare = compare;
                s.apply_inverse = false;
            }
        }
    });
    ui.add_space(4.0);
    ui.separator();
    ui.label(egui::RichText::new(t.affine_stack_heading).strong());
    secondary(ui, state, t.affine_stack_note);
    ui.label(
        egui::RichText::new(format!("M = {}", product_text(&state.lessons.affine.stack)))
            .monospace(),
    );
    add_menu(ui, state);
    stack_rows(ui, state);
    ui.add_space(4.0);
    ui.checkbox(&mut state.lessons.affine.compare, t.affine_compare);
    ui.separator();
    step_slider(ui, state);
    composed(ui, state);
    ui.separator();
    point_and_direction(ui, state);
}

fn add_menu(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    let full = state.lessons.affine.stack.len() >= super::stack::MAX_FACTORS;
    ui.add_enabled_ui(!full, |ui| {
        ui.menu_button(t.affine_add, |ui| {
            for (label, factor) in new_factors(state) {
                if ui.button(label).clicked() {
                    // Added on the left: applied after everything there is.
                    state.lessons.affine.stack.insert(0, Entry::on(factor));
                    state.lessons.affine.shown_steps = None;
                    ui.close();
                }
            }
        })
        .response
        .on_disabled_hover_text(fill(
            t.affine_full,
            &[&super::stack::MAX_FACTORS.to_string()],
        ));
    });
}

/// What a row asks the stack to do.
enum RowAction {
    Move { from: usize, to: usize },
    Delete(usize),
}

fn stack_rows(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    let count = state.lessons.affine.stack.len();
    let mut action = None;
    for index in 0..count {
        let step = count - index;
        let row = ui.horizontal(|ui| {
            let handle_id = ui.scope_id().with(("affine-drag", index));
            ui.dnd_drag_source(handle_id, index, |ui| {
                ui.label("↕").on_hover_text(t.affine_drag_hint);
            });
            let mut entry = state.lessons.affine.stack[index];
            let enabled = named(
                ui.checkbox(
                    &mut entry.enabled,
                    fill(t.affine_step, &[&step.to_string()]),
                ),
                &fill(t.affine_factor_on, &[&(index + 1).to_string()]),
            );
            if enabled.changed() {
                state.lessons.affine.stack[index].enabled = entry.enabled;
            }
            if let Some(edited) = factor_editor(ui, state, index) {
                state.lessons.affine.stack[index].factor = edited;
            }
            if index > 0
                && ui
                    .small_button("▲")
                    .on_hover_text(t.affine_move_left)
                    .clicked()
            {
                action = Some(RowAction::Move {
                    from: index,
                    to: index - 1,
                });
            }
            if index + 1 < count
                && ui
                    .small_button("▼")
                    .on_hover_text(t.affine_move_right)
                    .clicked()
            {
                action = Some(RowAction::Move {
                    from: index,
                    to: index + 1,
                });
            }
            let delete = ui.small_button("✕").on_hover_text(t.affine_delete);
            if named(
                delete,
                &fill(t.affine_delete_named, &[&(index + 1).to_string()]),
            )
            .clicked()
            {
                action = Some(RowAction::Delete(index));
            }
        });
        let drop_target = ui.interact(
            row.response.rect,
            ui.scope_id().with(("affine-row", index)),
            egui::Sense::hover(),
        );
        if let Some(from) = drop_target.dnd_hover_payload::<usize>()
            && *from != index
        {
            ui.painter().hline(
                row.response.rect.x_range(),
                if *from > index {
                    row.response.rect.top()
                } else {
                    row.response.rect.bottom()
                },
                egui::Stroke::new(2.0, ui.visuals().selection.stroke.color),
            );
        }
        if let Some(from) = drop_target.dnd_release_payload::<usize>() {
            action = Some(RowAction::Move {
                from: *from,
                to: index,
            });
        }
    }
    let stack = &mut state.lessons.affine.stack;
    match action {
        Some(RowAction::Move { from, to }) if from < stack.len() && to < stack.len() => {
            let entry = stack.remove(from);
            stack.insert(to, entry);
            state.lessons.affine.shown_steps = None;
        }
        Some(RowAction::Delete(index)) if index < stack.len() => {
            stack.remove(index);
            state.lessons.affine.shown_steps = None;
        }
        _ => {}
    }
}

/// The factor's numbers as editable fields; `Some` with the factor when one changed.
fn factor_editor(ui: &mut egui::Ui, state: &State, index: usize) -> Option<TransformFactor> {
    let factor = state.lessons.affine.stack[index].factor;
    let name = |what: &str| format!("factor {} {what}", index + 1);
    let numbers = |ui: &mut egui::Ui, kind: &str, labels: &[&str], values: &mut [f64]| {
        ui.label(egui::RichText::new(kind).monospace());
        let mut changed = false;
        for (label, value) in labels.iter().zip(values.iter_mut()) {
            changed |= number_edit(ui, value, state, 0.01, &name(label)).changed();
        }
        changed
    };
    let unit = state.unit;
    let angle = |ui: &mut egui::Ui, kind: &str, deg: f64| -> Option<f64> {
        let mut shown = [unit.from_deg(deg)];
        numbers(ui, kind, &["angle"], &mut shown).then(|| unit.to_deg(shown[0]))
    };
    match factor {
        TransformFactor::Translate(v) | TransformFactor::Scale(v) => {
            let kind = if matches!(factor, TransformFactor::Translate(_)) {
                "translate"
            } else {
                "scale"
            };
            let mut values = v.to_array();
            numbers(ui, kind, &["x", "y", "z"], &mut values).then(|| {
                let v = DVec3::from_array(values);
                if kind == "translate" {
                    TransformFactor::Translate(v)
                } else {
                    TransformFactor::Scale(v)
                }
            })
        }
        TransformFactor::ShearX(a, b) => {
            let mut values = [a, b];
            numbers(ui, "shearx", &["dy", "dz"], &mut values)
                .then(|| TransformFactor::ShearX(values[0], values[1]))
        }
        TransformFactor::ShearY(a, b) => {
            let mut values = [a, b];
            numbers(ui, "sheary", &["dx", "dz"], &mut values)
                .then(|| TransformFactor::ShearY(values[0], values[1]))
        }
        TransformFactor::ShearZ(a, b) => {
            let mut values = [a, b];
            numbers(ui, "shearz", &["dx", "dy"], &mut values)
                .then(|| TransformFactor::ShearZ(values[0], values[1]))
        }
        TransformFactor::RotX(d) => angle(ui, "rotx", d).map(TransformFactor::RotX),
        TransformFactor::RotY(d) => angle(ui, "roty", d).map(TransformFactor::RotY),
        TransformFactor::RotZ(d) => angle(ui, "rotz", d).map(TransformFactor::RotZ),
        TransformFactor::Rotation(spec) => rotation_field(ui, &spec, &name("rotation")),
    }
}

/// A rotation factor as its text; a typed spec replaces it once it reads
/// as a rotation, and until then a ⚠ says what is wrong.
fn rotation_field(ui: &mut egui::Ui, spec: &RotationSpec, name: &str) -> Option<TransformFactor> {
    let edit = rotation_spec_edit(ui, spec, 180.0, name);
    if let Some(problem) = &edit.problem {
        ui.colored_label(ui.visuals().error_fg_color, "⚠")
            .on_hover_text(crate::words::math::spec_error(problem));
    }
    edit.changed_to.map(TransformFactor::Rotation)
}

fn step_slider(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    let count = state.lessons.affine.stack.len();
    let mut shown = state.lessons.affine.shown_steps.unwrap_or(count).min(count);
    let response = ui.add(
        egui::Slider::new(&mut shown, 0..=count)
            .text(t.affine_show_steps)
            .integer(),
    );
    if response.changed() {
        state.lessons.affine.shown_steps = (shown < count).then_some(shown);
    }
    secondary(ui, state, t.affine_steps_note);
    let all = steps(&state.lessons.affine.stack);
    egui::CollapsingHeader::new(t.affine_partial_heading)
        .id_salt("affine-partials")
        .default_open(!state.present)
        .show(ui, |ui| {
            for (k, step) in all.iter().enumerate() {
                let entry = &state.lessons.affine.stack[step.index];
                let symbol = factor_symbol(&entry.factor);
                let off = if entry.enabled {
                    ""
                } else {
                    t.affine_off_suffix
                };
                ui.label(
                    egui::RichText::new(fill(
                        t.affine_step_line,
                        &[&(k + 1).to_string(), &symbol, off],
                    ))
                    .strong(),
                );
                // One above the other: side by side, two 4 × 4 grids would
                // widen the panel past the viewport's share.
                egui::Grid::new(("affine-step", k))
                    .spacing([10.0, 4.0])
                    .show(ui, |ui| {
                        ui.label(t.affine_factor_label);
                        number_grid(
                            ui,
                            &format!("affine-factor-{k}"),
                            &format!("{} {}", t.affine_factor_label, k + 1),
                            &rows4(&step.factor),
                            state,
                        );
                        ui.end_row();
                        ui.label(t.affine_so_far_label);
                        number_grid(
                            ui,
                            &format!("affine-partial-{k}"),
                            &format!("{} {}", t.affine_so_far_label, k + 1),
                            &rows4(&step.world_from_object),
                            state,
                        );
                        ui.end_row();
                    });
            }
        });
}

/// The composed matrix, its determinant and its inverse.
fn composed(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    let shown = state.lessons.affine.shown_steps;
    let m = product_up_to(&state.lessons.affine.stack, shown);
    ui.label(egui::RichText::new(t.affine_composed).strong());
    number_grid(ui, "affine-m", t.affine_composed, &rows4(&m), state);
    let det = m.determinant();
    ui.label(egui::RichText::new(format!("det M = {}", state.number(det))).monospace());
    match gimbal_math::affine::try_inverse(&m) {
        Ok(inverse) => {
            ui.label(egui::RichText::new(t.affine_inverse).strong());
            number_grid(
                ui,
                "affine-inverse",
                t.affine_inverse,
                &rows4(&inverse),
                state,
            );
            ui.checkbox(
                &mut state.lessons.affine.apply_inverse,
                t.affine_apply_inverse,
            );
        }
        Err(singular) => {
            error(ui, &fill(t.affine_singular, &[&state.number(singular.det)]));
            state.lessons.affine.apply_inverse = false;
        }
    }
}

/// The point (w = 1) and the direction (w = 0) after every step.
fn point_and_direction(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.affine_point_heading).strong());
    secondary(ui, state, t.affine_point_note);
    let mut point = state.lessons.affine.point;
    let mut direction = state.lessons.affine.direction;
    vector_edit(ui, "p =", &mut point, state, "point");
    vector_edit(ui, "d =", &mut direction, state, "direction");
    state.lessons.affine.point = point;
    state.lessons.affine.direction = direction;
    let (p, d) = (DVec3::from_array(point), DVec3::from_array(direction));
    let mut products = vec![DMat4::IDENTITY];
    products.extend(
        steps(&state.lessons.affine.stack)
            .iter()
            .map(|s| s.world_from_object),
    );
    // One table each, so that the panel stays narrow enough for the view.
    for (id, heading, v, w) in [
        ("affine-carried-point", "(p, 1)", p, 1.0),
        ("affine-carried-direction", "(d, 0)", d, 0.0),
    ] {
        egui::Grid::new(id).spacing([10.0, 2.0]).show(ui, |ui| {
            ui.label(t.affine_after_step);
            ui.label(heading);
            ui.end_row();
            for (k, m) in products.iter().enumerate() {
                ui.label(k.to_string());
                ui.label(egui::RichText::new(state.tuple(&carry(m, v, w).to_array())).monospace());
                ui.end_row();
            }
        });
        ui.add_space(4.0);
    }
}

/// A 4×4 matrix as rows.
fn rows4(m: &DMat4) -> [[f64; 4]; 4] {
    let t = m.transpose();
    [
        t.x_axis.to_array(),
        t.y_axis.to_array(),
        t.z_axis.to_array(),
        t.w_axis.to_array(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_matrix_that_is_no_rotation_is_not_added_as_one() {
        let mut state = State::default();
        let stretched = RotationSpec::Matrix([2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
        let _ = state.rotation.set(stretched);
        assert!(state.rotation.problem().is_some(), "kept, with its problem");
        assert!(shared_rotation(&state).rotation().is_ok());
        let _ = state.rotation.set("axis:0,0,1,30".parse().expect("spec"));
        assert_eq!(
            shared_rotation(&state),
            *state.rotation.spec(),
            "as written"
        );
    }

    #[test]
    fn the_product_reads_as_the_lecture_writes_it() {
        let mut stack = parse_stack("translate:1.5,0,0 * rotz:90 * scale:2,1,0.25").expect("stack");
        assert_eq!(
            product_text(&stack),
            "T(1.5, 0, 0) · Rz(90°) · S(2, 1, 0.25)"
        );
        stack[1].enabled = false;
        assert_eq!(product_text(&stack), "T(1.5, 0, 0) · S(2, 1, 0.25)");
        for entry in &mut stack {
            entry.enabled = false;
        }
        assert_eq!(product_text(&stack), "I");
    }
}
