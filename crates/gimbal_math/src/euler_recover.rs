//! Euler angles of a rotation: the inverse of [`EulerSequence::quat`].
//!
//! The method is Bernardes & Viollet's ("Quaternion to Euler angles
//! conversion: a direct, general and computationally efficient method",
//! PLoS ONE 2022), which scipy uses: it reads all three angles from the
//! quaternion with `atan2` and `hypot` only, so there is no `asin`/`acos` to
//! lose precision or return NaN, and every one of the 24 conventions runs the
//! same code.

use crate::euler::{EulerSequence, Frame};
use glam::DQuat;
use std::f64::consts::{FRAC_PI_2, PI};

/// The angles of a rotation in one convention.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// In the order of the sequence's letters. First and third in
    /// `[-π, π]`; the middle in `[-π/2, π/2]` (Tait–Bryan) or `[0, π]` (proper).
    pub angles_rad: [f64; 3],
    /// The middle angle is at its limit (±90° Tait–Bryan; 0° or 180° proper):
    /// the first and third axes line up and only their sum (or difference) is
    /// determined. Then the third angle is 0 and the first carries the whole
    /// turn about the aligned axes, as scipy does.
    pub gimbal_lock: bool,
}

/// How close (radians) the middle angle may come to its limit before the
/// first and third are treated as one: scipy's threshold.
pub const GIMBAL_LOCK_THRESHOLD_RAD: f64 = 1e-7;

impl EulerSequence {
    /// The angles of the rotation `q` (unit, either sign) in this convention.
    ///
    /// ```
    /// # use gimbal_math::euler::EulerSequence;
    /// let seq = EulerSequence::parse("ZXZ").unwrap();
    /// let angles = [0.5, 1.0, -2.0];
    /// let back = seq.angles(seq.quat(angles));
    /// assert!(!back.gimbal_lock);
    /// for (a, b) in angles.iter().zip(back.angles_rad) {
    ///     assert!((a - b).abs() < 1e-14);
    /// }
    /// ```
    #[inline]
    #[must_use]
    pub fn angles(&self, q: DQuat) -> EulerAngles {
        let extrinsic = self.frame() == Frame::Extrinsic;
        // The method is written for extrinsic sequences; an intrinsic one is
        // the extrinsic sequence read backwards.
        let mut axes = self.axes();
        if !extrinsic {
            axes.reverse();
        }
        let (i, j) = (axes[0].index(), axes[1].index());
        let proper = axes[0] == axes[2];
        let k = if proper { 3 - i - j } else { axes[2].index() };
        // +1 for an even permutation (i, j, k), −1 for an odd one.
        let sign =
            ((i as i32 - j as i32) * (j as i32 - k as i32) * (k as i32 - i as i32) / 2) as f64;
        let v = [q.x, q.y, q.z];
        let (a, b, c, d) = if proper {
            (q.w, v[i], v[j], v[k] * sign)
        } else {
            (
                q.w - v[j],
                v[i] + v[k] * sign,
                v[j] + q.w,
                v[k] * sign - v[i],
            )
        };

        let mut angles = [0.0; 3];
        angles[1] = 2.0 * c.hypot(d).atan2(a.hypot(b));
        let at_zero = angles[1].abs() <= GIMBAL_LOCK_THRESHOLD_RAD;
        let at_pi = (angles[1] - PI).abs() <= GIMBAL_LOCK_THRESHOLD_RAD;
        let half_sum = b.atan2(a);
        let half_diff = d.atan2(c);
        if at_zero || at_pi {
            // Locked: the angle that ends up third is 0, the first carries the turn.
            let (zero, carrier) = if extrinsic { (2, 0) } else { (0, 2) };
            angles[zero] = 0.0;
            angles[carrier] = if at_zero {
                2.0 * half_sum
            } else {
                2.0 * half_diff * if extrinsic { -1.0 } else { 1.0 }
            };
        } else {
            angles[0] = half_sum - half_diff;
            angles[2] = half_sum + half_diff;
        }
        if !proper {
            angles[2] *= sign;
            angles[1] -= FRAC_PI_2;
        }
        if !extrinsic {
            // Back from the reversed sequence to the intrinsic one's order.
            angles.swap(0, 2);
        }
        for angle in &mut angles {
            if *angle < -PI {
                *angle += 2.0 * PI;
            } else if *angle > PI {
                *angle -= 2.0 * PI;
            }
        }
        EulerAngles {
            angles_rad: angles,
            gimbal_lock: at_zero || at_pi,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DMat3;

    fn same_rotation(a: DQuat, b: DQuat) -> bool {
        a.dot(b).abs() > 1.0 - 1e-12
    }

    #[test]
    fn every_convention_round_trips() {
        for seq in EulerSequence::ALL {
            let middle = if seq.is_proper() { 1.1 } else { 0.4 };
            let angles = [2.9, middle, -0.6];
            let back = seq.angles(seq.quat(angles));
            assert!(!back.gimbal_lock, "{seq}");
            for (a, b) in angles.iter().zip(back.angles_rad) {
                assert!(
                    (a - b).abs() < 1e-13,
                    "{seq}: {angles:?} came back as {:?}",
                    back.angles_rad
                );
            }
        }
    }

    #[test]
    fn gimbal_lock_is_reported_and_still_reproduces_the_rotation() {
        for seq in EulerSequence::ALL {
            let limits: &[f64] = if seq.is_proper() {
                &[0.0, PI]
            } else {
                &[FRAC_PI_2, -FRAC_PI_2]
            };
            for &middle in limits {
                let q = seq.quat([0.7, middle, 0.2]);
                let back = seq.angles(q);
                assert!(back.gimbal_lock, "{seq} at {middle}");
                assert!(back.angles_rad.iter().all(|a| a.is_finite()));
                assert!(
                    same_rotation(seq.quat(back.angles_rad), q),
                    "{seq} at {middle}: {:?}",
                    back.angles_rad
                );
            }
        }
    }

    #[test]
    fn ranges_are_scipys() {
        for seq in EulerSequence::ALL {
            for k in 0..50 {
                let t = f64::from(k);
                let q = DQuat::from_mat3(&DMat3::from_euler(
                    glam::EulerRot::ZXY,
                    t * 0.37,
                    t * 1.91,
                    t * -0.73,
                ));
                let [a, b, c] = seq.angles(q).angles_rad;
                assert!((-PI..=PI).contains(&a) && (-PI..=PI).contains(&c), "{seq}");
                let middle = if seq.is_proper() {
                    0.0..=PI
                } else {
                    -FRAC_PI_2..=FRAC_PI_2
                };
                assert!(middle.contains(&b), "{seq}: middle {b}");
            }
        }
    }
}
