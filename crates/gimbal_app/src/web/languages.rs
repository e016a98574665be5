//! The reader's languages on the web: the browser's list
//! (`navigator.languages`) and the choice made in Settings, which the
//! browser keeps (`localStorage`) for the next visit. Storage may be
//! refused (a sandboxed iframe, a private window): then nothing is kept.

use crate::words::Lang;

/// Where the choice is kept.
const KEY: &str = "gimbal-lang";

/// The first of the browser's languages that Gimbal speaks, else English.
#[must_use]
pub fn browser_lang() -> Lang {
    let tags: Vec<String> = web_sys::window()
        .map(|w| {
            w.navigator()
                .languages()
                .iter()
                .filter_map(|tag| tag.as_string())
                .collect()
        })
        .unwrap_or_default();
    Lang::preferred(tags.iter().map(String::as_str))
}

/// The language chosen in Settings on an earlier visit, if any.
#[must_use]
pub fn chosen_lang() -> Option<Lang> {
    let storage = web_sys::window()?.local_storage().ok()??;
    Lang::from_code(&storage.get_item(KEY).ok()??)
}

/// Keeps `choice` for the next visit (`None`: follow the browser again).
pub fn remember(choice: Option<Lang>) {
    let Some(storage) = web_sys::window().and_then(|w| w.local_storage().ok().flatten()) else {
        return;
    };
    let _ = match choice {
        Some(lang) => storage.set_item(KEY, lang.code()),
        None => storage.remove_item(KEY),
    };
}
