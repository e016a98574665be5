//! The offscreen target a scene is drawn into: multisampled colour and depth,
//! resolved into a single-sampled texture that egui shows or a test reads.

/// The resolved texture's format: not sRGB, as egui's window surfaces are
/// not, so the same bytes appear on screen and in golden images.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The depth buffer's format (WebGL2 has it).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// Samples per pixel: 4 is what WebGPU and WebGL2 both guarantee.
pub const SAMPLE_COUNT: u32 = 4;

/// Textures for drawing a scene of one size.
#[derive(Debug)]
pub struct SceneTarget {
    size: [u32; 2],
    msaa_color: wgpu::TextureView,
    depth: wgpu::TextureView,
    resolved: wgpu::Texture,
    resolved_view: wgpu::TextureView,
    /// This view's camera and instance buffers, made by its first render.
    pub(crate) view: Option<crate::renderer::ViewBuffers>,
}

impl SceneTarget {
    /// Allocates a target of `size` pixels (each side at least 1).
    #[must_use]
    pub fn new(device: &wgpu::Device, size: [u32; 2]) -> Self {
        let size = size.map(|s| s.max(1));
        let create = |label, format, sample_count, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width: size[0],
                    height: size[1],
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let attachment = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let msaa_color = create("scene msaa colour", COLOR_FORMAT, SAMPLE_COUNT, attachment);
        let depth = create("scene depth", DEPTH_FORMAT, SAMPLE_COUNT, attachment);
        let resolved = create(
            "scene resolved colour",
            COLOR_FORMAT,
            1,
            attachment | wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_SRC,
        );
        let view = |t: &wgpu::Texture| t.create_view(&wgpu::TextureViewDescriptor::default());
        Self {
            size,
            msaa_color: view(&msaa_color),
            depth: view(&depth),
            resolved_view: view(&resolved),
            resolved,
            view: None,
        }
    }

    /// Width and height in pixels.
    #[must_use]
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// The single-sampled result, for copying out.
    #[must_use]
    pub fn resolved_texture(&self) -> &wgpu::Texture {
        &self.resolved
    }

    /// The single-sampled result, for sampling.
    #[must_use]
    pub fn resolved_view(&self) -> &wgpu::TextureView {
        &self.resolved_view
    }

    pub(crate) fn color_attachment(&self, clear: [f32; 4]) -> wgpu::RenderPassColorAttachment<'_> {
        let [r, g, b, a] = clear.map(f64::from);
        wgpu::RenderPassColorAttachment {
            view: &self.msaa_color,
            depth_slice: None,
            resolve_target: Some(&self.resolved_view),
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                // Only the resolved texture is read afterwards.
                store: wgpu::StoreOp::Discard,
            },
        }
    }

    pub(crate) fn depth_attachment(&self) -> wgpu::RenderPassDepthStencilAttachment<'_> {
        wgpu::RenderPassDepthStencilAttachment {
            view: &self.depth,
            depth_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(1.0),
                store: wgpu::StoreOp::Discard,
            }),
            stencil_ops: None,
        }
    }
}
