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
    /// The depth range it was traced in.
    pub depth: DepthRange,
}

/// A side of the view volume.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ClipPlane {
    /// x < −w.
    Left,
    /// x > w.
    Right,
    /// y < −w.
    Bottom,
    /// y > w.
    Top,
    /// Nearer than the near plane: z < −w (OpenGL's range) or z < 0 ([0, 1]).
    Near,
    /// Beyond the far plane: z > w.
    Far,
}

impl ClipPlane {
    /// All six, in the order above.
    pub const ALL: [Self; 6] = [
        Self::Left,
        Self::Right,
        Self::Bottom,
        Self::Top,
        Self::Near,
        Self::Far,
    ];
}

impl Trace {
    /// The sides of the view volume the point lies beyond, tested in clip
    /// space as the GPU clips (`−w ≤ x ≤ w`, …), so also for w ≤ 0, where
    /// it lies behind the eye and beyond the near plane at least.
    #[must_use]
    pub fn beyond(&self) -> Vec<ClipPlane> {
        let c = self.clip;
        let low = self.depth.near_ndc() * c.w;
        ClipPlane::ALL
            .into_iter()
            .filter(|plane| match plane {
                ClipPlane::Left => c.x < -c.w,
                ClipPlane::Right => c.x > c.w,
                ClipPlane::Bottom => c.y < -c.w,
                ClipPlane::Top => c.y > c.w,
                ClipPlane::Near => c.z < low || c.w <= 0.0,
                ClipPlane::Far => c.z > c.w,
            })
            .collect()
    }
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
    let depth_low = depth.near_ndc();
    let inside =
        ndc.is_some_and(|n| n.x.abs() <= 1.0 && n.y.abs() <= 1.0 && n.z >= depth_low && n.z <= 1.0);
    Trace {
        world,
        eye,
        clip,
        ndc,
        window,
        inside,
        depth,
    }
}

/// The eight corners of the view volume in the world: the NDC box's
/// corners (x, y = ±1; z at the near and the far value of `depth`) taken
/// back through `(projection · view)⁻¹` and divided by w. Near first, then
/// far, each counter-clockwise from the bottom left as the camera sees it;
/// none when the product is singular.
#[must_use]
pub fn frustum_corners(view: &DMat4, projection: &DMat4, depth: DepthRange) -> Option<[DVec3; 8]> {
    let clip_from_world = *projection * *view;
    if clip_from_world.determinant().abs() < f64::MIN_POSITIVE {
        return None;
    }
    let world_from_clip = clip_from_world.inverse();
    let mut corners = [DVec3::ZERO; 8];
    for (i, corner) in corners.iter_mut().enumerate() {
        let z = if i < 4 { depth.near_ndc() } else { 1.0 };
        let (x, y) = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)][i % 4];
        let p = world_from_clip * DVec4::new(x, y, z, 1.0);
        *corner = p.truncate() / p.w;
    }
    corners.iter().all(|c| c.is_finite()).then_some(corners)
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

    #[test]
    fn the_frustum_corners_lie_on_the_near_and_far_planes() {
        let camera = Camera::new(
            DVec3::new(2.0, -3.0, 1.5),
            DVec3::new(0.0, 0.5, 0.2),
            DVec3::Z,
        )
        .expect("valid");
        let view = camera.view_from_world();
        let [s, u, f] = camera.basis();
        let (near, far, fovy, aspect) = (0.5, 6.0, 50_f64.to_radians(), 1.6);
        let perspective = Projection::Perspective {
            fovy_rad: fovy,
            aspect,
            near,
            far,
        };
        for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
            let p = perspective.clip_from_view(depth).expect("valid");
            let corners = frustum_corners(&view, &p, depth).expect("regular");
            for (i, corner) in corners.iter().enumerate() {
                let d = if i < 4 { near } else { far };
                let offset = *corner - camera.eye();
                assert!((offset.dot(f) - d).abs() < 1e-12, "{i}: {corner}");
                let half_height = d * (fovy / 2.0).tan();
                assert!((offset.dot(u).abs() - half_height).abs() < 1e-12);
                assert!((offset.dot(s).abs() - half_height * aspect).abs() < 1e-12);
            }
            // Bottom left first, as the camera sees it.
            let first = corners[0] - camera.eye();
            assert!(first.dot(s) < 0.0 && first.dot(u) < 0.0);
        }
    }

    #[test]
    fn beyond_names_the_sides() {
        let camera = Camera::new(DVec3::new(0.0, -5.0, 0.0), DVec3::ZERO, DVec3::Z).expect("valid");
        let p = Projection::Perspective {
            fovy_rad: 90_f64.to_radians(),
            aspect: 1.0,
            near: 1.0,
            far: 10.0,
        };
        for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
            let m = p.clip_from_view(depth).expect("valid");
            let at = |x, y, z| {
                trace(
                    &camera.view_from_world(),
                    &m,
                    depth,
                    [100.0, 100.0],
                    DVec3::new(x, y, z),
                )
            };
            assert!(at(0.0, 0.0, 0.0).beyond().is_empty() && at(0.0, 0.0, 0.0).inside);
            assert_eq!(at(-9.0, 0.0, 0.0).beyond(), [ClipPlane::Left]);
            assert_eq!(at(0.0, 0.0, 6.0).beyond(), [ClipPlane::Top]);
            assert_eq!(at(0.0, 6.0, 0.0).beyond(), [ClipPlane::Far]);
            assert_eq!(at(0.0, -4.5, 0.0).beyond(), [ClipPlane::Near]);
            // Behind the eye: beyond the near plane, and here also right of
            // the view, since the divide would mirror it.
            let behind = at(0.0, -6.0, 0.0);
            assert!(behind.beyond().contains(&ClipPlane::Near) && !behind.inside);
        }
    }
}
