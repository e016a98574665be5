//! Static figures: a link's views rendered offscreen by the desktop binary,
//! with no window (`gimbal render`). The views go through the app's own
//! viewport widget, so the picture is the one the app shows, labels and
//! captions included, without the panels; egui draws it into a texture
//! through egui_wgpu, as a window's frame would be. Native only.

use crate::lessons::{Live, by_id};
use crate::state::{State, ThemeChoice};
use crate::viewport::{split, viewport};
use crate::viewport_callback::ViewportResources;
use gimbal_render::headless::HeadlessGpu;

/// The smallest and largest side of a figure, in pixels: the largest is the
/// WebGL2 texture limit the renderer keeps to everywhere.
pub const SIDES: std::ops::RangeInclusive<u32> = 16..=2048;

/// The format egui draws into: plain RGBA, read back as the PNG's bytes.
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Points per pixel that make a figure look like the app on a 1280-wide
/// laptop, scaled: type and lines keep their proportion at any size.
#[must_use]
pub fn pixels_per_point(width_px: u32) -> f32 {
    (width_px as f32 / 1280.0).clamp(1.0, 3.0)
}

/// `state`'s views at `size_px`, as the app draws them: light unless the
/// state asks for the dark theme (paper is white).
///
/// # Errors
/// A size outside [`SIDES`], or no GPU adapter (the message says what to
/// install).
pub fn render(state: &State, size_px: [u32; 2]) -> Result<image::RgbaImage, String> {
    if !size_px.iter().all(|side| SIDES.contains(side)) {
        return Err(format!(
            "a figure is {} to {} pixels on each side, not {}x{}",
            SIDES.start(),
            SIDES.end(),
            size_px[0],
            size_px[1]
        ));
    }
    let gpu = HeadlessGpu::new().map_err(|err| err.to_string())?;
    let mut renderer =
        egui_wgpu::Renderer::new(&gpu.device, FORMAT, egui_wgpu::RendererOptions::PREDICTABLE);
    ViewportResources::insert(&mut renderer, &gpu.device, FORMAT);

    let ctx = egui::Context::default();
    crate::fonts::install(&ctx);
    let dark = state.theme == ThemeChoice::Dark;
    ctx.set_theme(if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    });
    let ppp = pixels_per_point(size_px[0]);
    let points = egui::vec2(size_px[0] as f32, size_px[1] as f32) / ppp;
    let mut input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, points)),
        ..egui::RawInput::default()
    };
    input
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .native_pixels_per_point = Some(ppp);
    let lesson = by_id(&state.lesson);
    let mut camera = state.camera.orbit();
    // Two passes: the first lays out the text, the second draws it settled.
    // Each pass's new textures (the font atlas) go to the GPU as they come.
    let mut shapes = Vec::new();
    for _ in 0..2 {
        let mut output = ctx.run_ui(input.clone(), |ui| {
            let rect = ui.max_rect();
            let views = lesson.views(state, &Live::default(), dark);
            let rects = split(rect, views.len());
            for (view, rect) in views.into_iter().zip(rects) {
                let _ = viewport(ui, rect, view, &mut camera, true, 0);
            }
        });
        upload_textures(&gpu, &mut renderer, &mut output.textures_delta);
        shapes = output.shapes;
    }
    draw(&gpu, &mut renderer, &ctx, shapes, size_px)
}

/// Sends egui's new and changed textures to the GPU and frees the old ones.
fn upload_textures(
    gpu: &HeadlessGpu,
    renderer: &mut egui_wgpu::Renderer,
    delta: &mut egui::TexturesDelta,
) {
    for (id, images) in &delta.set {
        for image in images {
            renderer.update_texture(&gpu.device, &gpu.queue, *id, image);
        }
    }
    for id in &delta.free {
        renderer.free_texture(id);
    }
    delta.clear();
}

/// Tessellates and draws one egui frame into a new texture and reads it back.
fn draw(
    gpu: &HeadlessGpu,
    renderer: &mut egui_wgpu::Renderer,
    ctx: &egui::Context,
    shapes: Vec<egui::epaint::ClippedShape>,
    [width, height]: [u32; 2],
) -> Result<image::RgbaImage, String> {
    let screen = egui_wgpu::ScreenDescriptor {
        size_in_pixels: [width, height],
        pixels_per_point: ctx.pixels_per_point(),
    };
    let triangles = ctx.tessellate(shapes, ctx.pixels_per_point());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    let scene_commands =
        renderer.update_buffers(&gpu.device, &gpu.queue, &mut encoder, &triangles, &screen);
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("figure"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    {
        let mut pass = encoder
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("figure"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                        store: wgpu::StoreOp::Store,
                    },
                    depth_slice: None,
                })],
                ..Default::default()
            })
            .forget_lifetime();
        renderer.render(&mut pass, &triangles, &screen);
    }
    gpu.queue.submit(
        scene_commands
            .into_iter()
            .chain(std::iter::once(encoder.finish())),
    );
    image::RgbaImage::from_raw(width, height, gpu.read_rgba8(&texture))
        .ok_or_else(|| "the figure's pixels did not read back".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_outside_the_range_are_refused_before_any_gpu_work() {
        let err = render(&State::default(), [8, 600]).expect_err("too small");
        assert!(err.contains("16 to 2048"), "{err}");
        assert!(render(&State::default(), [640, 4096]).is_err());
    }

    #[test]
    fn type_scales_with_the_width() {
        assert_eq!(pixels_per_point(640), 1.0);
        assert_eq!(pixels_per_point(2560), 2.0);
        assert_eq!(pixels_per_point(20_000), 3.0);
    }
}
