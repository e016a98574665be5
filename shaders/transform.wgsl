// The GPU half of Gimbal's transforms, shared by every pipeline that places
// geometry: `gimbal_render::shaders` prepends this file to each pipeline's
// source, so the GPU parity test checks exactly the code the viewport runs.
//
// Spaces follow the Rust side: `local` (an object's own frame), `world`
// (z up), `clip` (what the rasterizer wants). Matrices are column-major and
// act on column vectors, as in gimbal_math.

struct Camera {
    clip_from_world: mat4x4<f32>,
    // xyz: unit direction from the scene towards the key light, world space.
    light_dir_world: vec4<f32>,
};

// A point (w = 1): rotated, scaled, sheared and translated; or projected,
// when `world_from_local` is projective (the view lesson draws its object in
// NDC through `clip_from_world`), hence the divide by w.
fn world_from_local_point(world_from_local: mat4x4<f32>, p_local: vec3<f32>) -> vec3<f32> {
    let p = world_from_local * vec4<f32>(p_local, 1.0);
    return p.xyz / p.w;
}

// A surface normal: transformed by the inverse transpose of the linear part
// (computed in f64 on the CPU), so it stays perpendicular under non-uniform
// scale and shear. Not normalised: the fragment stage does that.
fn world_from_local_normal(normal_world_from_local: mat3x3<f32>, n_local: vec3<f32>) -> vec3<f32> {
    return normal_world_from_local * n_local;
}
