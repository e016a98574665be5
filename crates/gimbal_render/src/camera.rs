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
    /// Vertical field of view.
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
        let clip_from_view =
            rh::proj::directx::perspective(self.vertical_fov_rad, aspect, Self::NEAR, Self::FAR);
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
