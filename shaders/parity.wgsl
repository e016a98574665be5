// GPU parity probe: runs transform.wgsl's functions on N points and writes
// each result to its own texel of two Rgba32Float targets (position, normal),
// so a test can compare them with gimbal_math in f64. It uses only what
// WebGL2 has: vertex attributes, point lists, flat varyings, MRT.

struct Probe {
    // Size of the output images in texels; padded to 16 bytes for uniforms.
    width: u32,
    height: u32,
    _padding: vec2<u32>,
};

@group(0) @binding(0) var<uniform> probe: Probe;

struct VertexIn {
    @location(0) position_local: vec3<f32>,
    @location(1) normal_local: vec3<f32>,
    @location(2) world_from_local_0: vec4<f32>,
    @location(3) world_from_local_1: vec4<f32>,
    @location(4) world_from_local_2: vec4<f32>,
    @location(5) world_from_local_3: vec4<f32>,
    @location(6) normal_world_from_local_0: vec3<f32>,
    @location(7) normal_world_from_local_1: vec3<f32>,
    @location(8) normal_world_from_local_2: vec3<f32>,
};

struct VertexOut {
    @builtin(position) position_clip: vec4<f32>,
    @location(0) @interpolate(flat) p_world: vec4<f32>,
    @location(1) @interpolate(flat) n_world: vec4<f32>,
};

@vertex
fn vs_main(vertex: VertexIn, @builtin(vertex_index) index: u32) -> VertexOut {
    let world_from_local = mat4x4<f32>(
        vertex.world_from_local_0,
        vertex.world_from_local_1,
        vertex.world_from_local_2,
        vertex.world_from_local_3,
    );
    let normal_world_from_local = mat3x3<f32>(
        vertex.normal_world_from_local_0,
        vertex.normal_world_from_local_1,
        vertex.normal_world_from_local_2,
    );
    // Texel (index % width, index / width), at its centre.
    let texel = vec2<f32>(f32(index % probe.width), f32(index / probe.width)) + 0.5;
    let size = vec2<f32>(f32(probe.width), f32(probe.height));
    let ndc = vec2<f32>(texel.x / size.x * 2.0 - 1.0, 1.0 - texel.y / size.y * 2.0);
    var out: VertexOut;
    out.position_clip = vec4<f32>(ndc, 0.0, 1.0);
    out.p_world = vec4<f32>(world_from_local_point(world_from_local, vertex.position_local), 1.0);
    out.n_world = vec4<f32>(world_from_local_normal(normal_world_from_local, vertex.normal_local), 0.0);
    return out;
}

struct FragmentOut {
    @location(0) p_world: vec4<f32>,
    @location(1) n_world: vec4<f32>,
};

@fragment
fn fs_main(in: VertexOut) -> FragmentOut {
    return FragmentOut(in.p_world, in.n_world);
}
