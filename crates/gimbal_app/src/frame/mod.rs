//! The lesson frame: the app around the lessons, which lays out the bars,
//! panels and viewports for the screen it is on, handles the keyboard, and
//! shows the representations panel beside every lesson. It knows lessons
//! only through [`crate::lessons::LESSONS`] and the `Lesson` trait.
//!
//! # Files
//! - `app.rs`: the app (state, keys, link, the views); `app/panels.rs`: the
//!   panels, the link banner and the embed's chrome, placed as the layout
//!   says.
//! - `layout.rs`: which arrangement fits the screen, each side panel's share,
//!   presentation zoom.
//! - `top_bar.rs`: the lesson bar and Settings, the language among them;
//!   `keys.rs`: shortcuts and their help.
//! - `representations.rs`: the linked representations panel.
//! - `viewport.rs`: the 3D widget (input, labels; `viewport::split` tiles more
//!   than two views); `viewport_callback.rs`: its egui_wgpu paint callback, a
//!   target per view.
//! - `probe.rs`: what the browser tests read as `window.__gimbal`.

pub mod app;
pub mod compare;
pub(crate) mod keys;
pub mod layout;
pub mod probe;
pub(crate) mod representations;
pub(crate) mod top_bar;
pub(crate) mod viewport;
pub(crate) mod viewport_callback;
