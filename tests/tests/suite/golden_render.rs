//! Offscreen renders of fixed scenes match the committed PNGs in
//! `tests/golden/` within [`Tolerance::RENDER`]. Regenerate with
//! `UPDATE_SNAPSHOTS=1 cargo test -p gimbal_tests --test golden_render`.

use gimbal_math::affine::{rotation_x, rotation_zyx};
use gimbal_render::{OrbitCamera, Scene, SceneRenderer, SceneStyle};
use gimbal_tests::golden::{Tolerance, assert_matches_golden};
use glam::DMat4;

const SIZE: [u32; 2] = [320, 240];

fn render_golden(name: &str, world_from_object: DMat4, style: SceneStyle) {
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let scene = Scene {
        world_from_object,
        style,
        ..Scene::default()
    };
    let image = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    assert_matches_golden(name, &image, Tolerance::RENDER);
}

#[test]
fn identity() {
    render_golden("identity", DMat4::IDENTITY, SceneStyle::DARK);
}

#[test]
fn quarter_turn_about_x() {
    render_golden(
        "rot_x_90",
        rotation_x(90_f64.to_radians()),
        SceneStyle::DARK,
    );
}

#[test]
fn composed_rotation_light_theme() {
    let m = rotation_zyx(
        30_f64.to_radians(),
        (-20_f64).to_radians(),
        60_f64.to_radians(),
    );
    render_golden("rot_zyx_30_-20_60_light", m, SceneStyle::LIGHT);
}

/// The gizmos the lessons build on: gimbal rings (one emphasised, thicker),
/// an arc with its head, a ghost of the object, an emphasised basis arrow,
/// and presentation mode's bold arrows.
#[test]
fn gizmos_rings_arc_ghost_emphasis() {
    use gimbal_render::{Arc, Ghost, Ring};
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let world_from_object = rotation_zyx(0.0, 0.0, 40_f64.to_radians());
    let scene = Scene {
        world_from_object,
        style: SceneStyle::LIGHT,
        bold: true,
        emphasised_basis: Some(0),
        rings: vec![
            Ring {
                world_from_ring: DMat4::IDENTITY,
                radius: 1.9,
                tube_radius: 0.03,
                color: [0.22, 0.42, 0.95, 1.0],
            },
            Ring {
                world_from_ring: rotation_x(90_f64.to_radians()),
                radius: 1.6,
                tube_radius: 0.05,
                color: [1.0, 0.78, 0.15, 1.0],
            },
        ],
        arcs: vec![Arc {
            world_from_arc: DMat4::from_translation(glam::DVec3::new(0.0, 0.0, 0.05)),
            radius: 1.2,
            angle_rad: 40_f64.to_radians(),
            tube_radius: 0.02,
            color: [0.9, 0.2, 0.6, 1.0],
        }],
        ghosts: vec![Ghost {
            world_from_object: DMat4::IDENTITY,
            tint: [1.0, 1.0, 1.0, 0.3],
        }],
        ..Scene::default()
    };
    let image = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    assert_matches_golden("gizmos", &image, Tolerance::RENDER);
}

/// The gizmos of the affine and Rodrigues lessons: arrows (bold and thin,
/// a path of steps), balls for points and for a handle, a circle path and
/// numbered ghosts' translucent copies.
#[test]
fn gizmos_arrows_points_handle_path() {
    use gimbal_render::{Ghost, Ring, SceneArrow, ScenePoint};
    use glam::DVec3;
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let orange = [0.95, 0.55, 0.10, 1.0];
    let scene = Scene {
        world_from_object: DMat4::from_translation(DVec3::new(0.8, 0.4, 0.0)),
        style: SceneStyle::DARK,
        arrows: vec![
            SceneArrow {
                tail_world: DVec3::new(1.0, 0.0, 0.0),
                vector_world: DVec3::new(-1.0, 1.0, 0.0),
                color: orange,
                thin: true,
            },
            SceneArrow {
                tail_world: DVec3::new(0.0, 1.0, 0.0),
                vector_world: DVec3::new(0.8, 0.4, 0.0),
                color: orange,
                thin: true,
            },
            SceneArrow {
                tail_world: DVec3::new(0.8, 1.4, 0.0),
                vector_world: DVec3::new(-1.0, 0.0, 0.6),
                color: [0.70, 0.35, 0.90, 1.0],
                thin: false,
            },
        ],
        points: vec![
            ScenePoint {
                position_world: DVec3::new(0.8, 1.4, 0.0),
                color: orange,
                radius: 0.07,
            },
            ScenePoint {
                position_world: DVec3::new(0.0, 0.0, 1.9),
                color: [0.35, 0.88, 0.90, 1.0],
                radius: 0.11,
            },
        ],
        rings: vec![Ring {
            world_from_ring: DMat4::from_translation(DVec3::new(0.0, 0.0, 0.6)),
            radius: 1.1,
            tube_radius: 0.008,
            color: [0.6, 0.6, 0.6, 1.0],
        }],
        ghosts: vec![
            Ghost {
                world_from_object: DMat4::IDENTITY,
                tint: [1.0, 1.0, 1.0, 0.22],
            },
            Ghost {
                world_from_object: rotation_zyx(0.0, 0.0, 90_f64.to_radians()),
                tint: [1.0, 1.0, 1.0, 0.22],
            },
        ],
        ..Scene::default()
    };
    let image = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    assert_matches_golden("gizmos_points_arrows", &image, Tolerance::RENDER);
}

/// Two renders of the same scene are identical: the goldens can be strict.
#[test]
fn rendering_is_deterministic() {
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let scene = Scene {
        world_from_object: rotation_x(0.3),
        ..Scene::default()
    };
    let a = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    let b = gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE);
    assert!(a == b, "two renders of one scene differ");
}

/// A rotated object really changes the picture (the goldens are not blank).
#[test]
fn rotation_changes_the_picture() {
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let render = |renderer: &mut SceneRenderer, m| {
        let scene = Scene {
            world_from_object: m,
            ..Scene::default()
        };
        gpu.render_scene(renderer, &scene, &OrbitCamera::HOME, SIZE)
    };
    let a = render(&mut renderer, DMat4::IDENTITY);
    let b = render(&mut renderer, rotation_x(1.0));
    let diff = gimbal_tests::golden::difference(&a, &b, 24).expect("same size");
    assert!(
        diff.differing_pixels > diff.total_pixels / 50,
        "only {} pixels changed",
        diff.differing_pixels
    );
}

/// Two views drawn in one submission each show their own scene: their
/// per-frame buffers do not overwrite each other before the GPU reads them.
#[test]
fn two_views_in_one_submission_stay_apart() {
    use gimbal_render::SceneTarget;
    let gpu = gimbal_tests::gpu();
    let mut renderer = SceneRenderer::new(&gpu.device);
    let scenes = [DMat4::IDENTITY, rotation_x(1.2)].map(|m| Scene {
        world_from_object: m,
        ..Scene::default()
    });
    let separately = scenes
        .clone()
        .map(|scene| gpu.render_scene(&mut renderer, &scene, &OrbitCamera::HOME, SIZE));
    let mut targets = [
        SceneTarget::new(&gpu.device, SIZE),
        SceneTarget::new(&gpu.device, SIZE),
    ];
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    for (target, scene) in targets.iter_mut().zip(&scenes) {
        renderer.render(
            &gpu.device,
            &gpu.queue,
            &mut encoder,
            target,
            scene,
            &OrbitCamera::HOME,
        );
    }
    gpu.queue.submit([encoder.finish()]);
    for (target, expected) in targets.iter().zip(&separately) {
        let pixels = gpu.read_rgba8(target.resolved_texture());
        assert!(
            pixels == expected.as_raw().as_slice(),
            "a view shows another view's scene"
        );
    }
}
