//! Interpolating rotations, each method with the numbers that show why it
//! fails or works: element-wise matrix lerp leaves the rotations (its
//! determinant sags, its columns stop being orthonormal), Euler lerp takes
//! a detour, quaternion lerp leaves the unit sphere (its norm sags), nlerp
//! stays on it but runs at uneven speed, slerp turns at constant speed on
//! the shortest (or, if asked, the longest) arc.

use crate::euler::{EulerSequence, EulerSequenceError};
use crate::matrix_check::{OrthonormalityReport, nearest_rotation};
use crate::rotation::{Rotation, quat_from_rotation_matrix};
use glam::{DMat3, DQuat};

mod speed;
pub use speed::{angular_speed, turned_angle};

/// Which of the two arcs between two rotations slerp follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arc {
    /// The shorter one: at most 180°.
    Short,
    /// The other way round the great circle: at least 180°.
    Long,
}

/// An interpolation method, as the CLI names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// `mlerp`: `(1 − t)·A + t·B`, entry by entry.
    MatrixLerp,
    /// `mlerp-orth`: matrix lerp, then the nearest rotation.
    MatrixLerpOrthonormalised,
    /// `euler:SEQ`: each Euler angle lerped in that convention.
    EulerLerp(EulerSequence),
    /// `qlerp`: `(1 − t)·p + t·q` on quaternions (q's sign chosen next to p), not normalised.
    QuatLerp,
    /// `nlerp`: `qlerp`, normalised.
    Nlerp,
    /// `slerp`: spherical, constant speed, short arc.
    Slerp,
    /// `slerp-long`: spherical, the long arc.
    SlerpLong,
}

impl Method {
    /// Reads `mlerp`, `mlerp-orth`, `euler:SEQ`, `qlerp`, `nlerp`, `slerp`, `slerp-long`.
    ///
    /// # Errors
    /// An unknown name, or a bad Euler sequence after `euler:`.
    pub fn parse(name: &str) -> Result<Self, String> {
        Ok(match name {
            "mlerp" => Self::MatrixLerp,
            "mlerp-orth" => Self::MatrixLerpOrthonormalised,
            "qlerp" => Self::QuatLerp,
            "nlerp" => Self::Nlerp,
            "slerp" => Self::Slerp,
            "slerp-long" => Self::SlerpLong,
            _ => match name.strip_prefix("euler:") {
                Some(seq) => Self::EulerLerp(
                    EulerSequence::parse(seq).map_err(|e: EulerSequenceError| e.to_string())?,
                ),
                None => {
                    return Err(format!(
                        "unknown method `{name}`: use mlerp, mlerp-orth, euler:SEQ, qlerp, nlerp, slerp or slerp-long"
                    ));
                }
            },
        })
    }
}

impl std::fmt::Display for Method {
    /// The name [`Method::parse`] reads: `slerp`, `euler:ZYX`, …
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::MatrixLerp => f.write_str("mlerp"),
            Self::MatrixLerpOrthonormalised => f.write_str("mlerp-orth"),
            Self::EulerLerp(seq) => write!(f, "euler:{seq}"),
            Self::QuatLerp => f.write_str("qlerp"),
            Self::Nlerp => f.write_str("nlerp"),
            Self::Slerp => f.write_str("slerp"),
            Self::SlerpLong => f.write_str("slerp-long"),
        }
    }
}

/// An endpoint: a rotation, and for Euler lerp optionally the exact angles
/// it was given in (so that `euler:XYZ` interpolates those, not recovered ones).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Endpoint {
    /// The rotation.
    pub rotation: Rotation,
    /// Angles as given, with their convention.
    pub euler: Option<(EulerSequence, [f64; 3])>,
}

impl From<Rotation> for Endpoint {
    fn from(rotation: Rotation) -> Self {
        Self {
            rotation,
            euler: None,
        }
    }
}

/// One point along an interpolation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The interpolated matrix (a rotation or not: see `det` and `orthogonality_error`).
    pub matrix: DMat3,
    /// The quaternion, where the result is a rotation; `qlerp`'s un-normalised one as it is.
    pub quat: Option<DQuat>,
    /// `det(matrix)`: 1 along a rotation path.
    pub det: f64,
    /// `‖MᵀM − I‖_F`: 0 along a rotation path.
    pub orthogonality_error: f64,
    /// `|quat|` for quaternion methods: 1 except for `qlerp`.
    pub quat_norm: Option<f64>,
    /// Angle from the start to the result (to its nearest rotation for
    /// `mlerp`), or `None` when the result is singular.
    pub angle_from_start_rad: Option<f64>,
}

/// `p` and `q` as the shortest (or longest) path needs them: `q` negated when
/// it lies in the other (or same) hemisphere.
#[inline]
fn aligned(p: DQuat, q: DQuat, arc: Arc) -> DQuat {
    let same_side = p.dot(q) >= 0.0;
    match (arc, same_side) {
        (Arc::Short, true) | (Arc::Long, false) => q,
        _ => -q,
    }
}

/// Spherical linear interpolation from `from` (t = 0) to `to` (t = 1) at
/// constant angular speed. Identical and antipodal endpoints (q and −q, the
/// same rotation) give a constant on the short arc and a full turn on the
/// long one; nearly parallel ones fall back to nlerp, no NaN in any case.
///
/// ```
/// # use gimbal_math::interpolate::{slerp, Arc};
/// # use gimbal_math::rotation::Rotation;
/// # use glam::DVec3;
/// let a = Rotation::IDENTITY;
/// let b = Rotation::from_axis_angle(DVec3::Z, 2.0).unwrap();
/// let mid = slerp(&a, &b, 0.5, Arc::Short);
/// assert!((mid.axis_angle().angle_rad - 1.0).abs() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn slerp(from: &Rotation, to: &Rotation, t: f64, arc: Arc) -> Rotation {
    let p = from.quat();
    let q = aligned(p, to.quat(), arc);
    // The angle between them in 4D, robustly: 2·atan2(|p − q|, |p + q|).
    let between = 2.0 * (p - q).length().atan2((p + q).length());
    if between > std::f64::consts::PI - 1e-9 {
        // Opposite in 4D: only the long way between one rotation and itself.
        // That is a full turn (p → −p) about some axis; the body's x axis
        // serves as well as any other.
        let perpendicular = p * DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
        let (s, c) = (std::f64::consts::PI * t).sin_cos();
        return Rotation::from_nonzero_quat(p * c + perpendicular * s);
    }
    if between.sin() < 1e-9 {
        // (Nearly) parallel: the lerp is exact to rounding and needs no division.
        return Rotation::from_nonzero_quat(p * (1.0 - t) + q * t);
    }
    let half = between;
    let sin_half = half.sin();
    let a = ((1.0 - t) * half).sin() / sin_half;
    let b = (t * half).sin() / sin_half;
    Rotation::from_nonzero_quat(p * a + q * b)
}

/// The matrix `method` gives at `t`: [`interpolate`]'s `matrix`, without
/// the metrics (no nearest rotation for `mlerp`), for drawing many samples.
///
/// ```
/// # use gimbal_math::interpolate::{interpolate, matrix, Method};
/// # use gimbal_math::rotation::Rotation;
/// # use glam::DVec3;
/// let a = Rotation::IDENTITY.into();
/// let b = Rotation::from_axis_angle(DVec3::Z, 2.0).unwrap().into();
/// for method in [Method::MatrixLerp, Method::Nlerp, Method::Slerp] {
///     assert_eq!(matrix(method, &a, &b, 0.3), interpolate(method, &a, &b, 0.3).matrix);
/// }
/// ```
#[must_use]
pub fn matrix(method: Method, from: &Endpoint, to: &Endpoint, t: f64) -> DMat3 {
    match method {
        Method::MatrixLerp => from.rotation.matrix() * (1.0 - t) + to.rotation.matrix() * t,
        _ => interpolate(method, from, to, t).matrix,
    }
}

/// Interpolates `from` → `to` at `t` with `method`.
#[must_use]
pub fn interpolate(method: Method, from: &Endpoint, to: &Endpoint, t: f64) -> Sample {
    let (ma, mb) = (from.rotation.matrix(), to.rotation.matrix());
    match method {
        Method::MatrixLerp | Method::MatrixLerpOrthonormalised => {
            let m = ma * (1.0 - t) + mb * t;
            // Half-way between opposite rotations the lerp is singular: no
            // nearest rotation exists, and `mlerp-orth` fails there too.
            let nearest = nearest_rotation_of(m);
            match (method, nearest) {
                (Method::MatrixLerpOrthonormalised, Some(rotation)) => {
                    rotation_sample(&from.rotation, &rotation)
                }
                _ => {
                    let report = OrthonormalityReport::of(&m);
                    Sample {
                        matrix: m,
                        quat: None,
                        det: report.det,
                        orthogonality_error: report.orthogonality_error,
                        quat_norm: None,
                        angle_from_start_rad: nearest.map(|r| from.rotation.angle_to(&r)),
                    }
                }
            }
        }
        Method::EulerLerp(seq) => {
            let (a, b) = (euler_angles(from, seq), euler_angles(to, seq));
            let mixed = [0, 1, 2].map(|i| a[i] + (b[i] - a[i]) * t);
            let rotation = Rotation::from_euler(seq, mixed).unwrap_or(Rotation::IDENTITY);
            rotation_sample(&from.rotation, &rotation)
        }
        Method::QuatLerp | Method::Nlerp => {
            let p = from.rotation.quat();
            let q = aligned(p, to.rotation.quat(), Arc::Short);
            let mixed = p * (1.0 - t) + q * t;
            let rotation = Rotation::from_nonzero_quat(mixed);
            let mut sample = rotation_sample(&from.rotation, &rotation);
            // qlerp reports its own quaternion, off the unit sphere; nlerp the normalised one.
            let reported = if method == Method::QuatLerp {
                mixed
            } else {
                rotation.quat()
            };
            sample.quat = Some(reported);
            sample.quat_norm = Some(reported.length());
            sample
        }
        Method::Slerp | Method::SlerpLong => {
            let arc = if method == Method::Slerp {
                Arc::Short
            } else {
                Arc::Long
            };
            let r = slerp(&from.rotation, &to.rotation, t, arc);
            let mut sample = rotation_sample(&from.rotation, &r);
            sample.quat_norm = Some(1.0);
            sample
        }
    }
}

/// The angles Euler lerp mixes: those the endpoint was given in, when in
/// `seq`; else its angles recovered in `seq`.
fn euler_angles(end: &Endpoint, seq: EulerSequence) -> [f64; 3] {
    match end.euler {
        Some((given, angles)) if given == seq => angles,
        _ => end.rotation.euler(seq).angles_rad,
    }
}

fn rotation_sample(start: &Rotation, rotation: &Rotation) -> Sample {
    let matrix = rotation.matrix();
    let report = OrthonormalityReport::of(&matrix);
    Sample {
        matrix,
        quat: Some(rotation.quat()),
        det: report.det,
        orthogonality_error: report.orthogonality_error,
        quat_norm: None,
        angle_from_start_rad: Some(start.angle_to(rotation)),
    }
}

/// The rotation nearest to `m`, or `None` where `m` is singular (or a
/// reflection) and there is none.
fn nearest_rotation_of(m: DMat3) -> Option<Rotation> {
    let r = nearest_rotation(m).ok()?;
    Some(Rotation::from_nonzero_quat(quat_from_rotation_matrix(&r)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use std::f64::consts::PI;

    fn z_turn(angle: f64) -> Endpoint {
        Rotation::from_axis_angle(DVec3::Z, angle)
            .expect("valid")
            .into()
    }

    #[test]
    fn slerp_turns_at_constant_speed_and_nlerp_does_not() {
        let (a, b) = (z_turn(0.0), z_turn(2.5));
        let speeds =
            |m| [0.1, 0.5, 0.9].map(|t| angular_speed(m, &a, &b, t).expect("a rotation path"));
        for s in speeds(Method::Slerp) {
            assert!((s - 2.5).abs() < 1e-6, "slerp speed {s}");
        }
        let nlerp = speeds(Method::Nlerp);
        assert!(
            nlerp[1] > nlerp[0] * 1.2,
            "nlerp is faster in the middle: {nlerp:?}"
        );
    }

    #[test]
    fn matrix_lerp_leaves_the_rotations() {
        let (a, b) = (z_turn(0.0), z_turn(PI));
        let mid = interpolate(Method::MatrixLerp, &a, &b, 0.5);
        assert!(
            mid.det.abs() < 1e-15,
            "half-way between I and Rz(180°) the lerp is flat"
        );
        assert!(mid.orthogonality_error > 1.0);
        assert_eq!(mid.angle_from_start_rad, None);
        let orth = interpolate(Method::MatrixLerpOrthonormalised, &a, &b, 0.5);
        assert_eq!(
            orth.angle_from_start_rad, None,
            "no nearest rotation exists there"
        );
        let quarter = interpolate(Method::MatrixLerp, &a, &z_turn(PI / 2.0), 0.5);
        assert!((quarter.det - 0.5).abs() < 1e-15);
    }

    #[test]
    fn qlerp_norm_sags_and_nlerp_stays_unit() {
        let (a, b) = (z_turn(0.0), z_turn(2.0));
        let q = interpolate(Method::QuatLerp, &a, &b, 0.5);
        let expected = (1.0 + 1.0_f64.cos()) / 2.0;
        assert!(
            (q.quat_norm.expect("a quaternion method") - (expected * 2.0).sqrt() / 2.0_f64.sqrt())
                .abs()
                < 1e-15
        );
        assert!(
            (interpolate(Method::Nlerp, &a, &b, 0.5)
                .quat_norm
                .expect("norm")
                - 1.0)
                .abs()
                < 1e-15
        );
    }

    #[test]
    fn slerp_handles_identical_antipodal_and_long_arcs() {
        let a = Rotation::from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.7).expect("valid");
        let minus_a = Rotation::from_quat(-a.quat()).expect("valid");
        for t in [0.0, 0.3, 1.0] {
            let same = slerp(&a, &a, t, Arc::Short);
            assert!(same.angle_to(&a) < 1e-12);
            let antipodal = slerp(&a, &minus_a, t, Arc::Short);
            assert!(antipodal.angle_to(&a) < 1e-12);
            let full_turn = slerp(&a, &a, t, Arc::Long);
            assert!(full_turn.quat().is_finite());
        }
        let half = slerp(&a, &a, 0.5, Arc::Long);
        assert!(
            (half.angle_to(&a) - PI).abs() < 1e-12,
            "half of a full turn is 180°"
        );
        let b = Rotation::from_axis_angle(DVec3::Z, 1.0).expect("valid");
        let long_mid = slerp(&Rotation::IDENTITY, &b, 0.5, Arc::Long);
        assert!((long_mid.axis_angle().angle_rad - (PI - 0.5)).abs() < 1e-12);
    }

    #[test]
    fn euler_lerp_uses_the_given_angles() {
        let seq = EulerSequence::parse("XYZ").expect("valid");
        let start = [0.0, 0.0, 0.0];
        let end = [PI, 0.0, PI]; // the same rotation as (0, π, 0)
        let from = Endpoint {
            rotation: Rotation::from_euler(seq, start).expect("finite"),
            euler: Some((seq, start)),
        };
        let to = Endpoint {
            rotation: Rotation::from_euler(seq, end).expect("finite"),
            euler: Some((seq, end)),
        };
        let mid = interpolate(Method::EulerLerp(seq), &from, &to, 0.5);
        let expected = Rotation::from_euler(seq, [PI / 2.0, 0.0, PI / 2.0]).expect("finite");
        assert!(mid.matrix.abs_diff_eq(expected.matrix(), 1e-14));
    }

    #[test]
    fn methods_print_as_they_parse() {
        for name in [
            "mlerp",
            "mlerp-orth",
            "euler:ZYX",
            "euler:zxz",
            "qlerp",
            "nlerp",
            "slerp",
            "slerp-long",
        ] {
            assert_eq!(Method::parse(name).expect("known").to_string(), name);
        }
    }

    #[test]
    fn methods_parse_by_name() {
        assert_eq!(Method::parse("slerp-long"), Ok(Method::SlerpLong));
        assert!(matches!(
            Method::parse("euler:ZXZ"),
            Ok(Method::EulerLerp(_))
        ));
        assert!(
            Method::parse("euler:ZZX")
                .unwrap_err()
                .contains("same axis")
        );
        assert!(
            Method::parse("lerp")
                .unwrap_err()
                .contains("unknown method")
        );
    }
}
