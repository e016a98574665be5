// Lit, instanced triangle meshes: the object, the arrows of axes and bases.
// Prepended with transform.wgsl.

@group(0) @binding(0) var<uniform> camera: Camera;

struct VertexIn {
    @location(0) position_local: vec3<f32>,
    @location(1) normal_local: vec3<f32>,
    @location(2) color: vec4<f32>,
};

// One placement of a mesh: its transform (f64 on the CPU, f32 here) and a tint.
struct InstanceIn {
    @location(3) world_from_local_0: vec4<f32>,
    @location(4) world_from_local_1: vec4<f32>,
    @location(5) world_from_local_2: vec4<f32>,
    @location(6) world_from_local_3: vec4<f32>,
    @location(7) normal_world_from_local_0: vec3<f32>,
    @location(8) normal_world_from_local_1: vec3<f32>,
    @location(9) normal_world_from_local_2: vec3<f32>,
    @location(10) tint: vec4<f32>,
};

struct VertexOut {
    @builtin(position) position_clip: vec4<f32>,
    @location(0) normal_world: vec3<f32>,
    @location(1) color: vec4<f32>,
};

@vertex
fn vs_main(vertex: VertexIn, instance: InstanceIn) -> VertexOut {
    let world_from_local = mat4x4<f32>(
        instance.world_from_local_0,
        instance.world_from_local_1,
        instance.world_from_local_2,
        instance.world_from_local_3,
    );
    let normal_world_from_local = mat3x3<f32>(
        instance.normal_world_from_local_0,
        instance.normal_world_from_local_1,
        instance.normal_world_from_local_2,
    );
    let p_world = world_from_local_point(world_from_local, vertex.position_local);
    var out: VertexOut;
    out.position_clip = camera.clip_from_world * vec4<f32>(p_world, 1.0);
    out.normal_world = world_from_local_normal(normal_world_from_local, vertex.normal_local);
    out.color = vertex.color * instance.tint;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {
    // Culling is off (a reflection flips the winding), so light the face we see.
    var n = in.normal_world * select(-1.0, 1.0, front_facing);
    let len = length(n);
    // A degenerate (fully flattened) normal gets ambient light, not NaN.
    if len > 1e-8 {
        n = n / len;
    }
    let key = max(dot(n, camera.light_dir_world.xyz), 0.0);
    let fill = max(dot(n, -camera.light_dir_world.xyz), 0.0);
    let light = 0.38 + 0.55 * key + 0.12 * fill;
    return vec4<f32>(in.color.rgb * light, in.color.a);
}
