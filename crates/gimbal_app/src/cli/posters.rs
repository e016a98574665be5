//! `gimbal posters PAGE.html [--scale 2]`: a poster for every `data-gimbal`
//! box of a page, so that its figures show before any script runs and
//! print, and a dark one for readers who prefer dark (unless the figure's
//! link sets its theme). The posters go beside the page, in
//! `PAGE.posters/`, each named by a hash of what it shows and its size, so
//! that an unchanged figure keeps its file; each box gets its poster as an
//! image first inside it (`share/poster_page.rs`), which the browser
//! fetches as it reads the page, and nothing else changes in it. Running
//! it again changes nothing.

use crate::Controls;
use crate::link::state::{State, ThemeChoice};
use crate::share::poster::{PosterRequest, render};
use crate::share::poster_page::{FigureBox, PosterMarkup, figure_boxes, with_posters};
use serde_json::{Value, json};
use sha1::{Digest, Sha1};
use std::path::{Path, PathBuf};

/// The options.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct PostersArgs {
    /// The HTML page (lecture notes, an mdBook chapter) whose boxes get posters
    #[arg(value_name = "PAGE.html")]
    pub page: PathBuf,
    /// Pixels a CSS pixel, for sharp posters on sharp screens (1 to 4)
    #[arg(long, default_value_t = 1.0, value_parser = scale)]
    pub scale: f32,
}

/// What a run did: the summary printed as JSON, and the boxes left without
/// a poster, with why (`PAGE:LINE: …`).
#[derive(Debug)]
pub struct PostersOutcome {
    /// `{ page, changed, posters: [{ line, link, file, made }], skipped }`.
    pub summary: Value,
    /// One line a bad box.
    pub problems: Vec<String>,
}

fn scale(text: &str) -> Result<f32, String> {
    text.parse::<f32>()
        .ok()
        .filter(|s| (1.0..=4.0).contains(s))
        .ok_or_else(|| format!("must be a number from 1 to 4, not `{text}`"))
}

/// Renders the posters the page lacks, writes the page if a poster changed,
/// and removes the posters no box shows any more.
///
/// # Errors
/// The page cannot be read or written, no GPU, or a poster cannot be saved.
pub fn run(args: &PostersArgs) -> Result<PostersOutcome, String> {
    let page = &args.page;
    let html = std::fs::read_to_string(page)
        .map_err(|err| format!("reading {}: {err}", page.display()))?;
    let (folder, folder_name) = posters_folder(page)?;
    let boxes = figure_boxes(&html);
    let mut gpu = None;
    let mut problems = Vec::new();
    let mut posters = Vec::new();
    let mut listed = Vec::new();
    // The posters' file names the page shows, which the folder keeps.
    let mut shown = Vec::new();
    for figure in &boxes {
        let (request, state) = match check_box(figure, args.scale) {
            Ok(good) => good,
            Err(why) => {
                problems.push(format!(
                    "{}:{}: {why}; left without a poster",
                    page.display(),
                    figure.line
                ));
                posters.push(None);
                continue;
            }
        };
        let themed = state.theme != ThemeChoice::System;
        let dark = PosterRequest {
            dark: true,
            ..request.clone()
        };
        let mut names = [None, None];
        for (slot, request) in names
            .iter_mut()
            .zip([Some(&request), (!themed).then_some(&dark)])
        {
            let Some(request) = request else { continue };
            let name = poster_name(&state.lesson, request);
            let file = folder.join(&name);
            let made = !file.exists();
            if made {
                let gpu = match &mut gpu {
                    Some(gpu) => gpu,
                    none => none.insert(
                        gimbal_render::headless::HeadlessGpu::new()
                            .map_err(|err| err.to_string())?,
                    ),
                };
                let image = render(gpu, request)?;
                std::fs::create_dir_all(&folder)
                    .map_err(|err| format!("creating {}: {err}", folder.display()))?;
                write_poster(&image, &file)?;
            }
            listed.push(json!({
                "line": figure.line,
                "link": figure.link,
                "dark": request.dark,
                "file": file.display().to_string(),
                "made": made,
            }));
            shown.push(name.clone());
            *slot = Some(name);
        }
        let [light, dark] = names.map(|name| name.map(|name| format!("{folder_name}/{name}")));
        posters.push(light.map(|light| PosterMarkup {
            light,
            dark,
            alt: alt_text(figure, &state),
            size: figure.size,
        }));
    }
    let rewritten = with_posters(&html, &boxes, &posters);
    let changed = rewritten != html;
    if changed {
        std::fs::write(page, &rewritten)
            .map_err(|err| format!("writing {}: {err}", page.display()))?;
    }
    let removed = remove_unshown(&folder, &shown)?;
    Ok(PostersOutcome {
        summary: json!({
            "page": page.display().to_string(),
            "changed": changed,
            "posters": listed,
            "removed": removed,
            "skipped": problems.len(),
        }),
        problems,
    })
}

/// Writes a poster as a small PNG: 256 colours chosen for the picture
/// (NeuQuant), about half the bytes of the full-colour one, for about 1 %
/// of its pixels visibly changed. A poster is on the page's critical path,
/// and is replaced by the live figure.
fn write_poster(image: &image::RgbaImage, path: &Path) -> Result<(), String> {
    let bytes = indexed_png(image).map_err(|err| format!("encoding {}: {err}", path.display()))?;
    std::fs::write(path, bytes).map_err(|err| format!("writing {}: {err}", path.display()))
}

/// How finely NeuQuant samples the picture: 1 is every pixel (slowest).
const QUANT_SAMPLING: i32 = 3;

/// `image` (opaque) as an indexed PNG of 256 colours.
fn indexed_png(image: &image::RgbaImage) -> Result<Vec<u8>, png::EncodingError> {
    let pixels = image.as_raw();
    let quant = color_quant::NeuQuant::new(QUANT_SAMPLING, 256, pixels);
    let indices: Vec<u8> = pixels
        .chunks_exact(4)
        .map(|pixel| u8::try_from(quant.index_of(pixel)).unwrap_or(u8::MAX))
        .collect();
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, image.width(), image.height());
    encoder.set_color(png::ColorType::Indexed);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_palette(quant.color_map_rgb());
    encoder.set_compression(png::Compression::High);
    encoder.write_header()?.write_image_data(&indices)?;
    Ok(bytes)
}

/// `PAGE.posters` beside `page`, and its name as the page links to it.
fn posters_folder(page: &Path) -> Result<(PathBuf, String), String> {
    let stem = page
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .ok_or_else(|| format!("{} is not a page's file name", page.display()))?;
    let name = format!("{stem}.posters");
    Ok((page.with_file_name(&name), name))
}

/// What a box's poster shows, and the state of its link, or what is wrong
/// with it.
fn check_box(figure: &FigureBox, scale: f32) -> Result<(PosterRequest<'_>, State), String> {
    let state = super::render::whole_state(&figure.link)
        .map_err(|problems| format!("data-gimbal: {problems}"))?;
    let controls =
        Controls::named(&figure.controls).map_err(|why| format!("data-controls: {why}"))?;
    let request = PosterRequest {
        link: &figure.link,
        controls,
        size: figure.size,
        scale,
        dark: false,
    };
    crate::share::figure::check_size(request.pixels()).map_err(|why| {
        format!(
            "{}×{} at --scale {scale}: {why}",
            figure.size[0], figure.size[1]
        )
    })?;
    Ok((request, state))
}

/// A poster's `alt`: the box's own label, else what the figure shows (its
/// lesson) in its language, as its live figure is named.
fn alt_text(figure: &FigureBox, state: &State) -> String {
    figure
        .label
        .as_ref()
        .filter(|label| !label.trim().is_empty())
        .cloned()
        .unwrap_or_else(|| {
            crate::words::speaking(state.lang.unwrap_or_default(), || {
                crate::words::fill(
                    crate::words::tr().poster_alt,
                    &[crate::lessons::by_id(&state.lesson).title()],
                )
            })
        })
}

/// Goes into every poster's name: a new one when posters are drawn or
/// encoded otherwise, so that the next run makes them again.
const POSTER_FORMAT: &str = "gimbal poster 2 (256 colours)";

/// `LESSON-HASH.png` (`LESSON-dark-HASH.png` for a dark one): the hash of
/// everything the poster depends on.
fn poster_name(lesson: &str, request: &PosterRequest<'_>) -> String {
    let mut hash = Sha1::new();
    hash.update(POSTER_FORMAT.as_bytes());
    hash.update(request.link.as_bytes());
    hash.update(format!(
        "\n{:?}\n{:?}\n{}\n{}",
        request.controls, request.size, request.scale, request.dark
    ));
    let digest = hash.finalize();
    let hex: String = digest[..6].iter().map(|b| format!("{b:02x}")).collect();
    let dark = if request.dark { "-dark" } else { "" };
    format!("{lesson}{dark}-{hex}.png")
}

/// Removes the posters in `folder` (files named as [`poster_name`] names
/// them) that are not in `shown`; returns their names.
fn remove_unshown(folder: &Path, shown: &[String]) -> Result<Vec<String>, String> {
    let Ok(entries) = std::fs::read_dir(folder) else {
        return Ok(Vec::new());
    };
    let mut removed = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if is_poster_name(&name) && !shown.contains(&name) {
            std::fs::remove_file(entry.path())
                .map_err(|err| format!("removing {}: {err}", entry.path().display()))?;
            removed.push(name);
        }
    }
    removed.sort();
    Ok(removed)
}

/// Whether `name` is one [`poster_name`] gives: `LESSON-` and 12 hex digits.
fn is_poster_name(name: &str) -> bool {
    name.strip_suffix(".png")
        .and_then(|stem| stem.rsplit_once('-'))
        .is_some_and(|(lesson, hex)| {
            !lesson.is_empty()
                && hex.len() == 12
                && hex
                    .bytes()
                    .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Command;

    fn parse(list: &[&str]) -> Result<PostersArgs, clap::Error> {
        match crate::cli::tests::subcommand("posters", list)? {
            Command::Posters(args) => Ok(args),
            other => panic!("not posters: {other:?}"),
        }
    }

    #[test]
    fn the_scale_is_one_to_four() {
        assert_eq!(parse(&["notes.html"]).expect("valid").scale, 1.0);
        assert_eq!(
            parse(&["notes.html", "--scale", "2"]).expect("valid").scale,
            2.0
        );
        for bad in ["0", "5", "x", "-1"] {
            assert!(parse(&["notes.html", "--scale", bad]).is_err(), "{bad}");
        }
        assert!(parse(&[]).is_err(), "the page is required");
    }

    #[test]
    fn names_change_with_what_the_poster_shows_only() {
        let request = PosterRequest {
            link: "lesson=euler",
            controls: Controls::Compact,
            size: [640, 400],
            scale: 1.0,
            dark: false,
        };
        let name = poster_name("euler", &request);
        assert!(is_poster_name(&name), "{name}");
        assert_eq!(name, poster_name("euler", &request.clone()));
        for other in [
            PosterRequest {
                link: "lesson=quat",
                ..request.clone()
            },
            PosterRequest {
                controls: Controls::None,
                ..request.clone()
            },
            PosterRequest {
                size: [640, 401],
                ..request.clone()
            },
            PosterRequest {
                scale: 2.0,
                ..request.clone()
            },
            PosterRequest {
                dark: true,
                ..request.clone()
            },
        ] {
            assert_ne!(poster_name("euler", &other), name);
        }
        assert!(!is_poster_name("photo.png"));
        assert!(!is_poster_name("euler-12345.png"));
        assert!(!is_poster_name("euler-0123456789ab.jpg"));
    }

    #[test]
    fn a_poster_keeps_its_picture_in_256_colours() {
        // A gradient and a sharp edge, as a view's shading and its labels.
        let image = image::RgbaImage::from_fn(96, 64, |x, y| {
            let shade = (40 + x * 2) as u8;
            if y < 32 {
                image::Rgba([shade, shade, 230, 255])
            } else {
                image::Rgba([20, 20, 20, 255])
            }
        });
        let bytes = indexed_png(&image).expect("encoded");
        let back = image::load_from_memory(&bytes).expect("a PNG").into_rgba8();
        assert_eq!(back.dimensions(), image.dimensions());
        let off = image
            .pixels()
            .zip(back.pixels())
            .filter(|(a, b)| (0..3).any(|c| a[c].abs_diff(b[c]) > 24))
            .count();
        assert_eq!(off, 0, "no pixel visibly changed");
    }

    #[test]
    fn a_bad_box_says_what_is_wrong() {
        let html = "<div data-gimbal=\"lesson=nope\"></div>\n<div data-gimbal=\"lesson=quat\" data-controls=\"some\"></div>\
            <div data-gimbal=\"lesson=quat\" width=\"1500\"></div>";
        let boxes = figure_boxes(html);
        let why = |i: usize, scale| check_box(&boxes[i], scale).map(|_| ()).expect_err("bad");
        assert!(why(0, 1.0).contains("lesson"), "{}", why(0, 1.0));
        assert!(why(1, 1.0).contains("data-controls"), "{}", why(1, 1.0));
        assert!(check_box(&boxes[2], 1.0).is_ok());
        assert!(why(2, 2.0).contains("--scale 2"), "{}", why(2, 2.0));
    }
}
