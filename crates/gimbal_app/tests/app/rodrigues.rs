//! The Rodrigues lesson driven through its widgets: the axis typed and
//! dragged by its handle, the formula against gimbal_math, the inverse
//! problem's presets and routes, and its snapshots.
//! Regenerate with `UPDATE_SNAPSHOTS=1`.

use crate::common;

use common::{harness_sized, snapshot_options, value_of};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;
use gimbal_app::lessons::rodrigues::{axis_and_angle, formula};
use gimbal_math::rodrigues::axis_angle_of_matrix;
use glam::{DMat3, DVec2, DVec3};

fn open(theme: egui::Theme) -> egui_kittest::Harness<'static, GimbalApp> {
    common::open_with_rotation("rodrigues", theme, "axis:0,0,1,60")
}

#[test]
fn typing_the_axis_and_the_angle_sets_the_rotation() {
    let mut h = open(egui::Theme::Light);
    h.get_by_label("axis nx").set_value_accesskit(1.0);
    h.run();
    h.get_by_label("angle ω").set_value_accesskit(90.0);
    h.run();
    let (axis, angle) = axis_and_angle(h.state().state());
    let expected_axis = DVec3::new(1.0, 0.0, 1.0) / 2f64.sqrt();
    assert!((axis - expected_axis).length() < 1e-12, "{axis}");
    assert!((angle - 90f64.to_radians()).abs() < 1e-12);
    // The formula's R is the rotation's matrix, entry by entry.
    let r = formula(h.state().state());
    let expected = DMat3::from_axis_angle(expected_axis, angle);
    assert!(r.rotation.abs_diff_eq(expected, 1e-15));
    assert!(
        h.state()
            .state()
            .rotation
            .rotation()
            .matrix()
            .abs_diff_eq(expected, 1e-12)
    );
    // A zero axis is refused, with the reason, and the rotation stays.
    for name in ["axis nx", "axis ny", "axis nz"] {
        h.get_by_label(name).set_value_accesskit(0.0);
        h.run();
    }
    assert!(
        h.query_by_label_contains("this axis was not used")
            .is_some()
    );
    assert!((axis_and_angle(h.state().state()).1 - angle).abs() < 1e-12);
}

#[test]
fn dragging_the_handle_turns_the_axis_towards_the_pointer() {
    let mut h = open(egui::Theme::Dark);
    let rect = h.state().viewport_rects().0[0];
    let camera = h.state().state().camera.orbit();
    let size = DVec2::new(rect.width().into(), rect.height().into());
    let to_screen = |p: DVec3| {
        let q = camera.viewport_from_world(p, size).expect("in view");
        rect.min + egui::vec2(q.x as f32, q.y as f32)
    };
    let radius = gimbal_app::lessons::rodrigues::HANDLE_RADIUS;
    let from = to_screen(DVec3::Z * radius);
    let target = DVec3::new(0.6, -0.2, 0.77).normalize_or_zero();
    let to = to_screen(target * radius);
    h.drag_at(from);
    h.run();
    for i in 1..=8 {
        h.hover_at(from + (to - from) * (i as f32 / 8.0));
        h.run();
    }
    h.drop_at(to);
    h.run();
    let (axis, angle) = axis_and_angle(h.state().state());
    assert!(
        (axis - target).length() < 0.02,
        "axis {axis}, aimed at {target}"
    );
    assert!(
        (angle - 60f64.to_radians()).abs() < 1e-12,
        "the angle stays"
    );
    assert_eq!(
        h.state().state().camera,
        gimbal_app::link::state::CameraState::HOME,
        "the drag moved the handle, not the camera"
    );
}

#[test]
fn each_inverse_preset_shows_its_route_and_angle() {
    let mut h = open(egui::Theme::Light);
    for (button, route, angle) in [
        ("0°", "the angle is 0", "0.0000°"),
        ("1e-7°", "the skew part", "0.0000°"),
        ("90°", "the skew part", "90.0000°"),
        ("179.9999°", "the symmetric part", "179.9999°"),
        ("180°", "the symmetric part", "180.0000°"),
    ] {
        let press = |h: &mut egui_kittest::Harness<'_, GimbalApp>| {
            h.get_by_role_and_label(Role::Button, button).scroll_to_me();
            h.run();
            h.get_by_role_and_label(Role::Button, button).click();
            h.run();
        };
        press(&mut h);
        assert!(
            h.query_by_label_contains(&format!("Route: {route}"))
                .is_some(),
            "{button}: route"
        );
        let found = axis_angle_of_matrix(&h.state().state().rotation.written_matrix());
        assert_eq!(h.state().state().angle(found.angle_rad), angle, "{button}");
        assert!(
            h.query_all_by_label(angle).count() >= 1,
            "{button}: ω = {angle} is shown"
        );
    }
    // 1e-7° is not 0: ten decimals show it.
    h.state_mut().state_mut().decimals = 10;
    h.run();
    h.get_by_role_and_label(Role::Button, "1e-7°")
        .scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::Button, "1e-7°").click();
    h.run();
    let found = axis_angle_of_matrix(&h.state().state().rotation.written_matrix());
    assert_eq!(h.state().state().angle(found.angle_rad), "0.0000001000°");
    assert!(h.query_by_label("0.0000001000°").is_some());
}

#[test]
fn the_split_adds_up_and_the_rotated_point_is_r_p() {
    let mut h = open(egui::Theme::Light);
    h.get_by_label("point x").set_value_accesskit(1.0);
    h.run();
    let p = DVec3::from_array(h.state().state().lessons.rodrigues.point);
    let r = formula(h.state().state());
    let split = r.split(p);
    assert!((split.parallel + split.perpendicular - p).length() < 1e-15);
    assert!((split.rotated - r.rotation * p).length() < 1e-15);
    assert_eq!(value_of(&h, "point x"), 1.0);
    let view = &h.state().views(true)[0];
    assert_eq!(
        view.handle,
        Some(DVec3::Z * gimbal_app::lessons::rodrigues::HANDLE_RADIUS)
    );
    assert!(view.scene.rings.len() == 1 && view.scene.arcs.len() == 2);
}

fn snapshot(theme: egui::Theme, name: &str) {
    common::snapshot_lesson("rodrigues", theme, name, |state| {
        state
            .rotation
            .set("axis:1,-1,2,75".parse().expect("spec"))
            .expect("valid");
    });
}

#[test]
fn snapshot_rodrigues_light() {
    snapshot(egui::Theme::Light, "rodrigues_light");
}

#[test]
fn snapshot_rodrigues_dark() {
    snapshot(egui::Theme::Dark, "rodrigues_dark");
}

#[test]
fn snapshot_rodrigues_presentation() {
    let mut h = harness_sized(egui::vec2(1920.0, 1080.0), egui::Theme::Dark);
    let state = h.state_mut().state_mut();
    state.lesson = "rodrigues".into();
    state.present = true;
    state.theme = gimbal_app::link::state::ThemeChoice::Dark;
    h.run();
    h.run();
    h.snapshot_options("rodrigues_present_1920x1080", &snapshot_options());
}
