//! Draws a [`Scene`] into a [`SceneTarget`]: the pipelines, the static meshes
//! and the per-frame buffers.

use crate::camera::OrbitCamera;
use crate::figure::letter_f;
use crate::grid::ground_grid;
use crate::mesh::Mesh;
use crate::scene::{DrawList, Scene, SceneStyle};
use crate::shaders;
use crate::target::{COLOR_FORMAT, DEPTH_FORMAT, SAMPLE_COUNT, SceneTarget};
use crate::vertex::{LineVertex, MeshInstance, MeshVertex};
use bytemuck::{Pod, Zeroable};
use wgpu::util::DeviceExt as _;

/// `transform.wgsl`'s `Camera` uniform.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct CameraUniform {
    clip_from_world: [[f32; 4]; 4],
    light_dir_world: [f32; 4],
}

/// A mesh uploaded once.
#[derive(Debug)]
struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

impl GpuMesh {
    fn new(device: &wgpu::Device, label: &str, mesh: &Mesh) -> Self {
        let init = |contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage,
            })
        };
        Self {
            vertices: init(
                bytemuck::cast_slice(&mesh.vertices),
                wgpu::BufferUsages::VERTEX,
            ),
            indices: init(
                bytemuck::cast_slice(&mesh.indices),
                wgpu::BufferUsages::INDEX,
            ),
            index_count: u32::try_from(mesh.indices.len()).expect("small meshes"),
        }
    }
}

/// The ground grid's line vertices, rebuilt when the theme changes.
#[derive(Debug)]
struct GridBuffer {
    style: SceneStyle,
    vertices: wgpu::Buffer,
    vertex_count: u32,
}

/// A view's own per-frame buffers: its camera and its instances. They live
/// in the [`SceneTarget`], so that several viewports drawn in one submission
/// do not overwrite each other's data before the GPU reads it.
#[derive(Debug)]
pub(crate) struct ViewBuffers {
    camera_buffer: wgpu::Buffer,
    camera_bind_group: wgpu::BindGroup,
    instances: InstanceBuffer,
    /// Ghosts apart: there may be thousands, and they change only when the
    /// path does, so they are uploaded only then.
    ghosts: InstanceBuffer,
    /// The ghosts last uploaded.
    ghosts_uploaded: Vec<MeshInstance>,
    /// None of them reflects (all keep the mesh's winding), so their back
    /// faces can be culled: half the fragments, where thousands overlap.
    ghosts_keep_winding: bool,
}

/// A vertex buffer of instances that grows as needed.
#[derive(Debug)]
struct InstanceBuffer {
    buffer: wgpu::Buffer,
    capacity: usize,
}

impl InstanceBuffer {
    fn new(device: &wgpu::Device, capacity: usize) -> Self {
        Self {
            buffer: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("mesh instances"),
                size: (capacity * size_of::<MeshInstance>()) as u64,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
            capacity,
        }
    }

    /// Writes `instances` from the start, growing first if they do not fit;
    /// returns the bytes written.
    fn write(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        instances: &[MeshInstance],
    ) -> u64 {
        if instances.len() > self.capacity {
            *self = Self::new(device, instances.len().next_power_of_two());
        }
        let bytes: &[u8] = bytemuck::cast_slice(instances);
        queue.write_buffer(&self.buffer, 0, bytes);
        bytes.len() as u64
    }
}

/// What one [`SceneRenderer::render`] did, for tests and benchmarks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameStats {
    /// Draw calls recorded, the grid's included.
    pub draw_calls: u32,
    /// Of those, the ones that drew ghosts (one, whatever their number).
    pub ghost_draw_calls: u32,
    /// Ghosts drawn.
    pub ghosts: u32,
    /// Bytes of ghost instances uploaded (0 when they did not change).
    pub ghost_bytes_written: u64,
}

/// Everything needed to draw scenes on one device; one per device, any
/// number of targets.
#[derive(Debug)]
pub struct SceneRenderer {
    mesh_pipeline: wgpu::RenderPipeline,
    ghost_pipeline: wgpu::RenderPipeline,
    /// Translucent with back faces culled, for ghosts that all keep their winding.
    culled_ghost_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    camera_layout: wgpu::BindGroupLayout,
    figure: GpuMesh,
    cylinder: GpuMesh,
    cone: GpuMesh,
    sphere: GpuMesh,
    square: GpuMesh,
    grid: Option<GridBuffer>,
}

const ARROW_SEGMENTS: u32 = 24;

impl SceneRenderer {
    /// Builds the pipelines and meshes on `device`.
    #[must_use]
    pub fn new(device: &wgpu::Device) -> Self {
        let camera_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("camera"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(size_of::<CameraUniform>() as u64),
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&camera_layout)],
            immediate_size: 0,
        });
        let mesh_module = shaders::MESH.create_module(device);
        let mesh_buffers = [Some(MeshVertex::LAYOUT), Some(MeshInstance::LAYOUT)];
        let mesh_pipeline = scene_pipeline(
            device,
            &layout,
            &mesh_module,
            &mesh_buffers,
            wgpu::PrimitiveTopology::TriangleList,
            Opacity::Opaque,
        );
        let ghost_pipeline = scene_pipeline(
            device,
            &layout,
            &mesh_module,
            &mesh_buffers,
            wgpu::PrimitiveTopology::TriangleList,
            Opacity::Translucent,
        );
        let culled_ghost_pipeline = scene_pipeline(
            device,
            &layout,
            &mesh_module,
            &mesh_buffers,
            wgpu::PrimitiveTopology::TriangleList,
            Opacity::TranslucentFrontFaces,
        );
        let line_pipeline = scene_pipeline(
            device,
            &layout,
            &shaders::LINE.create_module(device),
            &[Some(LineVertex::LAYOUT)],
            wgpu::PrimitiveTopology::LineList,
            Opacity::Opaque,
        );
        let white = [1.0; 4];
        Self {
            mesh_pipeline,
            ghost_pipeline,
            culled_ghost_pipeline,
            line_pipeline,
            camera_layout,
            figure: GpuMesh::new(device, "letter F", &letter_f()),
            cylinder: GpuMesh::new(
                device,
                "unit cylinder",
                &Mesh::cylinder(ARROW_SEGMENTS, white),
            ),
            cone: GpuMesh::new(device, "unit cone", &Mesh::cone(ARROW_SEGMENTS, white)),
            sphere: GpuMesh::new(device, "unit sphere", &Mesh::sphere(12, 24, white)),
            square: GpuMesh::new(device, "unit square", &Mesh::square(white)),
            grid: None,
        }
    }

    fn view_buffers(&self, device: &wgpu::Device) -> ViewBuffers {
        let camera_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("camera"),
            size: size_of::<CameraUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let camera_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("camera"),
            layout: &self.camera_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: camera_buffer.as_entire_binding(),
            }],
        });
        ViewBuffers {
            camera_buffer,
            camera_bind_group,
            instances: InstanceBuffer::new(device, 64),
            ghosts: InstanceBuffer::new(device, 1),
            ghosts_uploaded: Vec::new(),
            ghosts_keep_winding: true,
        }
    }

    /// Records the drawing of `scene`, seen by `camera`, into `target`. The
    /// target keeps its own camera and instance buffers, so any number of
    /// targets can be drawn before one submit.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        target: &mut SceneTarget,
        scene: &Scene,
        camera: &OrbitCamera,
    ) -> FrameStats {
        let mut view = target
            .view
            .take()
            .unwrap_or_else(|| self.view_buffers(device));
        let [width, height] = target.size();
        let aspect = f64::from(width) / f64::from(height);
        let uniform = CameraUniform {
            clip_from_world: camera.clip_from_world(aspect).as_mat4().to_cols_array_2d(),
            light_dir_world: camera.light_dir_world().extend(0.0).as_vec4().to_array(),
        };
        queue.write_buffer(&view.camera_buffer, 0, bytemuck::bytes_of(&uniform));

        let DrawList {
            figure,
            cylinders,
            cones,
            spheres,
            planes,
            moving_ghosts,
            ghosts,
        } = scene.draw_list();
        let all: Vec<MeshInstance> = [
            figure.as_slice(),
            &cylinders,
            &cones,
            &spheres,
            &planes,
            &moving_ghosts,
        ]
        .concat();
        view.instances.write(device, queue, &all);
        let mut stats = FrameStats {
            ghosts: u32::try_from(ghosts.len()).expect("fewer than 2³² ghosts"),
            ..FrameStats::default()
        };
        if ghosts != view.ghosts_uploaded {
            stats.ghost_bytes_written = view.ghosts.write(device, queue, &ghosts);
            view.ghosts_keep_winding = ghosts
                .iter()
                .all(|g| glam::Mat4::from_cols_array_2d(&g.world_from_local).determinant() > 1e-9);
            view.ghosts_uploaded = ghosts;
        }
        self.update_grid(device, &scene.style);

        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene"),
            color_attachments: &[Some(target.color_attachment(scene.style.background))],
            depth_stencil_attachment: Some(target.depth_attachment()),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &view.camera_bind_group, &[]);
        if let Some(grid) = self.grid.as_ref().filter(|_| scene.show_grid) {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, grid.vertices.slice(..));
            pass.draw(0..grid.vertex_count, 0..1);
            stats.draw_calls += 1;
        }
        let mut first = 0_u32;
        // Opaque first; the planes and ghosts blend over what is already
        // drawn and write no depth, so they never hide each other or the object.
        for (pipeline, mesh, count) in [
            (&self.mesh_pipeline, &self.figure, figure.len()),
            (&self.mesh_pipeline, &self.cylinder, cylinders.len()),
            (&self.mesh_pipeline, &self.cone, cones.len()),
            (&self.mesh_pipeline, &self.sphere, spheres.len()),
            (&self.ghost_pipeline, &self.square, planes.len()),
            (&self.ghost_pipeline, &self.figure, moving_ghosts.len()),
        ] {
            let count = u32::try_from(count).expect("few instances");
            if count > 0 {
                pass.set_pipeline(pipeline);
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_vertex_buffer(1, view.instances.buffer.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, first..first + count);
                stats.draw_calls += 1;
            }
            first += count;
        }
        if stats.ghosts > 0 {
            // Every ghost in one instanced draw, from their own buffer.
            pass.set_pipeline(if view.ghosts_keep_winding {
                &self.culled_ghost_pipeline
            } else {
                &self.ghost_pipeline
            });
            pass.set_vertex_buffer(0, self.figure.vertices.slice(..));
            pass.set_vertex_buffer(1, view.ghosts.buffer.slice(..));
            pass.set_index_buffer(self.figure.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.figure.index_count, 0, 0..stats.ghosts);
            stats.draw_calls += 1;
            stats.ghost_draw_calls += 1;
        }
        drop(pass);
        target.view = Some(view);
        stats
    }

    fn update_grid(&mut self, device: &wgpu::Device, style: &SceneStyle) {
        if self.grid.as_ref().is_some_and(|grid| grid.style == *style) {
            return;
        }
        let lines = ground_grid(4.0, 0.5, 2, style.grid_minor, style.grid_major);
        self.grid = Some(GridBuffer {
            style: *style,
            vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("ground grid"),
                contents: bytemuck::cast_slice(&lines),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            vertex_count: u32::try_from(lines.len()).expect("small grid"),
        });
    }
}

/// Whether a pipeline writes depth and replaces colour, or blends.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Opacity {
    Opaque,
    Translucent,
    /// Translucent, back faces culled (only for what no reflection flips).
    TranslucentFrontFaces,
}

/// A depth-tested, multisampled pipeline into [`SceneTarget`]'s formats.
fn scene_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
    topology: wgpu::PrimitiveTopology,
    opacity: Opacity,
) -> wgpu::RenderPipeline {
    let translucent = opacity != Opacity::Opaque;
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("scene"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers,
        },
        primitive: wgpu::PrimitiveState {
            topology,
            // No culling unless asked: a reflecting transform flips the winding.
            cull_mode: (opacity == Opacity::TranslucentFrontFaces).then_some(wgpu::Face::Back),
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(!translucent),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: SAMPLE_COUNT,
            ..Default::default()
        },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: COLOR_FORMAT,
                blend: translucent.then_some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
