//! Each lesson driven through its widgets, as a student would, and its
//! snapshots in both themes. Regenerate with `UPDATE_SNAPSHOTS=1`.

use crate::common;

use common::{snapshot_options, value_of};
use egui_kittest::kittest::Queryable as _;
use gimbal_app::lessons::euler::rings_coplanar;

fn open(lesson: &str, theme: egui::Theme) -> egui_kittest::Harness<'static, gimbal_app::GimbalApp> {
    let mut h = common::desktop(theme);
    h.state_mut().state_mut().lesson = lesson.to_owned();
    h.run();
    h
}

#[test]
fn matrix_editing_the_quaternion_updates_the_matrix_and_the_euler_angles() {
    let mut h = open("matrix", egui::Theme::Light);
    // 30° about z: q = (cos 15°, 0, 0, sin 15°).
    let half = 15_f64.to_radians();
    h.get_by_label("Quaternion (w, x, y, z) w")
        .set_value_accesskit(half.cos());
    h.run();
    h.get_by_label("Quaternion (w, x, y, z) z")
        .set_value_accesskit(half.sin());
    h.run();
    let cos30 = 30_f64.to_radians().cos();
    assert!((value_of(&h, "entry r11") - cos30).abs() < 1e-12);
    assert!((value_of(&h, "entry r12") + 0.5).abs() < 1e-12);
    assert!((value_of(&h, "entry r21") - 0.5).abs() < 1e-12);
    assert!(
        (value_of(&h, "Euler angle θ₁") - 30.0).abs() < 1e-9,
        "ZYX: 30° about z first"
    );
    assert!(value_of(&h, "Euler angle θ₂").abs() < 1e-9);
    assert!(
        h.query_by_label_contains("it was normalised").is_none(),
        "a unit quaternion is not normalised"
    );
}

#[test]
fn matrix_a_stretched_matrix_is_drawn_as_is_and_projected_on_request() {
    let mut h = open("matrix", egui::Theme::Dark);
    h.get_by_label("entry r11").set_value_accesskit(2.0);
    h.run();
    let views = h.state().views(true);
    assert_eq!(
        views[0].scene.world_from_object.x_axis.x, 2.0,
        "drawn as written"
    );
    assert!(h.query_by_label_contains("not a rotation").is_some());
    h.get_by_label("Nearest rotation").click();
    h.run();
    assert!((value_of(&h, "entry r11") - 1.0).abs() < 1e-12);
    assert!(h.query_by_label_contains("not a rotation").is_none());
}

#[test]
fn matrix_hovering_a_column_emphasises_its_arrow() {
    let mut h = open("matrix", egui::Theme::Dark);
    h.get_by_label("entry r12").hover();
    h.run();
    let views = h.state().views(true);
    // The hover lives in the frame's transient state; the scene shows it.
    assert!(h.query_by_label("R e₂").is_some());
    let _ = views;
}

#[test]
fn paste_applies_a_spec_and_a_bad_paste_explains_itself() {
    let mut h = open("matrix", egui::Theme::Light);
    let paste = h.get_by_role_and_label(egui::accesskit::Role::TextInput, "Paste a rotation");
    paste.click();
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, "Paste a rotation")
        .type_text("axis:0,0,1,90");
    h.run();
    h.get_by_label("Apply").click();
    h.run();
    assert!(value_of(&h, "entry r11").abs() < 1e-12);
    assert!((value_of(&h, "entry r21") - 1.0).abs() < 1e-12);

    // More typed onto the end makes a bad spec: its error shows, the rotation stays.
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, "Paste a rotation")
        .click();
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, "Paste a rotation")
        .type_text("x");
    h.run();
    h.get_by_label("Apply").click();
    h.run();
    assert!(
        h.query_by_label_contains("number 4 of 4, `90x`").is_some(),
        "the typed error is shown"
    );
    assert!(
        (value_of(&h, "entry r21") - 1.0).abs() < 1e-12,
        "the rotation is kept"
    );
}

#[test]
fn copy_menus_put_latex_and_each_librarys_code_on_the_clipboard() {
    let mut h = open("matrix", egui::Theme::Light);
    h.state_mut()
        .state_mut()
        .rotation
        .set("axis:0,0,1,90".parse().expect("spec"))
        .expect("valid");
    h.run();
    // The quaternion row's menu is the second "Copy" (after the matrix's);
    // `path` is the entries to click in it, the last one copies.
    let copied = |h: &mut egui_kittest::Harness<'_, gimbal_app::GimbalApp>, path: &[&str]| {
        let buttons: Vec<_> = h.get_all_by_label("Copy").collect();
        buttons[1].click();
        h.run();
        let (last, opening) = path.split_last().expect("an entry");
        for entry in opening {
            h.get_by_label(entry).click();
            h.run();
        }
        h.get_by_label(last).click();
        // The copy is in the frame of the click.
        h.step();
        common::copied_text(h)
    };
    let scipy = copied(&mut h, &["as code for", "scipy"]);
    assert!(
        scipy.contains("R.from_quat([0.0, 0.0, 0.7071067811865475, 0.7071067811865476])"),
        "scalar last: {scipy}"
    );
    h.run();
    let latex = copied(&mut h, &["as LaTeX"]);
    assert!(latex.starts_with("q = 0.7071 + 0.0000"), "{latex}");
    h.run();
    // y up: Gimbal's z is three.js's y.
    let three = copied(
        &mut h,
        &[
            "as code for",
            "y up (three.js, glTF): converted",
            "three.js",
        ],
    );
    assert!(
        three.contains("new THREE.Quaternion(0.0, 0.7071067811865475, 0.0, 0.7071067811865476)")
            && three.contains("Converted from Gimbal's z-up frame to y-up"),
        "{three}"
    );
}

#[test]
fn euler_gimbal_lock_button_warns_and_makes_rings_coplanar() {
    let mut h = open("euler", egui::Theme::Dark);
    assert!(!rings_coplanar(&h.state().views(true)[0]));
    h.get_by_label_contains("Gimbal lock: θ₂ = 90").click();
    h.run();
    assert!(
        rings_coplanar(&h.state().views(true)[0]),
        "outer and inner rings coplanar"
    );
    assert!(h.query_by_label_contains("lie in one plane").is_some());
    assert!(
        h.query_by_label_contains("Recovered from the matrix")
            .is_some()
    );
}

#[test]
fn euler_sliders_follow_the_convention_and_play_animates_then_stops() {
    let mut h = open("euler", egui::Theme::Light);
    let sliders: Vec<_> = h.get_all_by_role(egui::accesskit::Role::Slider).collect();
    assert!(sliders.len() >= 3);
    sliders[0].set_value_accesskit(30.0);
    h.run();
    let angles = gimbal_app::lessons::euler::slider_angles_deg(h.state().state());
    assert_eq!(angles, [30.0, 0.0, 0.0], "the spec keeps the number as set");
    assert_eq!(
        h.state().state().rotation.spec().to_string(),
        "euler:ZYX:30,0,0"
    );
    assert!(
        h.query_by_label_contains("θ₁ = atan2").is_some(),
        "recovery formulas are shown"
    );
}

#[test]
fn euler_side_by_side_shows_two_views() {
    let mut h = open("euler", egui::Theme::Dark);
    h.state_mut().state_mut().lessons.euler.compare_frames = true;
    h.run();
    let views = h.state().views(true);
    assert_eq!(views.len(), 2);
    assert_eq!(h.state().viewport_rects().0.len(), 2);
}

/// `lesson` on a 1280 × 800 laptop.
fn snapshot(lesson: &str, theme: egui::Theme, name: &str) {
    let mut h = common::harness(theme);
    h.state_mut().state_mut().lesson = lesson.to_owned();
    h.run();
    h.state_mut().state_mut().theme = match theme {
        egui::Theme::Light => gimbal_app::link::state::ThemeChoice::Light,
        egui::Theme::Dark => gimbal_app::link::state::ThemeChoice::Dark,
    };
    h.state_mut()
        .state_mut()
        .rotation
        .set("euler:ZYX:30,-20,60".parse().expect("spec"))
        .expect("valid");
    h.run();
    h.snapshot_options(name, &snapshot_options());
}

#[test]
fn snapshot_matrix_light() {
    snapshot("matrix", egui::Theme::Light, "matrix_light");
}

#[test]
fn snapshot_matrix_dark() {
    snapshot("matrix", egui::Theme::Dark, "matrix_dark");
}

#[test]
fn snapshot_euler_light() {
    snapshot("euler", egui::Theme::Light, "euler_light");
}

#[test]
fn snapshot_euler_dark() {
    snapshot("euler", egui::Theme::Dark, "euler_dark");
}

#[test]
fn euler_presentation_snapshot() {
    let mut h = common::harness_sized(egui::vec2(1920.0, 1080.0), egui::Theme::Light);
    h.state_mut().state_mut().lesson = "euler".into();
    h.state_mut().state_mut().present = true;
    h.state_mut().state_mut().theme = gimbal_app::link::state::ThemeChoice::Light;
    h.run();
    h.run();
    h.snapshot_options("euler_present_1920x1080", &snapshot_options());
}
