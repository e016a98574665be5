//! Access without the pointer: the 3D view's text alternative, the
//! keyboard's way to orbit and to move a handle, and the tree the web page
//! mirrors, taken from the running app.

use crate::common;

use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use gimbal_app::access::mirror::Mirror;

fn open(lesson: &str) -> egui_kittest::Harness<'static, gimbal_app::GimbalApp> {
    let mut h = common::desktop(egui::Theme::Light);
    h.state_mut().state_mut().lesson = lesson.to_owned();
    h.run();
    h
}

fn view_text(h: &egui_kittest::Harness<'_, gimbal_app::GimbalApp>) -> String {
    h.get_by_role(Role::Image)
        .accesskit_node()
        .label()
        .unwrap_or_default()
}

#[test]
fn the_view_tells_the_rotation_and_the_lock() {
    let mut h = open("euler");
    let before = view_text(&h);
    assert!(
        before.starts_with("3D view: the object is not turned; 3 rings; labels drawn: "),
        "{before}"
    );
    assert!(
        before.contains("Euler angles ZYX: θ₁ = 0°, θ₂ = 0°, θ₃ = 0°"),
        "{before}"
    );
    h.get_by_label_contains("Gimbal lock: θ₂ = 90").click();
    h.run();
    let locked = view_text(&h);
    assert!(
        locked.contains("the object turned 90° about (0, 1, 0)"),
        "{locked}"
    );
    assert!(locked.ends_with("θ₂ = 90°: gimbal lock"), "{locked}");
    let node = h.get_by_role(Role::Image);
    assert_eq!(
        node.accesskit_node().description().as_deref(),
        Some("Arrow keys orbit the camera")
    );
}

#[test]
fn arrow_keys_orbit_the_focused_view_and_shift_moves_the_handle() {
    let mut h = common::open_with_rotation("rodrigues", egui::Theme::Light, "axis:1,0,0,60");
    h.get_by_role(Role::Image).focus();
    h.run();
    let camera = h.state().state().camera;
    h.key_press(egui::Key::ArrowLeft);
    h.run();
    let turned = h.state().state().camera;
    assert!(
        (turned.azimuth_deg - camera.azimuth_deg).abs() > 14.9,
        "{camera:?} → {turned:?}"
    );
    assert_eq!(turned.elevation_deg, camera.elevation_deg);
    // Still focused: the arrow did not move the focus to another widget.
    h.key_press(egui::Key::ArrowUp);
    h.run();
    assert_ne!(h.state().state().camera.elevation_deg, camera.elevation_deg);

    let axis_before = h.state().state().rotation.rotation().axis_angle();
    h.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::ArrowRight);
    h.run();
    let axis_after = h.state().state().rotation.rotation().axis_angle();
    let turned_by = axis_before.axis.angle_between(axis_after.axis).to_degrees();
    assert!(
        (turned_by - 15.0).abs() < 1e-6,
        "the axis turned {turned_by}°"
    );
    assert!(
        (axis_after.angle_rad - axis_before.angle_rad).abs() < 1e-9,
        "the angle stays"
    );
}

#[test]
fn the_mirror_of_the_euler_lesson_names_every_control_and_changes_little() {
    let mut h = open("euler");
    let tapped = common::TreeTap::add(&h);
    h.run();
    let mut mirror = Mirror::default();
    let first = mirror.changes(&tapped.last(), 1.0).expect("the whole tree");
    let json: serde_json::Value = serde_json::from_str(&first).expect("JSON");
    let nodes = json["nodes"].as_array().expect("nodes");
    let unnamed = common::unnamed_controls(&tapped.last());
    assert!(unnamed.is_empty(), "controls without a name: {unnamed:#?}");
    let sliders: Vec<&str> = nodes
        .iter()
        .filter(|n| n["k"] == "range")
        .filter_map(|n| n["n"].as_str())
        .collect();
    assert!(sliders.iter().any(|n| n.contains("θ₂")), "{sliders:?}");
    assert!(
        nodes.len() > 20 && nodes.len() < 400,
        "{} nodes",
        nodes.len()
    );

    // A frame that changes nothing writes nothing; the lock changes the
    // slider, the view and the panel's warning, not the whole tree.
    h.run();
    assert_eq!(mirror.changes(&tapped.last(), 1.0), None);
    h.get_by_label_contains("Gimbal lock: θ₂ = 90").click();
    h.run();
    h.run();
    let after_json = mirror.changes(&tapped.last(), 1.0).expect("changes");
    let after: serde_json::Value = serde_json::from_str(&after_json).expect("JSON");
    let changed = after["nodes"].as_array().map_or(0, Vec::len);
    assert!(
        changed < nodes.len() / 2,
        "{changed} of {} nodes rewritten",
        nodes.len()
    );
    assert!(after_json.contains("gimbal lock"), "{after_json}");
}

#[test]
fn the_representations_matrix_is_a_table_with_its_headers() {
    let mut h = open("euler");
    let spec = "euler:ZYX:0,90,0".parse().expect("a spec");
    h.state_mut()
        .state_mut()
        .rotation
        .set(spec)
        .expect("a rotation");
    h.run();
    let table = h.get_by_role_and_label(Role::Table, "Matrix R (3 × 3)");
    let rows: Vec<_> = table.children().collect();
    let roles = |row: &egui_kittest::Node<'_>| -> Vec<Role> {
        row.children()
            .map(|cell| cell.accesskit_node().role())
            .collect()
    };
    assert_eq!(
        rows.len(),
        4,
        "a row of column headers and three of entries"
    );
    assert_eq!(
        roles(&rows[0]),
        [
            Role::Cell,
            Role::ColumnHeader,
            Role::ColumnHeader,
            Role::ColumnHeader
        ]
    );
    let headers: Vec<String> = rows[0]
        .children()
        .skip(1)
        .filter_map(|header| header.accesskit_node().label())
        .collect();
    assert_eq!(headers, ["column 1", "column 2", "column 3"]);
    for (r, row) in rows.iter().skip(1).enumerate() {
        assert_eq!(
            roles(row),
            [Role::RowHeader, Role::Cell, Role::Cell, Role::Cell]
        );
        let header = row.children().next().expect("a row header");
        assert_eq!(
            header.accesskit_node().label(),
            Some(format!("row {}", r + 1))
        );
    }
    // R = Ry(90°): its entry r13 is sin 90° = 1, in row 1, column 3.
    let cell = rows[1].children().nth(3).expect("r13's cell");
    let entry = cell.children().next().expect("r13's field");
    assert_eq!(
        entry.accesskit_node().label().as_deref(),
        Some("Matrix R (3 × 3) r13")
    );
    let value = entry.accesskit_node().numeric_value().expect("a number");
    assert!((value - 1.0).abs() < 1e-12, "{value}");
}
