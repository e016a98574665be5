//! The vertex-transform WGSL (`shaders/transform.wgsl`, through the parity
//! probe in `shaders/parity.wgsl`) run on the GPU agrees with gimbal_math in
//! f64 for hundreds of random affine transforms.
//!
//! The same probe runs projective matrices, `clip_from_view · view_from_world
//! · world_from_object` of random cameras and projections: the NDC view
//! draws the object through them, and the vertex shader divides by w.
//!
//! Tolerance: each output component may differ from the f64 value by
//! `8 · f32::EPSILON · Σ|terms|`, where the terms are the products summed to
//! make that component (e.g. `|m₀₀ x| + |m₀₁ y| + |m₀₂ z| + |m₀₃|`). That is
//! the error of rounding the inputs to f32 and of four f32 multiply-adds,
//! with a margin; a wrong matrix layout or transform misses it by orders of
//! magnitude.

use bytemuck::{Pod, Zeroable};
use gimbal_math::affine::{rotation_x, rotation_y, rotation_z, scale, shear_z, translation};
use gimbal_render::shaders;
use gimbal_render::vertex::normal_matrix;
use glam::{DMat3, DMat4, DVec3};
use wgpu::util::DeviceExt as _;

const WIDTH: u32 = 64;
const HEIGHT: u32 = 16;
const COUNT: usize = (WIDTH * HEIGHT) as usize;
const TRANSFORMS: usize = COUNT / 2;

/// `parity.wgsl`'s vertex input.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct ProbeVertex {
    position_local: [f32; 3],
    normal_local: [f32; 3],
    world_from_local: [[f32; 4]; 4],
    normal_world_from_local: [[f32; 3]; 3],
}

/// A small, seeded generator (SplitMix64): the cases are the same every run.
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
    fn vec3(&mut self, lo: f64, hi: f64) -> DVec3 {
        DVec3::new(self.range(lo, hi), self.range(lo, hi), self.range(lo, hi))
    }
}

/// A random composition of the lecture's transforms, built in f64.
fn random_transform(rng: &mut Rng) -> DMat4 {
    let tau = std::f64::consts::TAU;
    translation(rng.vec3(-4.0, 4.0))
        * rotation_z(rng.range(-tau, tau))
        * rotation_y(rng.range(-tau, tau))
        * rotation_x(rng.range(-tau, tau))
        * shear_z(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))
        * scale(rng.vec3(0.2, 3.0))
}

fn rgba32f_target(device: &wgpu::Device, label: &str) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: WIDTH,
            height: HEIGHT,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba32Float,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    })
}

/// Runs the probe on `vertices`; returns world positions and normals, one per vertex.
fn run_probe(
    gpu: &gimbal_render::headless::HeadlessGpu,
    vertices: &[ProbeVertex],
) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let device = &gpu.device;
    let module = shaders::PARITY.create_module(device);
    let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("probe"),
        contents: bytemuck::cast_slice(&[WIDTH, HEIGHT, 0, 0]),
        usage: wgpu::BufferUsages::UNIFORM,
    });
    let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("probe vertices"),
        contents: bytemuck::cast_slice(vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("parity"),
        layout: None,
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<ProbeVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![
                    0 => Float32x3, 1 => Float32x3,
                    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
                    6 => Float32x3, 7 => Float32x3, 8 => Float32x3,
                ],
            })],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::PointList,
            ..Default::default()
        },
        depth_stencil: None,
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[
                Some(wgpu::TextureFormat::Rgba32Float.into()),
                Some(wgpu::TextureFormat::Rgba32Float.into()),
            ],
        }),
        multiview_mask: None,
        cache: None,
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("probe"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: uniform.as_entire_binding(),
        }],
    });
    let positions = rgba32f_target(device, "positions");
    let normals = rgba32f_target(device, "normals");
    let views = [&positions, &normals].map(|t| t.create_view(&Default::default()));
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let attachment = |view| {
            Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color {
                        r: f64::NAN,
                        g: f64::NAN,
                        b: f64::NAN,
                        a: f64::NAN,
                    }),
                    store: wgpu::StoreOp::Store,
                },
            })
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("parity"),
            color_attachments: &[attachment(&views[0]), attachment(&views[1])],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.set_vertex_buffer(0, vertex_buffer.slice(..));
        pass.draw(0..vertices.len() as u32, 0..1);
    }
    gpu.queue.submit([encoder.finish()]);
    let read =
        |t: &wgpu::Texture| bytemuck::pod_collect_to_vec::<u8, [f32; 4]>(&gpu.read_texture(t, 16));
    (read(&positions), read(&normals))
}

/// `8 ε Σ|terms|` per component of `m · v` (v with its w).
fn tolerance(m: &DMat4, v: glam::DVec4) -> DVec3 {
    let abs = DMat4::from_cols(
        m.x_axis.abs(),
        m.y_axis.abs(),
        m.z_axis.abs(),
        m.w_axis.abs(),
    );
    (abs * v.abs()).truncate() * (8.0 * f64::from(f32::EPSILON))
}

#[test]
fn gpu_transforms_match_gimbal_math() {
    let gpu = gimbal_tests::gpu();
    let mut rng = Rng(0x6A4D_BA11);
    let mut vertices = Vec::with_capacity(COUNT);
    let mut cases = Vec::with_capacity(COUNT);
    for _ in 0..TRANSFORMS {
        let world_from_local = random_transform(&mut rng);
        for _ in 0..COUNT / TRANSFORMS {
            let p = rng.vec3(-3.0, 3.0);
            let n = rng.vec3(-1.0, 1.0).try_normalize().unwrap_or(DVec3::Z);
            vertices.push(ProbeVertex {
                position_local: p.as_vec3().to_array(),
                normal_local: n.as_vec3().to_array(),
                world_from_local: world_from_local.as_mat4().to_cols_array_2d(),
                normal_world_from_local: normal_matrix(world_from_local)
                    .as_mat3()
                    .to_cols_array_2d(),
            });
            cases.push((world_from_local, p, n));
        }
    }
    let (positions, normals) = run_probe(&gpu, &vertices);

    let mut failures = Vec::new();
    let mut worst_ratio = 0.0_f64;
    for (i, (m, p, n)) in cases.iter().enumerate() {
        let normal_m = DMat4::from_mat3(normal_matrix(*m));
        let checks = [
            (
                "position",
                m.transform_point3(*p),
                tolerance(m, p.extend(1.0)),
                positions[i],
            ),
            (
                "normal",
                DMat3::from_mat4(normal_m) * *n,
                tolerance(&normal_m, n.extend(0.0)),
                normals[i],
            ),
        ];
        for (what, expected, tol, got) in checks {
            let got = DVec3::new(got[0].into(), got[1].into(), got[2].into());
            let err = (got - expected).abs();
            worst_ratio =
                worst_ratio.max((err / tol.max(DVec3::splat(f64::MIN_POSITIVE))).max_element());
            if !(err.cmple(tol).all()) {
                failures.push(format!(
                    "case {i} {what}: gpu {got}, f64 {expected}, error {err}, allowed {tol}"
                ));
            }
        }
    }
    report("parity", "values", &failures, 2 * COUNT, worst_ratio, &gpu);
}

/// `8 ε Σ|terms|` for all four components of `m · v`.
fn tolerance4(m: &DMat4, v: glam::DVec4) -> glam::DVec4 {
    let abs = DMat4::from_cols(
        m.x_axis.abs(),
        m.y_axis.abs(),
        m.z_axis.abs(),
        m.w_axis.abs(),
    );
    (abs * v.abs()) * (8.0 * f64::from(f32::EPSILON))
}

/// A random camera and projection, as the view lesson makes them.
fn random_clip_from_world(rng: &mut Rng) -> DMat4 {
    use gimbal_math::view::{Camera, DepthRange, Projection};
    loop {
        let camera = Camera::new(
            rng.vec3(-8.0, 8.0),
            rng.vec3(-2.0, 2.0),
            rng.vec3(-1.0, 1.0),
        );
        let near = rng.range(0.05, 2.0);
        let far = near + rng.range(0.5, 200.0);
        let aspect = rng.range(0.5, 2.5);
        let projection = if rng.next_f64() < 0.7 {
            Projection::Perspective {
                fovy_rad: rng.range(10.0, 150.0).to_radians(),
                aspect,
                near,
                far,
            }
        } else {
            Projection::Orthographic {
                half_height: rng.range(0.5, 10.0),
                aspect,
                near,
                far,
            }
        };
        let depth = if rng.next_f64() < 0.5 {
            DepthRange::NegativeOneToOne
        } else {
            DepthRange::ZeroToOne
        };
        if let (Ok(camera), Ok(p)) = (camera, projection.clip_from_view(depth)) {
            return p * camera.view_from_world();
        }
    }
}

#[test]
fn gpu_projections_match_gimbal_math() {
    let gpu = gimbal_tests::gpu();
    let mut rng = Rng(0x0050_1EC7);
    let mut vertices = Vec::with_capacity(COUNT);
    let mut cases = Vec::with_capacity(COUNT);
    while cases.len() < COUNT {
        let m = random_clip_from_world(&mut rng) * random_transform(&mut rng);
        for _ in 0..COUNT / TRANSFORMS {
            // A point in front of the eye, as the NDC view draws only an
            // object wholly in front (w > 0).
            let p = rng.vec3(-3.0, 3.0);
            let v = m * p.extend(1.0);
            if v.w < 0.05 || cases.len() == COUNT {
                continue;
            }
            vertices.push(ProbeVertex {
                position_local: p.as_vec3().to_array(),
                normal_local: [0.0, 0.0, 1.0],
                world_from_local: m.as_mat4().to_cols_array_2d(),
                normal_world_from_local: normal_matrix(m).as_mat3().to_cols_array_2d(),
            });
            cases.push((m, p));
        }
    }
    let (positions, _) = run_probe(&gpu, &vertices);
    let mut failures = Vec::new();
    let mut worst_ratio = 0.0_f64;
    for (i, (m, p)) in cases.iter().enumerate() {
        let v = *m * p.extend(1.0);
        let expected = v.truncate() / v.w;
        // d(x/w) = (dx − (x/w) dw) / w, and the division's own rounding.
        let t = tolerance4(m, p.extend(1.0));
        let eps = f64::from(f32::EPSILON);
        let tol = (t.truncate() + expected.abs() * t.w) / v.w.abs() + expected.abs() * (2.0 * eps);
        let got = DVec3::new(
            positions[i][0].into(),
            positions[i][1].into(),
            positions[i][2].into(),
        );
        let err = (got - expected).abs();
        worst_ratio =
            worst_ratio.max((err / tol.max(DVec3::splat(f64::MIN_POSITIVE))).max_element());
        if !err.cmple(tol).all() {
            failures.push(format!(
                "case {i}: gpu {got}, f64 {expected}, error {err}, allowed {tol}"
            ));
        }
    }
    report(
        "projective parity",
        "projected points",
        &failures,
        COUNT,
        worst_ratio,
        &gpu,
    );
}

/// Fails with the first failures, if any; says how close the worst came.
fn report(
    test: &str,
    what: &str,
    failures: &[String],
    total: usize,
    worst_ratio: f64,
    gpu: &gimbal_render::headless::HeadlessGpu,
) {
    assert!(
        failures.is_empty(),
        "{} of {total} {what} outside tolerance on {}:\n{}",
        failures.len(),
        gpu.adapter_info.name,
        failures
            .iter()
            .take(10)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
    // The bound is meant to be tight enough to mean something.
    assert!(
        worst_ratio > 0.0,
        "every value exact: the probe did not run"
    );
    eprintln!("{test}: {total} {what}, worst error {worst_ratio:.3} of the bound");
}
