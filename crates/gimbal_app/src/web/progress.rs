//! The exercises' progress in the browser's local storage, under
//! `gimbal-progress`, in [`Progress::to_text`]'s short form. Storage may be
//! refused (a sandboxed iframe, a private window): then nothing is kept.

use crate::exercises::Progress;

/// Where it is kept.
const KEY: &str = "gimbal-progress";

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok()?
}

/// The progress kept, or none yet.
#[must_use]
pub fn load() -> Progress {
    storage()
        .and_then(|s| s.get_item(KEY).ok()?)
        .map(|text| Progress::from_text(&text))
        .unwrap_or_default()
}

/// Keeps `progress` for the next visit.
pub fn save(progress: &Progress) {
    if let Some(storage) = storage() {
        let _ = storage.set_item(KEY, &progress.to_text());
    }
}
