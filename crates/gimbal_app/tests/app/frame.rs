//! The lesson frame, its wgpu viewport included, driven and snapshotted with
//! egui_kittest on the software rasterizer (lavapipe): start-up, keyboard,
//! presentation mode, layouts for a phone, a laptop and a projector, the
//! camera, links, embed mode.
//! Regenerate with `UPDATE_SNAPSHOTS=1 cargo test -p gimbal_app`.

use crate::common;

use common::{harness, harness_sized, snapshot_options};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use gimbal_app::{AppOptions, Controls, GimbalApp};

#[test]
fn starts_on_the_rotation_matrix_with_the_identity() {
    let mut h = harness(egui::Theme::Dark);
    h.run();
    assert_ne!(
        h.state().backend_name(),
        "none",
        "the viewport has a GPU device"
    );
    assert_eq!(h.state().state().lesson, "matrix");
    // A 1280-point laptop has one panel: two would leave the view less
    // than half the screen.
    assert_eq!(h.state().viewport_rects().1, "narrow");
    // The heading, and the lesson bar's button: on a laptop the seven
    // titles do not fit, so the bar shows the short ones.
    assert!(h.query_by_label("Rotation matrices").is_some(), "heading");
    assert!(h.query_by_label("2 Matrix").is_some(), "lesson bar");
}

#[test]
fn number_keys_switch_lessons_p_presents_question_mark_helps_r_resets() {
    let mut h = harness(egui::Theme::Dark);
    h.run();
    // The lecture's order: 1 affine, 2 matrix, 3 Euler, … 6 interpolation,
    // 7 the next lecture's viewing.
    h.key_press(egui::Key::Num3);
    h.run();
    assert_eq!(h.state().state().lesson, "euler");
    h.key_press(egui::Key::Num2);
    h.run();
    assert_eq!(h.state().state().lesson, "matrix");
    h.key_press(egui::Key::Num6);
    h.run();
    assert_eq!(h.state().state().lesson, "interp");
    h.key_press(egui::Key::Num7);
    h.run();
    assert_eq!(h.state().state().lesson, "view");
    h.key_press(egui::Key::Num8);
    h.run();
    assert_eq!(h.state().state().lesson, "view", "no eighth lesson");
    h.key_press(egui::Key::Num1);
    h.run();
    assert_eq!(h.state().state().lesson, "affine");
    h.key_press(egui::Key::Num2);
    h.run();

    h.key_press(egui::Key::P);
    h.run();
    assert!(h.state().state().present);
    h.key_press(egui::Key::P);
    h.run();
    assert!(!h.state().state().present);

    h.event(egui::Event::Text("?".into()));
    h.run();
    assert!(h.state().help_open());
    assert!(
        h.query_by_label_contains("switch lesson").is_some(),
        "the help lists the keys"
    );
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().help_open());

    h.state_mut().state_mut().rotation =
        gimbal_app::link::current_rotation::CurrentRotation::from_spec(
            "axis:1,0,0,40".parse().expect("spec"),
        )
        .expect("valid");
    h.state_mut().state_mut().camera.distance = 9.0;
    h.key_press(egui::Key::R);
    h.run();
    assert_eq!(h.state().state().rotation, Default::default());
    assert_eq!(
        h.state().state().camera,
        gimbal_app::link::state::CameraState::HOME
    );
}

#[test]
fn shortcuts_do_not_fire_while_typing() {
    let mut h = common::desktop(egui::Theme::Light);
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, "Paste a rotation")
        .click();
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, "Paste a rotation")
        .type_text("2");
    h.key_press(egui::Key::Num2);
    h.key_press(egui::Key::P);
    h.run();
    assert_eq!(h.state().state().lesson, "matrix");
    assert!(!h.state().state().present);
}

#[test]
fn presentation_mode_on_a_projector() {
    let mut h = harness_sized(egui::vec2(1920.0, 1080.0), egui::Theme::Dark);
    h.state_mut().state_mut().present = true;
    h.run();
    h.run();
    let (viewports, layout) = h.state().viewport_rects();
    assert_eq!(layout, "narrow");
    // Zoom 2: the 1920 × 1080 screen is 960 × 540 points.
    let area: f32 = viewports.iter().map(|r| r.area()).sum();
    assert!(
        area >= 0.5 * 960.0 * 540.0 * 0.95,
        "the viewport has {area} of 960 × 540 points"
    );
    assert!(
        h.query_by_label_contains("A rotation matrix's columns")
            .is_none(),
        "secondary text is hidden"
    );
    h.snapshot_options("matrix_present_1920x1080", &snapshot_options());
}

#[test]
fn a_phone_in_portrait_stacks_the_viewport_on_top() {
    let mut h = harness_sized(egui::vec2(390.0, 844.0), egui::Theme::Light);
    h.run();
    h.run();
    let (viewports, layout) = h.state().viewport_rects();
    assert_eq!(layout, "stacked");
    let view = viewports[0];
    assert!(view.height() >= 844.0 * 0.5 - 1.0, "viewport {view:?}");
    assert!(view.width() >= 389.0);
    // Touch targets: the lesson picker and the buttons are 44 points tall.
    for button in h.get_all_by_role(Role::Button) {
        let rect = button.rect();
        if rect.height() > 1.0 && rect.max.y < 844.0 {
            assert!(
                rect.height() >= 43.5,
                "a {rect:?} button is too small to touch"
            );
        }
    }
    h.snapshot_options("matrix_phone_390x844", &snapshot_options());
}

#[test]
fn a_phone_in_landscape_folds_its_panel() {
    let mut h = harness_sized(egui::vec2(844.0, 390.0), egui::Theme::Dark);
    h.run();
    assert_eq!(h.state().viewport_rects().1, "narrow");
    let before = h.state().viewport_rects().0[0];
    let toggle = h.get_by_label("Controls");
    assert!(toggle.rect().height() >= 43.5, "a touch target on a phone");
    toggle.click();
    h.run();
    h.run();
    let after = h.state().viewport_rects().0[0];
    assert!(
        after.width() > before.width() + 100.0,
        "{before:?} → {after:?}"
    );
}

#[test]
fn the_camera_orbits_zooms_resets_and_lands_in_the_link() {
    let mut h = common::harness_60fps();
    h.run();
    let centre = h.state().viewport_rects().0[0].center();
    let link_before = h.state().link();
    h.hover_at(centre);
    h.drag_at(centre);
    h.run();
    h.hover_at(centre + egui::vec2(80.0, 30.0));
    h.run();
    h.drop_at(centre + egui::vec2(80.0, 30.0));
    h.run();
    let moved = h.state().state().camera;
    assert_ne!(moved.azimuth_deg, -55.0, "dragging right turns the view");
    assert!(moved.elevation_deg > 22.0, "dragging down raises the eye");
    assert_ne!(h.state().link(), link_before, "the link follows the camera");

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
        h.state().state().camera.distance < moved.distance,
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
        h.state().state().camera,
        gimbal_app::link::state::CameraState::HOME,
        "double-click resets"
    );
}

#[test]
fn a_link_opens_its_view_and_a_bad_one_shows_the_banner() {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| {
            GimbalApp::new(
                cc,
                AppOptions {
                    link: Some(
                        "lesson=euler&rotation=euler:ZYX:30,20,10&decimals=2&theme=dark&zoom=3"
                            .into(),
                    ),
                    ..AppOptions::default()
                },
            )
        });
    h.run();
    let state = h.state().state();
    assert_eq!(state.lesson, "euler");
    assert_eq!(state.decimals, 2);
    assert_eq!(h.state().link_issues().len(), 1);
    assert!(
        h.query_by_label_contains("`zoom`").is_some(),
        "the banner names the key"
    );
    h.get_by_label("Dismiss").click();
    h.run();
    assert!(h.query_by_label_contains("`zoom`").is_none());
    assert!(h.state().link().contains("rotation=euler:ZYX:30,20,10"));
}

#[test]
fn embed_mode_is_all_viewport() {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(400.0, 300.0))
        .with_theme(egui::Theme::Dark)
        .wgpu()
        .build_eframe(|cc| {
            GimbalApp::new(
                cc,
                AppOptions {
                    controls: Controls::Compact,
                    ..AppOptions::default()
                },
            )
        });
    h.run();
    assert!(
        h.query_by_label("Nearest rotation").is_none(),
        "controls start folded"
    );
    let view = h.state().viewport_rects().0[0];
    assert!(view.width() >= 399.0 && view.height() >= 299.0);
    h.snapshot_options("embed_400x300", &snapshot_options());
    // A click on the pill's name, not only its arrow, unfolds the controls,
    // and one more folds them.
    h.get_by_label("▶ Rotation matrices").click();
    h.run();
    let panel = "Columns are the images of the basis";
    assert!(h.query_by_label(panel).is_some(), "unfolded");
    h.get_by_label("▼ Rotation matrices").click();
    h.run();
    assert!(h.query_by_label(panel).is_none(), "folded again");
    // "Open in Gimbal" opens the full app on the same view, in a new tab.
    h.get_by_label("Open in Gimbal ↗").click();
    h.step();
    let link = h.state().link();
    let opened = common::opened_url(&h);
    assert_eq!(opened.url, format!("index.html#{link}"));
    assert!(opened.new_tab);
}

#[test]
fn copy_link_and_embed_put_this_view_on_the_clipboard() {
    let mut h = harness(egui::Theme::Light);
    h.state_mut().state_mut().lesson = "interp".into();
    h.run();
    let copied = |h: &mut egui_kittest::Harness<'_, GimbalApp>, button: &str| {
        h.get_by_label("Share").click();
        h.run();
        h.get_by_label(button).click();
        h.step();
        common::copied_text(h)
    };
    let link = h.state().link();
    assert_eq!(copied(&mut h, "Copy link"), format!("gimbal open '{link}'"));
    let snippet = copied(&mut h, "Copy embed snippet");
    let escaped = link.replace('&', "&amp;");
    assert!(
        snippet.contains(&format!(
            "<iframe src=\"https://YOUR.HOST/gimbal/embed.html#{escaped}\""
        )),
        "{snippet}"
    );
    assert!(snippet.contains(&format!("<div data-gimbal=\"{escaped}\"")));
    assert!(snippet.contains(
        "<script type=\"module\" src=\"https://YOUR.HOST/gimbal/gimbal-embed.js\"></script>"
    ));
    assert!(snippet.contains(&format!("{{ state: \"{link}\", controls: \"compact\" }}")));
}
