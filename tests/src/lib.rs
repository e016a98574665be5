//! Helpers shared by Gimbal's workspace-level tests: a headless GPU and
//! golden-image comparison.
//!
//! Set `UPDATE_SNAPSHOTS=1` to rewrite golden images that differ (and
//! `UPDATE_SNAPSHOTS=force` to rewrite all), as egui_kittest does for the app.
//!
//! # The suites
//! One test binary, `tests/suite/` (one link for all, not one each):
//! - `shader_validation.rs`: every WGSL file parsed and validated by naga,
//!   and translated to GLSL ES 3.00 for WebGL2.
//! - `gpu_parity.rs`: the WGSL transform against gimbal_math.
//! - Golden renders (`tests/golden/*.png`): `golden_render.rs`, and
//!   `ghosts_planes_trails.rs` with the mirrors, trails, 1 000 ghosts and the
//!   one-draw test of 10 000.
//!
//! Beside them:
//! - `browser/`: the Chromium end-to-end tests (node's test runner,
//!   playwright-core): `e2e.test.mjs` the lab and its page, `links.test.mjs`
//!   links in and out, `lessons.test.mjs` the interpolation lesson and the
//!   exercises, `embed.test.mjs`
//!   figures in other pages, `poster.test.mjs` posters and print,
//!   `slides.test.mjs` a reveal.js deck's scaled slides, `access.test.mjs`,
//!   `class.test.mjs` over a real Mosquitto, `reliability.test.mjs` panics and
//!   lost GPUs; `helpers.mjs` what they share.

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
