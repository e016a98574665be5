//! `gimbal convert SPEC` and `gimbal convert --batch`.

use super::json;
use gimbal_math::code::read::{From, read};
use gimbal_math::code::{CodeFrame, Library};
use gimbal_math::euler::EulerSequence;
use gimbal_math::spec::RotationSpec;
use serde_json::{Map, Value, json};
use std::io::BufRead;

/// One spec, or many from standard input.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
pub struct ConvertArgs {
    /// The rotation, e.g. axis:0,0,1,90 (see the formats below); with --from, what a library printed
    #[arg(
        value_name = "SPEC",
        required_unless_present = "batch",
        conflicts_with = "batch"
    )]
    pub spec: Option<String>,
    /// Read one SPEC per line from standard input; write one JSON line per line
    #[arg(long)]
    pub batch: bool,
    /// Read a library's printing instead of a SPEC: auto (recognised by its shape), or one of
    /// glm, eigen, three, gl-matrix, unity, blender, glsl, wgsl, numpy, scipy, glam, nalgebra
    #[arg(long, value_name = "LIB", value_parser = from_choice)]
    pub from: Option<From>,
    /// With --from: the frame the printing's numbers are in (y-up is converted to Gimbal's z-up)
    #[arg(long, value_name = "z-up|y-up", value_parser = super::code::frame, default_value = "z-up", requires = "from")]
    pub frame: CodeFrame,
}

pub(crate) fn from_choice(text: &str) -> Result<From, String> {
    if ["auto", "automatic"].contains(&text.to_ascii_lowercase().as_str()) {
        return Ok(From::Automatic);
    }
    Library::from_name(text).map(From::Library).ok_or_else(|| {
        let names: Vec<&str> = Library::ALL.iter().map(|l| l.name()).collect();
        format!(
            "'{text}' is not a library Gimbal reads; it reads auto, {}",
            names.join(", ")
        )
    })
}

/// What a library printed, read `from` it in `frame`: the rotation in every
/// representation, as [`convert`], with `read` saying how it was read.
///
/// # Errors
/// The printing's error, or its rotation's (a zero quaternion).
pub fn convert_printing(text: &str, from: From, frame: CodeFrame) -> Result<Value, String> {
    let (spec, note) = read(text, from, frame).map_err(|e| e.to_string())?;
    let mut value = convert(&spec.to_string())?;
    value["read"] = json!(note.to_string());
    value["spec"] = json!(spec.to_string());
    Ok(value)
}

/// A rotation in every representation, or the reason it is none.
///
/// # Errors
/// The spec's parse or conversion error.
pub fn convert(text: &str) -> Result<Value, String> {
    let spec: RotationSpec = text
        .parse()
        .map_err(|e: gimbal_math::spec::SpecError| e.to_string())?;
    let (rotation, warnings) = spec.rotation().map_err(|e| e.to_string())?;
    let warnings: Vec<String> = warnings.iter().map(ToString::to_string).collect();
    let axis_angle = rotation.axis_angle();
    let mut euler = Map::new();
    for sequence in EulerSequence::ALL {
        let angles = rotation.euler(sequence);
        euler.insert(
            sequence.name(),
            json!({
                "angles_deg": angles.angles_rad.map(f64::to_degrees),
                "gimbal_lock": angles.gimbal_lock,
            }),
        );
    }
    Ok(json::without_negative_zeros(json!({
        "quat": json::quat(rotation.quat()),
        "matrix": json::mat3(&rotation.matrix()),
        "axis_angle": { "axis": json::vec3(axis_angle.axis), "angle_deg": axis_angle.angle_rad.to_degrees() },
        "rotvec": json::vec3(rotation.rotvec()),
        "euler": euler,
        "warnings": warnings,
    })))
}

/// Runs `convert`; the JSON text, or the message for standard error.
///
/// # Errors
/// A bad spec.
pub fn run(
    args: &ConvertArgs,
    input: &mut dyn BufRead,
    output: &mut dyn std::io::Write,
) -> Result<(), String> {
    let one = |text: &str| match args.from {
        Some(from) => convert_printing(text, from, args.frame),
        None => convert(text),
    };
    match &args.spec {
        Some(spec) if !args.batch => {
            let value = one(spec)?;
            writeln!(output, "{value}").map_err(|e| e.to_string())
        }
        _ => {
            for (number, line) in input.lines().enumerate() {
                let line = line.map_err(|e| format!("reading standard input: {e}"))?;
                let value = if line.trim().is_empty() {
                    json!({ "error": format!("line {} is empty: write one rotation SPEC per line", number + 1) })
                } else {
                    one(&line).unwrap_or_else(|error| json!({ "error": error }))
                };
                writeln!(output, "{value}").map_err(|e| e.to_string())?;
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turn_about_z_in_every_form() {
        let v = convert("axis:0,0,1,90").expect("valid");
        let q = v["quat"].as_array().expect("quat");
        assert!((q[0].as_f64().expect("w") - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert_eq!(v["axis_angle"]["angle_deg"].as_f64(), Some(90.0));
        assert_eq!(v["euler"].as_object().expect("euler").len(), 24);
        // Extrinsic zyx: the first angle is about z.
        assert!((v["euler"]["zyx"]["angles_deg"][0].as_f64().expect("z") - 90.0).abs() < 1e-12);
        assert_eq!(v["euler"]["zyx"]["angles_deg"][2].as_f64(), Some(0.0));
        assert_eq!(v["euler"]["XYZ"]["gimbal_lock"], json!(false));
        assert_eq!(v["warnings"], json!([]));
    }

    #[test]
    fn batch_answers_every_line_in_order() {
        let input = "quat:1,0,0,0\n\nnonsense\neuler:ZXZ:0,0,0\n";
        let mut out = Vec::new();
        run(
            &ConvertArgs {
                spec: None,
                batch: true,
                from: None,
                frame: CodeFrame::ZUp,
            },
            &mut input.as_bytes(),
            &mut out,
        )
        .expect("batch runs");
        let lines: Vec<Value> = String::from_utf8(out)
            .expect("utf-8")
            .lines()
            .map(|l| serde_json::from_str(l).expect("json"))
            .collect();
        assert_eq!(lines.len(), 4);
        assert!(lines[0]["quat"].is_array());
        assert!(
            lines[1]["error"]
                .as_str()
                .expect("error")
                .contains("line 2 is empty")
        );
        assert!(
            lines[2]["error"]
                .as_str()
                .expect("error")
                .contains("no `:`")
        );
        assert_eq!(lines[3]["euler"]["ZXZ"]["gimbal_lock"], json!(true));
    }

    #[test]
    fn a_printing_is_read_from_its_library_and_says_how() {
        let v = convert_printing(
            "dquat(0.7071068, {0, 0, 0.7071068})",
            From::Automatic,
            CodeFrame::ZUp,
        )
        .expect("reads");
        assert!((v["axis_angle"]["angle_deg"].as_f64().expect("angle") - 90.0).abs() < 1e-4);
        assert!(v["read"].as_str().expect("read").contains("glm"), "{v}");
        let error =
            convert_printing("1 2 3 4 5", From::Automatic, CodeFrame::ZUp).expect_err("five");
        assert!(error.contains("5 numbers"), "{error}");
        assert!(
            from_choice("fortran")
                .expect_err("unknown")
                .contains("it reads auto")
        );
    }
}
