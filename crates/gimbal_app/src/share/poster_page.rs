//! The `data-gimbal` boxes of an HTML page, for `gimbal posters`: where
//! each is, what it shows and at what size, and the rewrite that puts each
//! box's poster into its own markup (an `<img>`, or a `<picture>` with the
//! dark one, first in the box) so that the browser fetches it while it
//! parses the page, before any script; every other byte of the page stays
//! as it was. The page is read by html5gum, a WHATWG tokenizer, so
//! comments, scripts and entities (`&amp;` in a link) are read as a browser
//! reads them; the rewrite itself works on the tokenizer's byte offsets.

use html5gum::{DefaultEmitter, Token, Tokenizer};
use std::ops::Range;

/// A poster's size when the box gives none, in CSS pixels.
pub const DEFAULT_SIZE: [u32; 2] = [640, 400];

/// The class of the poster markup in a box, which `gimbal-embed.js` adopts.
pub const POSTER_CLASS: &str = "gimbal-poster";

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
    /// Its `aria-label`, which its poster's `alt` repeats.
    pub label: Option<String>,
    /// Its posters as the page has them now: in its poster markup, else in
    /// the `data-poster` attributes of earlier versions.
    pub posters: Posters,
    /// The bytes of its `data-poster` and `data-poster-dark` attributes
    /// (name to closing quote), which the markup replaces.
    attributes: [Option<Range<usize>>; 2],
    /// The bytes of the poster markup it holds, or an empty range just
    /// after its start tag, where the markup goes.
    markup: Range<usize>,
}

/// A box's posters: the one a page shows, and the one it shows a reader
/// who prefers dark (none when the figure's link sets its theme).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Posters {
    /// The light poster's URL.
    pub light: Option<String>,
    /// The dark poster's URL.
    pub dark: Option<String>,
}

/// A poster as [`with_posters`] writes it into its box.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PosterMarkup {
    /// The poster's URL, relative to the page.
    pub light: String,
    /// The dark poster's URL, for a reader who prefers dark.
    pub dark: Option<String>,
    /// What the figure shows, in words: the image's `alt`.
    pub alt: String,
    /// The box's size in CSS pixels: the image's `width` and `height`, so
    /// that the page keeps its place before the image arrives.
    pub size: [u32; 2],
}

impl PosterMarkup {
    /// The HTML: `<img class="gimbal-poster" …>`, or with a dark poster
    /// `<picture class="gimbal-poster"><source media="(prefers-color-scheme:
    /// dark)" …><img …></picture>`, on one line (in Markdown an HTML block
    /// ends at a blank line). No inline style: a strict CSP allows it.
    #[must_use]
    pub fn html(&self) -> String {
        let [width, height] = self.size;
        let image = |class: &str| {
            format!(
                "<img{class} src=\"{}\" width=\"{width}\" height=\"{height}\" alt=\"{}\" decoding=\"async\" fetchpriority=\"high\">",
                escape_attribute(&url_path(&self.light)),
                escape_attribute(&self.alt),
            )
        };
        let class = format!(" class=\"{POSTER_CLASS}\"");
        match &self.dark {
            None => image(&class),
            Some(dark) => format!(
                "<picture{class}><source media=\"(prefers-color-scheme: dark)\" srcset=\"{}\">{}</picture>",
                escape_attribute(&url_path(dark)),
                image(""),
            ),
        }
    }
}

/// The attributes of earlier versions, in the order of [`Posters`]' fields.
const ATTRIBUTES: [&str; 2] = ["data-poster", "data-poster-dark"];

/// Every `data-gimbal` box of `html`, in the page's order.
#[must_use]
pub fn figure_boxes(html: &str) -> Vec<FigureBox> {
    let mut emitter = DefaultEmitter::<usize>::new_with_span();
    // Script and style bodies are text, not tags, as in a browser.
    emitter.naively_switch_states(true);
    let tokens: Vec<Token<usize>> = Tokenizer::new_with_emitter(html, emitter)
        .filter_map(Result::ok)
        .collect();
    let mut boxes = Vec::new();
    for (at, token) in tokens.iter().enumerate() {
        let Token::StartTag(tag) = token else {
            continue;
        };
        let attribute = |name: &str| {
            tag.attributes
                .get(name.as_bytes())
                .map(|value| (String::from_utf8_lossy(value).into_owned(), value.span))
        };
        let Some((link, _)) = attribute("data-gimbal") else {
            continue;
        };
        let style = attribute("style").map(|(style, _)| style);
        let side = |name: &str, fallback: u32| {
            attribute(name)
                .and_then(|(value, _)| pixels(&value))
                .or_else(|| style.as_deref().and_then(|s| style_pixels(s, name)))
                .unwrap_or(fallback)
        };
        let attributes = ATTRIBUTES.map(|name| {
            attribute(name).and_then(|(_, span)| Some(span.start..attribute_end(html, span.start)?))
        });
        let [light, dark] = ATTRIBUTES.map(|name| attribute(name).map(|(value, _)| value));
        let (markup, in_markup) = poster_markup(&tokens[at + 1..])
            .unwrap_or((tag.span.end..tag.span.end, Posters::default()));
        boxes.push(FigureBox {
            line: html[..tag.span.start].matches('\n').count() + 1,
            link,
            controls: attribute("data-controls").map_or_else(|| "compact".to_owned(), |(c, _)| c),
            size: [
                side("width", DEFAULT_SIZE[0]),
                side("height", DEFAULT_SIZE[1]),
            ],
            label: attribute("aria-label").map(|(label, _)| label),
            posters: if in_markup.light.is_some() {
                in_markup
            } else {
                Posters { light, dark }
            },
            attributes,
            markup,
        });
    }
    boxes
}

/// The poster markup that `after` (the tokens after a box's start tag)
/// opens with, past white space: its bytes and its posters.
fn poster_markup(after: &[Token<usize>]) -> Option<(Range<usize>, Posters)> {
    let mut tokens = after.iter().skip_while(
        |token| matches!(token, Token::String(text) if text.iter().all(u8::is_ascii_whitespace)),
    );
    let Some(Token::StartTag(first)) = tokens.next() else {
        return None;
    };
    let value = |tag: &html5gum::StartTag<usize>, name: &str| {
        tag.attributes
            .get(name.as_bytes())
            .map(|value| String::from_utf8_lossy(value).into_owned())
    };
    let ours = value(first, "class")
        .is_some_and(|class| class.split_ascii_whitespace().any(|c| c == POSTER_CLASS));
    if !ours {
        return None;
    }
    let mut posters = Posters::default();
    match first.name.as_slice() {
        b"img" => {
            posters.light = value(first, "src");
            Some((first.span.start..first.span.end, posters))
        }
        b"picture" => {
            let mut end = first.span.end;
            for token in tokens {
                match token {
                    Token::StartTag(tag) if tag.name.as_slice() == b"source" => {
                        posters.dark = posters.dark.or_else(|| value(tag, "srcset"));
                        end = tag.span.end;
                    }
                    Token::StartTag(tag) if tag.name.as_slice() == b"img" => {
                        posters.light = value(tag, "src");
                        end = tag.span.end;
                    }
                    Token::EndTag(tag) if tag.name.as_slice() == b"picture" => {
                        end = tag.span.end;
                        break;
                    }
                    _ => break,
                }
            }
            Some((first.span.start..end, posters))
        }
        _ => None,
    }
}

/// `html` with each box's poster markup as `posters` says (`None`: the box
/// is left as it is): written first in the box, in place of the markup it
/// had and of the `data-poster` attributes of earlier versions. Every other
/// byte stays as it was, so a second run with the same posters changes
/// nothing.
///
/// # Panics
/// If `posters` is not one entry per box of [`figure_boxes`]`(html)`.
#[must_use]
pub fn with_posters(html: &str, boxes: &[FigureBox], posters: &[Option<PosterMarkup>]) -> String {
    assert_eq!(boxes.len(), posters.len(), "one entry a box");
    // Each edit: the bytes it replaces and what goes there.
    let mut edits: Vec<(Range<usize>, String)> = Vec::new();
    for (figure, wanted) in boxes.iter().zip(posters) {
        let Some(wanted) = wanted else { continue };
        for span in figure.attributes.iter().flatten() {
            edits.push((with_space_before(html, span), String::new()));
        }
        let markup = wanted.html();
        if html[figure.markup.clone()] != markup {
            edits.push((figure.markup.clone(), markup));
        }
    }
    edits.sort_by_key(|(range, _)| (range.start, range.end));
    let mut out = String::with_capacity(html.len() + 256 * boxes.len());
    let mut at = 0;
    for (range, text) in edits {
        out.push_str(&html[at..range.start]);
        out.push_str(&text);
        at = range.end;
    }
    out.push_str(&html[at..]);
    out
}

/// `span` (an attribute) with the white space before it, which goes with it.
fn with_space_before(html: &str, span: &Range<usize>) -> Range<usize> {
    let before = html[..span.start].trim_end_matches(|c: char| c.is_ascii_whitespace());
    before.len()..span.end
}

/// `path` fit for a URL's path (and for `srcset`, which white space and
/// commas split): those, `%`, `#`, `?` and quotes percent-encoded; the
/// rest, non-ASCII letters too, as it is (browsers take them).
fn url_path(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    for c in path.chars() {
        if c.is_ascii_whitespace() || matches!(c, ',' | '%' | '#' | '?' | '"' | '\'') {
            out.push_str(&format!("%{:02X}", u32::from(c)));
        } else {
            out.push(c);
        }
    }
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

    fn markup(light: &str, dark: Option<&str>, size: [u32; 2]) -> Option<PosterMarkup> {
        Some(PosterMarkup {
            light: light.to_owned(),
            dark: dark.map(str::to_owned),
            alt: "T · R".to_owned(),
            size,
        })
    }

    #[test]
    fn posters_go_into_their_boxes_and_nothing_else_moves() {
        let boxes = figure_boxes(PAGE);
        let posters = [
            markup("p/a.png", Some("p/a-dark.png"), boxes[0].size),
            markup("p/b.png", None, boxes[1].size),
            None,
        ];
        let out = with_posters(PAGE, &boxes, &posters);
        let expected = PAGE
            .replace(
                "aria-label=\"T · R\"></div>",
                "aria-label=\"T · R\"><picture class=\"gimbal-poster\">\
                 <source media=\"(prefers-color-scheme: dark)\" srcset=\"p/a-dark.png\">\
                 <img src=\"p/a.png\" width=\"640\" height=\"400\" alt=\"T · R\" decoding=\"async\" fetchpriority=\"high\">\
                 </picture></div>",
            )
            // The attribute of an earlier version goes, with its space.
            .replace(
                " data-poster=\"old.png\"></div>",
                "><img class=\"gimbal-poster\" src=\"p/b.png\" width=\"500\" height=\"300\" alt=\"T · R\" \
                 decoding=\"async\" fetchpriority=\"high\"></div>",
            );
        assert_eq!(out, expected);
        // The boxes read back with their posters, and once more changes nothing.
        let again = figure_boxes(&out);
        assert_eq!(again.len(), 3);
        assert_eq!(again[0].posters.light.as_deref(), Some("p/a.png"));
        assert_eq!(again[0].posters.dark.as_deref(), Some("p/a-dark.png"));
        assert_eq!(again[1].posters.light.as_deref(), Some("p/b.png"));
        assert_eq!(again[1].posters.dark, None);
        assert_eq!(with_posters(&out, &again, &posters), out);
    }

    #[test]
    fn a_poster_replaces_the_one_in_its_box_and_keeps_the_rest_of_it() {
        let html = "<div data-gimbal=\"lesson=quat\">\n  <img class=\"gimbal-poster\" src=\"old.png\" alt=\"x\">\
            <p>Without script: <a href=\"/#lesson=quat\">open it</a>.</p></div>";
        let boxes = figure_boxes(html);
        assert_eq!(boxes[0].posters.light.as_deref(), Some("old.png"));
        let out = with_posters(
            html,
            &boxes,
            &[markup("new.png", Some("dark.png"), [320, 200])],
        );
        assert!(
            out.starts_with(
                "<div data-gimbal=\"lesson=quat\">\n  <picture class=\"gimbal-poster\">"
            ) && out.ends_with(
                "</picture><p>Without script: <a href=\"/#lesson=quat\">open it</a>.</p></div>"
            ),
            "{out}"
        );
        // And back to one poster: the picture goes whole.
        let boxes = figure_boxes(&out);
        let back = with_posters(&out, &boxes, &[markup("new.png", None, [320, 200])]);
        assert_eq!(
            back,
            "<div data-gimbal=\"lesson=quat\">\n  <img class=\"gimbal-poster\" src=\"new.png\" width=\"320\" height=\"200\" \
             alt=\"T · R\" decoding=\"async\" fetchpriority=\"high\"><p>Without script: <a href=\"/#lesson=quat\">open it</a>.</p></div>"
        );
    }

    #[test]
    fn an_image_of_the_page_author_stays_where_it_is() {
        let html = "<div data-gimbal=\"lesson=quat\"><img src=\"photo.jpg\" alt=\"A photo\"></div>";
        let boxes = figure_boxes(html);
        assert_eq!(boxes[0].posters, Posters::default());
        let out = with_posters(html, &boxes, &[markup("p.png", None, [10, 10])]);
        assert!(
            out.ends_with("fetchpriority=\"high\"><img src=\"photo.jpg\" alt=\"A photo\"></div>"),
            "{out}"
        );
    }

    #[test]
    fn attributes_of_earlier_versions_go_on_any_line() {
        let html = "<div data-gimbal=lesson=quat\n     data-poster=x.png data-poster-dark='y.png'\n     hidden></div>";
        let boxes = figure_boxes(html);
        assert_eq!(boxes[0].posters.light.as_deref(), Some("x.png"));
        assert_eq!(boxes[0].posters.dark.as_deref(), Some("y.png"));
        let out = with_posters(html, &boxes, &[markup("z.png", None, [10, 10])]);
        assert!(out.starts_with("<div data-gimbal=lesson=quat\n     hidden><img class=\"gimbal-poster\" src=\"z.png\""), "{out}");
        let bare = "<div data-gimbal></div>";
        let boxes = figure_boxes(bare);
        assert_eq!(boxes[0].link, "");
        assert_eq!(boxes[0].label, None);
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
    fn a_poster_path_and_its_words_are_escaped_for_their_attributes() {
        let html = "<div data-gimbal=\"lesson=quat\"></div>";
        let boxes = figure_boxes(html);
        let poster = PosterMarkup {
            light: "my notes, 50%.posters/a&b.png".to_owned(),
            dark: Some("my notes, 50%.posters/d.png".to_owned()),
            alt: "\"q\" & p".to_owned(),
            size: [10, 10],
        };
        let out = with_posters(html, &boxes, &[Some(poster)]);
        assert!(
            out.contains("src=\"my%20notes%2C%2050%25.posters/a&amp;b.png\""),
            "{out}"
        );
        assert!(
            out.contains("srcset=\"my%20notes%2C%2050%25.posters/d.png\""),
            "{out}"
        );
        assert!(out.contains("alt=\"&quot;q&quot; &amp; p\""), "{out}");
    }
}
