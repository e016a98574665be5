//! `gimbal code SPEC --for LIB`: the rotation as code for a library, or
//! with `--program` a whole program that prints what the library holds.

use gimbal_math::code::{CodeFrame, Library, conventions, typed_program, typed_snippet};
use gimbal_math::export::latex;
use gimbal_math::spec::RotationSpec;

/// What to write, for which library.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
pub struct CodeArgs {
    /// The rotation, e.g. euler:ZXZ:30,45,60; the snippet builds it from this representation
    #[arg(value_name = "SPEC", required_unless_present = "conventions")]
    pub spec: Option<String>,
    /// The library: glm, eigen, three, gl-matrix, unity, blender, glsl, wgsl, numpy, scipy, glam, nalgebra, latex
    #[arg(long = "for", value_name = "LIB", value_parser = library, required_unless_present = "conventions")]
    pub library: Option<Target>,
    /// The frame to write it in: Gimbal's z-up, or y-up as three.js and glTF (converted)
    #[arg(long, value_name = "z-up|y-up", value_parser = frame, default_value = "z-up")]
    pub frame: CodeFrame,
    /// A whole program that prints the library's 3 × 3 matrix (row by row) and quaternion (w x y z)
    #[arg(long)]
    pub program: bool,
    /// Decimals of the LaTeX (--for latex)
    #[arg(long, value_name = "0-10", default_value_t = 3, value_parser = clap::value_parser!(u8).range(0..=10))]
    pub decimals: u8,
    /// Print every library's conventions as a Markdown table instead
    #[arg(long, conflicts_with_all = ["spec", "library", "program"])]
    pub conventions: bool,
}

/// A library, or LaTeX.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// Code for a library.
    Library(Library),
    /// LaTeX for slides and notes.
    Latex,
}

fn library(text: &str) -> Result<Target, String> {
    if text.eq_ignore_ascii_case("latex") {
        return Ok(Target::Latex);
    }
    Library::from_name(text)
        .map(Target::Library)
        .ok_or_else(|| {
            let names: Vec<&str> = Library::ALL.iter().map(|l| l.name()).collect();
            format!(
                "'{text}' is not a library Gimbal writes; it writes {}, latex",
                names.join(", ")
            )
        })
}

pub(crate) fn frame(text: &str) -> Result<CodeFrame, String> {
    CodeFrame::from_name(text)
        .ok_or_else(|| format!("'{text}' is not a frame: write z-up (Gimbal's) or y-up"))
}

/// The code, or why there is none.
///
/// # Errors
/// A bad spec, `--frame` for Unity or Blender, or `--program` for LaTeX.
pub fn run(args: &CodeArgs) -> Result<String, String> {
    if args.conventions {
        return Ok(conventions::markdown_table());
    }
    let (Some(text), Some(target)) = (&args.spec, args.library) else {
        return Err("give a SPEC and --for LIB (or --conventions)".to_owned());
    };
    let spec: RotationSpec = text
        .parse()
        .map_err(|e: gimbal_math::spec::SpecError| e.to_string())?;
    match target {
        Target::Latex if args.program => {
            Err("--program is for the libraries: LaTeX is not a program".to_owned())
        }
        Target::Latex if args.frame != CodeFrame::ZUp => {
            Err("--frame is for the libraries: LaTeX is written in Gimbal's frame".to_owned())
        }
        Target::Latex => {
            let (rotation, _) = spec.rotation().map_err(|e| e.to_string())?;
            Ok(latex(
                &rotation,
                spec.representation(),
                usize::from(args.decimals),
            ))
        }
        Target::Library(library) => {
            let write = if args.program {
                typed_program
            } else {
                typed_snippet
            };
            write(library, &spec, args.frame)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Command;
    use crate::cli::tests::subcommand;

    fn args(list: &[&str]) -> Result<CodeArgs, clap::Error> {
        match subcommand("code", list)? {
            Command::Code(args) => Ok(args),
            other => panic!("not code: {other:?}"),
        }
    }

    #[test]
    fn every_library_is_taken_by_its_name() {
        for library in Library::ALL {
            let parsed = args(&["quat:1,0,0,0", "--for", library.name()]).expect("valid");
            assert_eq!(parsed.library, Some(Target::Library(library)));
        }
        assert_eq!(
            args(&["quat:1,0,0,0", "--for", "three.js"])
                .expect("valid")
                .library,
            Some(Target::Library(Library::Three))
        );
        assert_eq!(
            args(&["quat:1,0,0,0", "--for", "latex"])
                .expect("valid")
                .library,
            Some(Target::Latex)
        );
    }

    #[test]
    fn bad_input_says_what_is_wrong() {
        let unknown = args(&["quat:1,0,0,0", "--for", "opengl"])
            .expect_err("unknown")
            .to_string();
        assert!(
            unknown.contains("'opengl' is not a library") && unknown.contains("gl-matrix"),
            "{unknown}"
        );
        let frame = args(&["quat:1,0,0,0", "--for", "glm", "--frame", "x-up"])
            .expect_err("frame")
            .to_string();
        assert!(frame.contains("write z-up"), "{frame}");
        assert!(args(&["--for", "glm"]).is_err(), "no spec");
        let unity =
            run(&args(&["quat:1,0,0,0", "--for", "unity", "--frame", "y-up"]).expect("parses"))
                .expect_err("fixed");
        assert!(unity.contains("Unity's frame is its own"), "{unity}");
        let spec =
            run(&args(&["quat:0,0,0,0", "--for", "glm"]).expect("parses")).expect_err("zero");
        assert!(spec.contains("zero"), "{spec}");
        let latex = run(&args(&["quat:1,0,0,0", "--for", "latex", "--program"]).expect("parses"))
            .expect_err("latex");
        assert!(latex.contains("LaTeX is not a program"), "{latex}");
    }

    #[test]
    fn the_snippet_is_written_from_the_specs_representation() {
        let code =
            run(&args(&["euler:ZXZ:30,45,60", "--for", "three"]).expect("valid")).expect("code");
        assert!(
            code.contains("three.js has no proper Euler orders such as ZXZ"),
            "{code}"
        );
        let latex =
            run(&args(&["axis:0,0,1,90", "--for", "latex", "--decimals", "1"]).expect("valid"))
                .expect("latex");
        assert!(latex.contains("\\theta = 90.0^\\circ"), "{latex}");
        let table = run(&args(&["--conventions"]).expect("valid")).expect("table");
        assert_eq!(table.lines().count(), 2 + Library::ALL.len());
    }
}
