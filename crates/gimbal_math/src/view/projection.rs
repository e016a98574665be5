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
    /// The matrix has an entry too large for f64: a field of view, a
    /// half-height or a gap between near and far too small to represent.
    Overflow,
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
            Self::Overflow => {
                "the matrix overflows: the field of view, the half-height or the gap between near and far is too small"
            }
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
        let m = match *self {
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
        };
        if m.is_finite() {
            Ok(m)
        } else {
            Err(ProjectionError::Overflow)
        }
    }
}

/// The projection's matrix entries as the lecture writes them, row by row:
/// `t = tan(θ/2)` for a vertical field of view θ, `a` the aspect, `h` the
/// half-height, `n` and `f` the near and far distances.
pub type Symbols = [[&'static str; 4]; 4];

impl Projection {
    /// The matrix of [`Self::clip_from_view`] in symbols, row by row.
    #[must_use]
    pub fn symbols(&self, depth: DepthRange) -> Symbols {
        use DepthRange::{NegativeOneToOne, ZeroToOne};
        match (self, depth) {
            (Self::Perspective { .. }, NegativeOneToOne) => [
                ["1/(a·t)", "0", "0", "0"],
                ["0", "1/t", "0", "0"],
                ["0", "0", "−(f+n)/(f−n)", "−2fn/(f−n)"],
                ["0", "0", "−1", "0"],
            ],
            (Self::Perspective { .. }, ZeroToOne) => [
                ["1/(a·t)", "0", "0", "0"],
                ["0", "1/t", "0", "0"],
                ["0", "0", "f/(n−f)", "−fn/(f−n)"],
                ["0", "0", "−1", "0"],
            ],
            (Self::Orthographic { .. }, NegativeOneToOne) => [
                ["1/(a·h)", "0", "0", "0"],
                ["0", "1/h", "0", "0"],
                ["0", "0", "−2/(f−n)", "−(f+n)/(f−n)"],
                ["0", "0", "0", "1"],
            ],
            (Self::Orthographic { .. }, ZeroToOne) => [
                ["1/(a·h)", "0", "0", "0"],
                ["0", "1/h", "0", "0"],
                ["0", "0", "−1/(f−n)", "−n/(f−n)"],
                ["0", "0", "0", "1"],
            ],
        }
    }

    /// The NDC depth of a point `distance` in front of the eye on the view
    /// axis, `(P · (0, 0, −distance, 1))` divided by its w; none when the
    /// projection is bad or w ≤ 0.
    ///
    /// ```
    /// # use gimbal_math::view::{DepthRange, Projection};
    /// let p = Projection::Perspective { fovy_rad: 1.0, aspect: 1.0, near: 1.0, far: 100.0 };
    /// let gl = DepthRange::NegativeOneToOne;
    /// assert!((p.ndc_depth(gl, 1.0).unwrap() + 1.0).abs() < 1e-15);
    /// // Twice the near distance is already most of the way to the far plane.
    /// assert!(p.ndc_depth(gl, 2.0).unwrap() > 0.0);
    /// ```
    #[must_use]
    pub fn ndc_depth(&self, depth: DepthRange, distance: f64) -> Option<f64> {
        let m = self.clip_from_view(depth).ok()?;
        let clip = m * DVec4::new(0.0, 0.0, -distance, 1.0);
        (clip.w > 0.0).then(|| clip.z / clip.w)
    }

    /// The distance in front of the eye whose NDC depth is `ndc_z`: the
    /// inverse of [`Self::ndc_depth`]; none when the projection is bad or no
    /// distance in front of the eye gives it.
    ///
    /// ```
    /// # use gimbal_math::view::{DepthRange, Projection};
    /// let p = Projection::Perspective { fovy_rad: 1.0, aspect: 1.0, near: 1.0, far: 100.0 };
    /// // Half of OpenGL's depth range is spent before 2nf/(n+f) ≈ 1.98.
    /// let half = p.distance_at_ndc_depth(DepthRange::NegativeOneToOne, 0.0).unwrap();
    /// assert!((half - 200.0 / 101.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn distance_at_ndc_depth(&self, depth: DepthRange, ndc_z: f64) -> Option<f64> {
        let m = self.clip_from_view(depth).ok()?;
        // ndc_z · (−m₃₂ d + m₃₃) = −m₂₂ d + m₂₃, solved for d.
        let numerator = m.w_axis.z - ndc_z * m.w_axis.w;
        let denominator = m.z_axis.z - ndc_z * m.z_axis.w;
        let distance = numerator / denominator;
        (distance.is_finite() && distance > 0.0).then_some(distance)
    }
}

impl DepthRange {
    /// The NDC depth of the near plane: −1 or 0 (the far plane's is 1).
    #[must_use]
    pub fn near_ndc(self) -> f64 {
        match self {
            Self::NegativeOneToOne => -1.0,
            Self::ZeroToOne => 0.0,
        }
    }

    /// The range as an interval: `[−1, 1]` or `[0, 1]`.
    #[must_use]
    pub fn interval(self) -> &'static str {
        match self {
            Self::NegativeOneToOne => "[−1, 1]",
            Self::ZeroToOne => "[0, 1]",
        }
    }

    /// The other range.
    #[must_use]
    pub fn other(self) -> Self {
        match self {
            Self::NegativeOneToOne => Self::ZeroToOne,
            Self::ZeroToOne => Self::NegativeOneToOne,
        }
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
            (p(1.8e-318, 1.0, 1.0, 2.0), ProjectionError::Overflow),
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

    #[test]
    fn the_symbols_have_the_matrix_zeros_and_ones() {
        let projections = [
            Projection::Perspective {
                fovy_rad: 0.9,
                aspect: 1.5,
                near: 0.3,
                far: 40.0,
            },
            Projection::Orthographic {
                half_height: 2.5,
                aspect: 0.75,
                near: 0.3,
                far: 40.0,
            },
        ];
        for p in projections {
            for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
                let m = p.clip_from_view(depth).expect("valid");
                let symbols = p.symbols(depth);
                for (r, row) in symbols.iter().enumerate() {
                    for (c, symbol) in row.iter().enumerate() {
                        let value = m.row(r)[c];
                        let constant = match *symbol {
                            "0" => Some(0.0),
                            "1" => Some(1.0),
                            "−1" => Some(-1.0),
                            _ => None,
                        };
                        match constant {
                            Some(k) => assert_eq!(value, k, "{p:?} {depth:?} [{r}][{c}]"),
                            None => assert!(value != 0.0, "{p:?} {depth:?} [{r}][{c}]"),
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn the_depth_curve_and_its_inverse_agree() {
        let p = Projection::Perspective {
            fovy_rad: 1.0,
            aspect: 1.0,
            near: 0.1,
            far: 1000.0,
        };
        for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
            assert!((p.ndc_depth(depth, 0.1).expect("front") - depth.near_ndc()).abs() < 1e-12);
            assert!((p.ndc_depth(depth, 1000.0).expect("front") - 1.0).abs() < 1e-12);
            for d in [0.2, 3.0, 250.0] {
                let z = p.ndc_depth(depth, d).expect("front");
                let back = p.distance_at_ndc_depth(depth, z).expect("in front");
                assert!((back - d).abs() < 1e-9 * d, "{depth:?} {d} {back}");
            }
            // Behind the eye there is no depth.
            assert_eq!(p.ndc_depth(depth, -1.0), None);
        }
        // Orthographic depth is linear: halfway in depth is halfway in distance.
        let o = Projection::Orthographic {
            half_height: 1.0,
            aspect: 1.0,
            near: 1.0,
            far: 3.0,
        };
        let half = o
            .distance_at_ndc_depth(DepthRange::ZeroToOne, 0.5)
            .expect("inside");
        assert!((half - 2.0).abs() < 1e-15);
    }
}
