//! The `data-gimbal` boxes of an HTML page, for `gimbal posters`: where
//! each is, what it shows and at what size, and the rewrite of their
//! `data-poster` and `data-poster-dark` attributes that leaves every other
//! byte of the page as it was. The page is read by html5gum, a WHATWG tokenizer, so comments,
//! scripts and entities (`&amp;` in a link) are read as a browser reads
//! them; the rewrite itself works on the tokenizer's byte offsets.

use html5gum::{DefaultEmitter, Token, Tokenizer};
use std::ops::Range;

/// A poster's size when the box gives none, in CSS pixels.
pub const DEFAULT_SIZE: [u32; 2] = [640, 400];

/// One `data-gimbal` box of a page.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FigureBox {
    /// The line of its start tag, from 1.
    pub line: usize,
    /// Its `data-gimbal` link, entities decoded.
    pub link: String,
    /// Its `data-controls` (`compact` when it has none).
    pub controls: String,
    /// Its size in CSS pixels: the `width` and `height` attributes, else the
    /// inline style's, else [`DEFAULT_SIZE`].
    pub size: [u32; 2],
    /// Its posters as the page has them now.
    pub posters: Posters,
    /// The bytes of its `data-poster` and `data-poster-dark` attributes
    /// (name to closing quote).
    spans: [Option<Range<usize>>; 2],
    /// Where a new attribute goes: just after the `data-gimbal` value.
    insert_at: usize,
}

/// A box's posters: the one a page shows, and the one it shows a reader
/// who prefers dark (none when the figure's link sets its theme).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Posters {
    /// `data-poster`.
    pub light: Option<String>,
    /// `data-poster-dark`.
    pub dark: Option<String>,
}

/// The attributes, in the order of [`Posters`]' fields.
const ATTRIBUTES: [&str; 2] = ["data-poster", "data-poster-dark"];

/// Every `data-gimbal` box of `html`, in the page's order.
#[must_use]
pub fn figure_boxes(html: &str) -> Vec<FigureBox> {
    let mut emitter = DefaultEmitter::<usize>::new_with_span();
    // Script and style bodies are text, not tags, as in a browser.
    emitter.naively_switch_states(true);
    let mut boxes = Vec::new();
    for Ok(token) in Tokenizer::new_with_emitter(html, emitter) {
        let Token::StartTag(tag) = token else {
            continue;
        };
        let attribute = |name: &str| {
            tag.attributes
                .get(name.as_bytes())
                .map(|value| (String::from_utf8_lossy(value).into_owned(), value.span))
        };
        let Some((link, link_span)) = attribute("data-gimbal") else {
            continue;
        };
        let Some(link_end) = attribute_end(html, link_span.start) else {
            continue;
        };
        let style = attribute("style").map(|(style, _)| style);
        let side = |name: &str, fallback: u32| {
            attribute(name)
                .and_then(|(value, _)| pixels(&value))
                .or_else(|| style.as_deref().and_then(|s| style_pixels(s, name)))
                .unwrap_or(fallback)
        };
        let spans = ATTRIBUTES.map(|name| {
            attribute(name).and_then(|(_, span)| Some(span.start..attribute_end(html, span.start)?))
        });
        let [light, dark] = ATTRIBUTES.map(|name| attribute(name).map(|(value, _)| value));
        boxes.push(FigureBox {
            line: html[..tag.span.start].matches('\n').count() + 1,
            link,
            controls: attribute("data-controls").map_or_else(|| "compact".to_owned(), |(c, _)| c),
            size: [
                side("width", DEFAULT_SIZE[0]),
                side("height", DEFAULT_SIZE[1]),
            ],
            posters: Posters { light, dark },
            spans,
            insert_at: link_end,
        });
    }
    boxes
}

/// `html` with each box's posters set as `posters` says (`None`: the box
/// is left as it is): each attribute replaced where the box has it, added
/// after its `data-gimbal` value where it has not, and removed where the
/// box has one that `posters` has not. Every other byte stays as it was.
///
/// # Panics
/// If `posters` is not one entry per box of [`figure_boxes`]`(html)`.
#[must_use]
pub fn with_posters(html: &str, boxes: &[FigureBox], posters: &[Option<Posters>]) -> String {
    assert_eq!(boxes.len(), posters.len(), "one entry a box");
    // Each edit: the bytes it replaces and what goes there.
    let mut edits: Vec<(Range<usize>, String)> = Vec::new();
    for (figure, wanted) in boxes.iter().zip(posters) {
        let Some(wanted) = wanted else { continue };
        // New attributes go after the `data-poster` the box has, else after the link.
        let mut added = String::new();
        let insert_at = figure.spans[0]
            .as_ref()
            .map_or(figure.insert_at, |span| span.end);
        let now = [&figure.posters.light, &figure.posters.dark];
        let next = [&wanted.light, &wanted.dark];
        for (((name, span), now), next) in ATTRIBUTES.iter().zip(&figure.spans).zip(now).zip(next) {
            if now == next {
                continue;
            }
            let attribute = next
                .as_ref()
                .map(|value| format!("{name}=\"{}\"", escape_attribute(value)));
            match (span, attribute) {
                (Some(span), Some(attribute)) => edits.push((span.clone(), attribute)),
                // With the space before it.
                (Some(span), None) => {
                    edits.push((span.start.saturating_sub(1)..span.end, String::new()));
                }
                (None, Some(attribute)) => {
                    added.push(' ');
                    added.push_str(&attribute);
                }
                (None, None) => {}
            }
        }
        if !added.is_empty() {
            edits.push((insert_at..insert_at, added));
        }
    }
    edits.sort_by_key(|(range, _)| (range.start, range.end));
    let mut out = String::with_capacity(html.len() + 96 * boxes.len());
    let mut at = 0;
    for (range, text) in edits {
        out.push_str(&html[at..range.start]);
        out.push_str(&text);
        at = range.end;
    }
    out.push_str(&html[at..]);
    out
}

/// The end of the attribute that starts at `start`: after its closing
/// quote, the end of an unquoted value, or of a name with no value.
fn attribute_end(html: &str, start: usize) -> Option<usize> {
    let bytes = html.as_bytes();
    let mut i = start;
    let skip_space = |mut i: usize| {
        while bytes.get(i).is_some_and(u8::is_ascii_whitespace) {
            i += 1;
        }
        i
    };
    while bytes
        .get(i)
        .is_some_and(|b| !b.is_ascii_whitespace() && !matches!(b, b'=' | b'>' | b'/'))
    {
        i += 1;
    }
    let name_end = i;
    i = skip_space(i);
    if bytes.get(i) != Some(&b'=') {
        return Some(name_end);
    }
    i = skip_space(i + 1);
    match bytes.get(i)? {
        quote @ (b'"' | b'\'') => {
            let close = html[i + 1..].find(char::from(*quote))?;
            Some(i + 1 + close + 1)
        }
        _ => {
            while bytes
                .get(i)
                .is_some_and(|b| !b.is_ascii_whitespace() && *b != b'>')
            {
                i += 1;
            }
            Some(i)
        }
    }
}

/// A whole number of CSS pixels: `640` or `640px`, within 1 to 4096.
fn pixels(text: &str) -> Option<u32> {
    let text = text.trim();
    let number = text.strip_suffix("px").unwrap_or(text).trim_end();
    number.parse().ok().filter(|n| (1..=4096).contains(n))
}

/// The `width` or `height` of an inline style, if it is in pixels.
fn style_pixels(style: &str, property: &str) -> Option<u32> {
    style.split(';').rev().find_map(|declaration| {
        let (name, value) = declaration.split_once(':')?;
        let value = value.trim();
        (name.trim().eq_ignore_ascii_case(property) && value.ends_with("px"))
            .then(|| pixels(value))
            .flatten()
    })
}

/// `text` fit for a double-quoted attribute.
fn escape_attribute(text: &str) -> String {
    text.replace('&', "&amp;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAGE: &str = "<!doctype html>\n<p>Text &amp; more</p>\n\
        <!-- <div data-gimbal=\"lesson=quat\"></div> -->\n\
        <div class=\"figure\" data-gimbal=\"lesson=affine&amp;reversed=1\"\n     data-controls=\"none\" aria-label=\"T · R\"></div>\n\
        <script>let s = '<div data-gimbal=\"lesson=euler\">';</script>\n\
        <div data-gimbal='lesson=euler' style=\"height: 300px; width:500px\" data-poster=\"old.png\"></div>\n\
        <DIV DATA-GIMBAL=lesson=interp width=\"720\" height=480></DIV>\n";

    #[test]
    fn boxes_are_found_as_a_browser_reads_them() {
        let boxes = figure_boxes(PAGE);
        assert_eq!(boxes.len(), 3, "not in a comment or a script: {boxes:#?}");
        assert_eq!(boxes[0].line, 4);
        assert_eq!(boxes[0].link, "lesson=affine&reversed=1");
        assert_eq!(boxes[0].controls, "none");
        assert_eq!(boxes[0].size, DEFAULT_SIZE);
        assert_eq!(boxes[0].posters, Posters::default());
        assert_eq!(boxes[1].line, 7);
        assert_eq!(boxes[1].size, [500, 300]);
        assert_eq!(boxes[1].controls, "compact");
        assert_eq!(boxes[1].posters.light.as_deref(), Some("old.png"));
        assert_eq!(boxes[2].link, "lesson=interp");
        assert_eq!(boxes[2].size, [720, 480]);
    }

    fn light(name: &str) -> Option<Posters> {
        Some(Posters {
            light: Some(name.to_owned()),
            dark: None,
        })
    }

    fn both(light: &str, dark: &str) -> Option<Posters> {
        Some(Posters {
            light: Some(light.to_owned()),
            dark: Some(dark.to_owned()),
        })
    }

    #[test]
    fn posters_are_added_and_replaced_and_nothing_else_moves() {
        let boxes = figure_boxes(PAGE);
        let posters = [both("p/a.png", "p/a-dark.png"), light("p/b.png"), None];
        let out = with_posters(PAGE, &boxes, &posters);
        let expected = PAGE
            .replace(
                "reversed=1\"\n",
                "reversed=1\" data-poster=\"p/a.png\" data-poster-dark=\"p/a-dark.png\"\n",
            )
            .replace("data-poster=\"old.png\"", "data-poster=\"p/b.png\"");
        assert_eq!(out, expected);
        // Once more changes nothing.
        let again = figure_boxes(&out);
        assert_eq!(Some(again[0].posters.clone()), posters[0]);
        assert_eq!(with_posters(&out, &again, &posters), out);
    }

    #[test]
    fn a_dark_poster_no_longer_wanted_goes_with_its_space() {
        let html = "<div data-gimbal=\"lesson=quat&amp;theme=light\" data-poster=\"a.png\" data-poster-dark=\"b.png\"></div>";
        let boxes = figure_boxes(html);
        let out = with_posters(html, &boxes, &[light("c.png")]);
        assert_eq!(
            out,
            "<div data-gimbal=\"lesson=quat&amp;theme=light\" data-poster=\"c.png\"></div>"
        );
        // And one wanted again comes back, after the light one.
        let boxes = figure_boxes(&out);
        let back = with_posters(&out, &boxes, &[both("c.png", "d.png")]);
        assert_eq!(
            back,
            "<div data-gimbal=\"lesson=quat&amp;theme=light\" data-poster=\"c.png\" data-poster-dark=\"d.png\"></div>"
        );
    }

    #[test]
    fn unquoted_and_valueless_attributes_end_where_they_should() {
        let html = "<div data-gimbal=lesson=quat data-poster=x.png hidden></div>";
        let boxes = figure_boxes(html);
        let out = with_posters(html, &boxes, &[light("y.png")]);
        assert_eq!(
            out,
            "<div data-gimbal=lesson=quat data-poster=\"y.png\" hidden></div>"
        );
        let bare = "<div data-gimbal></div>";
        let boxes = figure_boxes(bare);
        assert_eq!(boxes[0].link, "");
        let out = with_posters(bare, &boxes, &[light("z.png")]);
        assert_eq!(out, "<div data-gimbal data-poster=\"z.png\"></div>");
    }

    #[test]
    fn a_built_mdbook_chapter_is_read_as_its_reader_sees_it() {
        // mdBook's page: its scripts, and a code sample of a box (escaped, so
        // text, not a box) beside the real one its Markdown holds.
        let chapter = "<!DOCTYPE HTML>\n<html lang=\"en\" class=\"light\" dir=\"ltr\">\n<head>\n\
            <script>var path_to_root = \"\"; if (x < 1 && y > 2) { document.write('<div data-gimbal=\"no\">'); }</script>\n\
            </head>\n<body>\n<main>\n<h1 id=\"euler\"><a class=\"header\" href=\"#euler\">Euler</a></h1>\n\
            <pre><code class=\"language-html\">&lt;div data-gimbal=\"lesson=quat\"&gt;&lt;/div&gt;\n</code></pre>\n\
            <div data-gimbal=\"lesson=euler&amp;convention=ZYX\" width=\"640\" height=\"360\"></div>\n\
            </main>\n<script src=\"book.js\"></script>\n</body>\n</html>\n";
        let boxes = figure_boxes(chapter);
        assert_eq!(boxes.len(), 1, "{boxes:#?}");
        assert_eq!(boxes[0].link, "lesson=euler&convention=ZYX");
        assert_eq!(boxes[0].size, [640, 360]);
        assert_eq!(boxes[0].line, 11);
    }

    #[test]
    fn sizes_come_from_pixels_only() {
        assert_eq!(pixels("640"), Some(640));
        assert_eq!(pixels(" 640px "), Some(640));
        assert_eq!(pixels("100%"), None);
        assert_eq!(pixels("0"), None);
        assert_eq!(pixels("99999"), None);
        assert_eq!(
            style_pixels("width: 100%; height: 420px", "height"),
            Some(420)
        );
        assert_eq!(style_pixels("width: 100%; height: 420px", "width"), None);
        assert_eq!(style_pixels("max-height: 20px", "height"), None);
        assert_eq!(style_pixels("height: 2em", "height"), None);
    }

    #[test]
    fn a_poster_path_is_escaped_for_its_attribute() {
        let html = "<div data-gimbal=\"lesson=quat\"></div>";
        let boxes = figure_boxes(html);
        let out = with_posters(html, &boxes, &[light("a\"&b.png")]);
        assert!(out.contains("data-poster=\"a&quot;&amp;b.png\""), "{out}");
    }
}
