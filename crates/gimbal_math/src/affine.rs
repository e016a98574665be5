//! Homogeneous 4×4 affine transforms, as the lecture writes them.
//!
//! Each constructor returns the `DMat4` of the lecture's slide; compose them
//! by multiplication in written order (`a * b` applies `b` first).

use glam::{DMat3, DMat4, DVec3};

/// The lecture's `translate(dx, dy, dz)`: adds `d` to every point, leaves
/// directions alone.
///
/// ```
/// # use gimbal_math::affine::translation;
/// # use glam::DVec3;
/// let m = translation(DVec3::new(1.0, 2.0, 3.0));
/// assert_eq!(m.transform_point3(DVec3::ZERO), DVec3::new(1.0, 2.0, 3.0));
/// assert_eq!(m.transform_vector3(DVec3::X), DVec3::X);
/// ```
#[inline]
#[must_use]
pub fn translation(d: DVec3) -> DMat4 {
    DMat4::from_translation(d)
}

/// The lecture's `scale(sx, sy, sz)`: `diag(sx, sy, sz, 1)`.
#[inline]
#[must_use]
pub fn scale(s: DVec3) -> DMat4 {
    DMat4::from_scale(s)
}

/// The lecture's `shear_z(dx, dy)`: `x' = x + dx·z`, `y' = y + dy·z`, `z' = z`.
///
/// ```
/// # use gimbal_math::affine::shear_z;
/// # use glam::DVec3;
/// let p = shear_z(0.5, -1.0).transform_point3(DVec3::new(1.0, 1.0, 2.0));
/// assert_eq!(p, DVec3::new(2.0, -1.0, 2.0));
/// ```
#[inline]
#[must_use]
pub fn shear_z(dx: f64, dy: f64) -> DMat4 {
    DMat4::from_mat3(DMat3::from_cols(
        DVec3::X,
        DVec3::Y,
        DVec3::new(dx, dy, 1.0),
    ))
}

/// The x-shear: `y' = y + dy·x`, `z' = z + dz·x`, `x' = x` (the planes
/// x = const slide along y and z in proportion to x).
#[inline]
#[must_use]
pub fn shear_x(dy: f64, dz: f64) -> DMat4 {
    DMat4::from_mat3(DMat3::from_cols(
        DVec3::new(1.0, dy, dz),
        DVec3::Y,
        DVec3::Z,
    ))
}

/// The y-shear: `x' = x + dx·y`, `z' = z + dz·y`, `y' = y`.
#[inline]
#[must_use]
pub fn shear_y(dx: f64, dz: f64) -> DMat4 {
    DMat4::from_mat3(DMat3::from_cols(
        DVec3::X,
        DVec3::new(dx, 1.0, dz),
        DVec3::Z,
    ))
}

/// The lecture's `Rot_x(φ)`: rows `(1, 0, 0)`, `(0, cos φ, −sin φ)`,
/// `(0, sin φ, cos φ)`; turns y towards z.
///
/// ```
/// # use gimbal_math::affine::rotation_x;
/// # use glam::DVec3;
/// let p = rotation_x(std::f64::consts::FRAC_PI_2).transform_point3(DVec3::Y);
/// assert!((p - DVec3::Z).length() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn rotation_x(angle_rad: f64) -> DMat4 {
    DMat4::from_rotation_x(angle_rad)
}

/// The lecture's `Rot_y(φ)`: rows `(cos φ, 0, sin φ)`, `(0, 1, 0)`,
/// `(−sin φ, 0, cos φ)`; turns z towards x.
#[inline]
#[must_use]
pub fn rotation_y(angle_rad: f64) -> DMat4 {
    DMat4::from_rotation_y(angle_rad)
}

/// The lecture's `Rot_z(φ)`: rows `(cos φ, −sin φ, 0)`, `(sin φ, cos φ, 0)`,
/// `(0, 0, 1)`; turns x towards y.
#[inline]
#[must_use]
pub fn rotation_z(angle_rad: f64) -> DMat4 {
    DMat4::from_rotation_z(angle_rad)
}

/// `Rot_z(γ) · Rot_y(β) · Rot_x(α)`: first about x by `α`, then about the
/// fixed y by `β`, then about the fixed z by `γ` (angles in radians).
///
/// This is the order of the app's three sliders.
///
/// ```
/// # use gimbal_math::affine::{rotation_x, rotation_y, rotation_z, rotation_zyx};
/// let (a, b, c) = (0.3, -1.1, 2.0);
/// let m = rotation_zyx(a, b, c);
/// assert!(m.abs_diff_eq(rotation_z(c) * rotation_y(b) * rotation_x(a), 1e-15));
/// ```
#[inline]
#[must_use]
pub fn rotation_zyx(alpha_x_rad: f64, beta_y_rad: f64, gamma_z_rad: f64) -> DMat4 {
    rotation_z(gamma_z_rad) * rotation_y(beta_y_rad) * rotation_x(alpha_x_rad)
}

/// The answer for a matrix that has no inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singular {
    /// Its determinant (0, or too small against the size of its entries).
    pub det: f64,
}

impl std::fmt::Display for Singular {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the matrix is singular (det = {:e}): it flattens space and cannot be undone",
            self.det
        )
    }
}

impl std::error::Error for Singular {}

/// `m⁻¹`, or [`Singular`] when the determinant is zero or tiny against the
/// size of the entries: `|det| ≤ 1e-12 · ℓ³` for an affine `m` (ℓ the
/// longest column of its linear part; translation does not matter), `ℓ⁴` of
/// the whole matrix otherwise. Never a matrix of NaN or of astronomically
/// large numbers.
///
/// ```
/// # use gimbal_math::affine::{try_inverse, scale, translation};
/// # use glam::DVec3;
/// let m = translation(DVec3::X) * scale(DVec3::splat(2.0));
/// let inv = try_inverse(&m).unwrap();
/// assert!((inv * m).abs_diff_eq(glam::DMat4::IDENTITY, 1e-15));
/// assert!(try_inverse(&scale(DVec3::new(1.0, 0.0, 1.0))).is_err());
/// ```
///
/// # Errors
/// A singular matrix.
pub fn try_inverse(m: &DMat4) -> Result<DMat4, Singular> {
    let det = m.determinant();
    let affine = m.row(3) == glam::DVec4::W;
    let columns: &[glam::DVec4] = if affine {
        &[m.x_axis, m.y_axis, m.z_axis]
    } else {
        &[m.x_axis, m.y_axis, m.z_axis, m.w_axis]
    };
    let longest = columns.iter().map(|c| c.length()).fold(0.0, f64::max);
    let size = longest.powi(columns.len() as i32);
    if !det.is_finite() || det.abs() <= 1e-12 * size {
        return Err(Singular { det });
    }
    let inverse = m.inverse();
    if inverse.is_finite() {
        Ok(inverse)
    } else {
        Err(Singular { det })
    }
}

/// `m` applied to the point `p` (w = 1): translated.
#[inline]
#[must_use]
pub fn apply_to_point(m: &DMat4, p: DVec3) -> DVec3 {
    m.transform_point3(p)
}

/// `m` applied to the direction `v` (w = 0): not translated.
#[inline]
#[must_use]
pub fn apply_to_direction(m: &DMat4, v: DVec3) -> DVec3 {
    m.transform_vector3(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// The lecture's matrices, entry by entry (row, column).
    #[test]
    fn rotations_match_the_lecture_entries() {
        let phi = 0.7_f64;
        let (s, c) = phi.sin_cos();
        let rx = rotation_x(phi);
        assert_eq!(rx.row(1).truncate(), DVec3::new(0.0, c, -s));
        assert_eq!(rx.row(2).truncate(), DVec3::new(0.0, s, c));
        let ry = rotation_y(phi);
        assert_eq!(ry.row(0).truncate(), DVec3::new(c, 0.0, s));
        assert_eq!(ry.row(2).truncate(), DVec3::new(-s, 0.0, c));
        let rz = rotation_z(phi);
        assert_eq!(rz.row(0).truncate(), DVec3::new(c, -s, 0.0));
        assert_eq!(rz.row(1).truncate(), DVec3::new(s, c, 0.0));
    }

    #[test]
    fn columns_are_the_rotated_basis_vectors() {
        let m = rotation_zyx(0.4, 0.5, 0.6);
        for (i, e) in [DVec3::X, DVec3::Y, DVec3::Z].into_iter().enumerate() {
            assert_eq!(m.col(i).truncate(), m.transform_vector3(e));
        }
    }

    #[test]
    fn written_order_is_reverse_application_order() {
        // Rz · Rx applies Rx first: Rx takes y to z, and Rz keeps z.
        let m = rotation_z(FRAC_PI_2) * rotation_x(FRAC_PI_2);
        let p = m.transform_point3(DVec3::Y);
        assert!((p - DVec3::Z).length() < 1e-15);
        // The other order: Rz takes y to -x, Rx keeps x.
        let m = rotation_x(FRAC_PI_2) * rotation_z(FRAC_PI_2);
        let p = m.transform_point3(DVec3::Y);
        assert!((p + DVec3::X).length() < 1e-15);
    }

    #[test]
    fn the_six_shears_fill_the_six_off_diagonal_entries() {
        let (a, b) = (0.25, -0.5);
        let cases = [
            (shear_x(a, b), [(1, 0, a), (2, 0, b)]),
            (shear_y(a, b), [(0, 1, a), (2, 1, b)]),
            (shear_z(a, b), [(0, 2, a), (1, 2, b)]),
        ];
        for (m, entries) in cases {
            for (row, col, value) in entries {
                assert_eq!(m.row(row)[col], value);
            }
            assert_eq!(m.determinant(), 1.0, "shears keep volume");
        }
    }

    #[test]
    fn singular_matrices_have_no_inverse() {
        assert!(try_inverse(&scale(DVec3::new(1.0, 1.0, 0.0))).is_err());
        assert!(
            try_inverse(&scale(DVec3::splat(1e-3))).is_ok(),
            "small but not singular"
        );
        let tiny = scale(DVec3::new(1.0, 1.0, 1e-14));
        assert!(try_inverse(&tiny).is_err());
    }

    #[test]
    fn points_translate_but_directions_do_not() {
        let m = translation(DVec3::new(1.0, 2.0, 3.0)) * scale(DVec3::splat(2.0));
        assert_eq!(m.transform_point3(DVec3::X), DVec3::new(3.0, 2.0, 3.0));
        assert_eq!(m.transform_vector3(DVec3::X), DVec3::new(2.0, 0.0, 0.0));
    }
}
