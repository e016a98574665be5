//! The `gimbal` command line: without arguments it opens the app; the
//! subcommands are tools that print JSON (full-precision numbers) and exit.

pub mod affine;
pub mod convert;
pub mod interpolate;
mod json;

use std::path::PathBuf;

pub use affine::AffineArgs;
pub use convert::ConvertArgs;
pub use interpolate::InterpolateArgs;

/// What the command line asks for.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Open the desktop app.
    App,
    /// Open the app on a link (`lesson=euler&rotation=…`).
    Open(String),
    /// Open the app, save a PNG of its first settled frame, close.
    Screenshot(PathBuf),
    /// Print [`USAGE`].
    Help,
    /// Print the version.
    Version,
    /// `gimbal convert`.
    Convert(ConvertArgs),
    /// `gimbal interpolate`.
    Interpolate(InterpolateArgs),
    /// `gimbal affine`.
    Affine(AffineArgs),
}

/// Usage text for `gimbal --help`.
pub const USAGE: &str = "\
Gimbal: an interactive lab for 3D affine transformations and rotations.

Usage:
  gimbal                       open the desktop app
  gimbal open LINK             open the app on a link: the part after # of a
                               Gimbal web address, e.g. 'lesson=euler&rotation=euler:ZYX:30,20,10'
  gimbal screenshot FILE.png   open the app, save a picture of its window, close
  gimbal convert SPEC          a rotation in every representation, as JSON
  gimbal convert --batch       one SPEC per line on stdin, one JSON line out each
  gimbal interpolate --from SPEC --to SPEC --method M --t T
                               one point of an interpolation, with its metrics
                               (M: mlerp, mlerp-orth, euler:SEQ, qlerp, nlerp,
                               slerp, slerp-long; T from 0 to 1)
  gimbal affine EXPR [--apply x,y,z,w]...
                               a transform's 4x4 matrix, inverse, and images
  gimbal --help | --version

Rotation SPECs (degrees, except rotvec's radians):
  quat:w,x,y,z   matrix:r11,r12,r13,r21,r22,r23,r31,r32,r33   axis:nx,ny,nz,deg
  rotvec:x,y,z   euler:SEQ:a,b,c (SEQ as scipy: ZXZ intrinsic, zxz extrinsic)
Transform EXPRs: factors joined by *, the rightmost applied first:
  translate:x,y,z  scale:x,y,z  shearx:dy,dz  sheary:dx,dz  shearz:dx,dy
  rotx:deg  roty:deg  rotz:deg  or any rotation SPEC
";

/// A command line that means nothing to `gimbal`, or input it cannot use.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UsageError(pub String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

fn usage_error(message: impl Into<String>) -> UsageError {
    UsageError(format!(
        "{}\nRun `gimbal --help` for the usage.",
        message.into()
    ))
}

/// Reads the arguments after the program name.
///
/// # Errors
/// An unknown subcommand or option, or a missing or malformed value, named
/// in the message.
pub fn parse(args: &[String]) -> Result<Command, UsageError> {
    let Some((first, rest)) = args.split_first() else {
        return Ok(Command::App);
    };
    match first.as_str() {
        "--help" | "-h" | "help" => Ok(Command::Help),
        "--version" | "-V" => Ok(Command::Version),
        "screenshot" => match rest {
            [path] if path.ends_with(".png") && path.len() > 4 => {
                Ok(Command::Screenshot(path.into()))
            }
            [path] => Err(usage_error(format!(
                "`gimbal screenshot` writes PNG files: `{path}` does not end in .png"
            ))),
            _ => Err(usage_error(
                "`gimbal screenshot` takes one argument, the PNG file to write",
            )),
        },
        "open" => match rest {
            [link] => Ok(Command::Open(link.clone())),
            _ => Err(usage_error(
                "`gimbal open` takes one argument, the link (quote it: it holds `&`)",
            )),
        },
        "convert" => ConvertArgs::parse(rest).map(Command::Convert),
        "interpolate" => InterpolateArgs::parse(rest).map(Command::Interpolate),
        "affine" => AffineArgs::parse(rest).map(Command::Affine),
        other if other.starts_with('-') => Err(usage_error(format!("unknown option `{other}`"))),
        other => Err(usage_error(format!("unknown subcommand `{other}`"))),
    }
}

/// `(name, value)` of each option, in order.
pub(crate) type Options<'a> = Vec<(String, &'a str)>;

/// Splits `--name value` and `--name=value` options from the other arguments.
pub(crate) fn take_options<'a>(
    args: &'a [String],
    names: &[&str],
) -> Result<(Options<'a>, Vec<&'a str>), UsageError> {
    let mut options = Vec::new();
    let mut positional = Vec::new();
    let mut iter = args.iter();
    while let Some(arg) = iter.next() {
        if let Some(flag) = arg.strip_prefix("--") {
            let (name, inline) = match flag.split_once('=') {
                Some((name, value)) => (name, Some(value)),
                None => (flag, None),
            };
            if !names.contains(&name) {
                return Err(usage_error(format!(
                    "unknown option `--{name}`; this subcommand takes {}",
                    names
                        .iter()
                        .map(|n| format!("--{n}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
            let value = match inline {
                Some(value) => value,
                None => iter
                    .next()
                    .map(String::as_str)
                    .ok_or_else(|| usage_error(format!("`--{name}` needs a value")))?,
            };
            options.push((name.to_owned(), value));
        } else {
            positional.push(arg.as_str());
        }
    }
    Ok((options, positional))
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| (*s).to_owned()).collect()
    }

    #[test]
    fn no_arguments_open_the_app() {
        assert_eq!(parse(&[]), Ok(Command::App));
    }

    #[test]
    fn help_and_version() {
        assert_eq!(parse(&args(&["--help"])), Ok(Command::Help));
        assert_eq!(parse(&args(&["-V"])), Ok(Command::Version));
    }

    #[test]
    fn screenshot_takes_one_png_path() {
        assert_eq!(
            parse(&args(&["screenshot", "out/a.png"])),
            Ok(Command::Screenshot("out/a.png".into()))
        );
        assert!(parse(&args(&["screenshot", "a.jpg"])).is_err());
        assert!(parse(&args(&["screenshot"])).is_err());
    }

    #[test]
    fn unknown_words_are_named() {
        let err = parse(&args(&["frobnicate"])).expect_err("unknown");
        assert!(err.to_string().contains("`frobnicate`"));
        let err = parse(&args(&["--fast"])).expect_err("unknown");
        assert!(err.to_string().contains("`--fast`"));
        let err = parse(&args(&["interpolate", "--speed", "3"])).expect_err("unknown");
        assert!(err.to_string().contains("`--speed`"));
    }
}
