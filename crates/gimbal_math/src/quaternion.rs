//! Quaternions as the lecture uses them: the sandwich `q (0, v) q⁻¹` with its
//! intermediate products, the double cover (`q` and `−q`), and a rotation as
//! the product of two reflections. Products, conjugates, norms and inverses
//! are glam's `DQuat` operations (`a * b`, `conjugate`, `length`, `inverse`).

use crate::rotation::Rotation;
use glam::{DMat3, DQuat, DVec3};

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
        let norm_squared = q.length_squared();
        if !(norm_squared > 0.0 && norm_squared.is_finite()) {
            return None;
        }
        let pure = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
        let q_inverse = q.conjugate() / norm_squared;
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
        let n = axis_angle.axis;
        // Any unit vector perpendicular to the axis: the first mirror's normal.
        let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
        let first_normal = n.cross(helper).try_normalize().unwrap_or(DVec3::Z);
        let second_normal = DQuat::from_axis_angle(n, axis_angle.angle_rad / 2.0) * first_normal;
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
