//! Static figures: a state's views rendered offscreen at a chosen size, for
//! `gimbal render` (no window) and the app's "Save image". The views go
//! through the app's own viewport widget, so the picture is the one the app
//! shows, labels and captions included, without the panels; egui draws it
//! into a texture through egui_wgpu, as a window's frame would be.
//! [`draw_figure`] works on any device (the web app's own); [`render`] is
//! the desktop's, on a headless one, read back at once.

use crate::frame::viewport::{split, viewport};
use crate::frame::viewport_callback::ViewportResources;
use crate::lessons::{Live, by_id};
use crate::link::state::{State, ThemeChoice};

/// The smallest and largest side of a figure, in pixels: the largest is the
/// WebGL2 texture limit the renderer keeps to everywhere.
pub const SIDES: std::ops::RangeInclusive<u32> = 16..=2048;

/// `size` scaled down, if need be, to fit [`SIDES`] with its shape kept
/// (a projector's window at twice its pixels, as a page keeps for print,
/// is wider than a figure may be), then each side at least the smallest.
#[must_use]
pub fn within_sides([width, height]: [u32; 2]) -> [u32; 2] {
    let longest = width.max(height).max(1);
    let most = *SIDES.end();
    let fit = |side: u32| {
        let side = if longest > most {
            // At most `most`: `side` ≤ `longest`.
            u32::try_from(u64::from(side) * u64::from(most) / u64::from(longest)).unwrap_or(most)
        } else {
            side
        };
        side.max(*SIDES.start())
    };
    [fit(width), fit(height)]
}

/// The format egui draws into: plain RGBA, read back as the PNG's bytes.
pub(crate) const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Points per pixel that make a figure look like the app on a 1280-wide
/// laptop, scaled: type and lines keep their proportion at any size.
#[must_use]
pub fn pixels_per_point(width_px: u32) -> f32 {
    (width_px as f32 / 1280.0).clamp(1.0, 3.0)
}

/// What a figure looks like beyond its views.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Look {
    /// No background: the views' clear colour and the page are transparent,
    /// for a figure laid over a slide's own colour.
    pub transparent: bool,
}

/// `Ok` if `size_px` is within [`SIDES`] each way.
///
/// # Errors
/// Which size was asked and what is allowed.
pub fn check_size(size_px: [u32; 2]) -> Result<(), String> {
    if size_px.iter().all(|side| SIDES.contains(side)) {
        Ok(())
    } else {
        Err(crate::words::fill(
            crate::words::tr().figure_size,
            &[
                &SIDES.start().to_string(),
                &SIDES.end().to_string(),
                &size_px[0].to_string(),
                &size_px[1].to_string(),
            ],
        ))
    }
}

/// `state`'s views at `size_px`, as the app draws them: light unless the
/// state asks for the dark theme (paper is white).
///
/// # Errors
/// A size outside [`SIDES`], or no GPU adapter (the message says what to
/// install).
#[cfg(not(target_arch = "wasm32"))]
pub fn render(state: &State, size_px: [u32; 2], look: Look) -> Result<image::RgbaImage, String> {
    check_size(size_px)?;
    let gpu = gimbal_render::headless::HeadlessGpu::new().map_err(|err| err.to_string())?;
    let texture = draw_figure(&gpu.device, &gpu.queue, state, size_px, look);
    image::RgbaImage::from_raw(size_px[0], size_px[1], gpu.read_rgba8(&texture))
        .ok_or_else(|| "the figure's pixels did not read back".to_owned())
}

/// Draws `state`'s views at `size_px` (within [`SIDES`]) into a new RGBA
/// texture on `device`, which can be copied from, in the language in use. The commands are
/// submitted to `queue`.
#[must_use]
pub fn draw_figure(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    state: &State,
    size_px: [u32; 2],
    look: Look,
) -> wgpu::Texture {
    let mut renderer =
        egui_wgpu::Renderer::new(device, FORMAT, egui_wgpu::RendererOptions::PREDICTABLE);
    ViewportResources::insert(&mut renderer, device, FORMAT);

    let ctx = egui::Context::default();
    crate::words::fonts::install(&ctx);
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
            let mut views = lesson.views(state, &Live::default(), dark);
            if look.transparent {
                for view in &mut views {
                    // Premultiplied: no colour where nothing is drawn.
                    view.scene.style.background = [0.0; 4];
                }
            }
            let rects = split(rect, views.len());
            for (view, rect) in views.into_iter().zip(rects) {
                let _ = viewport(ui, rect, view, &mut camera, true, 0, |_| String::new());
            }
        });
        upload_textures(device, queue, &mut renderer, &mut output.textures_delta);
        shapes = output.shapes;
    }
    let clear = if look.transparent {
        wgpu::Color::TRANSPARENT
    } else {
        wgpu::Color::WHITE
    };
    draw(device, queue, &mut renderer, &ctx, shapes, size_px, clear)
}

/// Sends egui's new and changed textures to the GPU and frees the old ones.
pub(crate) fn upload_textures(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    renderer: &mut egui_wgpu::Renderer,
    delta: &mut egui::TexturesDelta,
) {
    for (id, images) in &delta.set {
        for image in images {
            renderer.update_texture(device, queue, *id, image);
        }
    }
    for id in &delta.free {
        renderer.free_texture(id);
    }
    delta.clear();
}

/// Tessellates and draws one egui frame into a new texture, on `clear`.
pub(crate) fn draw(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    renderer: &mut egui_wgpu::Renderer,
    ctx: &egui::Context,
    shapes: Vec<egui::epaint::ClippedShape>,
    [width, height]: [u32; 2],
    clear: wgpu::Color,
) -> wgpu::Texture {
    let screen = egui_wgpu::ScreenDescriptor {
        size_in_pixels: [width, height],
        pixels_per_point: ctx.pixels_per_point(),
    };
    let triangles = ctx.tessellate(shapes, ctx.pixels_per_point());
    let mut encoder = device.create_command_encoder(&Default::default());
    let scene_commands = renderer.update_buffers(device, queue, &mut encoder, &triangles, &screen);
    let texture = device.create_texture(&wgpu::TextureDescriptor {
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
                        load: wgpu::LoadOp::Clear(clear),
                        store: wgpu::StoreOp::Store,
                    },
                    depth_slice: None,
                })],
                ..Default::default()
            })
            .forget_lifetime();
        renderer.render(&mut pass, &triangles, &screen);
    }
    queue.submit(
        scene_commands
            .into_iter()
            .chain(std::iter::once(encoder.finish())),
    );
    texture
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_size_fits_the_sides_with_its_shape_kept() {
        assert_eq!(within_sides([1560, 840]), [1560, 840]);
        // A projector's window at twice its pixels.
        assert_eq!(within_sides([3840, 2160]), [2048, 1152]);
        assert_eq!(within_sides([1000, 4096]), [500, 2048]);
        assert_eq!(within_sides([0, 10]), [16, 16]);
        assert_eq!(within_sides([40_000, 10]), [2048, 16]);
    }

    #[test]
    #[cfg(not(target_arch = "wasm32"))]
    fn sizes_outside_the_range_are_refused_before_any_gpu_work() {
        let err = render(&State::default(), [8, 600], Look::default()).expect_err("too small");
        assert!(err.contains("16 to 2048"), "{err}");
        assert!(check_size([640, 4096]).is_err());
        assert!(check_size([16, 2048]).is_ok());
    }

    #[test]
    fn type_scales_with_the_width() {
        assert_eq!(pixels_per_point(640), 1.0);
        assert_eq!(pixels_per_point(2560), 2.0);
        assert_eq!(pixels_per_point(20_000), 3.0);
    }
}
