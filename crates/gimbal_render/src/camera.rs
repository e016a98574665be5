//! The orbit camera: it circles a target point, z up.
//!
//! Spaces: `world` (z up), `view` (the camera at the origin looking down −z,
//! y up, as glam's right-handed view matrices make it), `clip` (WebGPU's,
//! depth in 0..1).

use glam::{DMat4, DVec2, DVec3, dcamera::rh};

/// An orbit camera, angles in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point it looks at and turns about.
    pub target_world: DVec3,
    /// Angle of the eye around world z, from +x towards +y.
    pub azimuth_rad: f64,
    /// Angle of the eye above the ground plane; kept inside ±89°.
    pub elevation_rad: f64,
    /// Distance from the target to the eye; kept in `MIN_DISTANCE..=MAX_DISTANCE`.
    pub distance: f64,
    /// Vertical field of view (across, in a viewport taller than wide).
    pub vertical_fov_rad: f64,
}

impl OrbitCamera {
    /// The closest the eye may come to the target.
    pub const MIN_DISTANCE: f64 = 1.5;
    /// The farthest the eye may go from the target.
    pub const MAX_DISTANCE: f64 = 40.0;
    /// Radians of orbit per pixel dragged.
    pub const RAD_PER_PIXEL: f64 = 0.008;
    const MAX_ELEVATION_RAD: f64 = 89.0 * std::f64::consts::PI / 180.0;
    const NEAR: f64 = 0.05;
    const FAR: f64 = 200.0;

    /// Where every view starts and a reset returns: a three-quarter view from
    /// +x, −y and above, so x points out towards the viewer's right, y away
    /// and z up.
    pub const HOME: Self = Self {
        target_world: DVec3::new(0.0, 0.0, 0.35),
        azimuth_rad: -55.0 * std::f64::consts::PI / 180.0,
        elevation_rad: 22.0 * std::f64::consts::PI / 180.0,
        distance: 6.6,
        vertical_fov_rad: 40.0 * std::f64::consts::PI / 180.0,
    };

    /// The eye's position: `target + distance · (cos e cos a, cos e sin a, sin e)`.
    #[must_use]
    pub fn eye_world(&self) -> DVec3 {
        let (sa, ca) = self.azimuth_rad.sin_cos();
        let (se, ce) = self.elevation_rad.sin_cos();
        self.target_world + self.distance * DVec3::new(ce * ca, ce * sa, se)
    }

    /// The view matrix (looking from the eye at the target, z up).
    #[must_use]
    pub fn view_from_world(&self) -> DMat4 {
        rh::view::look_at_mat4(self.eye_world(), self.target_world, DVec3::Z)
    }

    /// `clip_from_view * view_from_world` for a viewport of `aspect` = width / height.
    #[must_use]
    pub fn clip_from_world(&self, aspect: f64) -> DMat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        // A viewport taller than wide (a phone held upright, views side by
        // side) keeps the field of view across instead of up and down, so
        // what fits a square view still fits.
        let fov = if aspect < 1.0 {
            2.0 * ((self.vertical_fov_rad / 2.0).tan() / aspect).atan()
        } else {
            self.vertical_fov_rad
        };
        let clip_from_view = rh::proj::directx::perspective(fov, aspect, Self::NEAR, Self::FAR);
        clip_from_view * self.view_from_world()
    }

    /// Where `p_world` appears in a viewport of `size` (any unit, origin top
    /// left, y down), or `None` when it is behind the eye. For labels drawn by
    /// the UI over the 3D picture.
    #[must_use]
    pub fn viewport_from_world(&self, p_world: DVec3, size: DVec2) -> Option<DVec2> {
        let clip = self.clip_from_world(size.x / size.y) * p_world.extend(1.0);
        if clip.w <= Self::NEAR * 0.5 {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        let p = DVec2::new((ndc.x + 1.0) * 0.5 * size.x, (1.0 - ndc.y) * 0.5 * size.y);
        p.is_finite().then_some(p)
    }

    /// The ray from the eye through `p` of a viewport of `size` (as
    /// [`Self::viewport_from_world`]): its origin on the near plane and its
    /// unit direction; `None` for an empty viewport.
    #[must_use]
    pub fn ray_through(&self, p: DVec2, size: DVec2) -> Option<(DVec3, DVec3)> {
        if !(size.x > 0.0 && size.y > 0.0) {
            return None;
        }
        let ndc = DVec2::new(2.0 * p.x / size.x - 1.0, 1.0 - 2.0 * p.y / size.y);
        let world_from_clip = self.clip_from_world(size.x / size.y).inverse();
        let near = world_from_clip.project_point3(ndc.extend(0.0));
        let far = world_from_clip.project_point3(ndc.extend(1.0));
        Some((near, (far - near).try_normalize()?))
    }

    /// The direction from the origin to the point of the sphere of `radius`
    /// about the origin under `p`: where the ray through `p` first meets
    /// the sphere, or, when it passes by, the sphere's point nearest to it
    /// (so a handle dragged past the rim slides along the rim).
    #[must_use]
    pub fn sphere_direction_under(&self, p: DVec2, size: DVec2, radius: f64) -> Option<DVec3> {
        let (origin, direction) = self.ray_through(p, size)?;
        let b = origin.dot(direction);
        let closest = origin - direction * b;
        let disc = radius * radius - closest.length_squared();
        let on_sphere = if disc >= 0.0 {
            origin + direction * (-b - disc.sqrt())
        } else {
            closest
        };
        on_sphere.try_normalize()
    }

    /// The key light's direction in world space: from the scene towards a
    /// lamp above and to the left of the eye, so lit faces are the ones seen.
    #[must_use]
    pub fn light_dir_world(&self) -> DVec3 {
        let world_from_view = self.view_from_world().inverse();
        world_from_view
            .transform_vector3(DVec3::new(-0.35, 0.55, 1.0))
            .try_normalize()
            .unwrap_or(DVec3::Z)
    }

    /// Turns the eye by a mouse or touch drag of `delta_px` screen pixels (y
    /// down), as if grabbing the scene: dragging right turns its near side to
    /// the right, dragging down tips its top towards the viewer.
    pub fn orbit(&mut self, delta_px: DVec2) {
        if !delta_px.is_finite() {
            return;
        }
        self.azimuth_rad =
            (self.azimuth_rad - delta_px.x * Self::RAD_PER_PIXEL).rem_euclid(std::f64::consts::TAU);
        self.elevation_rad = (self.elevation_rad + delta_px.y * Self::RAD_PER_PIXEL)
            .clamp(-Self::MAX_ELEVATION_RAD, Self::MAX_ELEVATION_RAD);
    }

    /// Moves the eye towards the target by `factor` (> 1 closer, < 1 farther),
    /// as a scroll wheel or a pinch gives it.
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE);
        }
    }

    /// Back to [`Self::HOME`].
    pub fn reset(&mut self) {
        *self = Self::HOME;
    }
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self::HOME
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ray_through_a_projected_point_finds_it_again() {
        let camera = OrbitCamera::HOME;
        let size = DVec2::new(800.0, 600.0);
        let n = DVec3::new(0.3, -0.5, 0.8).normalize_or_zero();
        let p = camera.viewport_from_world(n * 1.9, size).expect("in front");
        let found = camera.sphere_direction_under(p, size, 1.9).expect("a hit");
        assert!((found - n).length() < 1e-9, "{found} vs {n}");
        // Far off to the side: the nearest point of the rim, still unit.
        let rim = camera
            .sphere_direction_under(DVec2::new(0.0, 0.0), size, 1.9)
            .expect("the rim");
        assert!((rim.length() - 1.0).abs() < 1e-12);
        assert!(camera.ray_through(p, DVec2::ZERO).is_none());
    }

    #[test]
    fn target_projects_to_the_centre_at_mid_depth() {
        let camera = OrbitCamera::HOME;
        let clip = camera.clip_from_world(1.5) * camera.target_world.extend(1.0);
        let ndc = clip.truncate() / clip.w;
        assert!(ndc.x.abs() < 1e-12 && ndc.y.abs() < 1e-12);
        assert!(
            ndc.z > 0.0 && ndc.z < 1.0,
            "inside WebGPU's 0..1 depth range"
        );
    }

    #[test]
    fn the_target_lands_in_the_viewport_centre_and_the_eye_sees_nothing_behind() {
        let camera = OrbitCamera::HOME;
        let size = DVec2::new(800.0, 600.0);
        let centre = camera
            .viewport_from_world(camera.target_world, size)
            .expect("in front");
        assert!((centre - size / 2.0).length() < 1e-9);
        let behind = camera.eye_world() + (camera.eye_world() - camera.target_world);
        assert!(camera.viewport_from_world(behind, size).is_none());
    }

    #[test]
    fn world_z_points_up_on_screen() {
        let camera = OrbitCamera::HOME;
        let clip_from_world = camera.clip_from_world(1.0);
        let project = |p: DVec3| {
            let c = clip_from_world * p.extend(1.0);
            c.truncate() / c.w
        };
        assert!(project(DVec3::Z).y > project(DVec3::ZERO).y);
        // From the home view x points out to the right, y away and less so.
        let origin = project(DVec3::ZERO).x;
        assert!(project(DVec3::X).x > project(DVec3::Y).x && project(DVec3::Y).x > origin);
    }

    #[test]
    fn orbit_keeps_the_elevation_off_the_poles_and_ignores_nan() {
        let mut camera = OrbitCamera::HOME;
        camera.orbit(DVec2::new(0.0, 1e6));
        assert!(camera.elevation_rad < std::f64::consts::FRAC_PI_2);
        let before = camera;
        camera.orbit(DVec2::new(f64::NAN, 0.0));
        camera.zoom(f64::INFINITY);
        camera.zoom(0.0);
        assert_eq!(camera, before);
        assert!(camera.view_from_world().is_finite());
    }

    #[test]
    fn zoom_is_clamped_and_reset_goes_home() {
        let mut camera = OrbitCamera::HOME;
        camera.zoom(1e9);
        assert_eq!(camera.distance, OrbitCamera::MIN_DISTANCE);
        camera.reset();
        assert_eq!(camera, OrbitCamera::HOME);
    }
}
