//! The guide (`docs/*.md`) as pages of the site (`cargo xtask dist` writes
//! them to `dist/guide/`), and the check that every relative link in the
//! README, ARCHITECTURE and the guide reaches a file, and every `#anchor`
//! a heading of it.
//!
//! The Markdown is read by pulldown-cmark (CommonMark with GitHub's tables),
//! and headings get GitHub's anchors, so a link that works on the
//! repository's pages works in the site. Links between guide pages become
//! links between the site's pages; a link to a file outside `docs/` (the
//! code) becomes its text, since the site does not carry the code. A guide
//! page's live figures are `data-gimbal` boxes in its Markdown, with the
//! posters `gimbal posters docs/PAGE.md` made for them: the rendered page
//! loads `gimbal-embed.js` beside the lab, and the posters show at once and
//! on paper.

use crate::process::root;
use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The Markdown files whose links must resolve.
#[cfg(test)]
pub fn checked_files() -> Result<Vec<PathBuf>, String> {
    let mut files = vec![root().join("README.md"), root().join("ARCHITECTURE.md")];
    files.extend(guide_pages()?);
    Ok(files)
}

/// `docs/*.md`, sorted.
fn guide_pages() -> Result<Vec<PathBuf>, String> {
    let docs = root().join("docs");
    let mut pages: Vec<PathBuf> = std::fs::read_dir(&docs)
        .map_err(|err| format!("listing {}: {err}", docs.display()))?
        .flatten()
        .map(|entry| entry.path())
        .filter(|path| path.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    Ok(pages)
}

fn options() -> Options {
    Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH
}

/// Every relative link of `markdown` that does not resolve, as
/// `FILE: TARGET: why`; `anchors` caches each Markdown file's anchors.
#[cfg(test)]
fn broken_links(
    file: &Path,
    markdown: &str,
    anchors: &mut HashMap<PathBuf, Vec<String>>,
) -> Vec<String> {
    let here = file.parent().unwrap_or(Path::new("."));
    let mut broken = Vec::new();
    for event in Parser::new_ext(markdown, options()) {
        let (Event::Start(Tag::Link { dest_url, .. }) | Event::Start(Tag::Image { dest_url, .. })) =
            event
        else {
            continue;
        };
        let Some((path, anchor)) = relative_target(&dest_url) else {
            continue;
        };
        let target = if path.is_empty() {
            file.to_path_buf()
        } else {
            here.join(path)
        };
        let shown = format!("{}: {dest_url}", file.display());
        if !target.exists() {
            broken.push(format!("{shown}: no file {}", target.display()));
            continue;
        }
        let Some(anchor) = anchor else { continue };
        if target.extension().is_none_or(|e| e != "md") {
            broken.push(format!(
                "{shown}: an anchor into a file that is not Markdown"
            ));
            continue;
        }
        let known = anchors.entry(target.clone()).or_insert_with(|| {
            std::fs::read_to_string(&target)
                .map(|text| heading_anchors(&text))
                .unwrap_or_default()
        });
        if !known.iter().any(|a| a == anchor) {
            broken.push(format!(
                "{shown}: no heading with the anchor #{anchor} in {}",
                target.display()
            ));
        }
    }
    broken
}

/// `(path, anchor)` of a link that stays in the repository: none for
/// `https:`, `mailto:` and the like.
fn relative_target(url: &str) -> Option<(&str, Option<&str>)> {
    let scheme = url.split_once(':').map(|(s, _)| s);
    if scheme.is_some_and(|s| {
        !s.is_empty()
            && s.chars()
                .all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c))
    }) {
        return None;
    }
    Some(match url.split_once('#') {
        Some((path, anchor)) => (path, Some(anchor)),
        None => (url, None),
    })
}

/// The anchors GitHub gives the headings of `markdown`, in order.
#[cfg(test)]
#[must_use]
pub fn heading_anchors(markdown: &str) -> Vec<String> {
    let mut slugs = Slugs::default();
    let mut anchors = Vec::new();
    let mut text: Option<String> = None;
    for event in Parser::new_ext(markdown, options()) {
        match event {
            Event::Start(Tag::Heading { .. }) => text = Some(String::new()),
            Event::Text(t) | Event::Code(t) if text.is_some() => {
                text.as_mut().expect("in a heading").push_str(&t);
            }
            Event::End(TagEnd::Heading(_)) => {
                anchors.push(slugs.next(&text.take().unwrap_or_default()));
            }
            _ => {}
        }
    }
    anchors
}

/// GitHub's heading anchors: lower case, letters, digits, `-` and `_`
/// kept, spaces as `-`, everything else dropped; a repeated one gets `-1`,
/// `-2`, ….
#[derive(Default)]
struct Slugs {
    seen: HashMap<String, usize>,
}

impl Slugs {
    fn next(&mut self, heading: &str) -> String {
        let base: String = heading
            .trim()
            .to_lowercase()
            .chars()
            .filter_map(|c| match c {
                ' ' => Some('-'),
                c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
                _ => None,
            })
            .collect();
        let count = self.seen.entry(base.clone()).or_insert(0);
        let slug = if *count == 0 {
            base
        } else {
            format!("{base}-{count}")
        };
        *count += 1;
        slug
    }
}

/// Every broken relative link of the README, ARCHITECTURE and the guide.
#[cfg(test)]
pub fn check_links() -> Result<Vec<String>, String> {
    let mut anchors = HashMap::new();
    let mut broken = Vec::new();
    for file in checked_files()? {
        let text = std::fs::read_to_string(&file)
            .map_err(|err| format!("reading {}: {err}", file.display()))?;
        broken.extend(broken_links(&file, &text, &mut anchors));
    }
    Ok(broken)
}

/// Writes the guide into `dist/guide/`: a page for each `docs/*.md`
/// (`README.md` as `index.html`), the pictures they show or link, the
/// posters of their figures and the guide's style sheet.
pub fn render(dist: &Path) -> Result<(), String> {
    let out = dist.join("guide");
    std::fs::create_dir_all(&out).map_err(|err| format!("creating {}: {err}", out.display()))?;
    let docs = root().join("docs");
    for page in guide_pages()? {
        let markdown = std::fs::read_to_string(&page)
            .map_err(|err| format!("reading {}: {err}", page.display()))?;
        let html = page_html(&markdown);
        for asset in local_assets(&markdown) {
            copy_into(&docs, &asset, &out)?;
        }
        let name = site_name(
            page.file_name()
                .and_then(|n| n.to_str())
                .unwrap_or("page.md"),
        );
        std::fs::write(out.join(&name), html).map_err(|err| format!("writing {name}: {err}"))?;
    }
    std::fs::write(out.join("guide.css"), GUIDE_CSS)
        .map_err(|err| format!("writing guide.css: {err}"))?;
    Ok(())
}

/// The pictures and posters of a page that live in `docs/` and so go with it.
fn local_assets(markdown: &str) -> Vec<String> {
    let mut assets = Vec::new();
    for event in Parser::new_ext(markdown, options()) {
        if let Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) = &event
            && let Some((path, _)) = relative_target(dest_url)
            && is_asset(path)
        {
            assets.push(path.to_owned());
        }
    }
    // Posters, in the figures' boxes (the page's raw HTML, not an example
    // of a box in a code block): written into them by `gimbal posters`, or
    // named by the attributes of earlier versions.
    let html = raw_html(markdown);
    for attribute in [
        " src=\"",
        " srcset=\"",
        "data-poster=\"",
        "data-poster-dark=\"",
    ] {
        for (at, _) in html.match_indices(attribute) {
            let rest = &html[at + attribute.len()..];
            if let Some(end) = rest.find('"')
                && is_asset(&rest[..end])
                && !rest[..end].contains("://")
            {
                assets.push(rest[..end].to_owned());
            }
        }
    }
    assets
}

/// The page's raw HTML (its figures' boxes), without its code blocks.
fn raw_html(markdown: &str) -> String {
    Parser::new_ext(markdown, options())
        .filter_map(|event| match event {
            Event::Html(html) | Event::InlineHtml(html) => Some(html.into_string()),
            _ => None,
        })
        .collect()
}

/// A file the site carries beside the guide's pages: a picture in `docs/`.
fn is_asset(path: &str) -> bool {
    !path.is_empty() && !path.starts_with("../") && !path.ends_with(".md")
}

fn copy_into(docs: &Path, relative: &str, out: &Path) -> Result<(), String> {
    let from = docs.join(relative);
    let to = out.join(relative);
    if let Some(folder) = to.parent() {
        std::fs::create_dir_all(folder)
            .map_err(|err| format!("creating {}: {err}", folder.display()))?;
    }
    std::fs::copy(&from, &to)
        .map(drop)
        .map_err(|err| format!("copying {}: {err}", from.display()))
}

/// `teaching.md` → `teaching.html`, `README.md` → `index.html`.
fn site_name(markdown_name: &str) -> String {
    if markdown_name == "README.md" {
        "index.html".to_owned()
    } else {
        format!("{}.html", markdown_name.trim_end_matches(".md"))
    }
}

/// A guide page as the site's HTML page.
fn page_html(markdown: &str) -> String {
    let mut slugs = Slugs::default();
    let mut title = String::new();
    let mut events: Vec<Event> = Vec::new();
    // Links out of docs/ lose their link and keep their text: the site
    // does not carry the code. Their ends are dropped in step.
    let mut dropped_links = Vec::new();
    let parsed: Vec<Event> = Parser::new_ext(markdown, options()).collect();
    let mut i = 0;
    while i < parsed.len() {
        match &parsed[i] {
            Event::Start(Tag::Heading { level, .. }) => {
                let level = *level;
                let end = parsed[i..]
                    .iter()
                    .position(|e| matches!(e, Event::End(TagEnd::Heading(_))))
                    .map_or(parsed.len(), |n| i + n);
                let text: String = parsed[i + 1..end]
                    .iter()
                    .filter_map(|e| match e {
                        Event::Text(t) | Event::Code(t) => Some(t.as_ref()),
                        _ => None,
                    })
                    .collect();
                if level == HeadingLevel::H1 && title.is_empty() {
                    title.clone_from(&text);
                }
                events.push(Event::Start(Tag::Heading {
                    level,
                    id: Some(CowStr::from(slugs.next(&text))),
                    classes: Vec::new(),
                    attrs: Vec::new(),
                }));
                i += 1;
                continue;
            }
            Event::Start(Tag::Link {
                link_type,
                dest_url,
                title,
                id,
            }) => {
                let kept = site_link(dest_url);
                dropped_links.push(kept.is_none());
                if let Some(url) = kept {
                    events.push(Event::Start(Tag::Link {
                        link_type: *link_type,
                        dest_url: CowStr::from(url),
                        title: title.clone(),
                        id: id.clone(),
                    }));
                }
            }
            Event::End(TagEnd::Link) => {
                if !dropped_links.pop().unwrap_or(false) {
                    events.push(Event::End(TagEnd::Link));
                }
            }
            other => events.push(other.clone()),
        }
        i += 1;
    }
    let mut body = String::new();
    pulldown_cmark::html::push_html(&mut body, events.into_iter());
    let figures = if raw_html(markdown).contains("data-gimbal=") {
        "\n<script type=\"module\" src=\"../gimbal-embed.js\"></script>"
    } else {
        ""
    };
    format!(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title} · Gimbal</title>\n<link rel=\"stylesheet\" href=\"guide.css\">\n\
         <link rel=\"icon\" href=\"../favicon.svg\">\n</head>\n<body>\n\
         <nav><a href=\"index.html\">The Gimbal guide</a> · <a href=\"../index.html\">Open the lab</a></nav>\n\
         <main>\n{body}</main>{figures}\n</body>\n</html>\n",
        title = escape(&title),
    )
}

/// Where a guide link points in the site, or none for a link out of
/// `docs/` (the code, which the site does not carry).
fn site_link(url: &str) -> Option<String> {
    let Some((path, anchor)) = relative_target(url) else {
        return Some(url.to_owned());
    };
    if path.starts_with("../") {
        return None;
    }
    let path = if path.ends_with(".md") {
        site_name(path)
    } else {
        path.to_owned()
    };
    Some(match anchor {
        Some(anchor) => format!("{path}#{anchor}"),
        None => path,
    })
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The guide's style: readable measure, the lab's colours, tables and code
/// that scroll on a phone, and print without the navigation.
const GUIDE_CSS: &str = "\
:root { color-scheme: light dark; --ink: #1d1f24; --paper: #ffffff; --muted: #5b6270; --rule: #d9dce3; --code: #f3f4f7; --link: #1d5fd1; }
@media (prefers-color-scheme: dark) { :root { --ink: #e6e8ec; --paper: #16181d; --muted: #a3a9b5; --rule: #343842; --code: #20232a; --link: #7fb0ff; } }
body { margin: 0; background: var(--paper); color: var(--ink); font: 17px/1.55 system-ui, sans-serif; }
nav { padding: 0.6rem 1rem; border-bottom: 1px solid var(--rule); font-size: 0.95rem; }
main { max-width: 52rem; margin: 0 auto; padding: 1rem 1.25rem 4rem; }
a { color: var(--link); }
h1 { font-size: 2rem; line-height: 1.2; } h2 { margin-top: 2.2rem; border-bottom: 1px solid var(--rule); padding-bottom: 0.2rem; }
code { background: var(--code); padding: 0.08em 0.3em; border-radius: 3px; font-size: 0.92em; }
pre { background: var(--code); padding: 0.8rem 1rem; overflow-x: auto; border-radius: 6px; line-height: 1.4; }
pre code { padding: 0; background: none; }
table { border-collapse: collapse; display: block; overflow-x: auto; margin: 1rem 0; }
th, td { border: 1px solid var(--rule); padding: 0.35rem 0.6rem; vertical-align: top; text-align: left; }
img { max-width: 100%; height: auto; border: 1px solid var(--rule); }
[data-gimbal] { max-width: 100%; margin: 1rem 0; border: 1px solid var(--rule); }
@media print { nav { display: none; } body { font-size: 11pt; } a { color: inherit; } }
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_relative_link_of_the_readme_architecture_and_guide_resolves() {
        let broken = check_links().expect("the files read");
        assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
    }

    #[test]
    fn every_guide_page_says_what_it_is_for_and_has_contents() {
        for page in guide_pages().expect("docs/ lists") {
            let text = std::fs::read_to_string(&page).expect("a page");
            let name = page.display();
            assert!(text.starts_with("# "), "{name} opens with its title");
            if page.ends_with("README.md") {
                continue;
            }
            assert!(
                heading_anchors(&text).iter().any(|a| a == "contents"),
                "{name} has a Contents section"
            );
        }
    }

    #[test]
    fn the_readme_is_a_front_page_with_the_commands_first() {
        let readme = std::fs::read_to_string(root().join("README.md")).expect("README");
        let lines: Vec<&str> = readme.lines().collect();
        assert!(lines.len() <= 200, "README.md has {} lines", lines.len());
        let head = lines[..40.min(lines.len())].join("\n");
        for command in [
            "cargo xtask serve",
            "cargo xtask test",
            "cargo run --release -p gimbal_app",
        ] {
            assert!(
                head.contains(command),
                "`{command}` within README's first 40 lines"
            );
        }
    }

    #[test]
    fn anchors_are_githubs() {
        let anchors = heading_anchors(
            "# Links and the text format\n## For teachers: solutions and grading\n\
             ## The frame's keys\n## `data-gimbal` boxes\n## Notes\n## Notes\n",
        );
        assert_eq!(
            anchors,
            [
                "links-and-the-text-format",
                "for-teachers-solutions-and-grading",
                "the-frames-keys",
                "data-gimbal-boxes",
                "notes",
                "notes-1"
            ]
        );
    }

    #[test]
    fn broken_links_are_named() {
        let file = root().join("docs/teaching.md");
        let mut anchors = HashMap::new();
        let broken = broken_links(
            &file,
            "[a](links.md#no-such-heading) [b](missing.md) [c](#contents) [d](https://x.invalid/)",
            &mut anchors,
        );
        assert_eq!(broken.len(), 2, "{broken:?}");
        assert!(broken[0].contains("#no-such-heading"));
        assert!(broken[1].contains("missing.md"));
    }

    #[test]
    fn guide_links_become_site_links() {
        assert_eq!(
            site_link("links.md#a-link").as_deref(),
            Some("links.html#a-link")
        );
        assert_eq!(site_link("README.md").as_deref(), Some("index.html"));
        assert_eq!(
            site_link("euler_light.png").as_deref(),
            Some("euler_light.png")
        );
        assert_eq!(site_link("../crates/gimbal_app/tests/limits.rs"), None);
        assert_eq!(
            site_link("https://example.invalid/x.md").as_deref(),
            Some("https://example.invalid/x.md")
        );
        let html = page_html("# T\n\nSee [limits](../x.rs) and [links](links.md).\n");
        assert!(
            html.contains("See limits and <a href=\"links.html\">links</a>."),
            "{html}"
        );
        assert!(html.contains("<h1 id=\"t\">T</h1>"), "{html}");
    }

    #[test]
    fn a_box_in_a_code_block_is_an_example_not_a_figure() {
        let example = "# T\n\n```html\n<div data-gimbal=\"lesson=euler\" data-poster=\"p/e.png\"></div>\n```\n";
        assert!(local_assets(example).is_empty());
        assert!(!page_html(example).contains("gimbal-embed.js"));
        let figure = "# T\n\n<div data-gimbal=\"lesson=euler\" data-poster=\"p/e.png\"></div>\n";
        assert_eq!(local_assets(figure), ["p/e.png"]);
        let written = "# T\n\n<div data-gimbal=\"lesson=euler\"><picture class=\"gimbal-poster\">\
            <source media=\"(prefers-color-scheme: dark)\" srcset=\"p/e-dark.png\"><img src=\"p/e.png\" alt=\"E\">\
            </picture></div>\n";
        assert_eq!(local_assets(written), ["p/e.png", "p/e-dark.png"]);
        assert!(page_html(figure).contains("../gimbal-embed.js"));
    }

    #[test]
    fn the_guide_renders_with_everything_its_pages_show() {
        let dist = std::env::temp_dir().join(format!("gimbal-guide-{}", std::process::id()));
        render(&dist).expect("the guide renders");
        let guide = dist.join("guide");
        for page in guide_pages().expect("docs/ lists") {
            let name = site_name(page.file_name().and_then(|n| n.to_str()).expect("a name"));
            let html = std::fs::read_to_string(guide.join(&name)).expect("a page written");
            assert!(html.contains("<h1"), "{name} has its title");
            let markdown = std::fs::read_to_string(&page).expect("a page");
            for asset in local_assets(&markdown) {
                assert!(guide.join(&asset).is_file(), "{name} shows {asset}");
            }
        }
        assert!(guide.join("guide.css").is_file());
        std::fs::remove_dir_all(&dist).expect("the folder removed");
    }
}
