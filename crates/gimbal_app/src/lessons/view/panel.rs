//! The view lesson's panel: the camera (eye, target, up, its frame, its
//! world matrix and the view matrix), the projection with its matrix in
//! symbols beside its numbers, one point's way through the spaces, and
//! the depth plot.

use super::{Depth, Kind, Setup, VIEWPORT, depth_plot, projection, world_from_object};
use crate::link::state::State;
use crate::widgets::{error, named, number_edit, number_grid, secondary, vector_edit};
use crate::words::{fill, tr};
use gimbal_math::view::{ClipPlane, Trace};
use glam::{DMat4, DVec3, DVec4};

/// The lesson's controls, top to bottom.
pub fn show(ui: &mut egui::Ui, state: &mut State) {
    camera_section(ui, state);
    ui.add_space(6.0);
    ui.separator();
    projection_section(ui, state);
    ui.add_space(6.0);
    ui.separator();
    trace_section(ui, state);
    ui.add_space(6.0);
    ui.separator();
    depth_plot::show(ui, state);
}

fn heading(ui: &mut egui::Ui, text: &str) {
    ui.label(egui::RichText::new(text).strong());
}

/// A 4 × 4 matrix's rows.
fn rows(m: &DMat4) -> [[f64; 4]; 4] {
    std::array::from_fn(|r| m.row(r).to_array())
}

fn camera_section(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    heading(ui, t.viewing_camera_heading);
    let mut s = state.lessons.view.clone();
    vector_edit(
        ui,
        t.viewing_eye_symbol,
        &mut s.eye,
        state,
        t.viewing_eye_name,
    );
    vector_edit(
        ui,
        t.viewing_target_symbol,
        &mut s.target,
        state,
        t.viewing_target_name,
    );
    vector_edit(ui, t.viewing_up_symbol, &mut s.up, state, t.viewing_up_name);
    state.lessons.view.eye = s.eye;
    state.lessons.view.target = s.target;
    state.lessons.view.up = s.up;
    let setup = match Setup::of(&state.lessons.view) {
        Ok(setup) => setup,
        Err(problem) => {
            error(ui, &problem);
            return;
        }
    };
    secondary(ui, state, t.viewing_basis_note);
    let [right, up, forward] = setup.camera.basis();
    for (symbol, v) in [("s", right), ("u", up), ("f", forward)] {
        ui.label(
            egui::RichText::new(format!("{symbol} = {}", state.tuple(&v.to_array()))).monospace(),
        );
    }
    ui.add_space(4.0);
    ui.label(t.viewing_world_matrix);
    number_grid(
        ui,
        "view-world-matrix",
        t.viewing_world_matrix,
        &rows(&setup.camera.world_from_view()),
        state,
    );
    ui.add_space(2.0);
    ui.label(t.viewing_view_matrix);
    number_grid(
        ui,
        "view-view-matrix",
        t.viewing_view_matrix,
        &rows(&setup.view),
        state,
    );
    secondary(ui, state, t.viewing_view_matrix_note);
}

fn projection_section(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    heading(ui, t.viewing_projection_heading);
    let s = &mut state.lessons.view;
    ui.horizontal_wrapped(|ui| {
        ui.radio_value(&mut s.kind, Kind::Perspective, t.viewing_perspective);
        ui.radio_value(&mut s.kind, Kind::Orthographic, t.viewing_orthographic);
    });
    let mut edited = s.clone();
    let decimals = state.decimals();
    match edited.kind {
        Kind::Perspective => {
            let response = ui.add(
                // A link may hold any angle strictly between 0° and 180°:
                // the rail spans 1° to 179°, but the value is never clamped.
                egui::Slider::new(&mut edited.fovy_deg, 1.0..=179.0)
                    .text(t.viewing_fovy)
                    .suffix("°")
                    .clamping(egui::SliderClamping::Never)
                    .custom_formatter(move |v, _| crate::words::numbers::fixed(v, decimals))
                    .custom_parser(crate::words::numbers::parse),
            );
            named(response, t.viewing_fovy);
        }
        Kind::Orthographic => {
            ui.horizontal(|ui| {
                ui.label(t.viewing_half_height);
                number_edit(
                    ui,
                    &mut edited.half_height,
                    state,
                    0.01,
                    t.viewing_half_height,
                );
            });
        }
    }
    ui.horizontal(|ui| {
        ui.label(t.viewing_near);
        number_edit(ui, &mut edited.near, state, 0.01, t.viewing_near);
        ui.label(t.viewing_far);
        number_edit(ui, &mut edited.far, state, 0.02, t.viewing_far);
    });
    let aspect_text = fill(
        t.viewing_aspect,
        &[
            &state.number(super::aspect()),
            &VIEWPORT[0].to_string(),
            &VIEWPORT[1].to_string(),
        ],
    );
    secondary(ui, state, &aspect_text);
    ui.label(t.viewing_depth_range);
    ui.radio_value(&mut edited.depth, Depth::Gl, t.viewing_depth_gl);
    ui.radio_value(&mut edited.depth, Depth::Zero, t.viewing_depth_zero);
    state.lessons.view = edited;
    symbols_beside_numbers(ui, state);
}

/// The projection's matrix, each entry in symbols above its number, and
/// what the symbols stand for.
fn symbols_beside_numbers(ui: &mut egui::Ui, state: &State) {
    let t = tr();
    let s = &state.lessons.view;
    let projection = projection(s);
    let depth = s.depth.range();
    let m = match projection.clip_from_view(depth) {
        Ok(m) => m,
        Err(e) => {
            error(ui, &crate::words::math::projection_error(&e));
            return;
        }
    };
    ui.add_space(4.0);
    ui.label(t.viewing_projection_matrix);
    let symbols = projection.symbols(depth);
    ui.scope(|ui| {
        ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
        egui::ScrollArea::horizontal()
            .id_salt("view-symbols-scroll")
            .show(ui, |ui| {
                egui::Grid::new("view-symbols")
                    .spacing([12.0, 2.0])
                    .striped(true)
                    .show(ui, |ui| {
                        for (r, row) in symbols.iter().enumerate() {
                            for (c, symbol) in row.iter().enumerate() {
                                ui.vertical(|ui| {
                                    ui.label(egui::RichText::new(*symbol).monospace());
                                    if !matches!(*symbol, "0" | "1" | "−1") {
                                        ui.label(
                                            egui::RichText::new(format!(
                                                "= {}",
                                                state.number(m.row(r)[c])
                                            ))
                                            .monospace()
                                            .weak(),
                                        );
                                    }
                                });
                            }
                            ui.end_row();
                        }
                    });
            });
    });
    let legend = match s.kind {
        Kind::Perspective => fill(
            t.viewing_legend_perspective,
            &[
                &state.number((s.fovy_deg.to_radians() / 2.0).tan()),
                &state.number(super::aspect()),
                &state.number(s.near),
                &state.number(s.far),
            ],
        ),
        Kind::Orthographic => fill(
            t.viewing_legend_orthographic,
            &[
                &state.number(s.half_height),
                &state.number(super::aspect()),
                &state.number(s.near),
                &state.number(s.far),
            ],
        ),
    };
    secondary(ui, state, &legend);
}

fn trace_section(ui: &mut egui::Ui, state: &mut State) {
    let t = tr();
    heading(ui, t.viewing_trace_heading);
    let mut point = state.lessons.view.point;
    vector_edit(
        ui,
        t.viewing_point_symbol,
        &mut point,
        state,
        t.viewing_point_name,
    );
    state.lessons.view.point = point;
    let Ok(setup) = Setup::of(&state.lessons.view) else {
        secondary(ui, state, t.viewing_no_camera);
        return;
    };
    let object = DVec3::from_array(point);
    let world = world_from_object(state).transform_point3(object);
    let traced = setup.trace(world);
    let dash = "—".to_owned();
    let four = |v: DVec4| state.tuple(&v.to_array());
    let three = |v: Option<DVec3>| v.map_or(dash.clone(), |v| state.tuple(&v.to_array()));
    let steps = [
        (
            t.viewing_space_object,
            state.tuple(&object.extend(1.0).to_array()),
        ),
        (t.viewing_space_world, four(world.extend(1.0))),
        (t.viewing_space_eye, four(traced.eye)),
        (t.viewing_space_clip, four(traced.clip)),
        (t.viewing_space_ndc, three(traced.ndc)),
        (t.viewing_space_window, three(traced.window)),
    ];
    egui::Grid::new("view-trace")
        .spacing([10.0, 2.0])
        .striped(true)
        .show(ui, |ui| {
            for (space, value) in steps {
                ui.label(space);
                ui.label(egui::RichText::new(value).monospace());
                ui.end_row();
            }
        });
    let verdict = verdict(state, &traced);
    if traced.inside {
        ui.label(verdict);
    } else {
        crate::widgets::warning(ui, &verdict);
    }
    secondary(ui, state, t.viewing_trace_note);
}

/// Where the traced point is: inside the view volume, beyond which of its
/// sides, or behind the eye, with the reason.
#[must_use]
pub fn verdict(state: &State, traced: &Trace) -> String {
    let t = tr();
    if traced.clip.w <= 0.0 {
        return fill(t.viewing_behind, &[&state.number(traced.clip.w)]);
    }
    let beyond = traced.beyond();
    if beyond.is_empty() {
        return t.viewing_inside.to_owned();
    }
    let sides: Vec<&str> = beyond
        .iter()
        .map(|plane| match plane {
            ClipPlane::Left => t.viewing_side_left,
            ClipPlane::Right => t.viewing_side_right,
            ClipPlane::Bottom => t.viewing_side_bottom,
            ClipPlane::Top => t.viewing_side_top,
            ClipPlane::Near => t.viewing_side_near,
            ClipPlane::Far => t.viewing_side_far,
        })
        .collect();
    fill(t.viewing_outside, &[&sides.join(", ")])
}
