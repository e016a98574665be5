//! Shared set-up of the UI tests: the whole app on lavapipe.

#![allow(dead_code)]

use egui_kittest::{Harness, SnapshotOptions};
use gimbal_app::{AppOptions, GimbalApp};

/// The app on a 1280 × 800 laptop screen.
pub fn harness(theme: egui::Theme) -> Harness<'static, GimbalApp> {
    harness_sized(egui::vec2(1280.0, 800.0), theme)
}

/// The app on a screen of `size` points.
pub fn harness_sized(size: egui::Vec2, theme: egui::Theme) -> Harness<'static, GimbalApp> {
    Harness::builder()
        .with_size(size)
        .with_theme(theme)
        .wgpu()
        .build_eframe(|cc| GimbalApp::new(cc, AppOptions::default()))
}

/// 60 frames a second, so that two clicks fall in egui's double-click window.
pub fn harness_60fps() -> Harness<'static, GimbalApp> {
    Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_step_dt(1.0 / 60.0)
        .with_max_steps(400)
        .wgpu()
        .build_eframe(|cc| GimbalApp::new(cc, AppOptions::default()))
}

/// UI snapshots: text antialiasing may differ by a little on other rasterizers.
pub fn snapshot_options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(0.6).max_failed_pixels(200)
}

/// The numeric value of the widget labelled `label`.
pub fn value_of(h: &Harness<'_, GimbalApp>, label: &str) -> f64 {
    use egui_kittest::kittest::{NodeT as _, Queryable as _};
    h.get_by_label(label)
        .accesskit_node()
        .numeric_value()
        .unwrap_or_else(|| panic!("`{label}` has no numeric value"))
}
