//! Sharing a view: the Share menu's snippets and links ([`snippet`]), its
//! save entries and their window ([`export`]), static figures drawn
//! offscreen ([`figure`]), posters of embeds ([`poster`]) for the
//! boxes of a page ([`poster_page`]), and the desktop's screenshot of a first frame.

pub mod export;
pub mod figure;
#[cfg(not(target_arch = "wasm32"))]
pub mod poster;
#[cfg(not(target_arch = "wasm32"))]
pub mod poster_page;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) mod screenshot;
pub mod snippet;
