//! Sharing a view: the Share menu's snippets and links ([`snippet`]), its
//! save entries and their window ([`export`]), static figures drawn
//! offscreen ([`figure`]), posters of embeds ([`poster`]) for the
//! boxes of a page ([`poster_page`]), and the desktop's screenshot of a first frame.
//!
//! # Files
//! - `snippet.rs`: links, the iframe tag, the `data-gimbal` box, the `mount()`
//!   call, each escaped.
//! - `export.rs`: the Share menu's save entries and their window.
//! - `figure.rs`: static figures, a link's views through the same viewport
//!   widget, drawn offscreen by egui_wgpu on any device, optionally
//!   transparent (`gimbal render` and "Save image").
//! - `screenshot.rs`: the desktop's first-frame screenshot.
//! - `poster.rs`: an embed's first settled frame, the whole embed at its box's
//!   size, run headless as eframe runs it on the page (`gimbal posters`);
//!   `poster_page.rs`: a page's `data-gimbal` boxes as html5gum reads them,
//!   with their byte offsets, and the `data-poster` rewrite that leaves every
//!   other byte.

pub mod export;
pub mod figure;
#[cfg(not(target_arch = "wasm32"))]
pub mod poster;
#[cfg(not(target_arch = "wasm32"))]
pub mod poster_page;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) mod screenshot;
pub mod snippet;
