//! The interpolation lesson's controls: the keys, presets, t and play, the
//! methods, the view, and the numbers at t.

use super::paths::{endpoints, method_color};
use super::{MAX_GHOSTS, MAX_METHODS, Play, Settings, shown_t};
use crate::lessons::{Live, color32};
use crate::link::state::State;
use crate::widgets::{error, named, rotation_spec_edit, secondary};
use crate::words::{fill, tr};
use gimbal_math::interpolate::{Method, interpolate, turned_angle};
use gimbal_math::rotation::Rotation;
use gimbal_math::spec::RotationSpec;
use glam::DVec3;

/// The lesson's panel.
pub fn show(ui: &mut egui::Ui, state: &mut State, live: &mut Live) {
    keys(ui, state);
    ui.separator();
    parameter(ui, state, live);
    ui.separator();
    methods(ui, state);
    ui.separator();
    numbers(ui, state, live);
    ui.separator();
    super::plots::show(ui, state, live);
}

/// A method's name with what it does, for captions and the method list.
#[must_use]
pub fn method_name(method: Method) -> String {
    let t = tr();
    match method {
        Method::MatrixLerp => t.interp_mlerp.to_owned(),
        Method::MatrixLerpOrthonormalised => t.interp_mlerp_orth.to_owned(),
        Method::EulerLerp(seq) => fill(t.interp_euler, &[&seq.name()]),
        Method::QuatLerp => t.interp_qlerp.to_owned(),
        Method::Nlerp => t.interp_nlerp.to_owned(),
        Method::Slerp => t.interp_slerp.to_owned(),
        Method::SlerpLong => t.interp_slerp_long.to_owned(),
    }
}

/// `rotation` written as `like` was: Euler angles in its convention (so
/// Euler lerp keeps mixing given angles), else an axis and an angle;
/// rounded to 0.01° and 4 decimals, so that a dragged key reads well in a link.
#[must_use]
pub fn spec_like(like: &RotationSpec, rotation: &Rotation) -> RotationSpec {
    // Divided, not multiplied, by the steps per unit: 19.5, not 19.500000000000004.
    let round = |x: f64, per_unit: f64| (x * per_unit).round() / per_unit + 0.0;
    match *like {
        RotationSpec::Euler { sequence, .. } => RotationSpec::Euler {
            sequence,
            angles_deg: rotation
                .euler(sequence)
                .angles_rad
                .map(|a| round(a.to_degrees(), 100.0)),
        },
        _ => {
            let axis_angle = rotation.axis_angle();
            RotationSpec::AxisAngle {
                axis: DVec3::from_array(axis_angle.axis.to_array().map(|x| round(x, 1e4))),
                angle_deg: round(axis_angle.angle_rad.to_degrees(), 100.0),
            }
        }
    }
}

/// The two keys, each as text in any representation or from the
/// representations panel; the presets; which key the handle turns.
fn keys(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.interp_keys_heading).strong());
    for from in [true, false] {
        let (label, name) = if from {
            (t.interp_from, t.interp_from_name)
        } else {
            (t.interp_to, t.interp_to_name)
        };
        let s = &mut state.lessons.interp;
        let key = if from { &mut s.from } else { &mut s.to };
        let edit = ui
            .horizontal(|ui| {
                ui.label(format!("{label}:"));
                // The field gives way on a phone, so the button stays in sight.
                let room =
                    ui.available_width() - crate::widgets::button_width(ui, t.interp_use_current);
                let edit = rotation_spec_edit(ui, key, room.clamp(110.0, 190.0), name);
                let take = ui
                    .small_button(t.interp_use_current)
                    .on_hover_text(t.interp_use_current_hint);
                if take.clicked() {
                    *key = *state.rotation.spec();
                }
                edit
            })
            .inner;
        let key = if from {
            &mut state.lessons.interp.from
        } else {
            &mut state.lessons.interp.to
        };
        if let Some(spec) = edit.changed_to {
            *key = spec;
        }
        if let Some(problem) = &edit.problem {
            error(ui, &crate::words::math::spec_error(problem));
        }
    }
    let (from, to) = endpoints(&state.lessons.interp);
    ui.label(fill(
        t.interp_between,
        &[&state.angle(from.rotation.angle_to(&to.rotation))],
    ));
    ui.horizontal_wrapped(|ui| {
        ui.label(t.interp_handle);
        ui.radio_value(&mut state.lessons.interp.drag_from, true, t.interp_from);
        ui.radio_value(&mut state.lessons.interp.drag_from, false, t.interp_to);
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(t.interp_presets);
        let keep = |s: &Settings, preset: Settings| Settings {
            methods: s.methods.clone(),
            ghosts: s.ghosts,
            overlay: s.overlay,
            drag_from: s.drag_from,
            ..preset
        };
        if ui.button(t.interp_preset_detour).clicked() {
            state.lessons.interp = keep(&state.lessons.interp, Settings::default());
        }
        if ui
            .button(t.interp_preset_half_turn)
            .on_hover_text(t.interp_preset_half_turn_hint)
            .clicked()
        {
            state.lessons.interp = keep(&state.lessons.interp, Settings::half_turn());
        }
    });
}

/// t: a slider, and play or pause.
fn parameter(ui: &mut egui::Ui, state: &mut State, live: &mut Live) {
    let t = tr();
    let mut shown = shown_t(state, live);
    let decimals = state.decimals();
    ui.horizontal_wrapped(|ui| {
        let playing = live.lessons.interp.play.is_some();
        let label = if playing {
            t.interp_pause
        } else {
            t.interp_play
        };
        if ui.button(label).on_hover_text(t.interp_play_hint).clicked() {
            if playing {
                live.lessons.interp.play = None;
                state.lessons.interp.t = shown;
            } else {
                live.lessons.interp.play = Some(Play {
                    since: live.now,
                    from_t: shown,
                });
            }
        }
        let slider = ui.add(
            egui::Slider::new(&mut shown, 0.0..=1.0)
                .text("t")
                .custom_formatter(move |v, _| crate::words::numbers::fixed(v, decimals))
                .custom_parser(crate::words::numbers::parse),
        );
        if named(slider, t.interp_t_name).changed() {
            live.lessons.interp.play = None;
            state.lessons.interp.t = shown;
        }
    });
}

/// Which methods, and how they are shown.
fn methods(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    ui.label(egui::RichText::new(t.interp_methods_heading).strong());
    let convention = Method::EulerLerp(state.convention);
    let mut offered = vec![
        Method::MatrixLerp,
        Method::MatrixLerpOrthonormalised,
        convention,
    ];
    // Euler lerps in other conventions, from a link, stay listed while chosen.
    for &m in &state.lessons.interp.methods {
        if matches!(m, Method::EulerLerp(_)) && !offered.contains(&m) {
            offered.push(m);
        }
    }
    offered.extend([
        Method::QuatLerp,
        Method::Nlerp,
        Method::Slerp,
        Method::SlerpLong,
    ]);
    let chosen = &mut state.lessons.interp.methods;
    for method in offered {
        let mut on = chosen.contains(&method);
        let text = egui::RichText::new(method_name(method)).color(color32(method_color(method)));
        let full = chosen.len() >= MAX_METHODS && !on;
        let last = chosen.len() == 1 && on;
        let response = ui.add_enabled(!full && !last, egui::Checkbox::new(&mut on, text));
        if response.changed() {
            if on {
                chosen.push(method);
            } else {
                chosen.retain(|&m| m != method);
            }
        }
    }
    ui.checkbox(&mut state.lessons.interp.overlay, t.interp_overlay);
    let mut count = state.lessons.interp.ghosts;
    let slider = ui.add(
        egui::Slider::new(&mut count, 0..=MAX_GHOSTS)
            .logarithmic(true)
            .text(t.interp_ghosts),
    );
    if named(slider, t.interp_ghosts).changed() {
        // One ghost is no path: 1 means 2.
        state.lessons.interp.ghosts = if count == 1 { 2 } else { count };
    }
}

/// Each method's numbers at the t shown: a column per method (the default
/// three fit a laptop's panel; more scroll sideways).
fn numbers(ui: &mut egui::Ui, state: &State, live: &Live) {
    let t = tr();
    let at = shown_t(state, live);
    ui.label(egui::RichText::new(fill(t.interp_numbers_heading, &[&state.number(at)])).strong());
    let keys = endpoints(&state.lessons.interp);
    let methods = &state.lessons.interp.methods;
    let samples: Vec<_> = methods
        .iter()
        .map(|&m| {
            let speed = gimbal_math::interpolate::angular_speed(m, &keys.0, &keys.1, at);
            (interpolate(m, &keys.0, &keys.1, at), speed)
        })
        .collect();
    let dash = || "—".to_owned();
    let rows: [(&str, Vec<String>); 6] = [
        (
            "det M",
            samples.iter().map(|(s, _)| state.number(s.det)).collect(),
        ),
        (
            "‖MᵀM − I‖",
            samples
                .iter()
                .map(|(s, _)| state.number(s.orthogonality_error))
                .collect(),
        ),
        (
            "|q|",
            samples
                .iter()
                .map(|(s, _)| s.quat_norm.map_or_else(dash, |n| state.number(n)))
                .collect(),
        ),
        (
            t.interp_col_from_start,
            samples
                .iter()
                .map(|(s, _)| s.angle_from_start_rad.map_or_else(dash, |a| state.angle(a)))
                .collect(),
        ),
        (
            t.interp_col_speed,
            samples
                .iter()
                .map(|(_, w)| w.map_or_else(dash, |w| state.angle(w)))
                .collect(),
        ),
        (
            t.interp_col_in_all,
            methods
                .iter()
                .map(|&m| state.angle(turned_angle(m, &keys.0, &keys.1)))
                .collect(),
        ),
    ];
    egui::ScrollArea::horizontal()
        .id_salt("interp-numbers")
        .show(ui, |ui| {
            egui::Grid::new("interp-numbers")
                .striped(true)
                .spacing([10.0, 2.0])
                .show(ui, |ui| {
                    ui.label("");
                    for &method in methods {
                        let name = egui::RichText::new(method.to_string())
                            .strong()
                            .color(color32(method_color(method)));
                        ui.label(name);
                    }
                    ui.end_row();
                    for (name, values) in rows {
                        ui.label(name);
                        for value in values {
                            ui.label(egui::RichText::new(value).monospace());
                        }
                        ui.end_row();
                    }
                });
        });
    if methods.iter().zip(&samples).any(|(&m, (s, _))| {
        matches!(m, Method::MatrixLerp | Method::MatrixLerpOrthonormalised)
            && s.angle_from_start_rad.is_none()
    }) {
        ui.colored_label(ui.visuals().warn_fg_color, t.interp_singular);
    }
    secondary(ui, state, t.interp_numbers_note);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dragged_key_is_written_short() {
        let like: RotationSpec = "euler:ZYX:0,0,0".parse().expect("spec");
        let r = Rotation::from_euler(
            gimbal_math::euler::EulerSequence::parse("ZYX").expect("valid"),
            [0.123_456, -0.7, 0.3405].map(|d: f64| d.to_radians() * 100.0),
        )
        .expect("finite");
        let text = spec_like(&like, &r).to_string();
        for number in text.trim_start_matches("euler:ZYX:").split(',') {
            let decimals = number.split('.').nth(1).map_or(0, str::len);
            assert!(decimals <= 2, "{text}");
        }
        let axis = spec_like(&"axis:0,0,1,10".parse().expect("spec"), &r).to_string();
        assert!(axis.len() < 40, "{axis}");
    }
}
