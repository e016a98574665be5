//! Decomposition of an affine matrix into the factors a student would build
//! it from: `M = T · R · S · H` (shear first, then scale, rotate, translate).

use crate::rotation::Rotation;
use glam::{DMat3, DMat4, DVec3, DVec4};

/// The factors of an affine matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AffineDecomposition {
    /// `T`: the translation, the matrix's last column.
    pub translation: DVec3,
    /// `R`: a proper rotation.
    pub rotation: Rotation,
    /// `S`: scale factors along x, y, z; a reflection shows as a negative z.
    pub scale: DVec3,
    /// `H`'s entries (x by y, x by z, y by z): `x' = x + h_xy·y + h_xz·z`,
    /// `y' = y + h_yz·z`. `H = shear_z(h_xz, h_yz) · shear_y(h_xy, 0)`.
    pub shear: [f64; 3],
}

/// Why a matrix has no such decomposition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DecomposeError {
    /// The last row is not `(0, 0, 0, 1)`: a projective matrix, not an affine one.
    NotAffine {
        /// The last row.
        last_row: DVec4,
    },
    /// The linear part flattens space: no rotation or scale can be read off.
    Singular {
        /// Its determinant.
        det: f64,
    },
    /// An entry is NaN or infinite.
    NotFinite,
}

impl std::fmt::Display for DecomposeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotAffine { last_row } => write!(
                f,
                "the last row is {last_row}, not (0, 0, 0, 1): the matrix is projective, not affine"
            ),
            Self::Singular { det } => write!(
                f,
                "the linear part is singular (det = {det:e}), so it has no rotation and scale"
            ),
            Self::NotFinite => f.write_str("the matrix has an entry that is not a finite number"),
        }
    }
}

impl std::error::Error for DecomposeError {}

impl AffineDecomposition {
    /// Splits `m` by Gram–Schmidt on the columns of its linear part.
    ///
    /// ```
    /// # use gimbal_math::decompose::AffineDecomposition;
    /// # use gimbal_math::affine::{translation, rotation_z, scale, shear_z};
    /// # use glam::DVec3;
    /// let m = translation(DVec3::new(1.0, 2.0, 3.0)) * rotation_z(0.5)
    ///     * scale(DVec3::new(2.0, 3.0, 4.0)) * shear_z(0.1, 0.2);
    /// let d = AffineDecomposition::of(&m).unwrap();
    /// assert!((d.scale - DVec3::new(2.0, 3.0, 4.0)).length() < 1e-12);
    /// assert!(d.matrix().abs_diff_eq(m, 1e-12));
    /// ```
    ///
    /// # Errors
    /// See [`DecomposeError`].
    pub fn of(m: &DMat4) -> Result<Self, DecomposeError> {
        if !m.is_finite() {
            return Err(DecomposeError::NotFinite);
        }
        let last_row = m.row(3);
        if last_row != DVec4::W {
            return Err(DecomposeError::NotAffine { last_row });
        }
        let linear = DMat3::from_mat4(*m);
        let det = linear.determinant();
        let size = linear.x_axis.length() * linear.y_axis.length() * linear.z_axis.length();
        if det.abs() <= 1e-12 * size {
            return Err(DecomposeError::Singular { det });
        }
        let [c0, c1, c2] = [linear.x_axis, linear.y_axis, linear.z_axis];
        let sx = c0.length();
        let q0 = c0 / sx;
        let u01 = q0.dot(c1);
        let c1_rest = c1 - q0 * u01;
        let sy = c1_rest.length();
        let q1 = c1_rest / sy;
        let (u02, u12) = (q0.dot(c2), q1.dot(c2));
        let c2_rest = c2 - q0 * u02 - q1 * u12;
        let mut sz = c2_rest.length();
        let mut q2 = c2_rest / sz;
        // A reflection: keep R proper and put the mirror into the z scale.
        if DMat3::from_cols(q0, q1, q2).determinant() < 0.0 {
            q2 = -q2;
            sz = -sz;
        }
        let (rotation, _) = Rotation::from_matrix(DMat3::from_cols(q0, q1, q2))
            .map_err(|_| DecomposeError::Singular { det })?;
        Ok(Self {
            translation: m.w_axis.truncate(),
            rotation,
            scale: DVec3::new(sx, sy, sz),
            shear: [u01 / sx, u02 / sx, u12 / sy],
        })
    }

    /// `T · R · S · H`, which equals the decomposed matrix.
    #[must_use]
    pub fn matrix(&self) -> DMat4 {
        let [h_xy, h_xz, h_yz] = self.shear;
        let shear = DMat3::from_cols(
            DVec3::X,
            DVec3::new(h_xy, 1.0, 0.0),
            DVec3::new(h_xz, h_yz, 1.0),
        );
        let linear = self.rotation.matrix() * DMat3::from_diagonal(self.scale) * shear;
        DMat4::from_cols(
            linear.x_axis.extend(0.0),
            linear.y_axis.extend(0.0),
            linear.z_axis.extend(0.0),
            self.translation.extend(1.0),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::affine::{rotation_x, scale, shear_y, shear_z, translation};

    #[test]
    fn shear_factor_matches_the_constructors() {
        let h = shear_z(0.3, -0.4) * shear_y(0.2, 0.0);
        let d = AffineDecomposition::of(&h).expect("invertible");
        assert!(
            (d.shear[0] - 0.2).abs() < 1e-15
                && (d.shear[1] - 0.3).abs() < 1e-15
                && (d.shear[2] + 0.4).abs() < 1e-15
        );
        assert!(d.rotation.axis_angle().angle_rad < 1e-15);
    }

    #[test]
    fn reflections_show_as_negative_scale() {
        let m = rotation_x(0.4) * scale(DVec3::new(1.0, 1.0, -2.0));
        let d = AffineDecomposition::of(&m).expect("invertible");
        assert!((d.scale.z + 2.0).abs() < 1e-12);
        assert!(d.matrix().abs_diff_eq(m, 1e-12));
    }

    #[test]
    fn projective_and_singular_matrices_are_refused() {
        let mut p = translation(DVec3::X);
        p.x_axis.w = 0.5;
        assert!(matches!(
            AffineDecomposition::of(&p),
            Err(DecomposeError::NotAffine { .. })
        ));
        let flat = scale(DVec3::new(1.0, 0.0, 1.0));
        assert!(matches!(
            AffineDecomposition::of(&flat),
            Err(DecomposeError::Singular { .. })
        ));
    }
}
