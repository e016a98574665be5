//! The workspace-level tests, one module per suite, in one test binary
//! (one link of wgpu and naga, not four): shader validation, GPU parity,
//! golden renders.

#![cfg(not(target_arch = "wasm32"))]

mod ghosts_planes_trails;
mod golden_render;
mod gpu_parity;
mod libraries;
mod shader_validation;
mod view_glm;
