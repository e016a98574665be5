//! Helpers shared by Gimbal's workspace-level tests: a headless GPU and
//! golden-image comparison.
//!
//! Set `UPDATE_SNAPSHOTS=1` to rewrite golden images that differ (and
//! `UPDATE_SNAPSHOTS=force` to rewrite all), as egui_kittest does for the app.

#![cfg(not(target_arch = "wasm32"))]

pub mod golden;

use gimbal_render::headless::HeadlessGpu;

/// A headless device, or a panic that says what to install.
#[must_use]
pub fn gpu() -> HeadlessGpu {
    match HeadlessGpu::new() {
        Ok(gpu) => gpu,
        Err(err) => panic!("GPU tests need a wgpu adapter: {err}"),
    }
}
