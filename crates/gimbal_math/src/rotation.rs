//! A 3D rotation and its exact conversions to and from every representation:
//! unit quaternion, orthonormal matrix, Euler angles (24 conventions),
//! axis–angle and rotation vector.

use crate::euler::EulerSequence;
use crate::euler_recover::EulerAngles;
use crate::matrix_check::{MatrixError, OrthonormalityReport, nearest_rotation};
use glam::{DMat3, DQuat, DVec3};

/// A rotation, kept as a unit quaternion with the canonical sign
/// ([`canonical`]): `w > 0`, or for `w = 0` the first non-zero of `x, y, z`
/// positive, so each rotation has one stored form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation {
    quat: DQuat,
}

/// Why a quaternion is no rotation.
#[derive(Clone, Debug, PartialEq)]
pub enum QuatError {
    /// A component is NaN or infinite.
    NotFinite,
    /// All four components are (nearly) zero: there is no direction to normalise to.
    Zero,
}

impl std::fmt::Display for QuatError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotFinite => {
                f.write_str("the quaternion has a component that is not a finite number")
            }
            Self::Zero => {
                f.write_str("the zero quaternion is no rotation (its length must not be 0)")
            }
        }
    }
}

impl std::error::Error for QuatError {}

/// An axis and an angle: the rotation by `angle_rad` about `axis`, turning
/// counter-clockwise when the axis points at the viewer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle {
    /// Unit axis. For the identity (angle 0) it is +x by convention.
    pub axis: DVec3,
    /// In `[0, π]`.
    pub angle_rad: f64,
}

/// `q` or `−q` (the same rotation), whichever has `w > 0`; for `w = 0`, the
/// one whose first non-zero component of `x, y, z` is positive.
///
/// ```
/// # use gimbal_math::rotation::canonical;
/// # use glam::DQuat;
/// let q = DQuat::from_xyzw(0.0, -1.0, 0.0, 0.0);
/// assert_eq!(canonical(q), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
/// ```
#[inline]
#[must_use]
pub fn canonical(q: DQuat) -> DQuat {
    let first_nonzero = [q.w, q.x, q.y, q.z]
        .into_iter()
        .find(|c| *c != 0.0)
        .unwrap_or(1.0);
    if first_nonzero < 0.0 { -q } else { q }
}

impl Rotation {
    /// The identity.
    pub const IDENTITY: Self = Self {
        quat: DQuat::IDENTITY,
    };

    /// The rotation of a finite, non-zero `q`, normalised: for results of
    /// gimbal_math's own arithmetic, which need none of [`Self::from_quat`]'s checks.
    #[inline]
    pub(crate) fn from_nonzero_quat(q: DQuat) -> Self {
        Self {
            quat: canonical(unit(q)),
        }
    }

    /// The rotation of quaternion `q`, normalised if it is not unit.
    ///
    /// # Errors
    /// A non-finite or zero quaternion.
    #[inline]
    pub fn from_quat(q: DQuat) -> Result<Self, QuatError> {
        if !q.is_finite() {
            return Err(QuatError::NotFinite);
        }
        let length = q.length();
        if length < 1e-150 || !length.is_finite() {
            // Rescale first so that very small or very large inputs still normalise.
            let largest = [q.w, q.x, q.y, q.z]
                .into_iter()
                .map(f64::abs)
                .fold(0.0, f64::max);
            if largest == 0.0 {
                return Err(QuatError::Zero);
            }
            return Self::from_quat(q / largest);
        }
        Ok(Self {
            quat: canonical(q / length),
        })
    }

    /// The rotation of a matrix; one slightly off orthonormal is projected to
    /// the nearest rotation (polar decomposition) and the report says by how
    /// much it was off.
    ///
    /// # Errors
    /// Non-finite entries, a singular matrix, a reflection (det < 0), or one
    /// too far from orthonormal to be a rotation with rounding errors.
    pub fn from_matrix(m: DMat3) -> Result<(Self, OrthonormalityReport), MatrixError> {
        let report = OrthonormalityReport::of(&m);
        report.check()?;
        let rotation = if report.is_orthonormal() {
            m
        } else {
            nearest_rotation(m)?
        };
        Ok((
            Self {
                quat: canonical(quat_from_rotation_matrix(&rotation)),
            },
            report,
        ))
    }

    /// The rotation by `angle_rad` about `axis` (normalised here).
    ///
    /// # Errors
    /// A zero or non-finite axis, or a non-finite angle.
    pub fn from_axis_angle(axis: DVec3, angle_rad: f64) -> Result<Self, QuatError> {
        let axis = axis.try_normalize().ok_or(if axis.is_finite() {
            QuatError::Zero
        } else {
            QuatError::NotFinite
        })?;
        if !angle_rad.is_finite() {
            return Err(QuatError::NotFinite);
        }
        Ok(Self {
            quat: canonical(DQuat::from_axis_angle(axis, angle_rad)),
        })
    }

    /// The rotation by `|v|` radians about `v`'s direction; the zero vector is the identity.
    ///
    /// # Errors
    /// A non-finite component.
    pub fn from_rotvec(v: DVec3) -> Result<Self, QuatError> {
        if !v.is_finite() {
            return Err(QuatError::NotFinite);
        }
        let angle = v.length();
        // sin(θ/2)/θ, by its Taylor series where dividing would lose digits.
        let scale = if angle < 1e-3 {
            0.5 - angle * angle / 48.0 + angle.powi(4) / 3840.0
        } else {
            (angle / 2.0).sin() / angle
        };
        let xyz = v * scale;
        Ok(Self {
            quat: canonical(DQuat::from_xyzw(xyz.x, xyz.y, xyz.z, (angle / 2.0).cos())),
        })
    }

    /// The rotation of Euler `angles_rad` in `sequence`.
    ///
    /// # Errors
    /// A non-finite angle.
    pub fn from_euler(sequence: EulerSequence, angles_rad: [f64; 3]) -> Result<Self, QuatError> {
        if !angles_rad.iter().all(|a| a.is_finite()) {
            return Err(QuatError::NotFinite);
        }
        Ok(Self {
            quat: canonical(sequence.quat(angles_rad)),
        })
    }

    /// The unit quaternion, canonical sign.
    #[inline]
    #[must_use]
    pub fn quat(&self) -> DQuat {
        self.quat
    }

    /// The orthonormal matrix; its columns are the images of x, y and z.
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> DMat3 {
        DMat3::from_quat(self.quat)
    }

    /// Axis and angle, the angle in `[0, π]`, from `2·atan2(|v|, w)`: exact
    /// at 0° and at 180°, where `acos` of the trace loses every digit.
    #[inline]
    #[must_use]
    pub fn axis_angle(&self) -> AxisAngle {
        let v = self.quat.xyz();
        let angle_rad = 2.0 * v.length().atan2(self.quat.w);
        AxisAngle {
            axis: v.try_normalize().unwrap_or(DVec3::X),
            angle_rad,
        }
    }

    /// The rotation vector: the axis scaled by the angle in radians.
    #[inline]
    #[must_use]
    pub fn rotvec(&self) -> DVec3 {
        let v = self.quat.xyz();
        let angle = 2.0 * v.length().atan2(self.quat.w);
        // θ / sin(θ/2), by its Taylor series near 0.
        let scale = if angle < 1e-3 {
            2.0 + angle * angle / 12.0 + 7.0 * angle.powi(4) / 2880.0
        } else {
            angle / (angle / 2.0).sin()
        };
        v * scale
    }

    /// The Euler angles in `sequence`.
    #[inline]
    #[must_use]
    pub fn euler(&self, sequence: EulerSequence) -> EulerAngles {
        sequence.angles(self.quat)
    }

    /// `self` after `first`: `(self * first).matrix() == self.matrix() * first.matrix()`.
    #[inline]
    #[must_use]
    pub fn after(&self, first: &Self) -> Self {
        Self {
            quat: canonical(unit(self.quat * first.quat)),
        }
    }

    /// The inverse rotation (the transpose of the matrix).
    #[inline]
    #[must_use]
    pub fn inverse(&self) -> Self {
        Self {
            quat: canonical(self.quat.conjugate()),
        }
    }

    /// The angle in `[0, π]` of the rotation taking `self` to `other`.
    #[must_use]
    pub fn angle_to(&self, other: &Self) -> f64 {
        other.after(&self.inverse()).axis_angle().angle_rad
    }
}

/// The unit quaternion of a rotation matrix `m` (orthonormal, det +1: not
/// checked; [`Rotation::from_matrix`] checks), by Markley's method as scipy:
/// built from whichever of the trace and the diagonal is largest, so no
/// square root of a near-zero difference decides the result.
#[inline]
#[must_use]
pub fn quat_from_rotation_matrix(m: &DMat3) -> DQuat {
    // rRC is row R, column C (glam stores columns).
    let (r00, r10, r20) = (m.x_axis.x, m.x_axis.y, m.x_axis.z);
    let (r01, r11, r21) = (m.y_axis.x, m.y_axis.y, m.y_axis.z);
    let (r02, r12, r22) = (m.z_axis.x, m.z_axis.y, m.z_axis.z);
    let trace = r00 + r11 + r22;
    // The largest of (r00, r11, r22, trace), the first on ties as scipy's argmax.
    let (x, y, z, w) = if trace > r00.max(r11).max(r22) {
        (r21 - r12, r02 - r20, r10 - r01, 1.0 + trace)
    } else if r00 >= r11 && r00 >= r22 {
        (1.0 - trace + 2.0 * r00, r10 + r01, r20 + r02, r21 - r12)
    } else if r11 >= r22 {
        (r01 + r10, 1.0 - trace + 2.0 * r11, r21 + r12, r02 - r20)
    } else {
        (r02 + r20, r12 + r21, 1.0 - trace + 2.0 * r22, r10 - r01)
    };
    // The component chosen is at least 1 in size, so the length is too.
    unit(DQuat::from_xyzw(x, y, z, w))
}

/// `q / |q|` for a `q` known not to be zero.
#[inline]
fn unit(q: DQuat) -> DQuat {
    // One division, not four.
    q * q.length().recip()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn matrix_round_trips_near_half_turns() {
        for angle in [PI, PI - 1e-9, 1e-12, 0.0, 2.0] {
            let r = Rotation::from_axis_angle(DVec3::new(1.0, -2.0, 0.5), angle).expect("valid");
            let (back, _) = Rotation::from_matrix(r.matrix()).expect("a rotation");
            assert!(
                back.quat().dot(r.quat()).abs() > 1.0 - 1e-15,
                "angle {angle}"
            );
        }
    }

    #[test]
    fn axis_angle_is_exact_at_zero_and_half_turn() {
        let half = Rotation::from_axis_angle(DVec3::Y, PI)
            .expect("valid")
            .axis_angle();
        assert_eq!(half.angle_rad, PI);
        assert!((half.axis - DVec3::Y).length() < 1e-15);
        let tiny = Rotation::from_axis_angle(DVec3::Z, 1e-9)
            .expect("valid")
            .axis_angle();
        assert!((tiny.angle_rad - 1e-9).abs() < 1e-24);
        assert_eq!(
            Rotation::IDENTITY.axis_angle(),
            AxisAngle {
                axis: DVec3::X,
                angle_rad: 0.0
            }
        );
    }

    #[test]
    fn rotvec_round_trips_small_and_large() {
        for v in [
            DVec3::new(1e-9, 0.0, 0.0),
            DVec3::new(0.3, -0.2, 0.1),
            DVec3::new(0.0, 0.0, 3.1),
        ] {
            let back = Rotation::from_rotvec(v).expect("finite").rotvec();
            assert!(
                (back - v).length() < 1e-15 * (1.0 + v.length()),
                "{v} → {back}"
            );
        }
    }

    #[test]
    fn bad_quaternions_are_refused_and_any_length_normalises() {
        assert_eq!(
            Rotation::from_quat(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
            Err(QuatError::Zero)
        );
        assert_eq!(
            Rotation::from_quat(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)),
            Err(QuatError::NotFinite)
        );
        let tiny =
            Rotation::from_quat(DQuat::from_xyzw(0.0, 0.0, 1e-300, 1e-300)).expect("normalises");
        assert!((tiny.quat().length() - 1.0).abs() < 1e-15);
        let huge =
            Rotation::from_quat(DQuat::from_xyzw(1e300, 0.0, 0.0, 1e300)).expect("normalises");
        assert!((huge.quat().length() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn composition_matches_matrix_product() {
        let a = Rotation::from_axis_angle(DVec3::X, 0.4).expect("valid");
        let b = Rotation::from_axis_angle(DVec3::new(0.0, 1.0, 1.0), -1.3).expect("valid");
        assert!(
            a.after(&b)
                .matrix()
                .abs_diff_eq(a.matrix() * b.matrix(), 1e-15)
        );
    }
}
