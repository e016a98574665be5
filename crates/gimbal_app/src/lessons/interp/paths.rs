//! What the interpolation lesson draws and plots, from `gimbal_math` alone:
//! the keys as endpoints, each method's samples, ghosts and trail.

use super::{MAX_GHOSTS, Settings};
use gimbal_math::interpolate::{Endpoint, Method, Sample, angular_speed, interpolate, matrix};
use gimbal_math::rotation::Rotation;
use gimbal_math::spec::RotationSpec;
use gimbal_render::{Ghost, Trail};
use glam::{DMat3, DMat4, DVec3};

/// Samples per plot: t = 0, 1/200, …, 1.
pub const PLOT_STEPS: u32 = 200;
/// Straight pieces of a trail.
const TRAIL_STEPS: u32 = 128;

/// The body point whose path the trails show: on the unit sphere, off every
/// axis, so that no turn about x, y or z leaves it in place.
#[must_use]
pub fn body_point() -> DVec3 {
    DVec3::new(0.8, 0.36, 0.48)
}

/// A key as an endpoint: the rotation, and the Euler angles it was given in
/// (Euler lerp mixes those). A spec that names no rotation is the identity;
/// the panel and the link accept only specs that do.
#[must_use]
pub fn endpoint(spec: &RotationSpec) -> Endpoint {
    Endpoint {
        rotation: spec.rotation().map_or(Rotation::IDENTITY, |(r, _)| r),
        euler: spec.euler_radians(),
    }
}

/// Both keys.
#[must_use]
pub fn endpoints(settings: &Settings) -> (Endpoint, Endpoint) {
    (endpoint(&settings.from), endpoint(&settings.to))
}

/// The matrix `method` gives at `t`, as a transform.
#[must_use]
pub fn world_from_object(method: Method, keys: &(Endpoint, Endpoint), t: f64) -> DMat4 {
    DMat4::from_mat3(matrix(method, &keys.0, &keys.1, t))
}

/// One point of the plots.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotPoint {
    /// The parameter.
    pub t: f64,
    /// What `gimbal_math::interpolate` gives there.
    pub sample: Sample,
    /// Radians per unit of t; `None` where the rotation jumps.
    pub speed: Option<f64>,
}

/// `method` at t = 0, 1/[`PLOT_STEPS`], …, 1.
#[must_use]
pub fn plot_points(method: Method, keys: &(Endpoint, Endpoint)) -> Vec<PlotPoint> {
    (0..=PLOT_STEPS)
        .map(|i| {
            let t = f64::from(i) / f64::from(PLOT_STEPS);
            PlotPoint {
                t,
                sample: interpolate(method, &keys.0, &keys.1, t),
                speed: angular_speed(method, &keys.0, &keys.1, t),
            }
        })
        .collect()
}

/// Opacity of each of `count` ghosts: fainter the more there are, so that
/// a thousand still show the path's shape rather than a solid smear.
#[must_use]
pub fn ghost_alpha(count: usize) -> f32 {
    (0.55 / (count.max(1) as f32).sqrt()).clamp(0.012, 0.3)
}

/// `count` ghosts at t = 0, 1/(count − 1), …, 1, tinted `rgb`; none for a
/// count under 2, at most [`MAX_GHOSTS`]. The last few paths are kept, so
/// that a frame whose path did not change (t playing, the camera turning)
/// copies its ghosts instead of interpolating thousands again.
#[must_use]
pub fn ghosts(
    method: Method,
    keys: &(Endpoint, Endpoint),
    count: usize,
    rgb: [f32; 3],
) -> Vec<Ghost> {
    let count = count.min(MAX_GHOSTS);
    if count < 2 {
        return Vec::new();
    }
    let key = GhostKey {
        method,
        keys: *keys,
        count,
        rgb,
    };
    GHOSTS.with_borrow_mut(|cache| {
        if let Some((_, ghosts)) = cache.iter().find(|(k, _)| *k == key) {
            return ghosts.clone();
        }
        let alpha = ghost_alpha(count);
        let [r, g, b] = rgb;
        let ghosts: Vec<Ghost> = (0..count)
            .map(|i| Ghost {
                world_from_object: world_from_object(method, keys, i as f64 / (count - 1) as f64),
                tint: [r, g, b, alpha],
            })
            .collect();
        if cache.len() >= GHOST_CACHE_PATHS {
            cache.remove(0);
        }
        cache.push((key, ghosts.clone()));
        ghosts
    })
}

/// What a path's ghosts depend on.
#[derive(Clone, Copy, PartialEq)]
struct GhostKey {
    method: Method,
    keys: (Endpoint, Endpoint),
    count: usize,
    rgb: [f32; 3],
}

/// Paths kept: the most methods shown at once.
const GHOST_CACHE_PATHS: usize = super::MAX_METHODS;

thread_local! {
    static GHOSTS: std::cell::RefCell<Vec<(GhostKey, Vec<Ghost>)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// The path of [`body_point`] from t = 0 to 1.
#[must_use]
pub fn trail(method: Method, keys: &(Endpoint, Endpoint), color: [f32; 4]) -> Trail {
    Trail {
        points_world: (0..=TRAIL_STEPS)
            .map(|i| {
                let m: DMat3 = interpolate(
                    method,
                    &keys.0,
                    &keys.1,
                    f64::from(i) / f64::from(TRAIL_STEPS),
                )
                .matrix;
                m * body_point()
            })
            .collect(),
        color,
        radius: 0.02,
    }
}

/// Each method's colour, RGBA 0..1: the matrix methods warm, the Euler one
/// violet, the quaternion ones cool.
#[must_use]
pub fn method_color(method: Method) -> [f32; 4] {
    match method {
        Method::MatrixLerp => [0.93, 0.33, 0.22, 1.0],
        Method::MatrixLerpOrthonormalised => [0.95, 0.62, 0.15, 1.0],
        Method::EulerLerp(_) => [0.70, 0.42, 0.95, 1.0],
        Method::QuatLerp => [0.55, 0.78, 0.20, 1.0],
        Method::Nlerp => [0.15, 0.72, 0.52, 1.0],
        Method::Slerp => [0.22, 0.55, 0.98, 1.0],
        Method::SlerpLong => [0.10, 0.78, 0.90, 1.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_body_point_is_on_the_unit_sphere() {
        assert!((body_point().length() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn ghosts_run_from_key_to_key() {
        let settings = Settings::default();
        let keys = endpoints(&settings);
        let ghosts = ghosts(Method::Slerp, &keys, 5, [1.0; 3]);
        assert_eq!(ghosts.len(), 5);
        let first = DMat4::from_mat3(keys.0.rotation.matrix());
        let last = DMat4::from_mat3(keys.1.rotation.matrix());
        assert!(ghosts[0].world_from_object.abs_diff_eq(first, 1e-14));
        assert!(ghosts[4].world_from_object.abs_diff_eq(last, 1e-14));
        assert!(super::ghosts(Method::Slerp, &keys, 1, [1.0; 3]).is_empty());
    }

    #[test]
    fn slerp_keeps_the_body_point_on_the_sphere_and_mlerp_does_not() {
        let keys = endpoints(&Settings::half_turn());
        let on_sphere = |method| {
            trail(method, &keys, [1.0; 4])
                .points_world
                .iter()
                .map(|p| (p.length() - 1.0).abs())
                .fold(0.0, f64::max)
        };
        assert!(on_sphere(Method::Slerp) < 1e-14);
        assert!(
            on_sphere(Method::MatrixLerp) > 0.5,
            "it cuts through the middle"
        );
    }
}
