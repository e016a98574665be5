//! "Share" → save, on the desktop: the views as a PNG at a chosen size
//! and transparent, and the scene as a file that opens the same state.

use crate::common;

use common::harness;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::GimbalApp;

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("gimbal-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir.join(name)
}

/// Opens "Share" → `entry` and types `path` into its File field.
fn open_save_window(h: &mut Harness<'static, GimbalApp>, entry: &str, path: &std::path::Path) {
    h.get_by_label("Share").click();
    h.run();
    h.get_by_label(entry).click();
    h.run();
    h.get_by_role_and_label(Role::TextInput, "File").click();
    h.run();
    h.get_by_role_and_label(Role::TextInput, "File")
        .type_text(path.to_str().expect("a UTF-8 path"));
    h.run();
}

#[test]
fn save_image_writes_a_png_of_the_chosen_size_with_no_background() {
    let mut h = harness(egui::Theme::Light);
    h.run();
    let file = scratch("euler.png");
    h.state_mut().state_mut().lesson = "euler".into();
    h.run();
    open_save_window(&mut h, "Save image…", &file);
    h.get_by_label("800 × 800").click();
    h.get_by_label("Transparent background (for slides)")
        .click();
    h.run();
    h.get_by_label("Save PNG").click();
    h.run();
    h.get_by_label_contains("Saved");
    let image = image::open(&file).expect("a PNG").to_rgba8();
    assert_eq!(image.dimensions(), (800, 800));
    assert_eq!(image.get_pixel(0, 0).0[3], 0, "the corner is clear");
    assert!(image.pixels().any(|p| p.0[3] == 255), "the object is drawn");
}

#[test]
fn a_saved_scene_opens_the_same_state() {
    let mut h = harness(egui::Theme::Light);
    h.run();
    let state = h.state_mut().state_mut();
    state.lesson = "euler".into();
    state.rotation = gimbal_app::link::current_rotation::CurrentRotation::from_spec(
        "euler:ZYX:30,20,10".parse().expect("spec"),
    )
    .expect("valid");
    h.run();
    let saved = h.state().link();
    let file = scratch("scene.json");
    open_save_window(&mut h, "Save or open scene…", &file);
    h.get_by_label("Save scene").click();
    h.run();
    let json = std::fs::read_to_string(&file).expect("written");
    assert!(json.contains("\"gimbal_scene\": 1"), "{json}");

    h.state_mut().state_mut().lesson = "quat".into();
    h.run();
    h.get_by_label("Open").click();
    h.run();
    assert_eq!(h.state().link(), saved);
    assert!(h.state().link_issues().is_empty());
}

#[test]
fn a_picture_not_named_png_is_refused_with_why() {
    let mut h = harness(egui::Theme::Light);
    h.run();
    let file = scratch("figure.jpg");
    open_save_window(&mut h, "Save image…", &file);
    h.get_by_label("Save PNG").click();
    h.run();
    h.get_by_label_contains("does not end in .png");
    assert!(!file.exists());
}
