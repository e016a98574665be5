//! Access for screen readers and the keyboard beyond what egui gives every
//! widget: the 3D view's text alternative ([`describe`]), matrices read as
//! tables ([`table`]) and the reduction
//! of AccessKit's tree that the web page mirrors into its DOM ([`mirror`];
//! the page's side is `web/access.js`, the wasm's `web/access.rs`).
//!
//! # Files
//! - `describe.rs`: the 3D view's text alternative: the object's rotation in
//!   words, the rings, ghosts and labels drawn, and the lesson's own notes
//!   through `Lesson::view_notes`.
//! - `table.rs`: matrices read as tables: AccessKit table, row, header and
//!   cell nodes around an `egui::Grid`'s cells, with nothing drawn
//!   differently.
//! - `mirror.rs`: AccessKit's full tree each frame reduced to the nodes a
//!   reader meets and diffed against the last frame's, so the page is sent
//!   only what changed, as JSON.
//!
//! The 3D view's keys (arrows orbit, Shift+arrows move the handle) are in
//! `frame/viewport.rs`. On the web `web/access.rs` (an eframe plugin: it turns
//! AccessKit on, hands each frame's changes to the page and the page's actions
//! back to egui as `ActionRequest`s) pairs with the page's `web/access.js`
//! (the offer, hidden until the keyboard reaches it, and `a11y=1`) and
//! `web/mirror.js` (real buttons, inputs and tables over the canvas where each
//! widget is drawn, the view's text in a polite live region). Tests:
//! `tests/access.rs` and `tests/browser/access.test.mjs` (role locators,
//! Chromium's accessibility tree, the Tab order, axe-core); `cargo xtask bench
//! access` times frames with the mirror off and on.

pub mod describe;
pub mod mirror;
pub mod table;
