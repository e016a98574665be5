//! Access for screen readers and the keyboard beyond what egui gives every
//! widget: the 3D view's text alternative ([`describe`]), matrices read as
//! tables ([`table`]) and the reduction
//! of AccessKit's tree that the web page mirrors into its DOM ([`mirror`];
//! the page's side is `web/access.js`, the wasm's `web/access.rs`).

pub mod describe;
pub mod mirror;
pub mod table;
