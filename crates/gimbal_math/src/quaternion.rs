//! Quaternions as the lecture uses them: the sandwich `q (0, v) q⁻¹` with its
//! intermediate products, the double cover (`q` and `−q`), and a rotation as
//! the product of two reflections. Products, conjugates and norms are glam's
//! `DQuat` operations (`a * b`, `conjugate`, `length`); the inverse is
//! [`inverse`], since glam's `DQuat::inverse` is the conjugate, which is the
//! inverse only of a unit quaternion.

use crate::rotation::Rotation;
use glam::{DMat3, DQuat, DVec3};

/// `q⁻¹ = q̄ / |q|²` for any non-zero `q` (the lecture's formula), or
/// `None` for zero or non-finite input.
///
/// ```
/// # use gimbal_math::quaternion::inverse;
/// # use glam::DQuat;
/// let q = DQuat::from_xyzw(0.0, 0.0, 2.0, 0.0);
/// assert_eq!(inverse(q), Some(DQuat::from_xyzw(0.0, 0.0, -0.5, 0.0)));
/// assert_eq!(inverse(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), None);
/// ```
#[must_use]
pub fn inverse(q: DQuat) -> Option<DQuat> {
    let norm_squared = q.length_squared();
    (norm_squared > 0.0 && norm_squared.is_finite()).then(|| q.conjugate() / norm_squared)
}

/// `q · (0, v) · q⁻¹` one product at a time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sandwich {
    /// The rotating quaternion (any non-zero length).
    pub q: DQuat,
    /// `(0, v)`: the vector as a pure quaternion.
    pub pure: DQuat,
    /// `q⁻¹ = q̄ / |q|²`.
    pub q_inverse: DQuat,
    /// `q · (0, v)`: not pure in general.
    pub left_product: DQuat,
    /// `q · (0, v) · q⁻¹`: pure again, `(0, R v)`.
    pub result: DQuat,
}

impl Sandwich {
    /// The sandwich of `v` by `q`, or `None` for the zero quaternion.
    ///
    /// ```
    /// # use gimbal_math::quaternion::Sandwich;
    /// # use glam::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
    /// let s = Sandwich::new(q, DVec3::X).unwrap();
    /// assert!((s.rotated() - DVec3::Y).length() < 1e-15);
    /// assert!(s.result.w.abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn new(q: DQuat, v: DVec3) -> Option<Self> {
        let q_inverse = inverse(q)?;
        let pure = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
        let left_product = q * pure;
        Some(Self {
            q,
            pure,
            q_inverse,
            left_product,
            result: left_product * q_inverse,
        })
    }

    /// The vector part of the result: `v` rotated.
    #[must_use]
    pub fn rotated(&self) -> DVec3 {
        self.result.xyz()
    }
}

/// Both quaternions of a rotation: `[q, −q]`, canonical sign first.
#[must_use]
pub fn double_cover(rotation: &Rotation) -> [DQuat; 2] {
    [rotation.quat(), -rotation.quat()]
}

/// The reflection across the plane through the origin with unit normal `n`:
/// `I − 2 n nᵀ`.
#[must_use]
pub fn reflection_matrix(n: DVec3) -> DMat3 {
    DMat3::IDENTITY - DMat3::from_cols(n * n.x, n * n.y, n * n.z) * 2.0
}

/// A rotation as two reflections: first across the plane with normal
/// `first_normal`, then across the one with `second_normal`. Both planes
/// contain the rotation axis and meet at half the rotation angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoReflections {
    /// Unit normal of the first mirror.
    pub first_normal: DVec3,
    /// Unit normal of the second mirror.
    pub second_normal: DVec3,
}

impl TwoReflections {
    /// The mirrors of `rotation` (for the identity, the same plane twice).
    ///
    /// ```
    /// # use gimbal_math::quaternion::TwoReflections;
    /// # use gimbal_math::rotation::Rotation;
    /// # use glam::DVec3;
    /// let r = Rotation::from_axis_angle(DVec3::new(1.0, 1.0, 0.0), 2.0).unwrap();
    /// let mirrors = TwoReflections::of(&r);
    /// assert!(mirrors.matrix().abs_diff_eq(r.matrix(), 1e-15));
    /// ```
    #[must_use]
    pub fn of(rotation: &Rotation) -> Self {
        let axis_angle = rotation.axis_angle();
        Self::about(axis_angle.axis, axis_angle.angle_rad)
    }

    /// The mirrors of the turn by `angle_rad` about `axis` (any length; the
    /// z axis if zero): the second plane is the first turned by half the
    /// angle, so any angle works, past 360° included.
    ///
    /// ```
    /// # use gimbal_math::quaternion::TwoReflections;
    /// # use glam::{DMat3, DVec3};
    /// let mirrors = TwoReflections::about(DVec3::Z, 300_f64.to_radians());
    /// let expected = DMat3::from_rotation_z(300_f64.to_radians());
    /// assert!(mirrors.matrix().abs_diff_eq(expected, 1e-15));
    /// ```
    #[must_use]
    pub fn about(axis: DVec3, angle_rad: f64) -> Self {
        let n = axis.try_normalize().unwrap_or(DVec3::Z);
        // Any unit vector perpendicular to the axis: the first mirror's normal.
        let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
        let first_normal = n.cross(helper).try_normalize().unwrap_or(DVec3::Z);
        let second_normal = DQuat::from_axis_angle(n, angle_rad / 2.0) * first_normal;
        Self {
            first_normal,
            second_normal,
        }
    }

    /// `S₂ · S₁`: equals the rotation.
    #[must_use]
    pub fn matrix(&self) -> DMat3 {
        reflection_matrix(self.second_normal) * reflection_matrix(self.first_normal)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sandwich_with_any_length_rotates_like_the_matrix() {
        let q = DQuat::from_xyzw(0.3, -0.2, 0.9, 0.4) * 3.0;
        let v = DVec3::new(1.0, 2.0, -0.5);
        let s = Sandwich::new(q, v).expect("non-zero");
        let expected = DMat3::from_quat(q / q.length()) * v;
        assert!((s.rotated() - expected).length() < 1e-14);
        assert!(s.result.w.abs() < 1e-14);
        assert!(Sandwich::new(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), v).is_none());
    }

    /// glam's product is the lecture's: (a, b)(c, d) = (ac − b·d, ad + cb + b × d).
    #[test]
    #[expect(
        clippy::disallowed_methods,
        reason = "shows why glam's inverse is banned"
    )]
    fn product_conjugate_norm_inverse_are_the_lecture_formulas() {
        let (p, q) = (
            DQuat::from_xyzw(0.1, -0.7, 0.3, 0.5),
            DQuat::from_xyzw(-0.4, 0.2, 0.9, -0.2),
        );
        let (a, b, c, d) = (p.w, p.xyz(), q.w, q.xyz());
        let vector = b * c + d * a + b.cross(d);
        let expected = DQuat::from_xyzw(vector.x, vector.y, vector.z, a * c - b.dot(d));
        assert!((p * q - expected).length() < 1e-15);
        assert_eq!(p.conjugate(), DQuat::from_xyzw(-p.x, -p.y, -p.z, p.w));
        assert!((p.length() - (p * p.conjugate()).w.sqrt()).abs() < 1e-15);
        let expected_inverse = p.conjugate() / p.length_squared();
        assert!((inverse(p).expect("non-zero") - expected_inverse).length() < 1e-15);
        assert!((p * inverse(p).expect("non-zero") - DQuat::IDENTITY).length() < 1e-15);
        // glam's `inverse` is only the conjugate: right for unit quaternions alone.
        assert!((p.inverse() - expected_inverse).length() > 0.1);
    }

    /// The lecture's q = (cos ω/2, n sin ω/2) rotates by ω about n.
    #[test]
    fn half_angle_quaternion_rotates_by_the_whole_angle() {
        let (n, omega) = (DVec3::new(0.0, 0.6, 0.8), 1.2_f64);
        let v = n * (omega / 2.0).sin();
        let q = DQuat::from_xyzw(v.x, v.y, v.z, (omega / 2.0).cos());
        let s = Sandwich::new(q, DVec3::X).expect("non-zero");
        assert!((s.rotated() - DMat3::from_axis_angle(n, omega) * DVec3::X).length() < 1e-15);
    }

    #[test]
    fn both_covers_rotate_alike() {
        let r = Rotation::from_axis_angle(DVec3::Y, 0.8).expect("valid");
        let [q, minus_q] = double_cover(&r);
        assert!((q * DVec3::X - minus_q * DVec3::X).length() < 1e-15);
    }

    #[test]
    fn two_reflections_make_every_rotation() {
        for angle in [0.0, 0.5, 3.0, std::f64::consts::PI] {
            for axis in [DVec3::X, DVec3::new(0.2, -0.3, 0.9)] {
                let r = Rotation::from_axis_angle(axis, angle).expect("valid");
                let mirrors = TwoReflections::of(&r);
                assert!(
                    mirrors.matrix().abs_diff_eq(r.matrix(), 1e-14),
                    "{axis} {angle}"
                );
                assert!(mirrors.first_normal.dot(r.axis_angle().axis).abs() < 1e-15);
            }
        }
    }
}
