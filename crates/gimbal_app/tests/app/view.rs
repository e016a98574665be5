//! The viewing lesson driven through its widgets: the camera typed and its
//! eye dragged, a projection changed, the traced point's verdicts, key 7,
//! and its snapshots on a laptop, a phone and a projector.
//! Regenerate with `UPDATE_SNAPSHOTS=1`.

use crate::common;

use common::{app, snapshot_options};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;
use gimbal_app::lessons::view::{Setup, scene};
use gimbal_app::words::Lang;
use glam::{DVec2, DVec3};

fn laptop(link: &str) -> egui_kittest::Harness<'static, GimbalApp> {
    app(egui::vec2(1280.0, 800.0), Lang::En, link)
}

/// Sets the number field `label` to `value` as a screen reader would (a
/// label beside it may say the same).
fn type_number(h: &mut egui_kittest::Harness<'_, GimbalApp>, label: &str, value: f64) {
    h.get_by_role_and_label(Role::SpinButton, label)
        .scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::SpinButton, label)
        .set_value_accesskit(value);
    h.run();
}

/// Whether some text shown (in the panel, or a view's description) has `part`.
fn says(h: &egui_kittest::Harness<'_, GimbalApp>, part: &str) -> bool {
    h.query_all_by_label_contains(part).next().is_some()
}

#[test]
fn key_7_opens_the_lesson() {
    let mut h = laptop("lesson=matrix");
    h.key_press(egui::Key::Num7);
    h.run();
    assert_eq!(h.state().state().lesson, "view");
}

#[test]
fn typed_near_and_far_make_the_projection_and_a_bad_far_is_refused_with_its_reason() {
    let mut h = laptop("lesson=view");
    type_number(&mut h, "near n", 0.05);
    type_number(&mut h, "far f", 80.0);
    let s = &h.state().state().lessons.view;
    assert_eq!((s.near, s.far), (0.05, 80.0));
    let setup = Setup::of(s).expect("valid");
    // OpenGL's z row: −(f+n)/(f−n) and −2fn/(f−n).
    let m = setup.clip_from_view;
    assert!((m.z_axis.z + 80.05 / 79.95).abs() < 1e-15);
    assert!((m.w_axis.z + 2.0 * 80.0 * 0.05 / 79.95).abs() < 1e-15);
    // The depth sentence: half the depth values before 2nf/(n+f).
    assert!(says(&h, "before the distance 0.0999"));
    type_number(&mut h, "far f", 0.01);
    assert!(says(&h, "far must be greater than near"));
}

#[test]
fn a_point_behind_the_eye_and_one_beyond_the_far_plane_are_said_to_be_so() {
    let mut h = laptop("lesson=view&rotation=quat:1,0,0,0");
    // Behind the eye: beyond the eye, seen from the target.
    let eye = DVec3::from_array(h.state().state().lessons.view.eye);
    let behind = eye * 1.5;
    for (axis, value) in ["x", "y", "z"].into_iter().zip(behind.to_array()) {
        type_number(&mut h, &format!("traced point {axis}"), value);
    }
    assert!(says(&h, "behind the eye"));
    // Far beyond the target, on the view axis.
    let far = -eye * 3.0;
    for (axis, value) in ["x", "y", "z"].into_iter().zip(far.to_array()) {
        type_number(&mut h, &format!("traced point {axis}"), value);
    }
    assert!(says(&h, "beyond the far plane"));
}

#[test]
fn dragging_the_eye_moves_it_over_its_sphere_and_not_the_lab_camera() {
    let mut h = laptop("lesson=view");
    let rect = h.state().viewport_rects().0[0];
    let camera = h.state().state().camera.orbit();
    let size = DVec2::new(rect.width().into(), rect.height().into());
    let to_screen = |p: DVec3| {
        let q = camera.viewport_from_world(p, size).expect("in view");
        rect.min + egui::vec2(q.x as f32, q.y as f32)
    };
    let eye = DVec3::from_array(h.state().state().lessons.view.eye);
    let radius = eye.length();
    let aim = DVec3::new(0.9, -0.9, 0.5).normalize_or_zero() * radius;
    let (from, to) = (to_screen(eye), to_screen(aim));
    h.drag_at(from);
    h.run();
    for i in 1..=8 {
        h.hover_at(from + (to - from) * (i as f32 / 8.0));
        h.run();
    }
    h.drop_at(to);
    h.run();
    let moved = DVec3::from_array(h.state().state().lessons.view.eye);
    assert!((moved.length() - radius).abs() < 1e-9, "on its sphere");
    assert!((moved - aim).length() < 0.05, "eye {moved}, aimed at {aim}");
    assert_eq!(
        h.state().state().camera,
        gimbal_app::link::state::CameraState::HOME,
        "the drag moved the eye, not the lab's camera"
    );
    // The world view's handle is the eye, wherever it went.
    let views = gimbal_app::lessons::by_id("view").views(
        h.state().state(),
        &gimbal_app::lessons::Live::default(),
        false,
    );
    assert_eq!(views[0].id, scene::WORLD_VIEW);
    assert_eq!(views[0].handle, Some(moved));
}

#[test]
fn the_depth_range_and_the_projection_are_chosen_by_their_buttons() {
    let mut h = laptop("lesson=view");
    h.get_by_label_contains("[0, 1]: WebGPU").scroll_to_me();
    h.run();
    h.get_by_label_contains("[0, 1]: WebGPU").click();
    h.run();
    h.get_by_label("orthographic").click();
    h.run();
    let s = &h.state().state().lessons.view;
    assert_eq!(s.depth, gimbal_app::lessons::view::Depth::Zero);
    assert_eq!(s.kind, gimbal_app::lessons::view::Kind::Orthographic);
    assert!(
        h.query_by_label("−1/(f−n)").is_some(),
        "the [0, 1] ortho symbols"
    );
    assert!(gimbal_app::link::fragment::to_fragment(h.state().state()).contains("proj=ortho"));
}

fn snapshot(size: egui::Vec2, present: bool, link: &str, name: &str) {
    let mut h = app(size, Lang::En, link);
    h.state_mut().state_mut().present = present;
    h.run();
    h.run();
    h.snapshot_options(name, &snapshot_options());
}

#[test]
fn snapshot_view_light() {
    snapshot(
        egui::vec2(1280.0, 800.0),
        false,
        "lesson=view&theme=light",
        "view_light",
    );
}

#[test]
fn snapshot_view_dark_zero_to_one() {
    snapshot(
        egui::vec2(1280.0, 800.0),
        false,
        "lesson=view&theme=dark&depth=zero&near=0.2&far=3.5",
        "view_dark_zero",
    );
}

#[test]
fn snapshot_view_on_a_phone() {
    snapshot(
        egui::vec2(390.0, 844.0),
        false,
        "lesson=view&theme=light",
        "view_phone_390x844",
    );
}

#[test]
fn snapshot_view_on_a_projector() {
    snapshot(
        egui::vec2(1920.0, 1080.0),
        true,
        "lesson=view&theme=dark&proj=ortho",
        "view_present_1920x1080",
    );
}

/// Types `values` into the answer fields named `answer NAME`.
fn type_answer(h: &mut egui_kittest::Harness<'_, GimbalApp>, names: &[&str], values: &[f64]) {
    for (name, value) in names.iter().zip(values) {
        let label = format!("answer {name}");
        h.get_by_label(&label).scroll_to_me();
        h.run();
        h.get_by_label(&label).click();
        h.run();
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        h.run();
        h.get_by_label(&label).type_text(&value.to_string());
        h.run();
    }
}

#[test]
fn clip_coordinates_for_ndc_are_told_and_the_solution_traces_the_point() {
    use gimbal_math::exercise::{Exercise, ExerciseId, GivenValue};
    let names = [
        "clip x", "clip y", "clip z", "clip w", "NDC x", "NDC y", "NDC z",
    ];
    let mut h = laptop("exercise=project-point&seed=4");
    assert_eq!(
        h.state().state().lesson,
        "view",
        "the exercise opens its lesson"
    );
    let exercise = Exercise::new(ExerciseId::ProjectPoint, 4);
    let right = exercise.expected().numbers().to_vec();
    // The clip coordinates written twice: no divide by w.
    let undivided = [&right[..4], &right[..3]].concat();
    type_answer(&mut h, &names, &undivided);
    h.get_by_label("Check").click();
    h.run();
    let verdict = h.state().exercise().verdict().copied().expect("judged");
    assert_eq!(verdict.diagnosis.map(|d| d.code()), Some("no_divide"));
    assert!(says(&h, "These are clip coordinates"));
    type_answer(&mut h, &names, &right);
    h.get_by_label("Check").click();
    h.run();
    assert!(h.state().exercise().verdict().is_some_and(|v| v.correct));
    // The solution puts the projection and the point into the lesson: its
    // trace shows the given eye coordinates and the answer's numbers.
    h.get_by_label("Show solution").scroll_to_me();
    h.run();
    h.get_by_label("Show solution").click();
    h.run();
    let state = h.state().state();
    let setup = Setup::of(&state.lessons.view).expect("valid");
    let world = gimbal_app::lessons::view::world_from_object(state)
        .transform_point3(DVec3::from_array(state.lessons.view.point));
    let traced = setup.trace(world);
    let Some(GivenValue::Vector(p)) = exercise
        .given()
        .into_iter()
        .find(|g| g.name == "p")
        .map(|g| g.value)
    else {
        panic!("a point")
    };
    assert!(
        (traced.eye.truncate() - p).length() < 1e-12,
        "{}",
        traced.eye
    );
    let ndc = traced.ndc.expect("in front");
    assert!((ndc - DVec3::from_slice(&right[4..])).length() < 1e-12);
}

#[test]
fn a_linked_field_of_view_beyond_the_sliders_rail_is_kept() {
    let mut h = laptop("lesson=view&fovy=0.5");
    h.run();
    h.run();
    assert_eq!(h.state().state().lessons.view.fovy_deg, 0.5);
    assert!(h.state().link().contains("fovy=0.5"));
}
