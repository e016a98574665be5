//! `gimbal convert SPEC` and `gimbal convert --batch`.

use super::json;
use gimbal_math::euler::EulerSequence;
use gimbal_math::spec::RotationSpec;
use serde_json::{Map, Value, json};
use std::io::BufRead;

/// One spec, or many from standard input.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
pub struct ConvertArgs {
    /// The rotation, e.g. axis:0,0,1,90 (see the formats below)
    #[arg(
        value_name = "SPEC",
        required_unless_present = "batch",
        conflicts_with = "batch"
    )]
    pub spec: Option<String>,
    /// Read one SPEC per line from standard input; write one JSON line per line
    #[arg(long)]
    pub batch: bool,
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
    match &args.spec {
        Some(spec) if !args.batch => {
            let value = convert(spec)?;
            writeln!(output, "{value}").map_err(|e| e.to_string())
        }
        _ => {
            for (number, line) in input.lines().enumerate() {
                let line = line.map_err(|e| format!("reading standard input: {e}"))?;
                let value = if line.trim().is_empty() {
                    json!({ "error": format!("line {} is empty: write one rotation SPEC per line", number + 1) })
                } else {
                    convert(&line).unwrap_or_else(|error| json!({ "error": error }))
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
}
