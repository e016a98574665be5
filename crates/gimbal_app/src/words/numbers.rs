//! Numbers as the language in use writes them: German puts a decimal
//! comma (`0,7071`) and so separates the numbers of a tuple with a
//! semicolon (`(0,5; 0; 1)`). A field that takes one number reads both
//! marks. Only what the UI shows is written this way: the text format,
//! links, code exports and the command line keep the dot, since the text
//! format separates its numbers with commas.

use super::lang;

/// `value` with exactly `decimals` digits after the decimal mark, as
/// [`gimbal_math::format::fixed`] but in the language in use.
///
/// ```
/// # use gimbal_app::words::{Lang, numbers::fixed, speaking};
/// assert_eq!(fixed(-0.70710678, 4), "-0.7071");
/// assert_eq!(speaking(Lang::De, || fixed(-0.70710678, 4)), "-0,7071");
/// ```
#[must_use]
pub fn fixed(value: f64, decimals: usize) -> String {
    localized(gimbal_math::format::fixed(value, decimals))
}

/// `text`, a number (or several) written with decimal points, in the
/// language in use: the points become commas where it writes those.
#[must_use]
pub fn localized(text: String) -> String {
    if lang().decimal_comma() {
        text.replace('.', ",")
    } else {
        text
    }
}

/// What separates the numbers of a tuple: `, `, or `; ` where the decimal
/// mark is itself a comma.
#[must_use]
pub fn separator() -> &'static str {
    if lang().decimal_comma() { "; " } else { ", " }
}

/// A number typed into a field, in either convention: `0,5` and `0.5` are
/// both one half, whatever the language; spaces and a typographic minus
/// (`−`) are allowed. Text with more than one decimal mark is no number,
/// nor is one too large for an `f64`, an infinity or NaN.
///
/// ```
/// # use gimbal_app::words::numbers::parse;
/// assert_eq!(parse("0,5"), Some(0.5));
/// assert_eq!(parse(" −1.25 "), Some(-1.25));
/// assert_eq!(parse("1,000.5"), None);
/// assert_eq!(parse("1e999"), None);
/// assert_eq!(parse("NaN"), None);
/// ```
#[must_use]
pub fn parse(text: &str) -> Option<f64> {
    let text: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| match c {
            '−' => '-',
            ',' => '.',
            c => c,
        })
        .collect();
    if text.matches('.').count() > 1 {
        return None;
    }
    // `inf`, `NaN` and `1e999` are numbers to Rust, not to a student: a
    // field that took them would show (and compute with) no number at all.
    text.parse::<f64>().ok().filter(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::words::{Lang, speaking};

    #[test]
    fn german_writes_a_decimal_comma_and_semicolons_between_numbers() {
        speaking(Lang::De, || {
            assert_eq!(fixed(0.5, 2), "0,50");
            assert_eq!(fixed(-0.0001, 3), "0,000");
            assert_eq!(separator(), "; ");
        });
        assert_eq!(fixed(0.5, 2), "0.50");
        assert_eq!(separator(), ", ");
    }

    #[test]
    fn either_mark_parses_in_either_language() {
        for lang in Lang::ALL {
            speaking(lang, || {
                assert_eq!(parse("0,5"), Some(0.5));
                assert_eq!(parse("0.5"), Some(0.5));
                assert_eq!(parse("-3"), Some(-3.0));
                assert_eq!(parse("1e-3"), Some(0.001));
                assert_eq!(parse("0,5,1"), None);
                assert_eq!(parse(""), None);
            });
        }
    }
}
