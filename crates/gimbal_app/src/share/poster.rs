//! Posters: an embed's first frame drawn offscreen, for `gimbal posters`.
//! Unlike a [`super::figure`] (the views alone, type scaled to the
//! picture), a poster is the whole embed as a page shows it at its box's
//! size: the views, the folded controls and "Open in Gimbal", at the
//! box's CSS size in points and `scale` pixels a point, so that the live
//! figure replaces it without a jump. The app runs its frames here as
//! eframe runs them on the page, on a headless device.

use crate::{AppOptions, Controls, GimbalApp};

/// The most frames a poster waits to settle: a lesson that animates never
/// stops asking for more.
const MOST_FRAMES: usize = 6;

/// What a poster shows, and how large.
#[derive(Clone, Debug, PartialEq)]
pub struct PosterRequest<'a> {
    /// The embed's link, as its `data-gimbal` holds it.
    pub link: &'a str,
    /// Its controls.
    pub controls: Controls,
    /// Its box's size in CSS pixels.
    pub size: [u32; 2],
    /// Pixels a CSS pixel (2 for sharp screens).
    pub scale: f32,
    /// As a reader who prefers dark sees it (when the link does not set
    /// the theme).
    pub dark: bool,
}

impl PosterRequest<'_> {
    /// The poster's size in pixels.
    #[must_use]
    pub fn pixels(&self) -> [u32; 2] {
        self.size
            .map(|side| (side as f32 * self.scale).round() as u32)
    }
}

/// The embed's first settled frame for `request`, light as a page with no
/// preference shows it, or dark as a reader who prefers dark sees it (the
/// link's theme, if it has one, wins either way).
///
/// # Errors
/// A size outside [`super::figure::SIDES`] once scaled, or no GPU adapter.
pub fn render(
    gpu: &gimbal_render::headless::HeadlessGpu,
    request: &PosterRequest<'_>,
) -> Result<image::RgbaImage, String> {
    let pixels = request.pixels();
    super::figure::check_size(pixels)?;
    let format = super::figure::FORMAT;
    let render_state = egui_wgpu::RenderState {
        adapter: gpu.adapter.clone(),
        available_adapters: vec![gpu.adapter.clone()],
        instance: gpu.instance.clone(),
        device: gpu.device.clone(),
        queue: gpu.queue.clone(),
        target_format: format,
        renderer: std::sync::Arc::new(egui::mutex::RwLock::new(egui_wgpu::Renderer::new(
            &gpu.device,
            format,
            egui_wgpu::RendererOptions::PREDICTABLE,
        ))),
    };
    let ctx = egui::Context::default();
    let mut cc = eframe::CreationContext::_new_kittest(ctx.clone());
    cc.wgpu_render_state = Some(render_state.clone());
    let mut frame = eframe::Frame::_new_kittest();
    frame.wgpu_render_state = Some(render_state.clone());
    let mut app = GimbalApp::new(
        &cc,
        AppOptions {
            controls: request.controls,
            link: Some(request.link.to_owned()),
            ..AppOptions::default()
        },
    );
    let points = egui::vec2(request.size[0] as f32, request.size[1] as f32);
    let mut input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, points)),
        system_theme: Some(if request.dark {
            egui::Theme::Dark
        } else {
            egui::Theme::Light
        }),
        max_texture_side: Some(*super::figure::SIDES.end() as usize),
        ..egui::RawInput::default()
    };
    input
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .native_pixels_per_point = Some(request.scale);
    let mut shapes = Vec::new();
    for frame_index in 0..MOST_FRAMES {
        // A second a frame: windows have faded in, as on a page a moment after it starts.
        input.time = Some(frame_index as f64);
        input.predicted_dt = 1.0;
        let mut output = ctx.run_ui(input.clone(), |ui| {
            eframe::App::ui(&mut app, ui, &mut frame);
        });
        super::figure::upload_textures(
            &gpu.device,
            &gpu.queue,
            &mut render_state.renderer.write(),
            &mut output.textures_delta,
        );
        shapes = output.shapes;
        if !ctx.has_requested_repaint() {
            break;
        }
    }
    let texture = super::figure::draw(
        &gpu.device,
        &gpu.queue,
        &mut render_state.renderer.write(),
        &ctx,
        shapes,
        pixels,
        wgpu::Color::WHITE,
    );
    image::RgbaImage::from_raw(pixels[0], pixels[1], gpu.read_rgba8(&texture))
        .ok_or_else(|| "the poster's pixels did not read back".to_owned())
}
