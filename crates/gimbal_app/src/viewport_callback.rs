//! The viewport's wgpu side, through egui_wgpu's paint callbacks: `prepare`
//! draws the scene into an offscreen target (its own depth and MSAA, which
//! egui's pass does not have), `paint` copies it into egui's pass.

use gimbal_render::{BlitPipeline, OrbitCamera, Scene, SceneRenderer, SceneTarget};

/// GPU state of the viewport, kept in egui_wgpu's callback resources.
pub struct ViewportResources {
    renderer: SceneRenderer,
    blit: BlitPipeline,
    target: Option<(SceneTarget, wgpu::BindGroup)>,
}

impl ViewportResources {
    /// Creates the pipelines for eframe's device and output format.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let device = &render_state.device;
        let resources = Self {
            renderer: SceneRenderer::new(device),
            blit: BlitPipeline::new(device, render_state.target_format),
            target: None,
        };
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(resources);
    }
}

/// One frame of the viewport.
pub struct ViewportCallback {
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
        let stale = resources
            .target
            .as_ref()
            .is_none_or(|(target, _)| target.size() != self.size_px);
        if stale {
            let target = SceneTarget::new(device, self.size_px);
            let bind_group = resources.blit.bind_group(device, &target);
            resources.target = Some((target, bind_group));
        }
        if let Some((target, _)) = &mut resources.target {
            resources.renderer.render(
                device,
                queue,
                egui_encoder,
                target,
                &self.scene,
                &self.camera,
            );
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(ViewportResources {
            blit,
            target: Some((_, bind_group)),
            ..
        }) = callback_resources.get::<ViewportResources>()
        {
            blit.draw(render_pass, bind_group);
        }
    }
}
