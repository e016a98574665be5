//! One point's way through the spaces: world → eye → clip → NDC → window.

use super::DepthRange;
use glam::{DMat4, DVec3, DVec4};

/// A point in each space, as the lesson and `gimbal view` show it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trace {
    /// The point in the world.
    pub world: DVec3,
    /// In the camera's space (w = 1): `view · world`.
    pub eye: DVec4,
    /// In clip space: `projection · eye`.
    pub clip: DVec4,
    /// Normalised device coordinates, `clip / w`; none when w ≤ 0 (the
    /// point is behind the eye, or on its plane).
    pub ndc: Option<DVec3>,
    /// Window coordinates: x from the left, y from the bottom (pixels),
    /// depth in 0..1, as glm's `projectNO`/`projectZO` give them; none when
    /// w ≤ 0.
    pub window: Option<DVec3>,
    /// In front of the eye and within the view volume.
    pub inside: bool,
}

/// `world` through `view` and `projection` (in `depth`) onto a viewport
/// of `viewport` pixels (width, height) at the origin.
#[must_use]
pub fn trace(
    view: &DMat4,
    projection: &DMat4,
    depth: DepthRange,
    viewport: [f64; 2],
    world: DVec3,
) -> Trace {
    let eye = *view * world.extend(1.0);
    let clip = *projection * eye;
    let ndc = (clip.w > 0.0).then(|| clip.truncate() / clip.w);
    let window = ndc.map(|n| {
        let z = match depth {
            DepthRange::NegativeOneToOne => n.z * 0.5 + 0.5,
            DepthRange::ZeroToOne => n.z,
        };
        DVec3::new(
            (n.x * 0.5 + 0.5) * viewport[0],
            (n.y * 0.5 + 0.5) * viewport[1],
            z,
        )
    });
    let depth_low = match depth {
        DepthRange::NegativeOneToOne => -1.0,
        DepthRange::ZeroToOne => 0.0,
    };
    let inside =
        ndc.is_some_and(|n| n.x.abs() <= 1.0 && n.y.abs() <= 1.0 && n.z >= depth_low && n.z <= 1.0);
    Trace {
        world,
        eye,
        clip,
        ndc,
        window,
        inside,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::view::{Camera, Projection};

    #[test]
    fn a_point_behind_the_eye_has_no_ndc_and_is_not_inside() {
        let camera = Camera::new(
            DVec3::new(0.0, -5.0, 1.0),
            DVec3::new(0.0, 0.0, 1.0),
            DVec3::Z,
        )
        .expect("valid");
        let projection = Projection::Perspective {
            fovy_rad: 1.0,
            aspect: 1.0,
            near: 0.5,
            far: 50.0,
        };
        let p = projection
            .clip_from_view(DepthRange::ZeroToOne)
            .expect("valid");
        let behind = trace(
            &camera.view_from_world(),
            &p,
            DepthRange::ZeroToOne,
            [800.0, 600.0],
            DVec3::new(0.0, -8.0, 1.0),
        );
        assert!(
            behind.clip.w < 0.0
                && behind.ndc.is_none()
                && behind.window.is_none()
                && !behind.inside
        );
        // On the eye's own plane, w = 0: no division.
        let beside = trace(
            &camera.view_from_world(),
            &p,
            DepthRange::ZeroToOne,
            [800.0, 600.0],
            DVec3::new(3.0, -5.0, 1.0),
        );
        assert!(beside.clip.w.abs() < 1e-15 && beside.ndc.is_none());
        let centre = trace(
            &camera.view_from_world(),
            &p,
            DepthRange::ZeroToOne,
            [800.0, 600.0],
            DVec3::new(0.0, 0.0, 1.0),
        );
        let window = centre.window.expect("in front");
        assert!(
            (window.x - 400.0).abs() < 1e-9 && (window.y - 300.0).abs() < 1e-9 && centre.inside
        );
    }
}
