//! The affine lesson driven through its widgets: building, reordering and
//! switching off factors, the matrices against gimbal_math, the point and
//! the direction, a singular stack, and its snapshots.
//! Regenerate with `UPDATE_SNAPSHOTS=1`.

use crate::common;

use common::{harness, harness_sized, snapshot_options, value_of};
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;
use gimbal_app::lessons::affine::stack::{parse_stack, product_up_to, stack_text};
use gimbal_math::spec::TransformSpec;
use glam::{DMat4, DVec3};

fn open(theme: egui::Theme) -> egui_kittest::Harness<'static, GimbalApp> {
    let mut h = harness(theme);
    h.state_mut().state_mut().lesson = "affine".to_owned();
    h.run();
    h
}

/// The product the app shows, and the product gimbal_math gives for `text`.
fn assert_product(h: &egui_kittest::Harness<'_, GimbalApp>, text: &str) {
    let shown = product_up_to(&h.state().state().lessons.affine.stack, None);
    let spec: TransformSpec = text.parse().expect("spec");
    let expected = spec.matrix().expect("matrix");
    assert!(
        shown.abs_diff_eq(expected, 1e-12),
        "{text}: shown {shown}, expected {expected}"
    );
    assert!(
        h.state().views(true)[0]
            .scene
            .world_from_object
            .abs_diff_eq(expected, 1e-12)
    );
}

#[test]
fn a_stack_is_built_by_clicking_and_edited_in_place() {
    let mut h = open(egui::Theme::Light);
    assert_product(&h, "translate:1.5,0,0 * rotz:90");
    h.get_by_label("Add a factor").click();
    h.run();
    h.get_by_label("scale").click();
    h.run();
    // Added on the left: applied last.
    assert_eq!(
        stack_text(&h.state().state().lessons.affine.stack),
        "scale:2,1,1 * translate:1.5,0,0 * rotz:90"
    );
    assert_product(&h, "scale:2,1,1 * translate:1.5,0,0 * rotz:90");
    h.get_by_label("factor 1 y").set_value_accesskit(3.0);
    h.run();
    assert_eq!(value_of(&h, "factor 1 y"), 3.0);
    assert_product(&h, "scale:2,3,1 * translate:1.5,0,0 * rotz:90");
    h.get_by_label("factor 3 angle").set_value_accesskit(45.0);
    h.run();
    assert_product(&h, "scale:2,3,1 * translate:1.5,0,0 * rotz:45");
    h.get_by_label("remove factor 1").click();
    h.run();
    assert_product(&h, "translate:1.5,0,0 * rotz:45");
}

#[test]
fn dragging_a_factor_onto_another_row_reorders_the_stack() {
    let mut h = open(egui::Theme::Dark);
    let handles: Vec<egui::Rect> = h.get_all_by_label("↕").map(|n| n.rect()).collect();
    assert_eq!(handles.len(), 2);
    let (from, to) = (handles[0].center(), handles[1].center());
    h.drag_at(from);
    h.run();
    for i in 1..=6 {
        h.hover_at(from + (to - from) * (i as f32 / 6.0));
        h.run();
    }
    h.drop_at(to);
    h.run();
    h.run();
    assert_eq!(
        stack_text(&h.state().state().lessons.affine.stack),
        "rotz:90 * translate:1.5,0,0"
    );
    assert_product(&h, "rotz:90 * translate:1.5,0,0");
}

#[test]
fn a_factor_switched_off_is_the_identity_and_the_steps_are_its_partial_products() {
    let mut h = open(egui::Theme::Light);
    h.get_by_label("factor 2 applied").click();
    h.run();
    assert!(!h.state().state().lessons.affine.stack[1].enabled);
    assert_product(&h, "translate:1.5,0,0");
    h.get_by_label("factor 2 applied").click();
    h.run();
    // Step 1 (rotz alone), shown with the slider at 1: the object is only turned.
    h.state_mut().state_mut().lessons.affine.shown_steps = Some(1);
    h.run();
    let rz = gimbal_math::affine::rotation_z(90f64.to_radians());
    assert!(
        h.state().views(true)[0]
            .scene
            .world_from_object
            .abs_diff_eq(rz, 1e-12)
    );
    assert!(h.query_by_label_contains("Step 1: Rz(90°)").is_some());
    assert!(h.query_by_label_contains("Step 2: T(1.5, 0, 0)").is_some());
}

#[test]
fn the_translation_moves_the_point_and_not_the_direction() {
    let h = open(egui::Theme::Light);
    // p = (1, 0, 0), d = (0, 1, 0): rotz 90° gives (0, 1, 0) and (−1, 0, 0),
    // the translation by (1.5, 0, 0) moves the point only.
    assert!(
        h.query_by_label("(1.5000, 1.0000, 0.0000, 1.0000)")
            .is_some()
    );
    assert!(
        h.query_all_by_label("(-1.0000, 0.0000, 0.0000, 0.0000)")
            .count()
            >= 2,
        "the direction after step 1 and after step 2"
    );
}

#[test]
fn a_singular_stack_says_so_and_a_regular_one_can_be_undone() {
    let mut h = open(egui::Theme::Dark);
    h.state_mut().state_mut().lessons.affine.stack =
        parse_stack("scale:1,1,0 * rotx:30").expect("stack");
    h.run();
    assert!(h.query_by_label_contains("M is singular").is_some());
    assert!(h.query_by_label("Apply M⁻¹ after M").is_none());
    h.get_by_label("T · R vs R · T").click();
    h.run();
    assert_eq!(h.state().views(true).len(), 2, "both orders side by side");
    // Below the fold of the side panel: scrolled to, then clicked.
    h.get_by_label("Apply M⁻¹ after M").scroll_to_me();
    h.run();
    h.get_by_label("Apply M⁻¹ after M").click();
    h.run();
    assert!(h.state().state().lessons.affine.apply_inverse);
    let views = h.state().views(true);
    assert!(
        views[0]
            .scene
            .world_from_object
            .abs_diff_eq(DMat4::IDENTITY, 1e-12)
    );
    assert!(
        (views[0].scene.points[0].position_world - DVec3::X).length() < 1e-12,
        "the point is home too"
    );
}

fn snapshot(theme: egui::Theme, name: &str) {
    common::snapshot_lesson("affine", theme, name, |state| {
        state.lessons.affine.stack =
            parse_stack("translate:1,1,0 * rotz:90 * translate:-1,-1,0").expect("stack");
    });
}

#[test]
fn snapshot_affine_light() {
    snapshot(egui::Theme::Light, "affine_light");
}

#[test]
fn snapshot_affine_dark() {
    snapshot(egui::Theme::Dark, "affine_dark");
}

#[test]
fn snapshot_affine_presentation() {
    let mut h = harness_sized(egui::vec2(1920.0, 1080.0), egui::Theme::Light);
    let state = h.state_mut().state_mut();
    state.lesson = "affine".into();
    state.present = true;
    state.theme = gimbal_app::link::state::ThemeChoice::Light;
    state.lessons.affine.compare = true;
    h.run();
    h.run();
    h.snapshot_options("affine_present_1920x1080", &snapshot_options());
}
