//! The whole app, its wgpu viewport included, driven and snapshotted with
//! egui_kittest on the software rasterizer (lavapipe).
//! Regenerate with `UPDATE_SNAPSHOTS=1 cargo test -p gimbal_app`.

#![cfg(not(target_arch = "wasm32"))]

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use egui_kittest::{Harness, SnapshotOptions};
use gimbal_app::{AppOptions, GimbalApp};

fn harness(theme: egui::Theme) -> Harness<'static, GimbalApp> {
    Harness::builder()
        .with_size(egui::vec2(900.0, 560.0))
        .with_theme(theme)
        .wgpu()
        .build_eframe(move |cc| GimbalApp::new(cc, AppOptions::default()))
}

/// UI snapshots: text antialiasing may differ by a little on other rasterizers.
fn snapshot_options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(0.6).max_failed_pixels(120)
}

#[test]
fn app_starts_with_identity_and_draws_the_scene() {
    let mut h = harness(egui::Theme::Dark);
    h.run();
    assert_ne!(
        h.state().backend_name(),
        "none",
        "the viewport has a GPU device"
    );
    assert_eq!(h.state().angles(), gimbal_app::AxisAngles::default());
    h.snapshot_options("app_dark_identity", &snapshot_options());
}

#[test]
fn moving_a_slider_updates_angles_matrix_and_picture() {
    let mut h = harness(egui::Theme::Light);
    h.run();
    let before = h.render().expect("renders");
    let sliders: Vec<_> = h.get_all_by_role(Role::Slider).collect();
    assert_eq!(sliders.len(), 3, "one slider per axis");
    sliders[2].set_value_accesskit(30.0);
    h.run();
    assert_eq!(h.state().angles().z_deg, 30.0);
    // Rz(30°) has cos 30° = 0.8660 at (1,1) and (2,2), −sin 30° at (1,2)
    // and sin 30° at (2,1).
    let cells = |text: &str| h.query_all_by_label_contains(text).count();
    assert_eq!(cells("0.8660"), 2, "cos 30° shown twice");
    assert_eq!(cells("-0.5000"), 1, "−sin 30° shown once");
    assert_eq!(cells("0.5000"), 2, "±sin 30° shown twice");
    let after = h.render().expect("renders");
    let changed = before
        .pixels()
        .zip(after.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        changed > 2000,
        "only {changed} pixels changed after rotating"
    );
    h.snapshot_options("app_light_z30", &snapshot_options());
}

#[test]
fn embed_mode_is_all_viewport() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(400.0, 300.0))
        .with_theme(egui::Theme::Dark)
        .wgpu()
        .build_eframe(|cc| {
            GimbalApp::new(
                cc,
                AppOptions {
                    embed: true,
                    ..AppOptions::default()
                },
            )
        });
    h.run();
    assert!(
        h.query_by_label("Reset angles").is_none(),
        "controls start folded"
    );
    h.snapshot_options("embed_400x300", &snapshot_options());
}

#[test]
fn viewport_orbits_zooms_and_resets() {
    use gimbal_render::OrbitCamera;
    // 60 frames a second, so that two clicks fall in egui's double-click window.
    let mut h = Harness::builder()
        .with_size(egui::vec2(900.0, 560.0))
        .with_step_dt(1.0 / 60.0)
        .with_max_steps(120)
        .wgpu()
        .build_eframe(|cc| GimbalApp::new(cc, AppOptions::default()));
    h.run();
    let centre = egui::pos2(620.0, 280.0);
    h.hover_at(centre);
    h.drag_at(centre);
    h.run();
    h.hover_at(centre + egui::vec2(80.0, 30.0));
    h.run();
    h.drop_at(centre + egui::vec2(80.0, 30.0));
    h.run();
    let orbited = h.state().camera();
    assert!(
        orbited.azimuth_rad != OrbitCamera::HOME.azimuth_rad,
        "dragging right turns the view"
    );
    assert!(
        orbited.elevation_rad > OrbitCamera::HOME.elevation_rad,
        "dragging down raises the eye"
    );

    h.hover_at(centre);
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, 120.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    assert!(
        h.state().camera().distance < orbited.distance,
        "scrolling up zooms in"
    );

    h.hover_at(centre);
    h.run();
    for _ in 0..2 {
        for pressed in [true, false] {
            h.event(egui::Event::PointerButton {
                pos: centre,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: egui::Modifiers::NONE,
            });
        }
        h.step();
    }
    h.run();
    assert_eq!(
        h.state().camera(),
        OrbitCamera::HOME,
        "double-click resets the view"
    );
}
