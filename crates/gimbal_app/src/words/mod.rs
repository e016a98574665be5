//! Every string the UI shows, in two catalogs: English ([`en`], which
//! defines [`Catalog`]) and German ([`de`]); gimbal_math's messages in the
//! language in use ([`math`]); the numbers as the language writes them
//! ([`numbers`]); and the fonts that hold their glyphs.
//!
//! The language in use is per thread: the UI thread's app sets it every
//! frame from its state, and each test (a thread of its own) can speak
//! another without disturbing its neighbours. The command line's own
//! messages stay English.
//!
//! # Files
//! - `en.rs`: the English catalog, which defines `Catalog`, one field per
//!   string; `de.rs`: German, a `static` of the same struct, so a missing
//!   string does not compile, with the glossary of terms at its top.
//! - `mod.rs`: `Lang`, the thread's language, `tr()`, `fill`; `numbers.rs`:
//!   the decimal comma and `;` between numbers in German, and a parser that
//!   takes either mark.
//! - `math.rs`: gimbal_math's typed errors and warnings worded in German
//!   (English is gimbal_math's own); `fonts.rs`: the shipped font subsets.

pub mod de;
pub mod en;
pub mod exercises;
pub mod feedback;
pub mod fonts;
pub mod math;
pub mod numbers;
pub mod printing;

pub use en::Catalog;
use serde::{Deserialize, Serialize};
use std::cell::Cell;

/// A language Gimbal speaks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Lang {
    /// English, the default.
    #[default]
    En,
    /// German: the lecture's own language.
    De,
}

impl Lang {
    /// Every language, in the Settings menu's order.
    pub const ALL: [Self; 2] = [Self::En, Self::De];

    /// The code a link writes (`lang=de`): ISO 639-1.
    #[must_use]
    pub fn code(self) -> &'static str {
        match self {
            Self::En => "en",
            Self::De => "de",
        }
    }

    /// The language with `code` (`en`, `de`), as a link writes it.
    #[must_use]
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|lang| lang.code() == code)
    }

    /// The language's name in itself, as the Settings menu shows it.
    #[must_use]
    pub fn native_name(self) -> &'static str {
        match self {
            Self::En => "English",
            Self::De => "Deutsch",
        }
    }

    /// Its catalog.
    #[must_use]
    pub fn catalog(self) -> &'static Catalog {
        match self {
            Self::En => &en::EN,
            Self::De => &de::DE,
        }
    }

    /// Whether numbers are written with a decimal comma (`0,7071`).
    #[must_use]
    pub fn decimal_comma(self) -> bool {
        self == Self::De
    }

    /// The first of `preferred` that Gimbal speaks, best first, as the
    /// browser (`navigator.languages`) or the desktop's locale list them:
    /// `de-AT`, `de_DE.UTF-8` and `de` are German; English if none is.
    ///
    /// ```
    /// # use gimbal_app::words::Lang;
    /// assert_eq!(Lang::preferred(["fr-FR", "de-AT", "en"]), Lang::De);
    /// assert_eq!(Lang::preferred(["en-GB", "de"]), Lang::En);
    /// assert_eq!(Lang::preferred(["C.UTF-8"]), Lang::En);
    /// ```
    #[must_use]
    pub fn preferred<'a>(preferred: impl IntoIterator<Item = &'a str>) -> Self {
        preferred
            .into_iter()
            .find_map(|tag| {
                let primary = tag.split(['-', '_', '.', '@']).next().unwrap_or("");
                Self::from_code(&primary.to_ascii_lowercase())
            })
            .unwrap_or_default()
    }
}

thread_local! {
    static CURRENT: Cell<Lang> = const { Cell::new(Lang::En) };
}

/// The language this thread speaks.
#[must_use]
pub fn lang() -> Lang {
    CURRENT.with(Cell::get)
}

/// Makes this thread speak `lang` from now on.
pub fn set_lang(lang: Lang) {
    CURRENT.with(|current| current.set(lang));
}

/// `f`'s result, with this thread speaking `lang` while it runs.
pub fn speaking<T>(lang: Lang, f: impl FnOnce() -> T) -> T {
    let before = CURRENT.with(|current| current.replace(lang));
    let result = f();
    set_lang(before);
    result
}

/// Keeps the language chosen in Settings for the next visit: the browser
/// stores it; the desktop keeps it with the rest of its saved state.
pub fn remember_choice(choice: Option<Lang>) {
    #[cfg(target_arch = "wasm32")]
    crate::web::languages::remember(choice);
    #[cfg(not(target_arch = "wasm32"))]
    let _ = choice;
}

/// The catalog of the language in use.
#[must_use]
pub fn tr() -> &'static Catalog {
    lang().catalog()
}

/// `template` with each `{}` replaced by the next of `args`.
///
/// ```
/// # use gimbal_app::words::fill;
/// assert_eq!(fill("{} of {}", &["1", "3"]), "1 of 3");
/// ```
#[must_use]
pub fn fill(template: &str, args: &[&str]) -> String {
    let mut out = String::with_capacity(template.len());
    let mut args = args.iter();
    let mut rest = template;
    while let Some(at) = rest.find("{}") {
        out.push_str(&rest[..at]);
        out.push_str(args.next().copied().unwrap_or("{}"));
        rest = &rest[at + 2..];
    }
    out.push_str(rest);
    out
}

/// The keyboard help: each key and what it does.
#[must_use]
pub fn key_help() -> [(&'static str, &'static str); 7] {
    let t = tr();
    [
        ("1 – 7", t.key_lessons),
        ("R", t.key_reset),
        ("P", t.key_present),
        ("?", t.key_help),
        ("↑ ↓", t.key_arrows),
        ("Esc", t.key_escape),
        (t.key_mouse_name, t.key_mouse),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_string_is_non_empty_and_templates_are_balanced() {
        for (key, text) in en::EN.entries().into_iter().chain(de::DE.entries()) {
            assert!(!text.trim().is_empty(), "{key} is empty");
            assert!(!text.contains("{{") && !text.contains("}}"), "{key}");
            assert_eq!(
                text.matches('{').count(),
                text.matches('}').count(),
                "{key}"
            );
        }
    }

    #[test]
    fn fill_leaves_missing_arguments_visible() {
        assert_eq!(fill("a {} b {}", &["1"]), "a 1 b {}");
    }
}
