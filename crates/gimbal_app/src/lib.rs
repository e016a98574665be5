//! Gimbal's app: the eframe application shared by the desktop program and the
//! web page: the lesson frame, its lessons and panels, and its viewports.
//!
//! `main.rs` is the native entry point (the `gimbal` binary: the app and
//! the command-line tools); [`web`] is the browser's. Both build a
//! [`GimbalApp`]. The state ([`state::State`]) is what a link carries
//! ([`fragment`]); the lessons live in [`lessons`], one file each.

mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod current_rotation;
#[cfg(not(target_arch = "wasm32"))]
pub mod figure;
pub mod fonts;
pub mod fragment;
mod frame_probe;
mod keys;
mod layout;
pub mod lessons;
mod representations;
#[cfg(not(target_arch = "wasm32"))]
mod screenshot;
pub mod state;
pub mod text;
mod top_bar;
mod viewport;
mod viewport_callback;
#[cfg(target_arch = "wasm32")]
pub mod web;
mod widgets;

pub use app::{AppOptions, GimbalApp};
pub use layout::Layout;

/// What "copy link" puts on the clipboard: the page's address with the
/// fragment on the web, the command that opens it natively.
#[must_use]
pub fn link_text(fragment: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    {
        web::page_url(fragment)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        format!("gimbal open '{fragment}'")
    }
}
