//! Gimbal's app: the eframe application shared by the desktop program and the
//! web page, its panels and its viewport.
//!
//! `main.rs` is the native entry point (the `gimbal` binary: the app, and
//! later command-line tools); [`web`] is the browser's. Both build a
//! [`GimbalApp`].

mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
mod frame_probe;
mod matrix_view;
mod rotation_panel;
#[cfg(not(target_arch = "wasm32"))]
mod screenshot;
mod viewport;
mod viewport_callback;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::{AppOptions, GimbalApp};
pub use rotation_panel::AxisAngles;
