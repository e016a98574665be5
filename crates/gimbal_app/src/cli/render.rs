//! `gimbal render --state LINK --size WxH [--transparent] -o FILE.png`: a
//! link's views as a static figure, drawn offscreen (no window) exactly as
//! the app shows them.

use crate::link::fragment::state_from_fragment;
use crate::link::state::State;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// The options.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct RenderArgs {
    /// The view: a link, the part after # of a Gimbal web address (quote it: it holds `&`)
    #[arg(long, value_name = "LINK")]
    pub state: String,
    /// The picture's size in pixels, 16 to 2048 each way
    #[arg(long, value_name = "WxH", default_value = "1600x1000", value_parser = size)]
    pub size: [u32; 2],
    /// No background: transparent where the views draw nothing (for slides)
    #[arg(long)]
    pub transparent: bool,
    /// The PNG file to write
    #[arg(short = 'o', long = "output", value_name = "FILE.png", value_parser = super::png_path)]
    pub output: PathBuf,
}

/// `WIDTHxHEIGHT`, each within [`crate::share::figure::SIDES`].
fn size(text: &str) -> Result<[u32; 2], String> {
    let sides = crate::share::figure::SIDES;
    text.split_once(['x', 'X'])
        .and_then(|(w, h)| Some([w.trim().parse().ok()?, h.trim().parse().ok()?]))
        .filter(|wh: &[u32; 2]| wh.iter().all(|side| sides.contains(side)))
        .ok_or_else(|| {
            format!(
                "must be WIDTHxHEIGHT, {} to {} pixels each, not `{text}`",
                sides.start(),
                sides.end()
            )
        })
}

/// The state a link gives, or every problem with it (none is ignored: a
/// figure for print must be the one asked for).
fn state_of(link: &str) -> Result<State, String> {
    whole_state(link).map_err(|problems| format!("--state: {problems}"))
}

/// The state `link` gives, or its problems joined by `; `: a figure drawn
/// for print or a page (`gimbal render`, `gimbal posters`) takes a link whole.
pub(crate) fn whole_state(link: &str) -> Result<State, String> {
    let (state, issues) = state_from_fragment(&State::default(), link);
    if issues.is_empty() {
        Ok(state)
    } else {
        let problems: Vec<String> = issues.iter().map(ToString::to_string).collect();
        Err(problems.join("; "))
    }
}

/// Renders and writes the figure; nothing is written unless all went well.
///
/// # Errors
/// A bad link or size, no GPU, or a file that cannot be written.
pub fn run(args: &RenderArgs) -> Result<Value, String> {
    let state = state_of(&args.state)?;
    let look = crate::share::figure::Look {
        transparent: args.transparent,
    };
    // The figure speaks the link's language; the command's messages stay English.
    let lang = state.lang.unwrap_or_default();
    let image = crate::words::speaking(lang, || {
        crate::share::figure::render(&state, args.size, look)
    })?;
    write_png(&image, &args.output)?;
    Ok(json!({
        "file": args.output.display().to_string(),
        "size": args.size,
        "lesson": state.lesson,
        "transparent": args.transparent,
    }))
}

/// Writes `image` to `path` as a PNG.
///
/// # Errors
/// The file cannot be written, and why.
pub fn write_png(image: &image::RgbaImage, path: &Path) -> Result<(), String> {
    image
        .save_with_format(path, image::ImageFormat::Png)
        .map_err(|err| format!("writing {}: {err}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Command;

    fn parse(list: &[&str]) -> Result<RenderArgs, clap::Error> {
        match crate::cli::tests::subcommand("render", list)? {
            Command::Render(args) => Ok(args),
            other => panic!("not render: {other:?}"),
        }
    }

    #[test]
    fn sizes_are_width_by_height_within_the_limits() {
        let args = parse(&["--state", "lesson=euler", "-o", "a.png"]).expect("valid");
        assert_eq!(args.size, [1600, 1000]);
        let args = parse(&[
            "--state",
            "lesson=euler",
            "--size",
            "640x400",
            "-o",
            "a.png",
        ])
        .expect("valid");
        assert_eq!(args.size, [640, 400]);
        for bad in [
            "640",
            "640x",
            "0x400",
            "640x4000",
            "5x-10",
            "axb",
            "640x400x2",
        ] {
            let err = parse(&["--state", "x", "--size", bad, "-o", "a.png"]).expect_err(bad);
            assert_eq!(err.exit_code(), 2);
            assert!(err.to_string().contains("WIDTHxHEIGHT"), "{bad}: {err}");
        }
        assert!(parse(&["--state", "lesson=euler", "-o", "a.jpg"]).is_err());
        assert!(parse(&["-o", "a.png"]).is_err(), "--state is required");
    }

    #[test]
    fn a_bad_link_names_every_problem() {
        let err = state_of("lesson=nope&decimals=99").expect_err("bad");
        assert!(err.contains("lesson") && err.contains("decimals"), "{err}");
        assert_eq!(state_of("lesson=quat").expect("good").lesson, "quat");
    }
}
