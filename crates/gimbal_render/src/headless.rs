//! Rendering without a window: for golden-image tests, the parity test and
//! figures. Native only.

use crate::camera::OrbitCamera;
use crate::renderer::{FrameStats, SceneRenderer};
use crate::scene::Scene;
use crate::target::SceneTarget;

/// A device and queue with no surface.
#[derive(Debug)]
pub struct HeadlessGpu {
    /// The instance it came from.
    pub instance: wgpu::Instance,
    /// The adapter it runs on.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// What it runs on, for messages (e.g. "llvmpipe" for lavapipe).
    pub adapter_info: wgpu::AdapterInfo,
}

/// Why no headless device could be made.
#[derive(Debug)]
pub enum HeadlessError {
    /// No adapter at all: on Linux without a GPU, install Mesa's lavapipe.
    NoAdapter(wgpu::RequestAdapterError),
    /// The adapter refused a device with WebGL2's limits.
    NoDevice(wgpu::RequestDeviceError),
}

impl std::fmt::Display for HeadlessError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoAdapter(err) => write!(
                f,
                "no GPU adapter ({err}); without a GPU install a software one, \
                 e.g. `apt-get install mesa-vulkan-drivers libvulkan1`"
            ),
            Self::NoDevice(err) => write!(f, "the GPU adapter refused a device: {err}"),
        }
    }
}

impl std::error::Error for HeadlessError {}

impl HeadlessGpu {
    /// A device on the first adapter wgpu finds (`WGPU_BACKEND` may choose),
    /// limited to WebGL2's limits so that whatever works here works on the web.
    pub fn new() -> Result<Self, HeadlessError> {
        pollster::block_on(async {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends: wgpu::Backends::from_env()
                    .unwrap_or(wgpu::Backends::PRIMARY | wgpu::Backends::GL),
                ..wgpu::InstanceDescriptor::new_without_display_handle()
            });
            let adapter = instance
                .request_adapter(&wgpu::RequestAdapterOptions::default())
                .await
                .map_err(HeadlessError::NoAdapter)?;
            let (device, queue) = adapter
                .request_device(&wgpu::DeviceDescriptor {
                    label: Some("gimbal headless"),
                    required_limits: wgpu::Limits::downlevel_webgl2_defaults()
                        .using_resolution(adapter.limits()),
                    ..Default::default()
                })
                .await
                .map_err(HeadlessError::NoDevice)?;
            Ok(Self {
                adapter_info: adapter.get_info(),
                instance,
                adapter,
                device,
                queue,
            })
        })
    }

    /// Copies `texture` (RGBA8, one layer) back to the CPU, rows tightly packed.
    #[must_use]
    pub fn read_rgba8(&self, texture: &wgpu::Texture) -> Vec<u8> {
        self.read_texture(texture, 4)
    }

    /// Copies `texture` (one layer, `bytes_per_texel` wide texels) back to the
    /// CPU, rows tightly packed.
    #[must_use]
    pub fn read_texture(&self, texture: &wgpu::Texture, bytes_per_texel: u32) -> Vec<u8> {
        let readback =
            crate::readback::copy_to_buffer(&self.device, &self.queue, texture, bytes_per_texel);
        readback
            .buffer
            .map_async(wgpu::MapMode::Read, .., |result| {
                result.expect("mapping a readback buffer");
            });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("waiting for the GPU");
        readback.take_pixels().expect("the buffer was just mapped")
    }

    /// Renders `scene` seen by `camera` at `width × height` and returns the
    /// RGBA8 image.
    #[must_use]
    pub fn render_scene(
        &self,
        renderer: &mut SceneRenderer,
        scene: &Scene,
        camera: &OrbitCamera,
        [width, height]: [u32; 2],
    ) -> image::RgbaImage {
        let mut target = SceneTarget::new(&self.device, [width, height]);
        self.draw(renderer, &mut target, scene, camera);
        let [w, h] = target.size();
        image::RgbaImage::from_raw(w, h, self.read_rgba8(target.resolved_texture()))
            .expect("readback has width × height × 4 bytes")
    }

    /// Draws `scene` into `target`, which keeps its buffers for the next
    /// frame as a viewport's does, and submits; returns what was drawn.
    pub fn draw(
        &self,
        renderer: &mut SceneRenderer,
        target: &mut SceneTarget,
        scene: &Scene,
        camera: &OrbitCamera,
    ) -> FrameStats {
        let mut encoder = self.device.create_command_encoder(&Default::default());
        let stats = renderer.render(
            &self.device,
            &self.queue,
            &mut encoder,
            target,
            scene,
            camera,
        );
        self.queue.submit([encoder.finish()]);
        stats
    }
}
