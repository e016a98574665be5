//! The `gimbal` command line: without arguments it opens the app; the
//! subcommands are tools that print and exit.

/// What the command line asks for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Command {
    /// Open the desktop app.
    App,
    /// Open the app, save a PNG of its first settled frame, close.
    Screenshot(std::path::PathBuf),
    /// Print [`USAGE`].
    Help,
    /// Print the version.
    Version,
}

/// Usage text for `gimbal --help`.
pub const USAGE: &str = "\
Gimbal: an interactive lab for 3D affine transformations and rotations.

Usage:
  gimbal              open the desktop app
  gimbal screenshot FILE.png
                      open the app, save a picture of its window, close
  gimbal --help       print this help
  gimbal --version    print the version
";

/// A command line that means nothing to `gimbal`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UsageError(pub String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}\nRun `gimbal --help` for the usage.", self.0)
    }
}

/// Reads the arguments after the program name.
///
/// # Errors
/// An unknown subcommand or option, named in the message.
pub fn parse(args: &[String]) -> Result<Command, UsageError> {
    match args {
        [] => Ok(Command::App),
        [flag] if flag == "--help" || flag == "-h" || flag == "help" => Ok(Command::Help),
        [flag] if flag == "--version" || flag == "-V" => Ok(Command::Version),
        [sub, path] if sub == "screenshot" => match path.strip_suffix(".png") {
            Some(stem) if !stem.is_empty() => Ok(Command::Screenshot(path.into())),
            _ => Err(UsageError(format!(
                "`gimbal screenshot` writes PNG files: `{path}` does not end in .png"
            ))),
        },
        [sub, ..] if sub == "screenshot" => Err(UsageError(
            "`gimbal screenshot` takes one argument, the PNG file to write".into(),
        )),
        [first, ..] if first.starts_with('-') => {
            Err(UsageError(format!("unknown option `{first}`")))
        }
        [first, ..] => Err(UsageError(format!("unknown subcommand `{first}`"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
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
    }
}
