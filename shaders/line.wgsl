// Unlit world-space lines: the ground grid. Prepended with transform.wgsl.

@group(0) @binding(0) var<uniform> camera: Camera;

struct VertexIn {
    @location(0) position_world: vec3<f32>,
    @location(1) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) position_clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_main(vertex: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.position_clip = camera.clip_from_world * vec4<f32>(vertex.position_world, 1.0);
    out.color = vertex.color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.color;
}
