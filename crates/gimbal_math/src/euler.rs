//! Euler angles in all 24 conventions: 12 axis sequences, each intrinsic or
//! extrinsic, named as scipy names them (uppercase intrinsic, lowercase
//! extrinsic).
//!
//! - **Intrinsic** `"XYZ"` with angles `(a, b, c)`: turn about x by `a`,
//!   then about the *turned* y by `b`, then about the twice-turned z by `c`:
//!   `R = Rx(a) · Ry(b) · Rz(c)`.
//! - **Extrinsic** `"xyz"`: turn about the *fixed* x, then the fixed y, then
//!   the fixed z: `R = Rz(c) · Ry(b) · Rx(a)`.
//!
//! So intrinsic `"XYZ"` and extrinsic `"zyx"` with the angles reversed are
//! the same rotation. (The lecture's matrix printed for "Z, Y, Z" angles is
//! really `Rz(ϕ) Ry(θ) Rx(ψ)`: intrinsic `"ZYX"`, with angles `(ϕ, θ, ψ)`.)

use glam::{DMat3, DQuat, DVec3};

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// All three, in order.
    pub const ALL: [Self; 3] = [Self::X, Self::Y, Self::Z];

    /// 0, 1 or 2.
    #[inline]
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The unit vector along the axis.
    #[inline]
    #[must_use]
    pub fn unit(self) -> DVec3 {
        [DVec3::X, DVec3::Y, DVec3::Z][self.index()]
    }

    /// The elementary rotation about this axis: the lecture's `Rot_x(φ)`,
    /// `Rot_y(φ)` or `Rot_z(φ)`.
    #[inline]
    #[must_use]
    pub fn rotation(self, angle_rad: f64) -> DMat3 {
        match self {
            Self::X => DMat3::from_rotation_x(angle_rad),
            Self::Y => DMat3::from_rotation_y(angle_rad),
            Self::Z => DMat3::from_rotation_z(angle_rad),
        }
    }

    /// `"x"`, `"y"` or `"z"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        ["x", "y", "z"][self.index()]
    }
}

/// Whether the axes move with the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Frame {
    /// Each turn is about an axis of the already turned body (uppercase names).
    Intrinsic,
    /// Each turn is about a fixed world axis (lowercase names).
    Extrinsic,
}

/// An Euler-angle convention: three axes, consecutive ones different, and a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    axes: [Axis; 3],
    frame: Frame,
}

/// What is wrong with an Euler sequence's name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EulerSequenceError {
    /// Not three letters.
    Length(String),
    /// A letter that is not x, y or z.
    Letter(char),
    /// Upper and lower case mixed, so intrinsic or extrinsic is unclear.
    MixedCase(String),
    /// Two consecutive axes are the same (`"XXY"`): that is two angles, not three.
    RepeatedAxis(String),
}

impl std::fmt::Display for EulerSequenceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Length(s) => write!(
                f,
                "an Euler sequence has three axis letters, `{s}` has {}",
                s.chars().count()
            ),
            Self::Letter(c) => write!(f, "`{c}` is not an axis: use x, y or z"),
            Self::MixedCase(s) => write!(
                f,
                "`{s}` mixes upper and lower case: write it all uppercase for intrinsic (\"ZXZ\") or all lowercase for extrinsic (\"zxz\")"
            ),
            Self::RepeatedAxis(s) => write!(
                f,
                "`{s}` turns about the same axis twice in a row; consecutive axes must differ"
            ),
        }
    }
}

impl std::error::Error for EulerSequenceError {}

impl EulerSequence {
    /// The six Tait–Bryan and six proper Euler axis orders.
    const ORDERS: [[Axis; 3]; 12] = {
        use Axis::{X, Y, Z};
        [
            [X, Y, Z],
            [X, Z, Y],
            [Y, X, Z],
            [Y, Z, X],
            [Z, X, Y],
            [Z, Y, X],
            [X, Y, X],
            [X, Z, X],
            [Y, X, Y],
            [Y, Z, Y],
            [Z, X, Z],
            [Z, Y, Z],
        ]
    };

    /// All 24 conventions: the 12 intrinsic ones, then the 12 extrinsic.
    pub const ALL: [Self; 24] = {
        let mut all = [Self {
            axes: [Axis::X, Axis::Y, Axis::Z],
            frame: Frame::Intrinsic,
        }; 24];
        let mut i = 0;
        while i < 12 {
            all[i] = Self {
                axes: Self::ORDERS[i],
                frame: Frame::Intrinsic,
            };
            all[i + 12] = Self {
                axes: Self::ORDERS[i],
                frame: Frame::Extrinsic,
            };
            i += 1;
        }
        all
    };

    /// A sequence from its axes, or `None` when two consecutive axes are equal.
    #[must_use]
    pub fn new(axes: [Axis; 3], frame: Frame) -> Option<Self> {
        (axes[0] != axes[1] && axes[1] != axes[2]).then_some(Self { axes, frame })
    }

    /// Reads scipy's names: `"ZXZ"` is intrinsic, `"zxz"` extrinsic.
    ///
    /// ```
    /// # use gimbal_math::euler::{EulerSequence, Frame};
    /// let seq = EulerSequence::parse("ZXZ").unwrap();
    /// assert_eq!(seq.frame(), Frame::Intrinsic);
    /// assert!(EulerSequence::parse("ZxZ").is_err());
    /// assert!(EulerSequence::parse("zzx").is_err());
    /// ```
    ///
    /// # Errors
    /// The name's length, a letter, mixed case or a repeated axis.
    pub fn parse(name: &str) -> Result<Self, EulerSequenceError> {
        let letters: Vec<char> = name.chars().collect();
        if letters.len() != 3 {
            return Err(EulerSequenceError::Length(name.to_owned()));
        }
        let mut axes = [Axis::X; 3];
        for (axis, &letter) in axes.iter_mut().zip(&letters) {
            *axis = match letter.to_ascii_lowercase() {
                'x' => Axis::X,
                'y' => Axis::Y,
                'z' => Axis::Z,
                _ => return Err(EulerSequenceError::Letter(letter)),
            };
        }
        let frame = if letters.iter().all(char::is_ascii_uppercase) {
            Frame::Intrinsic
        } else if letters.iter().all(char::is_ascii_lowercase) {
            Frame::Extrinsic
        } else {
            return Err(EulerSequenceError::MixedCase(name.to_owned()));
        };
        Self::new(axes, frame).ok_or_else(|| EulerSequenceError::RepeatedAxis(name.to_owned()))
    }

    /// scipy's name: uppercase for intrinsic, lowercase for extrinsic.
    #[must_use]
    pub fn name(&self) -> String {
        let lower: String = self.axes.iter().map(|a| a.name()).collect();
        match self.frame {
            Frame::Intrinsic => lower.to_ascii_uppercase(),
            Frame::Extrinsic => lower,
        }
    }

    /// The axes, in the order the angles are given.
    #[inline]
    #[must_use]
    pub fn axes(&self) -> [Axis; 3] {
        self.axes
    }

    /// Intrinsic or extrinsic.
    #[inline]
    #[must_use]
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// A proper Euler sequence (first axis = third, like ZXZ) rather than
    /// Tait–Bryan (three different axes, like XYZ).
    #[inline]
    #[must_use]
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The rotation matrix of `angles_rad` (in the order of the sequence's
    /// letters): `R₁(a) R₂(b) R₃(c)` intrinsic, `R₃(c) R₂(b) R₁(a)` extrinsic.
    ///
    /// ```
    /// # use gimbal_math::euler::EulerSequence;
    /// # use glam::DMat3;
    /// let (a, b, c) = (0.1, 0.2, 0.3);
    /// let intrinsic = EulerSequence::parse("XYZ").unwrap().matrix([a, b, c]);
    /// let extrinsic = EulerSequence::parse("zyx").unwrap().matrix([c, b, a]);
    /// assert!(intrinsic.abs_diff_eq(extrinsic, 1e-15));
    /// let expected = DMat3::from_rotation_x(a) * DMat3::from_rotation_y(b) * DMat3::from_rotation_z(c);
    /// assert!(intrinsic.abs_diff_eq(expected, 1e-15));
    /// ```
    #[inline]
    #[must_use]
    pub fn matrix(&self, angles_rad: [f64; 3]) -> DMat3 {
        let [r1, r2, r3] = [0, 1, 2].map(|i| self.axes[i].rotation(angles_rad[i]));
        match self.frame {
            Frame::Intrinsic => r1 * r2 * r3,
            Frame::Extrinsic => r3 * r2 * r1,
        }
    }

    /// The unit quaternion of `angles_rad`, composed like [`Self::matrix`].
    #[inline]
    #[must_use]
    pub fn quat(&self, angles_rad: [f64; 3]) -> DQuat {
        let [q1, q2, q3] =
            [0, 1, 2].map(|i| DQuat::from_axis_angle(self.axes[i].unit(), angles_rad[i]));
        match self.frame {
            Frame::Intrinsic => q1 * q2 * q3,
            Frame::Extrinsic => q3 * q2 * q1,
        }
    }
}

impl std::fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn there_are_24_distinct_named_conventions() {
        let names: std::collections::HashSet<String> =
            EulerSequence::ALL.iter().map(EulerSequence::name).collect();
        assert_eq!(names.len(), 24);
        for seq in EulerSequence::ALL {
            assert_eq!(EulerSequence::parse(&seq.name()), Ok(seq));
        }
    }

    #[test]
    fn matrix_and_quaternion_agree() {
        for seq in EulerSequence::ALL {
            let angles = [0.7, -1.2, 2.5];
            let from_quat = DMat3::from_quat(seq.quat(angles));
            assert!(seq.matrix(angles).abs_diff_eq(from_quat, 1e-14), "{seq}");
        }
    }

    #[test]
    fn lecture_slip_zyz_matrix_is_really_zyx() {
        // The lecture's "Z, Y, Z" matrix: first row (cosθ cosϕ, sinψ sinθ cosϕ − cosψ sinϕ, …).
        let (psi, theta, phi) = (0.3_f64, 0.4_f64, 0.5_f64);
        let lecture_row0 = [
            theta.cos() * phi.cos(),
            psi.sin() * theta.sin() * phi.cos() - psi.cos() * phi.sin(),
            psi.cos() * theta.sin() * phi.cos() + psi.sin() * phi.sin(),
        ];
        let zyx = EulerSequence::parse("ZYX")
            .unwrap()
            .matrix([phi, theta, psi]);
        for (c, &expected) in lecture_row0.iter().enumerate() {
            assert!((zyx.row(0)[c] - expected).abs() < 1e-15);
        }
        let zyz = EulerSequence::parse("ZYZ")
            .unwrap()
            .matrix([phi, theta, psi]);
        assert!(
            (zyz.row(0)[0] - lecture_row0[0]).abs() > 1e-3,
            "not the ZYZ matrix"
        );
    }

    /// The lecture's angle recovery "for R = Rz(γ)Rx(β)Rz(α)" (−sin β = R31,
    /// tan α = R32/R33, tan γ = R21/R11) holds for Rz(γ)Ry(β)Rx(α), i.e.
    /// intrinsic ZYX with angles (γ, β, α), and not for ZXZ.
    #[test]
    fn lecture_slip_angle_recovery_is_zyx() {
        let (alpha, beta, gamma) = (0.3_f64, -0.5_f64, 1.1_f64);
        let r = EulerSequence::parse("ZYX")
            .unwrap()
            .matrix([gamma, beta, alpha]);
        let at = |row: usize, col: usize| r.row(row - 1)[col - 1];
        assert!((-beta.sin() - at(3, 1)).abs() < 1e-15);
        assert!((alpha.tan() - at(3, 2) / at(3, 3)).abs() < 1e-14);
        assert!((gamma.tan() - at(2, 1) / at(1, 1)).abs() < 1e-14);
        let zxz = EulerSequence::parse("ZXZ")
            .unwrap()
            .matrix([alpha, beta, gamma]);
        assert!((-beta.sin() - zxz.row(2)[0]).abs() > 1e-3, "not ZXZ's");
    }

    #[test]
    fn bad_names_say_what_is_wrong() {
        assert_eq!(
            EulerSequence::parse("XY"),
            Err(EulerSequenceError::Length("XY".into()))
        );
        assert_eq!(
            EulerSequence::parse("XYW"),
            Err(EulerSequenceError::Letter('W'))
        );
        assert!(
            EulerSequence::parse("XYz")
                .unwrap_err()
                .to_string()
                .contains("mixes")
        );
        assert!(
            EulerSequence::parse("xxy")
                .unwrap_err()
                .to_string()
                .contains("same axis twice")
        );
    }
}
