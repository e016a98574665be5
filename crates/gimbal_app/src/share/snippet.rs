//! What the Share menu puts on the clipboard: a link to this view, and the
//! snippets that show it in lecture notes (an iframe, a `data-gimbal` box,
//! a `mount()` call), each escaped for where it goes.

/// What "Embed" puts on the clipboard: an iframe tag that shows this view
/// in lecture notes, and the same view live in the page through the module,
/// both from `folder` (the app's, ending in `/`; empty natively, where a
/// host to fill in stands for it).
#[must_use]
pub fn embed_snippet(folder: &str, fragment: &str) -> String {
    let folder = if folder.is_empty() {
        "https://YOUR.HOST/gimbal/"
    } else {
        folder
    };
    format!(
        "<!-- Gimbal in an iframe: works on any page. -->\n{}\n\
         <!-- Or live in the page: every figure of the page shares one download. -->\n{}\n\
         <!-- Or driven by a script of your own (an inline one needs a CSP that allows it). -->\n{}",
        iframe_tag(folder, fragment),
        module_tag(folder, fragment),
        mount_call(folder, fragment)
    )
}

/// A box and an inline module that mounts the view into it and keeps its
/// handle, for a page that drives the figure (`view.set(…)`).
#[must_use]
pub fn mount_call(folder: &str, fragment: &str) -> String {
    format!(
        "<div id=\"gimbal-figure\" style=\"width: 640px; height: 400px\"></div>\n\
         <script type=\"module\">\n  \
         import {{ mount }} from \"{}\";\n  \
         const view = await mount(document.getElementById(\"gimbal-figure\"), {{ state: \"{}\", controls: \"compact\" }});\n\
         </script>",
        js_string(&format!("{folder}gimbal-embed.js")),
        js_string(fragment)
    )
}

/// `s` safe inside a double-quoted JS string in an HTML script: no quote,
/// backslash or `</script>` can end it early.
fn js_string(s: &str) -> String {
    s.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('<', "\\u003c")
        .replace('\n', "\\n")
}

/// The folder of the page the app runs in, with its `/` (empty natively).
#[must_use]
pub fn page_folder() -> String {
    #[cfg(target_arch = "wasm32")]
    return crate::web::page_folder();
    #[cfg(not(target_arch = "wasm32"))]
    String::new()
}

/// Where "Open in Gimbal" goes from an embed: the full app in `folder`, on
/// the same view.
#[must_use]
pub fn full_app_url(folder: &str, fragment: &str) -> String {
    format!("{folder}index.html#{fragment}")
}

/// `s` escaped for an HTML attribute's value.
fn attribute(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `<iframe src="{folder}embed.html#{fragment}" …>`, the attribute escaped.
#[must_use]
pub fn iframe_tag(folder: &str, fragment: &str) -> String {
    let src = attribute(&format!("{folder}embed.html#{fragment}"));
    format!(
        "<iframe src=\"{src}\" width=\"640\" height=\"400\" style=\"border: 0\" title=\"Gimbal\" allow=\"fullscreen\"></iframe>"
    )
}

/// A box that `gimbal-embed.js` mounts the view into, and the module: no
/// inline script, so it works under a strict Content-Security-Policy.
#[must_use]
pub fn module_tag(folder: &str, fragment: &str) -> String {
    let state = attribute(fragment);
    let module = attribute(&format!("{folder}gimbal-embed.js"));
    format!(
        "<div data-gimbal=\"{state}\" data-controls=\"compact\" style=\"width: 640px; height: 400px\"></div>\n\
         <script type=\"module\" src=\"{module}\"></script>"
    )
}

/// What "copy link" puts on the clipboard: the full app in `app_folder`
/// on this view when the app runs inside another page; else the page's
/// address with the fragment on the web, the command that opens it natively.
#[must_use]
pub fn link_text(app_folder: Option<&str>, fragment: &str) -> String {
    if let Some(folder) = app_folder {
        return full_app_url(folder, fragment);
    }
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::page_url(fragment)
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

    #[test]
    fn the_module_snippet_names_the_state_and_the_module_beside_the_app() {
        let tag = super::module_tag("https://uni.example/gimbal/", "lesson=quat&q=1");
        assert!(
            tag.starts_with("<div data-gimbal=\"lesson=quat&amp;q=1\" data-controls=\"compact\"")
        );
        assert!(tag.ends_with(
            "<script type=\"module\" src=\"https://uni.example/gimbal/gimbal-embed.js\"></script>"
        ));
        let snippet = super::embed_snippet("", "lesson=quat");
        assert_eq!(snippet.matches("https://YOUR.HOST/gimbal/").count(), 3);
    }

    #[test]
    fn the_mount_call_keeps_the_link_inside_its_string() {
        let call = super::mount_call("https://uni.example/gimbal/", "lesson=quat&q=1");
        assert!(
            call.contains(r#"import { mount } from "https://uni.example/gimbal/gimbal-embed.js";"#),
            "{call}"
        );
        assert!(
            call.contains(r#"{ state: "lesson=quat&q=1", controls: "compact" }"#),
            "{call}"
        );
        let hostile = super::mount_call("x/", "a\"</script><script>alert(1)//\\");
        assert!(!hostile.contains("</script><script>"), "{hostile}");
        assert!(
            hostile.contains(r#"a\"\u003c/script>\u003cscript>alert(1)//\\"#),
            "{hostile}"
        );
    }
}
