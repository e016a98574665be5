//! The `gimbal` command line (clap, derived): without a subcommand it opens
//! the app; `open` opens it on a link; the other subcommands are tools that
//! print JSON (full-precision numbers) and exit. Bad input exits with code 2
//! and a message that names the argument and what is wrong with it.

pub mod affine;
pub mod code;
pub mod compare;
pub mod convert;
pub mod exercise;
pub mod grade;
pub mod interpolate;
mod json;
pub mod posters;
pub mod render;
pub mod sheet;
pub mod view;

use clap::{Parser, Subcommand};
use std::path::PathBuf;

pub use affine::AffineArgs;
pub use code::CodeArgs;
pub use compare::CompareArgs;
pub use convert::ConvertArgs;
pub use exercise::ExerciseCommand;
pub use grade::GradeArgs;
pub use interpolate::InterpolateArgs;
pub use posters::PostersArgs;
pub use render::RenderArgs;
pub use sheet::SheetArgs;
pub use view::ViewArgs;

/// The text formats, shown after `gimbal --help`.
const FORMATS: &str = "\
Rotation SPECs (degrees, except rotvec's radians):
  quat:w,x,y,z   matrix:r11,r12,r13,r21,r22,r23,r31,r32,r33   axis:nx,ny,nz,deg
  rotvec:x,y,z   euler:SEQ:a,b,c (SEQ as scipy: ZXZ intrinsic, zxz extrinsic)
Transform EXPRs: factors joined by *, the rightmost applied first:
  translate:x,y,z  scale:x,y,z  shearx:dy,dz  sheary:dx,dz  shearz:dx,dy
  rotx:deg  roty:deg  rotz:deg  or any rotation SPEC
Links (gimbal open, gimbal render --state): key=value pairs joined by &, as after # in a
Gimbal web address:
  lesson=affine|matrix|euler|rodrigues|quat|interp  rotation=SPEC  convention=SEQ
  cam=azimuth,elevation,distance  unit=deg|rad  decimals=0-10  present=0|1
  theme=light|dark|system, and each lesson's own keys (the README lists them), e.g.
  stack=EXPR  point=x,y,z  q2=SPEC  from=SPEC  to=SPEC  t=0-1  method=slerp,nlerp
  exercise=ID  seed=N (gimbal exercise list lists the ids)";

/// Gimbal: an interactive lab for 3D affine transformations and rotations.
///
/// Without a subcommand, opens the desktop app.
#[derive(Clone, Debug, PartialEq, Parser)]
#[command(name = "gimbal", version, after_help = FORMATS)]
pub struct Cli {
    /// What to do; none opens the desktop app.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Teach a class through this MQTT broker: `mqtt://HOST:PORT` (its TCP
    /// listener; `cargo xtask serve --class` prints it) or
    /// `ws://HOST:PORT/PATH` (its WebSocket): Share → Teach a class
    #[arg(long, global = true, value_name = "URL")]
    pub broker: Option<String>,
    /// Where the students open Gimbal, for the room's link and QR code: the
    /// folder of its index.html, e.g. http://192.168.1.20:8080/
    #[arg(long, global = true, value_name = "URL", requires = "broker")]
    pub students: Option<String>,
}

/// The subcommands.
#[derive(Clone, Debug, PartialEq, Subcommand)]
pub enum Command {
    /// Open the app on a link, e.g. 'lesson=euler&rotation=euler:ZYX:30,20,10', or a scene file
    Open {
        /// The link: the part after # of a Gimbal web address (quote it: it holds `&`);
        /// or a scene file the app saved (`….json`)
        link: String,
    },
    /// Open the app, save a picture of its window, close
    Screenshot {
        /// The PNG file to write
        #[arg(value_parser = png_path)]
        file: PathBuf,
        /// Open this link first
        #[arg(long)]
        link: Option<String>,
    },
    /// A rotation in every representation, as JSON
    Convert(ConvertArgs),
    /// One point of an interpolation between two rotations, with its metrics
    Interpolate(InterpolateArgs),
    /// A transform's 4×4 matrix, inverse, decomposition, and images of vectors
    Affine(AffineArgs),
    /// A rotation as code for glm, Eigen, three.js, gl-matrix, Unity, Blender, GLSL, WGSL, numpy, scipy, glam, nalgebra
    Code(CodeArgs),
    /// What I wanted, what my code gives: the same rotation, or the likely mistake between them
    Compare(CompareArgs),
    /// Draw a link's views into a PNG, with no window (figures for notes and slides)
    Render(RenderArgs),
    /// Posters for every `data-gimbal` box of an HTML page: PNGs beside it, an image in each box
    Posters(PostersArgs),
    /// The exercises: list them, show one with its answer, judge an answer
    Exercise {
        /// What to do
        #[command(subcommand)]
        command: ExerciseCommand,
    },
    /// Grade a class's answers: a CSV of student,link,answer with a header line
    Grade(GradeArgs),
    /// A camera's view matrix, a projection (perspective or orthographic, either depth range), and points traced through the spaces
    View(ViewArgs),
    /// Pack an exercise sheet as a SCORM package for the course's LMS (Moodle, ILIAS), or print its answer key
    Sheet(SheetArgs),
}

/// The link `gimbal open` was given: the argument itself, or, if it names
/// a `.json` file, the link of the scene in it.
///
/// # Errors
/// A `.json` file that cannot be read or is not a scene file.
pub fn link_or_scene(argument: &str) -> Result<String, String> {
    if argument.ends_with(".json") && !argument.contains('=') {
        crate::share::export::read_scene(std::path::Path::new(argument))
    } else {
        Ok(argument.to_owned())
    }
}

/// A path that ends in `.png`.
pub(crate) fn png_path(text: &str) -> Result<PathBuf, String> {
    if text.len() > 4 && text.ends_with(".png") {
        Ok(PathBuf::from(text))
    } else {
        // The Save window checks its file name here too, in its language.
        Err(crate::words::fill(crate::words::tr().save_not_png, &[text]))
    }
}

/// Reads the command line (the program name first).
///
/// # Errors
/// clap's error: an unknown subcommand or option, a missing or malformed
/// value (named in the message), or a request for help or the version.
pub fn parse<I, T>(args: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    Cli::try_parse_from(args)
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn cli(list: &[&str]) -> Result<Cli, clap::Error> {
        parse(std::iter::once("gimbal").chain(list.iter().copied()))
    }

    /// `gimbal NAME ARGS…`'s subcommand, for the subcommands' own tests.
    pub(crate) fn subcommand(name: &str, args: &[&str]) -> Result<Command, clap::Error> {
        let all: Vec<&str> = std::iter::once(name).chain(args.iter().copied()).collect();
        Ok(cli(&all)?.command.expect("a subcommand was given"))
    }

    #[test]
    fn no_arguments_open_the_app() {
        assert_eq!(cli(&[]).expect("valid").command, None);
    }

    #[test]
    fn help_and_version_are_not_errors() {
        for flag in ["--help", "--version"] {
            assert_eq!(cli(&[flag]).expect_err("prints").exit_code(), 0, "{flag}");
        }
    }

    #[test]
    fn open_reads_a_scene_file_and_says_why_a_bad_one_fails() {
        let dir = std::env::temp_dir().join(format!("gimbal-open-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a scratch folder");
        let scene = dir.join("euler.json");
        let (state, _) = crate::link::fragment::state_from_fragment(
            &crate::link::state::State::default(),
            "lesson=euler&rotation=euler:ZYX:1,2,3",
        );
        std::fs::write(&scene, crate::link::scene_file::to_json(&state)).expect("written");
        let link = link_or_scene(scene.to_str().expect("UTF-8")).expect("a scene");
        let (opened, issues) = crate::link::fragment::state_from_fragment(
            &crate::link::state::State::default(),
            &link,
        );
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(opened, state);
        let missing = link_or_scene("/no/such/scene.json").expect_err("missing");
        assert!(missing.contains("/no/such/scene.json"), "{missing}");
        std::fs::write(dir.join("bad.json"), "[1, 2]").expect("written");
        let bad = link_or_scene(dir.join("bad.json").to_str().expect("UTF-8")).expect_err("bad");
        assert!(bad.contains("not a Gimbal scene file"), "{bad}");
        assert_eq!(link_or_scene("lesson=quat").as_deref(), Ok("lesson=quat"));
    }

    #[test]
    fn open_takes_the_link() {
        let parsed = cli(&["open", "lesson=euler&decimals=2"]).expect("valid");
        assert_eq!(
            parsed.command,
            Some(Command::Open {
                link: "lesson=euler&decimals=2".into()
            })
        );
        assert_eq!(cli(&["open"]).expect_err("no link").exit_code(), 2);
    }

    #[test]
    fn screenshot_takes_one_png_path_and_a_link() {
        assert_eq!(
            cli(&["screenshot", "out/a.png", "--link", "lesson=euler"])
                .expect("valid")
                .command,
            Some(Command::Screenshot {
                file: "out/a.png".into(),
                link: Some("lesson=euler".into())
            })
        );
        let e = cli(&["screenshot", "a.jpg"]).expect_err("not png");
        assert!(e.to_string().contains("does not end in .png"), "{e}");
        assert_eq!(e.exit_code(), 2);
    }

    #[test]
    fn unknown_words_are_named() {
        let err = cli(&["frobnicate"]).expect_err("unknown");
        assert!(err.to_string().contains("'frobnicate'"), "{err}");
        let err = cli(&["--fast"]).expect_err("unknown");
        assert!(err.to_string().contains("'--fast'"), "{err}");
        let err = cli(&["interpolate", "--speed", "3"]).expect_err("unknown");
        assert!(err.to_string().contains("'--speed'"), "{err}");
    }
}
