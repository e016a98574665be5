//! The quaternion lesson driven through its widgets: the double cover at
//! 360°, both product orders against gimbal_math, q₂ typed, the sandwich,
//! and its snapshots. Regenerate with `UPDATE_SNAPSHOTS=1`.

use crate::common;

use common::{harness_sized, snapshot_options};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;
use gimbal_app::lessons::quat::{second_quat, written_quat};
use gimbal_math::rotation::Rotation;
use glam::{DMat3, DMat4, DQuat, DVec3};

fn open(theme: egui::Theme) -> egui_kittest::Harness<'static, GimbalApp> {
    common::open_with_rotation("quat", theme, "axis:0,0,1,60")
}

#[test]
fn at_360_degrees_the_object_is_home_and_q_is_minus_one() {
    let mut h = open(egui::Theme::Light);
    let slider = "angle ω, 0 to 720°";
    h.get_by_label(slider).set_value_accesskit(360.0);
    h.run();
    let q = written_quat(h.state().state());
    assert!((q - DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0)).length() < 1e-15);
    let shown = |h: &egui_kittest::Harness<'_, GimbalApp>, text: &str| {
        h.query_all_by_label(text).count() >= 1
    };
    assert!(shown(&h, "(-1.0000, 0.0000, 0.0000, 0.0000)"), "q = −1");
    assert!(
        shown(&h, "(1.0000, 0.0000, 0.0000, 0.0000)"),
        "−q = 1 beside it"
    );
    assert!(h.query_by_label_contains("w < 0 here").is_some());
    let object = h.state().views(true)[0].scene.world_from_object;
    assert!(
        object.abs_diff_eq(DMat4::IDENTITY, 1e-12),
        "the object is home"
    );
    // 720°: q is 1 again, and the axis was kept all the way round.
    h.get_by_label(slider).set_value_accesskit(720.0);
    h.run();
    let q = written_quat(h.state().state());
    assert!((q - DQuat::IDENTITY).length() < 1e-15);
    h.get_by_label(slider).set_value_accesskit(90.0);
    h.run();
    let q = written_quat(h.state().state());
    assert!((q.xyz().normalize_or_zero() - DVec3::Z).length() < 1e-15);
}

#[test]
fn a_negative_angle_is_shown_as_the_positive_one_about_the_opposite_axis() {
    let h = common::open_with_rotation("quat", egui::Theme::Light, "axis:0,0,1,-30");
    // q = (cos 15°, 0, 0, −sin 15°) = (cos ω/2, n sin ω/2) with ω = 30°, n = −z.
    assert!(
        h.query_by_label("(0.0000, 0.0000, -1.0000)").is_some(),
        "n = −z"
    );
    assert!((common::value_of(&h, "angle ω, 0 to 720°") - 30.0).abs() < 1e-9);
    assert!(
        h.query_all_by_label("(0.9659, 0.0000, 0.0000, -0.2588)")
            .count()
            >= 1
    );
}

#[test]
fn both_orders_are_the_two_compositions_and_differ() {
    let mut h = open(egui::Theme::Dark);
    h.get_by_label("Both orders side by side").scroll_to_me();
    h.run();
    h.get_by_label("Both orders side by side").click();
    h.run();
    let views = h.state().views(true);
    assert_eq!(views.len(), 2);
    assert_eq!(h.state().viewport_rects().0.len(), 2);
    let r1 = Rotation::from_axis_angle(DVec3::Z, 60f64.to_radians()).expect("valid");
    let r2 = Rotation::from_axis_angle(DVec3::X, 90f64.to_radians()).expect("valid");
    // q₁ q₂: first q₂, then q₁.
    let first_r2 = DMat4::from_mat3(r1.after(&r2).matrix());
    let first_r1 = DMat4::from_mat3(r2.after(&r1).matrix());
    assert!(
        views[0]
            .scene
            .world_from_object
            .abs_diff_eq(first_r2, 1e-12)
    );
    assert!(
        views[1]
            .scene
            .world_from_object
            .abs_diff_eq(first_r1, 1e-12)
    );
    assert!(!first_r2.abs_diff_eq(first_r1, 1e-3), "not commutative");
}

#[test]
fn q2_is_typed_and_a_bad_one_explains_itself() {
    let mut h = open(egui::Theme::Light);
    let name = "the second rotation q₂";
    h.get_by_role_and_label(Role::TextInput, name)
        .scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::TextInput, name).click();
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run();
    h.get_by_role_and_label(Role::TextInput, name)
        .type_text("axis:0,1,0,45");
    h.run();
    let q2 = second_quat(h.state().state());
    let expected = Rotation::from_axis_angle(DVec3::Y, 45f64.to_radians()).expect("valid");
    assert!((q2 - expected.quat()).length() < 1e-12, "{q2}");
    // One number more: no rotation; the error shows, the last good q₂ stays.
    h.get_by_role_and_label(Role::TextInput, name)
        .type_text(",1");
    h.run();
    assert!(
        h.query_all_by_label_contains("numbers").count() >= 1,
        "the typed error is shown"
    );
    let kept = second_quat(h.state().state());
    assert!((kept - q2).length() < 1e-15, "the last good q₂ is kept");
}

#[test]
fn the_sandwich_turns_v_as_the_matrix_does() {
    let h = open(egui::Theme::Light);
    let state = h.state().state();
    let q = written_quat(state);
    let v = DVec3::from_array(state.lessons.quat.vector);
    let s = gimbal_math::quaternion::Sandwich::new(q, v).expect("non-zero");
    let r = DMat3::from_axis_angle(DVec3::Z, 60f64.to_radians());
    assert!((s.rotated() - r * v).length() < 1e-15);
    assert!(s.result.w.abs() < 1e-15, "pure again");
    let view = &h.state().views(true)[0];
    assert!((view.scene.arrows[1].vector_world - r * v).length() < 1e-12);
}

fn snapshot(theme: egui::Theme, name: &str) {
    common::snapshot_lesson("quat", theme, name, |state| {
        state
            .rotation
            .set("axis:1,1,1,400".parse().expect("spec"))
            .expect("valid");
    });
}

#[test]
fn snapshot_quat_light() {
    snapshot(egui::Theme::Light, "quat_light");
}

#[test]
fn snapshot_quat_dark() {
    snapshot(egui::Theme::Dark, "quat_dark");
}

#[test]
fn snapshot_quat_presentation_both_orders() {
    let mut h = harness_sized(egui::vec2(1920.0, 1080.0), egui::Theme::Light);
    let state = h.state_mut().state_mut();
    state.lesson = "quat".into();
    state.present = true;
    state.theme = gimbal_app::link::state::ThemeChoice::Light;
    state.lessons.quat.both_orders = true;
    state
        .rotation
        .set("axis:0,0,1,90".parse().expect("spec"))
        .expect("valid");
    h.run();
    h.run();
    h.snapshot_options("quat_present_1920x1080", &snapshot_options());
}

#[test]
fn two_mirrors_half_the_angle_apart_make_the_rotation() {
    let mut h = common::open_with_rotation("quat", egui::Theme::Light, "axis:0,0,1,300");
    h.get_by_label("Show the two mirrors").scroll_to_me();
    h.run();
    h.get_by_label("Show the two mirrors").click();
    h.run();
    let state = h.state().state();
    assert!(state.lessons.quat.mirrors);
    let scene = &h.state().views(true)[0].scene;
    assert_eq!(scene.planes.len(), 2);
    let m = gimbal_app::lessons::quat::reflections::mirrors(state);
    // The mirrors meet at ω/2 = 150° (their normals, as lines, at 150° or 30°).
    let cos = m.first_normal.dot(m.second_normal);
    assert!((cos - 150_f64.to_radians().cos()).abs() < 1e-15);
    let first_image = scene
        .ghosts
        .iter()
        .find(|g| g.world_from_object.determinant() < 0.0)
        .expect("the first image is a mirrored ghost");
    let s1 = DMat3::from_mat4(first_image.world_from_object);
    let r = state.rotation.rotation().matrix();
    assert!(
        gimbal_math::quaternion::reflection_matrix(m.second_normal)
            .mul_mat3(&s1)
            .abs_diff_eq(r, 1e-14),
        "S₂ S₁ = R"
    );
    assert!(h.query_by_label("150.0000°").is_some(), "ω/2 is shown");
    assert!(
        h.query_by_label("0.5000 − 0.8660 i").is_some(),
        "z = e^{{i 300°}}"
    );
}

#[test]
fn snapshot_quat_mirrors_dark() {
    common::snapshot_lesson("quat", egui::Theme::Dark, "quat_mirrors_dark", |state| {
        state.lessons.quat.mirrors = true;
        state
            .rotation
            .set("axis:0,0,1,120".parse().expect("spec"))
            .expect("valid");
    });
}
