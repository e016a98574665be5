//! The application: a side panel of controls beside the 3D viewport.

use crate::frame_probe::FrameProbe;
use crate::rotation_panel::{AxisAngles, rotation_panel};
use crate::viewport::{ViewportState, viewport};
use crate::viewport_callback::ViewportResources;
use gimbal_render::{Scene, SceneStyle};

/// How the app starts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AppOptions {
    /// Minimal chrome for an iframe in lecture notes: the viewport fills the
    /// page and the controls fold into a small window.
    pub embed: bool,
    /// Save a screenshot of the first settled frame here, then close (native).
    pub screenshot_to: Option<std::path::PathBuf>,
}

/// The Gimbal app.
pub struct GimbalApp {
    options: AppOptions,
    angles: AxisAngles,
    view: ViewportState,
    scene_toggles: SceneToggles,
    probe: FrameProbe,
    #[cfg(not(target_arch = "wasm32"))]
    screenshot: Option<crate::screenshot::Screenshot>,
}

/// Which parts of the scene are shown.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SceneToggles {
    grid: bool,
    world_axes: bool,
    object_basis: bool,
}

impl GimbalApp {
    /// Sets up the GPU resources of the viewport on eframe's wgpu device.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Self {
        let backend = match &cc.wgpu_render_state {
            Some(render_state) => {
                ViewportResources::install(render_state);
                Some(render_state.adapter.get_info().backend)
            }
            None => None,
        };
        Self {
            #[cfg(not(target_arch = "wasm32"))]
            screenshot: options
                .screenshot_to
                .clone()
                .map(crate::screenshot::Screenshot::new),
            options,
            angles: AxisAngles::default(),
            view: ViewportState::new(backend.is_some()),
            scene_toggles: SceneToggles {
                grid: true,
                world_axes: true,
                object_basis: true,
            },
            probe: FrameProbe::new(backend),
        }
    }

    /// The three slider angles, in degrees.
    #[must_use]
    pub fn angles(&self) -> AxisAngles {
        self.angles
    }

    /// The viewport's camera.
    #[must_use]
    pub fn camera(&self) -> gimbal_render::OrbitCamera {
        self.view.camera
    }

    /// The graphics backend drawing the viewport: `"WebGPU"`, `"WebGL2"`, a
    /// native one (`"vulkan"`, …) or `"none"`.
    #[must_use]
    pub fn backend_name(&self) -> &'static str {
        self.probe.backend_name()
    }

    /// Frames drawn so far (each call of `ui`).
    #[must_use]
    pub fn frames_drawn(&self) -> u64 {
        self.probe.frames
    }

    fn scene(&self, dark_mode: bool) -> Scene {
        let SceneToggles {
            grid,
            world_axes,
            object_basis,
        } = self.scene_toggles;
        Scene {
            world_from_object: self.angles.world_from_object(),
            show_grid: grid,
            show_world_axes: world_axes,
            show_object_basis: object_basis,
            style: if dark_mode {
                SceneStyle::DARK
            } else {
                SceneStyle::LIGHT
            },
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        let slider_rects = rotation_panel(ui, &mut self.angles);
        self.probe.slider_rects = slider_rects;
        ui.separator();
        ui.label(egui::RichText::new("Show").strong());
        let toggles = &mut self.scene_toggles;
        ui.checkbox(&mut toggles.grid, "Ground grid (z = 0)");
        ui.checkbox(&mut toggles.world_axes, "World axes x, y, z");
        ui.checkbox(
            &mut toggles.object_basis,
            "Object's basis (the matrix columns)",
        );
        ui.separator();
        ui.horizontal(|ui| {
            ui.label("Theme");
            theme_switch(ui);
        });
        ui.weak("Drag to orbit · scroll or pinch to zoom · double-click to reset the view");
    }
}

/// System, light or dark, in words (egui's own buttons use emoji that the
/// bundled fonts lack).
fn theme_switch(ui: &mut egui::Ui) {
    let mut preference = ui.ctx().options(|o| o.theme_preference);
    let before = preference;
    for (value, label) in [
        (egui::ThemePreference::System, "System"),
        (egui::ThemePreference::Light, "Light"),
        (egui::ThemePreference::Dark, "Dark"),
    ] {
        ui.selectable_value(&mut preference, value, label);
    }
    if preference != before {
        ui.ctx().set_theme(preference);
    }
}

impl eframe::App for GimbalApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.probe.begin_frame();
        let scene = self.scene(ui.visuals().dark_mode);
        if self.options.embed {
            egui::CentralPanel::no_frame().show(ui, |ui| {
                viewport(ui, &mut self.view, scene);
            });
            egui::Window::new("Rotation")
                .default_open(false)
                .resizable(false)
                .anchor(egui::Align2::LEFT_TOP, egui::vec2(6.0, 6.0))
                .show(ui.ctx(), |ui| self.controls(ui));
        } else {
            egui::Panel::left("controls")
                .resizable(true)
                .default_size(330.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        ui.heading("Gimbal");
                        ui.label("3D rotations, one axis at a time.");
                        ui.separator();
                        self.controls(ui);
                    });
                });
            egui::CentralPanel::no_frame().show(ui, |ui| {
                viewport(ui, &mut self.view, scene);
            });
        }
        self.probe.end_frame();
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(screenshot) = &mut self.screenshot {
            screenshot.update(ui.ctx(), self.probe.frames);
        }
    }
}
