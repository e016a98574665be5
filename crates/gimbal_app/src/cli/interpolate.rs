//! `gimbal interpolate --from SPEC --to SPEC --method M --t T`.

use super::json;
use gimbal_math::interpolate::{Endpoint, Method, angular_speed, interpolate};
use gimbal_math::spec::RotationSpec;
use serde_json::{Value, json};

/// The options: two endpoints, a method and a parameter.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct InterpolateArgs {
    /// The start rotation (a SPEC)
    #[arg(long, value_name = "SPEC")]
    from: RotationSpec,
    /// The end rotation (a SPEC)
    #[arg(long, value_name = "SPEC")]
    to: RotationSpec,
    /// mlerp, mlerp-orth, euler:SEQ, qlerp, nlerp, slerp or slerp-long
    #[arg(long, value_name = "METHOD", value_parser = Method::parse)]
    method: Method,
    /// Where between the two, from 0 to 1
    #[arg(long, value_name = "T", value_parser = parameter)]
    t: f64,
}

/// A number from 0 to 1.
fn parameter(text: &str) -> Result<f64, String> {
    text.trim()
        .parse()
        .ok()
        .filter(|t: &f64| (0.0..=1.0).contains(t))
        .ok_or_else(|| format!("must be a number from 0 to 1, not `{text}`"))
}

fn endpoint(spec: &RotationSpec, name: &str) -> Result<(Endpoint, Vec<String>), String> {
    let (rotation, warnings) = spec.rotation().map_err(|e| format!("--{name}: {e}"))?;
    let warnings = warnings
        .into_iter()
        .map(|w| format!("--{name}: {w}"))
        .collect();
    Ok((
        Endpoint {
            rotation,
            euler: spec.euler_radians(),
        },
        warnings,
    ))
}

/// The interpolation's point at `t` and its metrics.
///
/// # Errors
/// An endpoint that is no rotation.
pub fn run(args: &InterpolateArgs) -> Result<Value, String> {
    let (from, mut warnings) = endpoint(&args.from, "from")?;
    let (to, more) = endpoint(&args.to, "to")?;
    warnings.extend(more);
    let sample = interpolate(args.method, &from, &to, args.t);
    let speed = angular_speed(args.method, &from, &to, args.t);
    Ok(json::without_negative_zeros(json!({
        "quat": sample.quat.map(json::quat),
        "matrix": json::mat3(&sample.matrix),
        "angle_deg_from_start": sample.angle_from_start_rad.map(f64::to_degrees),
        "det": sample.det,
        "orthogonality_error": sample.orthogonality_error,
        "quat_norm": sample.quat_norm,
        "angular_speed_deg_per_t": speed.map(f64::to_degrees),
        "warnings": warnings,
    })))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Command;

    fn parse(list: &[&str]) -> Result<InterpolateArgs, clap::Error> {
        match crate::cli::tests::subcommand("interpolate", list)? {
            Command::Interpolate(args) => Ok(args),
            other => panic!("not interpolate: {other:?}"),
        }
    }

    #[test]
    fn slerp_half_way() {
        let a = parse(&[
            "--from",
            "quat:1,0,0,0",
            "--to=axis:0,0,1,120",
            "--method",
            "slerp",
            "--t",
            "0.5",
        ])
        .expect("valid");
        let v = run(&a).expect("runs");
        assert!((v["angle_deg_from_start"].as_f64().expect("angle") - 60.0).abs() < 1e-12);
        assert!((v["det"].as_f64().expect("det") - 1.0).abs() < 1e-15);
        assert!((v["angular_speed_deg_per_t"].as_f64().expect("speed") - 120.0).abs() < 1e-12);
    }

    #[test]
    fn mlerp_between_opposites_is_no_rotation() {
        let a = parse(&[
            "--from",
            "quat:1,0,0,0",
            "--to",
            "axis:0,0,1,180",
            "--method",
            "mlerp",
            "--t",
            "0.5",
        ])
        .expect("valid");
        let v = run(&a).expect("runs");
        assert_eq!(v["quat"], Value::Null);
        assert!(v["det"].as_f64().expect("det").abs() < 1e-15);
        assert_eq!(v["angle_deg_from_start"], Value::Null);
    }

    #[test]
    fn options_are_checked() {
        assert!(
            parse(&["--from", "quat:1,0,0,0"])
                .expect_err("missing")
                .to_string()
                .contains("--to <SPEC>")
        );
        let bad_t = parse(&[
            "--from",
            "quat:1,0,0,0",
            "--to",
            "quat:1,0,0,0",
            "--method",
            "slerp",
            "--t",
            "2",
        ]);
        assert!(bad_t.expect_err("t").to_string().contains("from 0 to 1"));
        let bad_m = parse(&[
            "--from",
            "quat:1,0,0,0",
            "--to",
            "quat:1,0,0,0",
            "--method",
            "lerp",
            "--t",
            "0",
        ]);
        assert!(
            bad_m
                .expect_err("method")
                .to_string()
                .contains("unknown method")
        );
        let bad_spec = parse(&[
            "--from",
            "quat:1,0",
            "--to",
            "quat:1,0,0,0",
            "--method",
            "slerp",
            "--t",
            "0",
        ]);
        let message = bad_spec.expect_err("spec").to_string();
        assert!(
            message.contains("--from <SPEC>") && message.contains("quat needs 4 numbers"),
            "{message}"
        );
    }
}
