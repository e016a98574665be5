//! `gimbal interpolate --from SPEC --to SPEC --method M --t T`.

use super::{UsageError, json, take_options, usage_error};
use gimbal_math::interpolate::{Endpoint, Method, angular_speed, interpolate};
use gimbal_math::spec::RotationSpec;
use serde_json::{Value, json};

/// The parsed options.
#[derive(Clone, Debug, PartialEq)]
pub struct InterpolateArgs {
    from: RotationSpec,
    to: RotationSpec,
    method: Method,
    t: f64,
}

impl InterpolateArgs {
    pub(super) fn parse(args: &[String]) -> Result<Self, UsageError> {
        let (options, positional) = take_options(args, &["from", "to", "method", "t"])?;
        if let Some(extra) = positional.first() {
            return Err(usage_error(format!(
                "`gimbal interpolate` takes only options; what is `{extra}`?"
            )));
        }
        let get = |name: &str| {
            options
                .iter()
                .rev()
                .find(|(n, _)| n == name)
                .map(|(_, v)| *v)
                .ok_or_else(|| usage_error(format!("`gimbal interpolate` needs --{name}")))
        };
        let spec = |name: &str| -> Result<RotationSpec, UsageError> {
            get(name)?
                .parse()
                .map_err(|e: gimbal_math::spec::SpecError| usage_error(format!("--{name}: {e}")))
        };
        let (from, to) = (spec("from")?, spec("to")?);
        let method =
            Method::parse(get("method")?).map_err(|e| usage_error(format!("--method: {e}")))?;
        let t_text = get("t")?;
        let t: f64 = t_text
            .trim()
            .parse()
            .ok()
            .filter(|t: &f64| (0.0..=1.0).contains(t))
            .ok_or_else(|| {
                usage_error(format!("--t must be a number from 0 to 1, not `{t_text}`"))
            })?;
        Ok(Self {
            from,
            to,
            method,
            t,
        })
    }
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
    let speed = angular_speed(args.method, &from, &to, args.t.clamp(1e-5, 1.0 - 1e-5));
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
    use crate::cli::tests::args;

    fn parse(list: &[&str]) -> Result<InterpolateArgs, UsageError> {
        InterpolateArgs::parse(&args(list))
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
        assert!((v["angular_speed_deg_per_t"].as_f64().expect("speed") - 120.0).abs() < 1e-4);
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
                .0
                .contains("needs --to")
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
        assert!(bad_t.expect_err("t").0.contains("from 0 to 1"));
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
        assert!(bad_m.expect_err("method").0.contains("unknown method"));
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
        assert!(
            bad_spec
                .expect_err("spec")
                .0
                .contains("--from: quat needs 4 numbers")
        );
    }
}
