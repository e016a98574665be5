//! Is a 3×3 matrix a rotation? Orthonormality diagnostics for the UI, the
//! errors for matrices that are no rotation, and the projection of an almost
//! orthonormal one to the nearest rotation.

use glam::DMat3;

/// How far a matrix is from orthonormal, entry by entry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrthonormalityReport {
    /// Lengths of the three columns (1 for a rotation).
    pub column_norms: [f64; 3],
    /// Dot products of columns (x·y, y·z, z·x): 0 for a rotation.
    pub column_dots: [f64; 3],
    /// The determinant: +1 for a rotation, −1 for a reflection.
    pub det: f64,
    /// `‖MᵀM − I‖_F`, the Frobenius norm of the Gram matrix's error.
    pub orthogonality_error: f64,
}

/// Why a matrix is no rotation.
#[derive(Clone, Debug, PartialEq)]
pub enum MatrixError {
    /// An entry is NaN or infinite.
    NotFinite,
    /// The determinant is (nearly) 0: the matrix flattens space.
    Singular {
        /// The determinant.
        det: f64,
    },
    /// The determinant is negative: a reflection (mirror), not a rotation.
    Reflection {
        /// The determinant.
        det: f64,
    },
    /// Too far from orthonormal to be a rotation with rounding errors.
    NotOrthonormal {
        /// `‖MᵀM − I‖_F`.
        orthogonality_error: f64,
    },
}

impl std::fmt::Display for MatrixError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotFinite => f.write_str("the matrix has an entry that is not a finite number"),
            Self::Singular { det } => write!(
                f,
                "the matrix is singular (det = {det:e}): it flattens space, so it is no rotation"
            ),
            Self::Reflection { det } => write!(
                f,
                "the matrix is a reflection (det = {det} < 0), not a rotation"
            ),
            Self::NotOrthonormal {
                orthogonality_error,
            } => write!(
                f,
                "the matrix is far from orthonormal (‖MᵀM − I‖ = {orthogonality_error:.3}, more than {MAX_PROJECTED_ERROR}): its columns must be unit length and perpendicular"
            ),
        }
    }
}

impl std::error::Error for MatrixError {}

/// Up to this `‖MᵀM − I‖_F` a matrix is taken as exactly orthonormal.
pub const ORTHONORMAL_TOLERANCE: f64 = 1e-12;
/// Up to this error a matrix is projected to the nearest rotation (numbers
/// typed to three or four decimals are off by about 1e-3); beyond, refused.
pub const MAX_PROJECTED_ERROR: f64 = 0.05;
/// Below this |det| a matrix counts as singular.
const SINGULAR_DET: f64 = 1e-12;

impl OrthonormalityReport {
    /// The diagnostics of `m`.
    #[must_use]
    pub fn of(m: &DMat3) -> Self {
        let [x, y, z] = [m.x_axis, m.y_axis, m.z_axis];
        let gram = m.transpose() * *m;
        let error = gram - DMat3::IDENTITY;
        let orthogonality_error = frobenius_norm(&error);
        Self {
            column_norms: [x.length(), y.length(), z.length()],
            column_dots: [x.dot(y), y.dot(z), z.dot(x)],
            det: m.determinant(),
            orthogonality_error,
        }
    }

    /// Within [`ORTHONORMAL_TOLERANCE`]: used as it is.
    #[must_use]
    pub fn is_orthonormal(&self) -> bool {
        self.orthogonality_error <= ORTHONORMAL_TOLERANCE
    }

    /// `Ok` for a rotation or a near one; the reason otherwise.
    ///
    /// # Errors
    /// See [`MatrixError`].
    pub fn check(&self) -> Result<(), MatrixError> {
        if !(self.det.is_finite() && self.orthogonality_error.is_finite()) {
            return Err(MatrixError::NotFinite);
        }
        if self.det.abs() < SINGULAR_DET {
            return Err(MatrixError::Singular { det: self.det });
        }
        if self.det < 0.0 {
            return Err(MatrixError::Reflection { det: self.det });
        }
        if self.orthogonality_error > MAX_PROJECTED_ERROR {
            return Err(MatrixError::NotOrthonormal {
                orthogonality_error: self.orthogonality_error,
            });
        }
        Ok(())
    }
}

/// `‖m‖_F`: the square root of the sum of the squared entries.
#[must_use]
pub fn frobenius_norm(m: &DMat3) -> f64 {
    (m.x_axis.length_squared() + m.y_axis.length_squared() + m.z_axis.length_squared()).sqrt()
}

/// The rotation nearest to `m` in the Frobenius norm: the orthogonal factor
/// of its polar decomposition `m = R·S`, by Higham's iteration
/// `X ← (X + X⁻ᵀ) / 2`, which converges quadratically for det > 0.
///
/// # Errors
/// A singular `m`, or one that is a reflection (no rotation is "nearest" in
/// the sense that matters here).
pub fn nearest_rotation(m: DMat3) -> Result<DMat3, MatrixError> {
    let det = m.determinant();
    if !det.is_finite() {
        return Err(MatrixError::NotFinite);
    }
    if det.abs() < SINGULAR_DET {
        return Err(MatrixError::Singular { det });
    }
    if det < 0.0 {
        return Err(MatrixError::Reflection { det });
    }
    let mut x = m;
    for _ in 0..100 {
        let next = (x + x.inverse().transpose()) * 0.5;
        let step = next - x;
        x = next;
        if frobenius_norm(&step) < 1e-16 {
            break;
        }
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn rotations_pass_and_mirrors_and_flat_matrices_fail() {
        let r = DMat3::from_rotation_y(0.8);
        assert!(OrthonormalityReport::of(&r).is_orthonormal());
        assert_eq!(OrthonormalityReport::of(&r).check(), Ok(()));
        let mirror = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
        assert!(matches!(
            OrthonormalityReport::of(&mirror).check(),
            Err(MatrixError::Reflection { .. })
        ));
        let flat = DMat3::from_diagonal(DVec3::new(1.0, 1.0, 0.0));
        assert!(matches!(
            OrthonormalityReport::of(&flat).check(),
            Err(MatrixError::Singular { .. })
        ));
        let stretched = DMat3::from_diagonal(DVec3::splat(2.0));
        assert!(matches!(
            OrthonormalityReport::of(&stretched).check(),
            Err(MatrixError::NotOrthonormal { .. })
        ));
    }

    #[test]
    fn rounded_rotation_is_projected_to_the_nearest() {
        // cos 45° and sin 45° to three decimals, as typed from a slide.
        let typed = DMat3::from_cols(
            DVec3::new(0.707, 0.707, 0.0),
            DVec3::new(-0.707, 0.707, 0.0),
            DVec3::Z,
        );
        let report = OrthonormalityReport::of(&typed);
        assert_eq!(report.check(), Ok(()));
        assert!(!report.is_orthonormal());
        let r = nearest_rotation(typed).expect("near a rotation");
        assert!(r.abs_diff_eq(DMat3::from_rotation_z(std::f64::consts::FRAC_PI_4), 1e-15));
    }

    #[test]
    fn diagnostics_name_each_column() {
        let m = DMat3::from_cols(
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::Y,
            DVec3::new(0.0, 1.0, 1.0),
        );
        let report = OrthonormalityReport::of(&m);
        assert_eq!(report.column_norms[0], 2.0);
        assert_eq!(report.column_dots, [0.0, 1.0, 0.0]);
        assert_eq!(report.det, 2.0);
    }
}
