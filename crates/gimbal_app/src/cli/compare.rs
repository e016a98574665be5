//! `gimbal compare WANTED OBTAINED`: whether what the code gives is the
//! rotation wanted, and if not the likely mistake between them.

use gimbal_math::code::CodeFrame;
use gimbal_math::code::compare::{Verdict, compare};
use gimbal_math::code::read::{From, read};
use gimbal_math::spec::RotationSpec;
use serde_json::{Value, json};

/// The two rotations, each a SPEC or a library's printing.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
pub struct CompareArgs {
    /// The rotation wanted: a SPEC (euler:ZYX:30,45,20) or what a library printed
    #[arg(value_name = "WANTED")]
    pub wanted: String,
    /// The rotation the code gives: a SPEC or what a library printed
    #[arg(value_name = "OBTAINED")]
    pub obtained: String,
    /// Whose printing WANTED is (auto, glm, eigen, three, …); without it, a SPEC or a printing recognised by its shape
    #[arg(long, value_name = "LIB", value_parser = super::convert::from_choice)]
    pub wanted_from: Option<From>,
    /// Whose printing OBTAINED is
    #[arg(long, value_name = "LIB", value_parser = super::convert::from_choice)]
    pub obtained_from: Option<From>,
    /// Print JSON
    #[arg(long)]
    pub json: bool,
}

/// `text` as a spec (Gimbal's text format, strictly, unless `from` is
/// given), else as a printing; and how the printing was read.
///
/// # Errors
/// Neither: the printing's message, or the spec's where the text has `kind:`.
pub fn side(text: &str, from: Option<From>) -> Result<(RotationSpec, Option<String>), String> {
    if from.is_none() {
        match text.trim().parse::<RotationSpec>() {
            Ok(spec) => return Ok((spec, None)),
            Err(problem) if text.contains(':') => return Err(problem.to_string()),
            Err(_) => {}
        }
    }
    let (spec, note) =
        read(text, from.unwrap_or(From::Automatic), CodeFrame::ZUp).map_err(|e| e.to_string())?;
    Ok((spec, Some(note.to_string())))
}

/// The verdict, as text or JSON.
///
/// # Errors
/// A side that is no rotation, with which side it is.
pub fn run(args: &CompareArgs) -> Result<String, String> {
    let (wanted, wanted_read) =
        side(&args.wanted, args.wanted_from).map_err(|e| format!("WANTED: {e}"))?;
    let (obtained, obtained_read) =
        side(&args.obtained, args.obtained_from).map_err(|e| format!("OBTAINED: {e}"))?;
    let comparison = compare(&wanted, &obtained).map_err(|e| e.to_string())?;
    let message = match comparison.verdict {
        Verdict::Same => "the same rotation".to_owned(),
        Verdict::Mistake(mistake) => mistake.to_string(),
        Verdict::None => format!(
            "no known mistake: the rotations differ by {:.4}°",
            comparison.angle_deg
        ),
    };
    if args.json {
        let value: Value = json!({
            "verdict": comparison.verdict.code(),
            "message": message,
            "angle_deg": comparison.angle_deg,
            "wanted": { "spec": wanted.to_string(), "read": wanted_read },
            "obtained": { "spec": obtained.to_string(), "read": obtained_read },
        });
        return Ok(value.to_string());
    }
    let mut text = String::new();
    for (name, read) in [("wanted", wanted_read), ("obtained", obtained_read)] {
        if let Some(read) = read {
            text.push_str(&format!("{name}: {read}\n"));
        }
    }
    text.push_str(&format!("{}: {message}\n", comparison.verdict.code()));
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Command;
    use crate::cli::tests::subcommand;

    fn args(list: &[&str]) -> CompareArgs {
        match subcommand("compare", list).expect("parses") {
            Command::Compare(args) => args,
            other => panic!("not compare: {other:?}"),
        }
    }

    #[test]
    fn a_transposed_glm_matrix_is_the_inverse_and_a_bad_side_is_named() {
        // Rz(90°) wanted; glm's to_string of the transpose obtained.
        let text = run(&args(&[
            "axis:0,0,1,90",
            "mat3x3((0, -1, 0), (1, 0, 0), (0, 0, 1))",
        ]))
        .expect("compared");
        assert!(
            text.contains("read as glm's to_string")
                && text.contains("inverse: your code gives the inverse"),
            "{text}"
        );
        let json: Value = serde_json::from_str(
            &run(&args(&[
                "quat:1,0,0,0",
                "matrix:1,0,0,0,1,0,0,0,1",
                "--json",
            ]))
            .expect("compared"),
        )
        .expect("JSON");
        assert_eq!(json["verdict"], "same");
        let bad = run(&args(&["quat:1,0,0", "quat:1,0,0,0"])).expect_err("bad");
        assert!(bad.starts_with("WANTED:"), "{bad}");
    }
}
