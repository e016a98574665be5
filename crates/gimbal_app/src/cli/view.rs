//! `gimbal view`: a camera's view matrix, a projection, and points on
//! their way through the spaces, as JSON.

use super::json;
use gimbal_math::view::{Camera, DepthRange, Projection, trace};
use glam::DVec3;
use serde_json::{Value, json};

/// A camera, a projection and the points to trace.
#[derive(Clone, Debug, PartialEq, clap::Args)]
#[command(group = clap::ArgGroup::new("projection").required(true).args(["fovy", "ortho"]))]
pub struct ViewArgs {
    /// The eye
    #[arg(long, value_name = "X,Y,Z", value_parser = three, allow_hyphen_values = true)]
    eye: DVec3,
    /// The point looked at
    #[arg(long, value_name = "X,Y,Z", value_parser = three, allow_hyphen_values = true)]
    target: DVec3,
    /// Which way is up (need not be orthogonal to the view)
    #[arg(long, value_name = "X,Y,Z", value_parser = three, default_value = "0,0,1", allow_hyphen_values = true)]
    up: DVec3,
    /// Perspective: the vertical field of view, degrees
    #[arg(long, value_name = "DEG")]
    fovy: Option<f64>,
    /// Orthographic: half the view's height
    #[arg(long, value_name = "HALF_HEIGHT")]
    ortho: Option<f64>,
    /// Width over height
    #[arg(long)]
    aspect: f64,
    /// The near plane's distance
    #[arg(long)]
    near: f64,
    /// The far plane's distance
    #[arg(long)]
    far: f64,
    /// The depth range: gl ([-1, 1], OpenGL) or zero ([0, 1], WebGPU, Vulkan, Direct3D, Metal)
    #[arg(long, value_name = "gl|zero", value_parser = depth, default_value = "gl")]
    depth: DepthRange,
    /// The viewport in pixels
    #[arg(long, value_name = "W,H", value_parser = size, default_value = "1280,720")]
    viewport: [f64; 2],
    /// A point to trace; repeatable
    #[arg(long, value_name = "X,Y,Z", value_parser = three, allow_hyphen_values = true)]
    point: Vec<DVec3>,
    /// Print JSON (the only form: accepted for scripts that say so)
    #[arg(long)]
    json: bool,
}

fn numbers(text: &str, count: usize) -> Option<Vec<f64>> {
    let parts: Vec<&str> = text.split(',').collect();
    let values: Vec<f64> = parts
        .iter()
        .filter_map(|p| p.trim().parse().ok())
        .filter(|v: &f64| v.is_finite())
        .collect();
    (parts.len() == count && values.len() == count).then_some(values)
}

fn three(text: &str) -> Result<DVec3, String> {
    numbers(text, 3)
        .map(|v| DVec3::new(v[0], v[1], v[2]))
        .ok_or_else(|| format!("needs three finite numbers x,y,z, not `{text}`"))
}

fn size(text: &str) -> Result<[f64; 2], String> {
    numbers(text, 2)
        .filter(|v| v[0] > 0.0 && v[1] > 0.0)
        .map(|v| [v[0], v[1]])
        .ok_or_else(|| {
            format!("needs a width and a height in pixels, both positive: W,H, not `{text}`")
        })
}

fn depth(text: &str) -> Result<DepthRange, String> {
    match text {
        "gl" => Ok(DepthRange::NegativeOneToOne),
        "zero" => Ok(DepthRange::ZeroToOne),
        _ => Err(format!(
            "`{text}` is not a depth range: gl ([-1, 1]) or zero ([0, 1])"
        )),
    }
}

/// The view, the projection and each point's trace.
///
/// # Errors
/// A bad camera or projection, with the reason.
pub fn run(args: &ViewArgs) -> Result<Value, String> {
    let camera = Camera::new(args.eye, args.target, args.up).map_err(|e| e.to_string())?;
    let projection = match (args.fovy, args.ortho) {
        (Some(fovy), _) => Projection::Perspective {
            fovy_rad: fovy.to_radians(),
            aspect: args.aspect,
            near: args.near,
            far: args.far,
        },
        (None, Some(half_height)) => Projection::Orthographic {
            half_height,
            aspect: args.aspect,
            near: args.near,
            far: args.far,
        },
        (None, None) => {
            return Err(
                "give --fovy DEG (perspective) or --ortho HALF_HEIGHT (orthographic)".to_owned(),
            );
        }
    };
    let proj = projection
        .clip_from_view(args.depth)
        .map_err(|e| e.to_string())?;
    let view = camera.view_from_world();
    let points: Vec<Value> = args
        .point
        .iter()
        .map(|p| {
            let t = trace(&view, &proj, args.depth, args.viewport, *p);
            json!({
                "world": json::vec3(t.world),
                "eye": t.eye.to_array(),
                "clip": t.clip.to_array(),
                "ndc": t.ndc.map(json::vec3),
                "window": t.window.map(json::vec3),
                "inside": t.inside,
            })
        })
        .collect();
    Ok(json::without_negative_zeros(json!({
        "view": json::mat4(&view),
        "projection": json::mat4(&proj),
        "points": points,
    })))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Command;
    use crate::cli::tests::subcommand;

    fn args(list: &[&str]) -> Result<ViewArgs, clap::Error> {
        match subcommand("view", list)? {
            Command::View(args) => Ok(args),
            other => panic!("not view: {other:?}"),
        }
    }

    #[test]
    fn a_point_is_traced_and_a_bad_camera_says_why() {
        let a = args(&[
            "--eye", "0,-5,0", "--target", "0,0,0", "--fovy", "90", "--aspect", "1", "--near", "1",
            "--far", "10", "--depth", "zero", "--point", "0,0,0", "--point", "0,-8,0",
        ])
        .expect("parses");
        let v = run(&a).expect("a view");
        assert_eq!(v["points"][0]["inside"], json!(true));
        assert_eq!(v["points"][1]["ndc"], Value::Null, "behind the eye");
        let refused = [
            (
                "--eye=1,1,1 --target=1,1,1 --fovy=60",
                "the eye is at the target",
            ),
            (
                "--eye=0,-5,0 --target=0,0,0 --up=0,2,0 --fovy=60",
                "up points along the view",
            ),
            (
                "--eye=0,-5,0 --target=0,0,0 --fovy=180",
                "strictly between 0° and 180°",
            ),
            (
                "--eye=0,-5,0 --target=0,0,0 --ortho=-1",
                "half-height must be positive",
            ),
        ];
        for (camera, reason) in refused {
            let mut list: Vec<&str> = camera.split(' ').collect();
            list.extend(["--aspect", "1", "--near", "1", "--far", "2"]);
            let error = run(&args(&list).expect("parses")).expect_err(camera);
            assert!(error.contains(reason), "{camera}: {error}");
        }
        let far = args(&[
            "--eye=0,-5,0",
            "--target=0,0,0",
            "--ortho=2",
            "--aspect=1",
            "--near=2",
            "--far=1",
        ]);
        assert!(
            run(&far.expect("parses"))
                .expect_err("far")
                .contains("far must be greater than near")
        );
        assert!(
            args(&[
                "--eye", "0,-5", "--target", "0,0,0", "--fovy", "60", "--aspect", "1", "--near",
                "1", "--far", "2"
            ])
            .is_err()
        );
        assert!(
            args(&[
                "--eye", "0,-5,0", "--target", "0,0,0", "--aspect", "1", "--near", "1", "--far",
                "2"
            ])
            .is_err(),
            "no projection"
        );
    }
}
