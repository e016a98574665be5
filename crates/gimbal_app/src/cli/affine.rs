//! `gimbal affine EXPR [--apply x,y,z,w]…`.

use super::json;
use gimbal_math::affine::try_inverse;
use gimbal_math::decompose::AffineDecomposition;
use gimbal_math::spec::TransformSpec;
use glam::DVec4;
use serde_json::{Value, json};

/// A transform and the vectors to apply it to.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct AffineArgs {
    /// The transform, e.g. 'translate:1,2,3 * rotz:90' (quote it: it has spaces)
    #[arg(value_name = "EXPR")]
    expression: TransformSpec,
    /// A homogeneous vector x,y,z,w to transform (w = 1 a point, 0 a direction); repeatable
    #[arg(long, value_name = "x,y,z,w", value_parser = homogeneous_vector)]
    apply: Vec<DVec4>,
}

/// Four finite numbers `x,y,z,w`.
fn homogeneous_vector(text: &str) -> Result<DVec4, String> {
    let numbers: Vec<f64> = text
        .split(',')
        .filter_map(|p| p.trim().parse().ok())
        .filter(|v: &f64| v.is_finite())
        .collect();
    match numbers[..] {
        [x, y, z, w] if text.split(',').count() == 4 => Ok(DVec4::new(x, y, z, w)),
        _ => Err(format!(
            "needs four finite numbers x,y,z,w (w = 1 for a point, 0 for a direction), not `{text}`"
        )),
    }
}

/// The transform's matrix, inverse, decomposition and the images of the `--apply` vectors.
///
/// # Errors
/// A rotation factor that is no rotation.
pub fn run(args: &AffineArgs) -> Result<Value, String> {
    let m = args.expression.matrix().map_err(|e| e.to_string())?;
    let inverse = try_inverse(&m);
    let decomposition = AffineDecomposition::of(&m).ok().map(|d| {
        json!({
            "translation": json::vec3(d.translation),
            "rotation_quat": json::quat(d.rotation.quat()),
            "scale": json::vec3(d.scale),
            "shear": { "xy": d.shear[0], "xz": d.shear[1], "yz": d.shear[2] },
        })
    });
    Ok(json::without_negative_zeros(json!({
        "expression": args.expression.to_string(),
        "matrix4": json::mat4(&m),
        "inverse": inverse.as_ref().ok().map(json::mat4),
        "singular": inverse.is_err(),
        "det": m.determinant(),
        "decomposition": decomposition,
        "applied": args.apply.iter().map(|v| (m * *v).to_array()).collect::<Vec<_>>(),
    })))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Command;

    fn parse(list: &[&str]) -> Result<AffineArgs, clap::Error> {
        match crate::cli::tests::subcommand("affine", list)? {
            Command::Affine(args) => Ok(args),
            other => panic!("not affine: {other:?}"),
        }
    }

    #[test]
    fn points_move_and_directions_do_not() {
        let a = parse(&[
            "translate:1,2,3 * rotz:90",
            "--apply",
            "1,0,0,1",
            "--apply=1,0,0,0",
        ])
        .expect("valid");
        let v = run(&a).expect("runs");
        let applied = &v["applied"];
        let close = |value: &Value, expected: [f64; 4]| {
            (0..4).all(|i| (value[i].as_f64().expect("number") - expected[i]).abs() < 1e-15)
        };
        assert!(close(&applied[0], [1.0, 3.0, 3.0, 1.0]), "{applied}");
        assert!(close(&applied[1], [0.0, 1.0, 0.0, 0.0]), "{applied}");
        assert_eq!(v["singular"], json!(false));
    }

    #[test]
    fn singular_transforms_have_no_inverse() {
        let v = run(&parse(&["scale:1,0,1"]).expect("valid")).expect("runs");
        assert_eq!(v["singular"], json!(true));
        assert_eq!(v["inverse"], Value::Null);
        assert_eq!(v["decomposition"], Value::Null);
    }

    #[test]
    fn bad_apply_vectors_are_named() {
        let e = parse(&["rotx:1", "--apply", "1,2,3"]).expect_err("three numbers");
        assert!(e.to_string().contains("`1,2,3`"), "{e}");
        assert_eq!(e.exit_code(), 2);
        assert!(parse(&["rotx:1", "--apply", "1,2,inf,1"]).is_err());
    }
}
