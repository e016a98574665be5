//! What a link carries: the state ([`state::State`]), the rotation every
//! lesson shares ([`current_rotation`]), the fragment grammar that writes and
//! reads it ([`fragment`]), the values its keys take ([`values`]), where a
//! running app's link goes ([`port`]), and the desktop's scene files.
//!
//! # Files
//! - `state.rs`: the serde `State`, the frame's fields and `lessons:
//!   lessons::Settings`.
//! - `current_rotation.rs`: the shared rotation, kept as its spec so it never
//!   drifts, with typed warnings.
//! - `fragment.rs`: the link grammar (`docs/links.md` is its reference).
//! - `values.rs`: the values keys share (a flag, a vector, a spec as text):
//!   the lessons' keys use these, never the grammar.
//! - `port.rs`: the `LinkPort` trait (the address bar, an embed's host page,
//!   or nowhere); a state from a script or message is checked whole by
//!   `Incoming::checked`.
//! - `scene_file.rs`: the desktop's scene file, the link's keys as JSON with a
//!   version.

pub mod current_rotation;
pub mod fragment;
pub mod port;
#[cfg(not(target_arch = "wasm32"))]
pub mod scene_file;
pub mod state;
pub mod values;
