//! The WGSL sources of every pipeline, from the workspace's `shaders/` folder.
//!
//! WGSL has no `#include`, so each pipeline's source is `transform.wgsl`
//! (the shared transform functions) followed by the pipeline's own file.

/// A pipeline's complete WGSL source and the file it comes from.
#[derive(Clone, Copy, Debug)]
pub struct ShaderSource {
    /// The pipeline's file name in `shaders/`, for messages and labels.
    pub file_name: &'static str,
    /// The complete source, shared prelude included.
    pub wgsl: &'static str,
}

macro_rules! with_transform_prelude {
    ($file:literal) => {
        ShaderSource {
            file_name: $file,
            wgsl: concat!(
                include_str!("../../../shaders/transform.wgsl"),
                "\n",
                include_str!(concat!("../../../shaders/", $file))
            ),
        }
    };
}

/// Lit, instanced meshes (`mesh.wgsl`).
pub const MESH: ShaderSource = with_transform_prelude!("mesh.wgsl");
/// World-space lines (`line.wgsl`).
pub const LINE: ShaderSource = with_transform_prelude!("line.wgsl");
/// GPU parity probe (`parity.wgsl`).
pub const PARITY: ShaderSource = with_transform_prelude!("parity.wgsl");
/// Scene-texture blit into egui's pass (`blit.wgsl`).
pub const BLIT: ShaderSource = ShaderSource {
    file_name: "blit.wgsl",
    wgsl: include_str!("../../../shaders/blit.wgsl"),
};

/// Every pipeline's source: what the shader validation test checks.
pub const ALL: &[ShaderSource] = &[MESH, LINE, PARITY, BLIT];

/// The shared prelude's file name, which [`ALL`] does not list on its own.
pub const PRELUDE_FILE_NAME: &str = "transform.wgsl";

impl ShaderSource {
    /// Compiles this source into a shader module on `device`.
    #[must_use]
    pub fn create_module(&self, device: &wgpu::Device) -> wgpu::ShaderModule {
        device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(self.file_name),
            source: wgpu::ShaderSource::Wgsl(self.wgsl.into()),
        })
    }
}
