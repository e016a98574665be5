//! The camera as a rigid transform: its frame from eye, target and up.

use glam::{DMat4, DVec3, DVec4};

/// A camera at `eye` looking at `target`, `up` telling which way is up
/// (it need not be orthogonal to the view direction).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    eye: DVec3,
    target: DVec3,
    up: DVec3,
}

/// Why eye, target and up give no camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraError {
    /// A coordinate is not finite.
    NotFinite,
    /// The eye is at the target: there is no view direction.
    EyeAtTarget,
    /// Up is zero or along the view direction: no right-hand side.
    UpAlongView,
}

impl std::fmt::Display for CameraError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::NotFinite => "the camera's numbers must be finite",
            Self::EyeAtTarget => "the eye is at the target: a camera needs a direction to look in",
            Self::UpAlongView => {
                "up points along the view direction (or is zero): it cannot tell right from left; choose an up across the view"
            }
        })
    }
}

impl std::error::Error for CameraError {}

impl Camera {
    /// The camera at `eye` looking at `target` with `up`.
    ///
    /// # Errors
    /// Non-finite numbers, the eye at the target, or up along the view
    /// (within 10⁻¹² of parallel, relative).
    pub fn new(eye: DVec3, target: DVec3, up: DVec3) -> Result<Self, CameraError> {
        if !(eye.is_finite() && target.is_finite() && up.is_finite()) {
            return Err(CameraError::NotFinite);
        }
        let forward = (target - eye)
            .try_normalize()
            .ok_or(CameraError::EyeAtTarget)?;
        let up_unit = up.try_normalize().ok_or(CameraError::UpAlongView)?;
        if forward.cross(up_unit).length() < 1e-12 {
            return Err(CameraError::UpAlongView);
        }
        Ok(Self { eye, target, up })
    }

    /// The eye.
    #[must_use]
    pub fn eye(&self) -> DVec3 {
        self.eye
    }

    /// The target.
    #[must_use]
    pub fn target(&self) -> DVec3 {
        self.target
    }

    /// Up as given.
    #[must_use]
    pub fn up(&self) -> DVec3 {
        self.up
    }

    /// The camera's frame in world coordinates: `s` (right), `u` (up) and
    /// `f` (forward, from the eye to the target), orthonormal: `f` is the
    /// view direction, `s = f × up` normalised, `u = s × f`.
    #[must_use]
    pub fn basis(&self) -> [DVec3; 3] {
        let f = (self.target - self.eye).normalize_or_zero();
        let s = f.cross(self.up).normalize_or_zero();
        let u = s.cross(f);
        [s, u, f]
    }

    /// The camera's world matrix: its axes s, u and −f (the camera looks
    /// down its own −z) as columns, and the eye as translation.
    #[must_use]
    pub fn world_from_view(&self) -> DMat4 {
        let [s, u, f] = self.basis();
        DMat4::from_cols(
            s.extend(0.0),
            u.extend(0.0),
            (-f).extend(0.0),
            self.eye.extend(1.0),
        )
    }

    /// The view matrix, the inverse of the camera's world matrix: `Rᵀ` (the
    /// basis in its rows) and `−Rᵀ · eye`, as glm's `lookAtRH`.
    ///
    /// ```
    /// # use gimbal_math::view::Camera;
    /// # use glam::DVec3;
    /// let camera = Camera::new(DVec3::new(0.0, -5.0, 0.0), DVec3::ZERO, DVec3::Z).unwrap();
    /// // The target is 5 in front of the eye: on the camera's −z.
    /// let target = camera.view_from_world().transform_point3(DVec3::ZERO);
    /// assert!((target - DVec3::new(0.0, 0.0, -5.0)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn view_from_world(&self) -> DMat4 {
        let [s, u, f] = self.basis();
        let row = |v: DVec3, t: f64| DVec4::new(v.x, v.y, v.z, t);
        DMat4::from_cols(
            row(s, -s.dot(self.eye)),
            row(u, -u.dot(self.eye)),
            row(-f, f.dot(self.eye)),
            DVec4::W,
        )
        .transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degenerate_cameras_say_why() {
        let at = DVec3::new(1.0, 2.0, 3.0);
        assert_eq!(Camera::new(at, at, DVec3::Z), Err(CameraError::EyeAtTarget));
        assert_eq!(
            Camera::new(DVec3::ZERO, DVec3::Z, DVec3::Z * 3.0),
            Err(CameraError::UpAlongView)
        );
        assert_eq!(
            Camera::new(DVec3::ZERO, DVec3::X, DVec3::ZERO),
            Err(CameraError::UpAlongView)
        );
        assert_eq!(
            Camera::new(DVec3::NAN, DVec3::X, DVec3::Z),
            Err(CameraError::NotFinite)
        );
    }

    #[test]
    fn the_view_matrix_undoes_the_cameras_world_matrix() {
        // An up that is not orthogonal to the view.
        let camera = Camera::new(
            DVec3::new(3.0, -4.0, 2.0),
            DVec3::new(0.5, 0.2, 0.4),
            DVec3::new(0.1, 0.3, 1.0),
        )
        .expect("valid");
        let product = camera.view_from_world() * camera.world_from_view();
        assert!(product.abs_diff_eq(DMat4::IDENTITY, 1e-14), "{product}");
        let [s, u, f] = camera.basis();
        assert!((s.dot(u)).abs() < 1e-15 && (s.dot(f)).abs() < 1e-15 && (u.dot(f)).abs() < 1e-15);
        assert!(u.dot(camera.up()) > 0.0, "up stays up");
    }
}
