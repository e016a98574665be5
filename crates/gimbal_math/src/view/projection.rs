//! Projections: perspective and orthographic, each in both depth ranges.

use glam::{DMat4, DVec4};

/// Where depth lands in normalised device coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum DepthRange {
    /// OpenGL's [−1, 1] (glm's `…_NO`).
    #[default]
    NegativeOneToOne,
    /// [0, 1]: WebGPU, Vulkan, Direct3D, Metal (glm's `…_ZO`).
    ZeroToOne,
}

/// A projection of the view space (the camera looking down −z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Perspective: the vertical field of view (radians), width over height,
    /// and the distances of the near and far planes.
    Perspective {
        /// Vertical field of view, radians, strictly between 0 and π.
        fovy_rad: f64,
        /// Width over height.
        aspect: f64,
        /// The near plane's distance, > 0.
        near: f64,
        /// The far plane's distance, > near.
        far: f64,
    },
    /// Orthographic: half the view's height, width over height, near and far.
    Orthographic {
        /// Half the view's height, > 0.
        half_height: f64,
        /// Width over height.
        aspect: f64,
        /// The near plane's distance (> 0, as for a perspective).
        near: f64,
        /// The far plane's distance, > near.
        far: f64,
    },
}

/// Why a projection is no projection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProjectionError {
    /// A number is not finite.
    NotFinite,
    /// The field of view is not strictly between 0° and 180°.
    FieldOfView,
    /// The aspect is not positive.
    Aspect,
    /// The half-height is not positive.
    HalfHeight,
    /// The near plane is not in front of the eye (near ≤ 0).
    Near,
    /// The far plane is not beyond the near one (far ≤ near).
    Far,
}

impl std::fmt::Display for ProjectionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::NotFinite => "the projection's numbers must be finite",
            Self::FieldOfView => "the field of view must be strictly between 0° and 180°",
            Self::Aspect => "the aspect (width over height) must be positive",
            Self::HalfHeight => "the half-height must be positive",
            Self::Near => "near must be positive: the near plane lies in front of the eye",
            Self::Far => "far must be greater than near",
        })
    }
}

impl std::error::Error for ProjectionError {}

impl Projection {
    fn check(&self) -> Result<(), ProjectionError> {
        let (near, far, aspect) = match *self {
            Self::Perspective {
                fovy_rad,
                aspect,
                near,
                far,
            } => {
                if !fovy_rad.is_finite() {
                    return Err(ProjectionError::NotFinite);
                }
                if !(fovy_rad > 0.0 && fovy_rad < std::f64::consts::PI) {
                    return Err(ProjectionError::FieldOfView);
                }
                (near, far, aspect)
            }
            Self::Orthographic {
                half_height,
                aspect,
                near,
                far,
            } => {
                if !half_height.is_finite() {
                    return Err(ProjectionError::NotFinite);
                }
                if half_height <= 0.0 {
                    return Err(ProjectionError::HalfHeight);
                }
                (near, far, aspect)
            }
        };
        if !(near.is_finite() && far.is_finite() && aspect.is_finite()) {
            return Err(ProjectionError::NotFinite);
        }
        if aspect <= 0.0 {
            return Err(ProjectionError::Aspect);
        }
        if near <= 0.0 {
            return Err(ProjectionError::Near);
        }
        if far <= near {
            return Err(ProjectionError::Far);
        }
        Ok(())
    }

    /// The projection matrix in `depth`, as glm's `perspectiveRH_NO`/`_ZO`
    /// and `orthoRH_NO`/`_ZO` (left = −right, bottom = −top).
    ///
    /// ```
    /// # use gimbal_math::view::{DepthRange, Projection};
    /// let p = Projection::Perspective { fovy_rad: 90_f64.to_radians(), aspect: 1.0, near: 1.0, far: 3.0 };
    /// let m = p.clip_from_view(DepthRange::ZeroToOne).unwrap();
    /// // A point on the near plane lands at depth 0, on the far plane at 1.
    /// let near = m * glam::DVec4::new(0.0, 0.0, -1.0, 1.0);
    /// let far = m * glam::DVec4::new(0.0, 0.0, -3.0, 1.0);
    /// assert!((near.z / near.w).abs() < 1e-15 && (far.z / far.w - 1.0).abs() < 1e-15);
    /// ```
    ///
    /// # Errors
    /// The projection's [`ProjectionError`].
    pub fn clip_from_view(&self, depth: DepthRange) -> Result<DMat4, ProjectionError> {
        self.check()?;
        Ok(match *self {
            Self::Perspective {
                fovy_rad,
                aspect,
                near,
                far,
            } => {
                let tan_half = (fovy_rad / 2.0).tan();
                let (zz, wz) = match depth {
                    DepthRange::NegativeOneToOne => (
                        -(far + near) / (far - near),
                        -(2.0 * far * near) / (far - near),
                    ),
                    DepthRange::ZeroToOne => (far / (near - far), -(far * near) / (far - near)),
                };
                DMat4::from_cols(
                    DVec4::new(1.0 / (aspect * tan_half), 0.0, 0.0, 0.0),
                    DVec4::new(0.0, 1.0 / tan_half, 0.0, 0.0),
                    DVec4::new(0.0, 0.0, zz, -1.0),
                    DVec4::new(0.0, 0.0, wz, 0.0),
                )
            }
            Self::Orthographic {
                half_height,
                aspect,
                near,
                far,
            } => {
                let (right, top) = (half_height * aspect, half_height);
                let (zz, wz) = match depth {
                    DepthRange::NegativeOneToOne => {
                        (-2.0 / (far - near), -(far + near) / (far - near))
                    }
                    DepthRange::ZeroToOne => (-1.0 / (far - near), -near / (far - near)),
                };
                DMat4::from_cols(
                    DVec4::new(1.0 / right, 0.0, 0.0, 0.0),
                    DVec4::new(0.0, 1.0 / top, 0.0, 0.0),
                    DVec4::new(0.0, 0.0, zz, 0.0),
                    DVec4::new(0.0, 0.0, wz, 1.0),
                )
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_projections_say_why() {
        let p = |fovy: f64, aspect, near, far| Projection::Perspective {
            fovy_rad: fovy.to_radians(),
            aspect,
            near,
            far,
        };
        let depth = DepthRange::NegativeOneToOne;
        let cases = [
            (p(0.0, 1.0, 1.0, 2.0), ProjectionError::FieldOfView),
            (p(180.0, 1.0, 1.0, 2.0), ProjectionError::FieldOfView),
            (p(60.0, 0.0, 1.0, 2.0), ProjectionError::Aspect),
            (p(60.0, 1.0, 0.0, 2.0), ProjectionError::Near),
            (p(60.0, 1.0, 2.0, 2.0), ProjectionError::Far),
            (p(60.0, f64::NAN, 1.0, 2.0), ProjectionError::NotFinite),
        ];
        for (projection, error) in cases {
            assert_eq!(
                projection.clip_from_view(depth),
                Err(error),
                "{projection:?}"
            );
        }
        let o = Projection::Orthographic {
            half_height: 0.0,
            aspect: 1.0,
            near: 1.0,
            far: 2.0,
        };
        assert_eq!(o.clip_from_view(depth), Err(ProjectionError::HalfHeight));
    }

    #[test]
    fn a_far_plane_at_a_million_keeps_the_near_plane_at_its_depth() {
        let p = Projection::Perspective {
            fovy_rad: 1.0,
            aspect: 1.5,
            near: 0.1,
            far: 1e6,
        };
        for (depth, near_ndc) in [
            (DepthRange::NegativeOneToOne, -1.0),
            (DepthRange::ZeroToOne, 0.0),
        ] {
            let m = p.clip_from_view(depth).expect("valid");
            let near = m * DVec4::new(0.0, 0.0, -0.1, 1.0);
            let far = m * DVec4::new(0.0, 0.0, -1e6, 1.0);
            assert!((near.z / near.w - near_ndc).abs() < 1e-12);
            assert!((far.z / far.w - 1.0).abs() < 1e-9);
        }
    }
}
