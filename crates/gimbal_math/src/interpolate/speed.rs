//! The angular speed of each interpolation, in closed form: derived from the
//! method's formula, not by differencing two nearby samples, so it is exact
//! to rounding (a 180° slerp turns at 180° per unit of t, not 179.9999999987).

use super::{Arc, Endpoint, Method, aligned, euler_angles};
use glam::{DQuat, DVec3};
use std::f64::consts::TAU;

/// The angular speed (radians per unit of t) of the rotation `method` gives
/// at `t`; for `mlerp`, of its nearest rotation (which is `mlerp-orth`'s).
/// `None` where that rotation jumps: half-way between opposite rotations,
/// where the matrix lerp is singular.
///
/// Each method's formula, with θ the angle between the keys and Ω = θ/2 the
/// angle between their quaternions (taken in one hemisphere):
/// - `slerp`: θ, constant; `slerp-long`: 2π − θ.
/// - `nlerp` and `qlerp` (the same rotations): 2 sin Ω / |(1 − t) p + t q|².
/// - `mlerp` and `mlerp-orth`: (1 − t) I + t R (R the turn from one key to
///   the other) scales the plane of R's axis and turns it by
///   φ = atan2(t sin θ, 1 − t + t cos θ); its nearest rotation turns by φ,
///   at φ′ = sin θ / ((1 − t)² + t² + 2t(1 − t) cos θ).
/// - `euler:SEQ`: each angle changes at a constant rate, and the angular
///   velocity is the sum of those rates about the axes as the earlier
///   factors have turned them: |a′ e₁ + b′ R₁ e₂ + c′ R₁ R₂ e₃| for the
///   product R₁ R₂ R₃.
///
/// ```
/// # use gimbal_math::interpolate::{angular_speed, Method};
/// # use gimbal_math::rotation::Rotation;
/// # use glam::DVec3;
/// let a = Rotation::IDENTITY.into();
/// let b = Rotation::from_axis_angle(DVec3::Z, std::f64::consts::PI).unwrap().into();
/// let speed = angular_speed(Method::Slerp, &a, &b, 0.3).unwrap();
/// assert_eq!(speed.to_degrees(), 180.0);
/// assert_eq!(angular_speed(Method::MatrixLerp, &a, &b, 0.5), None);
/// ```
#[must_use]
pub fn angular_speed(method: Method, from: &Endpoint, to: &Endpoint, t: f64) -> Option<f64> {
    let theta = from.rotation.angle_to(&to.rotation);
    match method {
        Method::Slerp => Some(theta),
        Method::SlerpLong => Some(TAU - theta),
        Method::QuatLerp | Method::Nlerp => {
            let p = from.rotation.quat();
            let q = aligned(p, to.rotation.quat(), Arc::Short);
            let omega = 2.0 * (p - q).length().atan2((p + q).length());
            // q is in p's hemisphere, so the mix is never zero.
            let mixed = (p * (1.0 - t) + q * t).length_squared();
            Some(2.0 * omega.sin() / mixed)
        }
        Method::MatrixLerp | Method::MatrixLerpOrthonormalised => {
            let (s, c) = theta.sin_cos();
            // |1 − t + t e^{iθ}|², the squared scale of the turning plane.
            let scale = (1.0 - t).powi(2) + t * t + 2.0 * t * (1.0 - t) * c;
            (scale > 1e-12).then(|| s / scale)
        }
        Method::EulerLerp(seq) => {
            let (a, b) = (euler_angles(from, seq), euler_angles(to, seq));
            let axes = seq.axes();
            let factors: [(DVec3, f64, f64); 3] = [0, 1, 2].map(|i| {
                let angle = a[i] + (b[i] - a[i]) * t;
                (axes[i].unit(), angle, b[i] - a[i])
            });
            // The product's factors from the left: R₁R₂R₃ (intrinsic) or
            // R₃R₂R₁ (extrinsic).
            let ordered = match seq.frame() {
                crate::euler::Frame::Intrinsic => factors,
                crate::euler::Frame::Extrinsic => [factors[2], factors[1], factors[0]],
            };
            let mut turned = DQuat::IDENTITY;
            let mut velocity = DVec3::ZERO;
            for (axis, angle, rate) in ordered {
                velocity += turned * axis * rate;
                turned *= DQuat::from_axis_angle(axis, angle);
            }
            Some(velocity.length())
        }
    }
}

/// How far `method` turns in all from t = 0 to 1, radians: the integral of
/// its angular speed. θ (the angle between the keys) for every path that
/// keeps to one great circle (matrix lerp's nearest rotation, nlerp, qlerp,
/// slerp), 2π − θ for `slerp-long`; Euler lerp wanders, and its integral has
/// no closed form: composite Simpson over 512 steps of the exact speed,
/// within 1e-9 of the integral wherever the speed stays away from 0.
///
/// ```
/// # use gimbal_math::interpolate::{turned_angle, Method};
/// # use gimbal_math::euler::EulerSequence;
/// # use gimbal_math::rotation::Rotation;
/// let xyz = EulerSequence::parse("XYZ").unwrap();
/// let a = Rotation::IDENTITY.into();
/// let b = Rotation::from_euler(xyz, [1.0, 0.5, 1.0]).unwrap().into();
/// let direct = turned_angle(Method::Slerp, &a, &b);
/// assert!(turned_angle(Method::EulerLerp(xyz), &a, &b) > direct);
/// ```
#[must_use]
pub fn turned_angle(method: Method, from: &Endpoint, to: &Endpoint) -> f64 {
    const STEPS: u32 = 512;
    let theta = from.rotation.angle_to(&to.rotation);
    match method {
        Method::SlerpLong => TAU - theta,
        Method::EulerLerp(_) => {
            let speed = |i: u32| {
                angular_speed(method, from, to, f64::from(i) / f64::from(STEPS)).unwrap_or(0.0)
            };
            let inner: f64 = (1..STEPS)
                .map(|i| if i % 2 == 1 { 4.0 } else { 2.0 } * speed(i))
                .sum();
            (speed(0) + inner + speed(STEPS)) / (3.0 * f64::from(STEPS))
        }
        _ => theta,
    }
}

#[cfg(test)]
mod tests {
    use super::super::{interpolate, nearest_rotation_of};
    use super::*;
    use crate::euler::EulerSequence;
    use crate::rotation::Rotation;
    use std::f64::consts::PI;

    /// The speed by a central difference, the independent check.
    fn by_difference(method: Method, from: &Endpoint, to: &Endpoint, t: f64) -> Option<f64> {
        const H: f64 = 1e-6;
        let at = |t: f64| nearest_rotation_of(interpolate(method, from, to, t).matrix);
        let (before, after) = (at(t - H)?, at(t + H)?);
        Some(before.angle_to(&after) / (2.0 * H))
    }

    fn endpoints() -> Vec<(Endpoint, Endpoint)> {
        let r = |axis: DVec3, deg: f64| {
            Rotation::from_axis_angle(axis, deg.to_radians()).expect("valid")
        };
        let xyz = EulerSequence::parse("XYZ").expect("valid");
        let zyx = EulerSequence::parse("zyx").expect("valid");
        let euler = |seq: EulerSequence, deg: [f64; 3]| {
            let rad = deg.map(f64::to_radians);
            Endpoint {
                rotation: Rotation::from_euler(seq, rad).expect("finite"),
                euler: Some((seq, rad)),
            }
        };
        vec![
            (Rotation::IDENTITY.into(), r(DVec3::Z, 90.0).into()),
            (
                r(DVec3::new(1.0, 2.0, 3.0), 40.0).into(),
                r(DVec3::new(-2.0, 0.5, 1.0), 150.0).into(),
            ),
            (r(DVec3::X, 10.0).into(), r(DVec3::Y, 179.0).into()),
            (
                euler(xyz, [10.0, 20.0, 30.0]),
                euler(xyz, [170.0, -60.0, 80.0]),
            ),
            (euler(zyx, [0.0, 0.0, 0.0]), euler(zyx, [90.0, 80.0, -45.0])),
        ]
    }

    #[test]
    fn closed_forms_match_the_difference_quotient() {
        let zxz = EulerSequence::parse("ZXZ").expect("valid");
        let xyz = EulerSequence::parse("XYZ").expect("valid");
        let yxz_extrinsic = EulerSequence::parse("yxz").expect("valid");
        let methods = [
            Method::EulerLerp(yxz_extrinsic),
            Method::MatrixLerp,
            Method::MatrixLerpOrthonormalised,
            Method::EulerLerp(xyz),
            Method::EulerLerp(zxz),
            Method::QuatLerp,
            Method::Nlerp,
            Method::Slerp,
            Method::SlerpLong,
        ];
        for (from, to) in endpoints() {
            for method in methods {
                for t in [0.05, 0.3, 0.5, 0.77, 0.95] {
                    let exact = angular_speed(method, &from, &to, t).expect("smooth here");
                    let numeric = by_difference(method, &from, &to, t).expect("smooth here");
                    assert!(
                        (exact - numeric).abs() < 1e-6 * exact.max(1.0),
                        "{method:?} at {t}: {exact} against {numeric}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_half_turn_is_exact_and_the_matrix_lerp_jumps() {
        let from: Endpoint = Rotation::IDENTITY.into();
        let to: Endpoint = Rotation::from_axis_angle(DVec3::Z, PI)
            .expect("valid")
            .into();
        for t in [0.0, 0.25, 0.5, 1.0] {
            let speed = angular_speed(Method::Slerp, &from, &to, t).expect("slerp");
            assert_eq!(speed.to_degrees(), 180.0);
        }
        assert_eq!(angular_speed(Method::MatrixLerp, &from, &to, 0.5), None);
        let still = angular_speed(Method::MatrixLerp, &from, &to, 0.25).expect("smooth");
        assert!(still < 1e-15, "it shrinks without turning: {still}");
        // nlerp: 2 at the ends, 4 in the middle, π on average.
        let nlerp = |t| angular_speed(Method::Nlerp, &from, &to, t).expect("nlerp");
        assert!((nlerp(0.0) - 2.0).abs() < 1e-15 && (nlerp(0.5) - 4.0).abs() < 1e-14);
    }

    #[test]
    fn turned_angles_integrate_the_speed() {
        let xyz = EulerSequence::parse("XYZ").expect("valid");
        let methods = [
            Method::MatrixLerp,
            Method::Nlerp,
            Method::Slerp,
            Method::SlerpLong,
            Method::EulerLerp(xyz),
        ];
        for (from, to) in endpoints() {
            for method in methods {
                // The trapezoid rule on 4 000 steps of the difference quotient.
                let n = 4_000;
                let speed = |i: u32| {
                    let t = (f64::from(i) / f64::from(n)).clamp(1e-6, 1.0 - 1e-6);
                    by_difference(method, &from, &to, t).expect("smooth")
                };
                let speeds: Vec<f64> = (0..=n).map(speed).collect();
                let sum: f64 = speeds.windows(2).map(|w| (w[0] + w[1]) / 2.0).sum();
                let numeric = sum / f64::from(n);
                let exact = turned_angle(method, &from, &to);
                assert!(
                    (exact - numeric).abs() < 1e-5,
                    "{method:?}: {exact} against {numeric}"
                );
            }
        }
    }

    #[test]
    fn simpson_on_512_steps_is_within_1e_9_for_euler_lerp() {
        let xyz = EulerSequence::parse("XYZ").expect("valid");
        let method = Method::EulerLerp(xyz);
        for (from, to) in endpoints() {
            // The same rule on 16 times the steps, as the reference.
            let n = 8192_u32;
            let speed = |i: u32| {
                angular_speed(method, &from, &to, f64::from(i) / f64::from(n)).expect("smooth")
            };
            let inner: f64 = (1..n)
                .map(|i| if i % 2 == 1 { 4.0 } else { 2.0 } * speed(i))
                .sum();
            let fine = (speed(0) + inner + speed(n)) / (3.0 * f64::from(n));
            let turned = turned_angle(method, &from, &to);
            assert!((turned - fine).abs() < 1e-9, "{turned} against {fine}");
        }
    }

    #[test]
    fn the_long_slerp_turns_the_rest_of_the_way() {
        let a = Rotation::from_axis_angle(DVec3::Z, 1.0).expect("valid");
        let identity: Endpoint = Rotation::IDENTITY.into();
        let long = turned_angle(Method::SlerpLong, &identity, &a.into());
        assert!((long - (TAU - 1.0)).abs() < 1e-15);
        let same: Endpoint = a.into();
        assert_eq!(
            angular_speed(Method::SlerpLong, &same, &same, 0.5),
            Some(TAU)
        );
        assert_eq!(angular_speed(Method::Slerp, &same, &same, 0.5), Some(0.0));
    }
}
