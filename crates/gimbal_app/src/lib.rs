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

/// What "Embed" puts on the clipboard: an iframe tag that shows this view
/// in lecture notes, next to the page it came from (on the web), or on a
/// host to fill in (natively).
#[must_use]
pub fn embed_snippet(fragment: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    let folder = web::page_folder();
    #[cfg(not(target_arch = "wasm32"))]
    let folder = "https://YOUR.HOST/gimbal/".to_owned();
    iframe_tag(&folder, fragment)
}

/// Where "Open in Gimbal" goes from an embed: the full app beside it, on
/// the same view.
#[must_use]
pub fn full_app_url(fragment: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    let folder = web::page_folder();
    #[cfg(not(target_arch = "wasm32"))]
    let folder = String::new();
    format!("{folder}index.html#{fragment}")
}

/// `<iframe src="{folder}embed.html#{fragment}" …>`, the attribute escaped.
#[must_use]
pub fn iframe_tag(folder: &str, fragment: &str) -> String {
    let src = format!("{folder}embed.html#{fragment}")
        .replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    format!(
        "<iframe src=\"{src}\" width=\"640\" height=\"400\" style=\"border: 0\" title=\"Gimbal\" allow=\"fullscreen\"></iframe>"
    )
}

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

#[cfg(test)]
mod tests {
    #[test]
    fn the_embed_snippet_points_beside_the_page_and_escapes_the_link() {
        let tag = super::iframe_tag("https://uni.example/~me/gimbal/", "lesson=euler&t=0.5");
        assert_eq!(
            tag,
            "<iframe src=\"https://uni.example/~me/gimbal/embed.html#lesson=euler&amp;t=0.5\" \
             width=\"640\" height=\"400\" style=\"border: 0\" title=\"Gimbal\" allow=\"fullscreen\"></iframe>"
        );
        assert!(!super::iframe_tag("x/", "a\"><script>").contains("<script>"));
    }
}
