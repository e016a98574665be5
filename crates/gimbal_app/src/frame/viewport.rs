//! The 3D viewport widget: orbit-camera input, the paint callback, and the
//! labels placed at 3D points.

use crate::frame::viewport_callback::ViewportCallback;
use crate::lessons::View;
use gimbal_render::OrbitCamera;
use glam::{DVec2, DVec3};

/// Scroll: points of wheel travel per e-fold of zoom.
const SCROLL_POINTS_PER_E: f64 = 400.0;
/// A press this close to a view's handle (points) drags the handle, not the camera.
const HANDLE_GRAB_POINTS: f64 = 22.0;

/// Fills `rect` with `view` seen through `camera`: drag orbits (or, from
/// the view's handle, moves the handle: its new direction is returned),
/// scroll or pinch zooms, double-click resets the camera. `frame` is the
/// app's frame counter (the GPU side drops targets of views no longer shown).
///
/// For screen readers the view is an image named by `describe(&view)` (asked
/// only while AccessKit is on), and it takes focus: then the arrow keys
/// orbit the camera, and with Shift move the handle.
pub fn viewport(
    ui: &mut egui::Ui,
    rect: egui::Rect,
    view: View,
    camera: &mut OrbitCamera,
    gpu_available: bool,
    frame: u64,
    describe: impl FnOnce(&View) -> String,
) -> (egui::Response, Option<DVec3>) {
    let id = ui.scope_id().with(("viewport", view.id));
    let response = ui.interact(rect, id, egui::Sense::click_and_drag());
    if ui.ctx().accesskit_node_builder(id, |_| ()).is_some() {
        let description = describe(&view);
        let t = crate::words::tr();
        let keys = if view.handle.is_some() {
            t.view_keys
        } else {
            t.view_keys_no_handle
        };
        ui.ctx().accesskit_node_builder(id, |node| {
            use egui::accesskit::{Action, Rect, Role};
            node.set_role(Role::Image);
            node.set_label(description);
            node.set_description(keys);
            node.set_bounds(Rect::new(
                rect.min.x.into(),
                rect.min.y.into(),
                rect.max.x.into(),
                rect.max.y.into(),
            ));
            node.add_action(Action::Focus);
        });
    }
    let keyed_handle = keyboard(ui, &response, view.handle, camera);
    let size = DVec2::new(rect.width().into(), rect.height().into());
    let local = |p: egui::Pos2| DVec2::new((p.x - rect.min.x).into(), (p.y - rect.min.y).into());
    let grab_id = id.with("handle");
    if response.drag_started()
        && let (Some(handle), Some(press)) = (view.handle, ui.input(|i| i.pointer.press_origin()))
        && let Some(on_screen) = camera.viewport_from_world(handle, size)
        && on_screen.distance(local(press)) <= HANDLE_GRAB_POINTS
    {
        ui.data_mut(|d| d.insert_temp(grab_id, handle.length()));
    }
    let grabbed: Option<f64> = ui.data(|d| d.get_temp(grab_id));
    let mut moved = None;
    if response.double_clicked() {
        camera.reset();
    } else if let (Some(radius), true) = (grabbed, response.dragged()) {
        moved = response
            .interact_pointer_pos()
            .and_then(|p| camera.sphere_direction_under(local(p), size, radius));
    } else if response.dragged() {
        let delta = response.drag_delta();
        camera.orbit(DVec2::new(delta.x.into(), delta.y.into()));
    }
    if response.drag_stopped() {
        ui.data_mut(|d| d.remove::<f64>(grab_id));
    }
    moved = moved.or(keyed_handle);
    if let Some(handle) = view.handle
        && (grabbed.is_some() || response.hovered())
        && let Some(p) = ui.input(|i| i.pointer.hover_pos())
        && camera
            .viewport_from_world(handle, size)
            .is_some_and(|h| h.distance(local(p)) <= HANDLE_GRAB_POINTS)
    {
        ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
    }
    if response.contains_pointer() {
        // Without a wheel or pinch these factors are 1: no change.
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        camera.zoom((f64::from(scroll) / SCROLL_POINTS_PER_E).exp() * f64::from(pinch));
    }
    let painter = ui.painter_at(rect);
    if gpu_available {
        let pixels_per_point = ui.ctx().pixels_per_point();
        let size_px =
            [rect.width(), rect.height()].map(|s| (s * pixels_per_point).round().max(1.0) as u32);
        painter.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            ViewportCallback {
                view_id: view.id,
                scene: view.scene,
                camera: *camera,
                size_px,
                frame,
            },
        ));
    } else {
        painter.text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            crate::words::tr().no_gpu,
            egui::FontId::proportional(15.0),
            ui.visuals().warn_fg_color,
        );
    }
    let font = egui::FontId::proportional(16.0);
    let backdrop = ui.visuals().extreme_bg_color.gamma_multiply(0.75);
    for label in &view.labels {
        let on_screen = |p: &glam::DVec3| camera.viewport_from_world(*p, size);
        let place = if label.topmost_of.is_empty() {
            on_screen(&label.position_world)
        } else {
            label
                .topmost_of
                .iter()
                .filter_map(on_screen)
                .filter(|p| p.x > 12.0 && p.x < size.x - 12.0 && p.y > 12.0)
                .min_by(|a, b| a.y.total_cmp(&b.y))
        };
        if let Some(p) = place {
            let at = rect.min + egui::vec2(p.x as f32, p.y as f32);
            let galley = painter.layout_no_wrap(label.text.clone(), font.clone(), label.color);
            let text_rect = egui::Align2::CENTER_CENTER.anchor_size(at, galley.size());
            painter.rect_filled(text_rect.expand(2.0), 4.0, backdrop);
            painter.galley(text_rect.min, galley, label.color);
        }
    }
    if let Some(caption) = &view.caption {
        painter.text(
            rect.center_top() + egui::vec2(0.0, 8.0),
            egui::Align2::CENTER_TOP,
            caption,
            egui::FontId::proportional(16.0),
            ui.visuals().strong_text_color(),
        );
    }
    (response, moved)
}

/// One arrow key's turn of the camera or the handle.
const KEY_STEP_DEG: f64 = 15.0;

/// The arrow keys while the view has focus (egui then leaves them to it,
/// instead of moving the focus): alone they orbit the camera as a drag
/// would, with Shift they turn `handle` about the vertical axis (left,
/// right) or towards and away from it (up, down). Returns the handle's new
/// direction (unit).
fn keyboard(
    ui: &egui::Ui,
    response: &egui::Response,
    handle: Option<DVec3>,
    camera: &mut OrbitCamera,
) -> Option<DVec3> {
    use egui::{Key, Modifiers};
    if !response.has_focus() {
        return None;
    }
    ui.memory_mut(|m| {
        m.set_focus_lock_filter(
            response.id,
            egui::EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                ..Default::default()
            },
        );
    });
    let steps = |modifiers| {
        ui.input_mut(|i| {
            let mut count = |key| f64::from(u8::from(i.consume_key(modifiers, key)));
            DVec2::new(
                count(Key::ArrowRight) - count(Key::ArrowLeft),
                count(Key::ArrowDown) - count(Key::ArrowUp),
            )
        })
    };
    // Shift first: a pattern without Shift also matches a key with it.
    let turn = steps(Modifiers::SHIFT);
    let orbit = steps(Modifiers::NONE);
    if orbit != DVec2::ZERO {
        camera.orbit(orbit * KEY_STEP_DEG.to_radians() / OrbitCamera::RAD_PER_PIXEL);
    }
    let direction = handle?.try_normalize()?;
    if turn == DVec2::ZERO {
        return None;
    }
    let step = KEY_STEP_DEG.to_radians();
    let about_vertical = glam::DQuat::from_rotation_z(turn.x * step);
    // Down tilts away from +z, up towards it; at a pole, about y.
    let tilt_axis = DVec3::Z
        .cross(direction)
        .try_normalize()
        .unwrap_or(DVec3::Y);
    let tilt = glam::DQuat::from_axis_angle(tilt_axis, turn.y * step);
    (about_vertical * tilt * direction).try_normalize()
}

/// `n` parts of `rect`: two side by side (stacked in a tall area), more in
/// the grid whose cells are nearest to square, filled row by row; a last
/// row with fewer views shares the whole width.
#[must_use]
pub fn split(rect: egui::Rect, n: usize) -> Vec<egui::Rect> {
    let n = n.max(1);
    let tall = rect.height() > rect.width() * 1.1;
    let columns = match n {
        1 => 1,
        2 if tall => 1,
        2 => 2,
        _ => (1..=n)
            .min_by(|&a, &b| {
                let squareness = |columns: usize| {
                    let rows = n.div_ceil(columns);
                    let aspect = (rect.width() / columns as f32) / (rect.height() / rows as f32);
                    aspect.ln().abs()
                };
                squareness(a).total_cmp(&squareness(b))
            })
            .unwrap_or(1),
    };
    let rows = n.div_ceil(columns);
    (0..n)
        .map(|i| {
            let (row, column) = (i / columns, i % columns);
            let in_row = if row + 1 == rows {
                n - row * columns
            } else {
                columns
            };
            let x = |c: usize| egui::lerp(rect.x_range(), c as f32 / in_row as f32);
            let y = |r: usize| egui::lerp(rect.y_range(), r as f32 / rows as f32);
            egui::Rect::from_x_y_ranges(x(column)..=x(column + 1), y(row)..=y(row + 1))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn many_views_tile_the_area_in_near_square_cells() {
        let wide = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1200.0, 600.0));
        let cells = split(wide, 7);
        assert_eq!(cells.len(), 7);
        // 4 × 2: cells of 300 × 300.
        assert!(
            (cells[0].width() - 300.0).abs() < 1e-3 && (cells[0].height() - 300.0).abs() < 1e-3
        );
        let tall = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 900.0));
        assert_eq!(split(tall, 2)[1].min, egui::pos2(0.0, 450.0));
        assert_eq!(split(tall, 3)[2].min.y, 600.0, "one column of three");
        assert!(cells.iter().all(|c| wide.contains_rect(*c)));
        // The last row's three share the width: no empty cell.
        assert!((cells[6].width() - 400.0).abs() < 1e-3);
        let area: f32 = cells.iter().map(|c| c.area()).sum();
        assert!((area - wide.area()).abs() < 1.0);
    }
}
