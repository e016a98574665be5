//! What a link carries: the state ([`state::State`]), the rotation every
//! lesson shares ([`current_rotation`]), the fragment grammar that writes and
//! reads it ([`fragment`]), the values its keys take ([`values`]), where a
//! running app's link goes ([`port`]), and the desktop's scene files.

pub mod current_rotation;
pub mod fragment;
pub mod port;
#[cfg(not(target_arch = "wasm32"))]
pub mod scene_file;
pub mod state;
pub mod values;
