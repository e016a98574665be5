//! The 3D viewport widget: orbit-camera input and the paint callback.

use crate::viewport_callback::ViewportCallback;
use gimbal_render::{OrbitCamera, Scene};
use glam::DVec2;

/// What the viewport keeps between frames.
#[derive(Clone, Debug)]
pub struct ViewportState {
    /// The orbit camera.
    pub camera: OrbitCamera,
    /// False when eframe has no wgpu device (then the viewport says why).
    gpu_available: bool,
}

impl ViewportState {
    /// A viewport at the camera's home view.
    #[must_use]
    pub fn new(gpu_available: bool) -> Self {
        Self {
            camera: OrbitCamera::HOME,
            gpu_available,
        }
    }
}

/// Scroll: points of wheel travel per e-fold of zoom.
const SCROLL_POINTS_PER_E: f64 = 400.0;

/// Fills the available space with the scene seen through `state.camera`:
/// drag orbits, scroll or pinch zooms, double-click resets the view.
pub fn viewport(ui: &mut egui::Ui, state: &mut ViewportState, scene: Scene) -> egui::Response {
    let (rect, response) =
        ui.allocate_exact_size(ui.available_size(), egui::Sense::click_and_drag());
    let camera = &mut state.camera;
    if response.double_clicked() {
        camera.reset();
    } else if response.dragged() {
        let delta = response.drag_delta();
        camera.orbit(DVec2::new(delta.x.into(), delta.y.into()));
    }
    if response.contains_pointer() {
        // Without a wheel or pinch these factors are 1: no change.
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        camera.zoom((f64::from(scroll) / SCROLL_POINTS_PER_E).exp() * f64::from(pinch));
    }
    if state.gpu_available {
        let pixels_per_point = ui.ctx().pixels_per_point();
        let size_px =
            [rect.width(), rect.height()].map(|s| (s * pixels_per_point).round().max(1.0) as u32);
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            ViewportCallback {
                scene,
                camera: *camera,
                size_px,
            },
        ));
    } else {
        ui.painter().text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "The 3D view needs WebGPU or WebGL2, and this device offers neither.",
            egui::FontId::proportional(15.0),
            ui.visuals().warn_fg_color,
        );
    }
    response
}
