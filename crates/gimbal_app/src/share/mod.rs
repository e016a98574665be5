//! Sharing a view: the Share menu's snippets and links ([`snippet`]), its
//! save entries and their window ([`export`]), static figures drawn
//! offscreen ([`figure`]), and the desktop's screenshot of a first frame.

pub mod export;
pub mod figure;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) mod screenshot;
pub mod snippet;
