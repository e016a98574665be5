//! The interpolation and reflection gizmos: golden images of two mirror
//! planes, of trails, and of 1 000 ghosts; and that any number of ghosts
//! goes through one draw call, uploaded only when they change. Regenerate
//! with `UPDATE_SNAPSHOTS=1 cargo test -p gimbal_tests --test ghosts_planes_trails`.

use gimbal_math::interpolate::{Arc, Method, interpolate, slerp};
use gimbal_math::quaternion::TwoReflections;
use gimbal_math::rotation::Rotation;
use gimbal_render::{
    Ghost, OrbitCamera, Scene, ScenePlane, SceneRenderer, SceneStyle, SceneTarget, Trail,
};
use gimbal_tests::golden::{Tolerance, assert_matches_golden};
use glam::{DMat4, DQuat, DVec3};

const SIZE: [u32; 2] = [320, 240];

fn half_turn() -> Rotation {
    Rotation::from_axis_angle(DVec3::new(1.0, 1.0, 1.0), 150_f64.to_radians()).expect("valid")
}

/// `count` ghosts along the slerp from the identity to `half_turn`.
fn slerp_ghosts(count: usize, alpha: f32) -> Vec<Ghost> {
    let to = half_turn();
    (0..count)
        .map(|i| {
            let t = i as f64 / (count - 1) as f64;
            let r = slerp(&Rotation::IDENTITY, &to, t, Arc::Short);
            Ghost {
                world_from_object: DMat4::from_quat(r.quat()),
                tint: [0.4, 0.7, 1.0, alpha],
            }
        })
        .collect()
}

/// A square of half-size 1.6 in the plane through the origin with `normal`.
fn mirror(normal: DVec3, color: [f32; 4]) -> ScenePlane {
    ScenePlane {
        world_from_plane: DMat4::from_quat(DQuat::from_rotation_arc(DVec3::Z, normal))
            * DMat4::from_scale(DVec3::splat(1.6)),
        color,
    }
}

/// The object turned by 120° about z, its two mirrors 60° apart, and the
/// ghost of its first reflection.
#[test]
fn two_mirror_planes() {
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let rotation = Rotation::from_axis_angle(DVec3::Z, 120_f64.to_radians()).expect("valid");
    let mirrors = TwoReflections::of(&rotation);
    let reflect =
        |n: DVec3| glam::DMat3::IDENTITY - 2.0 * glam::DMat3::from_cols(n * n.x, n * n.y, n * n.z);
    let scene = Scene {
        world_from_object: DMat4::from_quat(rotation.quat()),
        style: SceneStyle::LIGHT,
        planes: vec![
            mirror(mirrors.first_normal, [0.95, 0.55, 0.15, 0.28]),
            mirror(mirrors.second_normal, [0.25, 0.55, 0.95, 0.28]),
        ],
        ghosts: vec![Ghost {
            world_from_object: DMat4::from_mat3(reflect(mirrors.first_normal)),
            tint: [1.0, 0.8, 0.6, 0.35],
        }],
        ..Scene::default()
    };
    let image = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    assert_matches_golden("mirror_planes", &image, Tolerance::RENDER);
}

/// The path of the body point (1, 0, 0) under slerp (on the unit sphere)
/// and matrix lerp (cutting inside it) from the identity to 150° about
/// (1, 1, 1).
#[test]
fn trails_of_slerp_and_matrix_lerp() {
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let (from, to) = (Rotation::IDENTITY.into(), half_turn().into());
    let trail = |method, color| Trail {
        points_world: (0..=64)
            .map(|i| interpolate(method, &from, &to, f64::from(i) / 64.0).matrix * DVec3::X)
            .collect(),
        color,
        radius: 0.02,
    };
    let scene = Scene {
        world_from_object: DMat4::from_quat(half_turn().quat()),
        trails: vec![
            trail(Method::Slerp, [0.25, 0.6, 1.0, 1.0]),
            trail(Method::MatrixLerp, [0.95, 0.35, 0.2, 1.0]),
        ],
        ..Scene::default()
    };
    let image = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    assert_matches_golden("trails", &image, Tolerance::RENDER);
}

#[test]
fn a_thousand_ghosts() {
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let scene = Scene {
        world_from_object: DMat4::from_quat(half_turn().quat()),
        ghosts: slerp_ghosts(1000, 0.02),
        ..Scene::default()
    };
    let image = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    assert_matches_golden("ghosts_1000", &image, Tolerance::RENDER);
}

/// Ten thousand ghosts are one instanced draw; drawn again unchanged they
/// upload nothing, and a changed path uploads them once more.
#[test]
fn ten_thousand_ghosts_are_one_draw_uploaded_when_they_change() {
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let mut target = SceneTarget::new(&gpu.device, SIZE);
    let mut scene = Scene {
        ghosts: slerp_ghosts(10_000, 0.01),
        ..Scene::default()
    };
    let camera = OrbitCamera::HOME;
    let first = gpu.draw(&mut renderer, &mut target, &scene, &camera);
    assert_eq!(first.ghosts, 10_000);
    assert_eq!(first.ghost_draw_calls, 1);
    let instance_bytes = size_of::<gimbal_render::vertex::MeshInstance>() as u64;
    assert_eq!(first.ghost_bytes_written, 10_000 * instance_bytes);

    scene.world_from_object = DMat4::from_rotation_z(0.5);
    let again = gpu.draw(&mut renderer, &mut target, &scene, &camera);
    assert_eq!(again.ghost_bytes_written, 0, "the ghosts did not change");
    assert_eq!(again.draw_calls, first.draw_calls);

    scene.ghosts = slerp_ghosts(10_000, 0.02);
    let changed = gpu.draw(&mut renderer, &mut target, &scene, &camera);
    assert_eq!(changed.ghost_bytes_written, 10_000 * instance_bytes);
    assert_eq!(changed.ghost_draw_calls, 1);
}
