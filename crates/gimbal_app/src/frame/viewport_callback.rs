//! The viewport's wgpu side, through egui_wgpu's paint callbacks: `prepare`
//! draws the scene into an offscreen target (its own depth and MSAA, which
//! egui's pass does not have), `paint` copies it into egui's pass. A view
//! whose scene, camera and size are those it last drew is not drawn again:
//! most frames (a hover, a panel, a caret) change only the panels, and on a
//! phone, or in a browser that renders on the CPU, the 3D view is the cost.

use gimbal_render::{BlitPipeline, OrbitCamera, Scene, SceneRenderer, SceneTarget};
use std::collections::HashMap;

/// One view's offscreen target, its blit bind group, the last frame that
/// showed it, and what the target holds.
struct ViewTarget {
    target: SceneTarget,
    bind_group: wgpu::BindGroup,
    last_frame: u64,
    drawn: Option<(Scene, OrbitCamera)>,
}

/// GPU state of the viewports, kept in egui_wgpu's callback resources: one
/// renderer, and a target per view (several lessons show two side by side).
pub struct ViewportResources {
    renderer: SceneRenderer,
    blit: BlitPipeline,
    targets: HashMap<&'static str, ViewTarget>,
}

impl ViewportResources {
    /// Creates the pipelines for eframe's device and output format.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        Self::insert(
            &mut render_state.renderer.write(),
            &render_state.device,
            render_state.target_format,
        );
    }

    /// Creates the pipelines for `device`, blitting into `format`, in the
    /// callback resources of `renderer` (a window's, or a figure's).
    pub fn insert(
        renderer: &mut egui_wgpu::Renderer,
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
    ) {
        renderer.callback_resources.insert(Self {
            renderer: SceneRenderer::new(device),
            blit: BlitPipeline::new(device, format),
            targets: HashMap::new(),
        });
    }
}

/// One frame of one viewport.
pub struct ViewportCallback {
    /// Which view: each keeps its own target.
    pub view_id: &'static str,
    /// The app's frame counter: targets unused for a few frames are freed.
    pub frame: u64,
    /// What to draw.
    pub scene: Scene,
    /// From where.
    pub camera: OrbitCamera,
    /// The viewport's size in physical pixels.
    pub size_px: [u32; 2],
}

impl egui_wgpu::CallbackTrait for ViewportCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(resources) = callback_resources.get_mut::<ViewportResources>() else {
            return Vec::new();
        };
        // A lesson left behind: its views' targets (full-size textures) go.
        let frame = self.frame;
        resources
            .targets
            .retain(|_, view| view.last_frame + 2 >= frame);
        let stale = resources
            .targets
            .get(self.view_id)
            .is_none_or(|view| view.target.size() != self.size_px);
        if stale {
            let target = SceneTarget::new(device, self.size_px);
            let bind_group = resources.blit.bind_group(device, &target);
            resources.targets.insert(
                self.view_id,
                ViewTarget {
                    target,
                    bind_group,
                    last_frame: frame,
                    drawn: None,
                },
            );
        }
        if let Some(view) = resources.targets.get_mut(self.view_id) {
            view.last_frame = frame;
            let unchanged = view
                .drawn
                .as_ref()
                .is_some_and(|(scene, camera)| *scene == self.scene && *camera == self.camera);
            if unchanged {
                return Vec::new();
            }
            resources.renderer.render(
                device,
                queue,
                egui_encoder,
                &mut view.target,
                &self.scene,
                &self.camera,
            );
            view.drawn = Some((self.scene.clone(), self.camera));
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(resources) = callback_resources.get::<ViewportResources>()
            && let Some(view) = resources.targets.get(self.view_id)
        {
            resources.blit.draw(render_pass, &view.bind_group);
        }
    }
}
