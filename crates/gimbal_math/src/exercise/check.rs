//! Judging an answer: what counts as close, what a verdict holds, and how
//! far off a wrong answer is.

use super::Diagnosis;
use crate::rotation::Rotation;
use std::fmt;

/// How close an answer must be: the defaults, or an exercise's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// For rotations typed as numbers, in degrees: the angle between the
    /// answer's rotation and the right one.
    pub rotation_deg: f64,
    /// For other numbers, entry by entry: this, or this share of the size
    /// of the right answer (its largest entry), whichever is larger.
    pub number: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Self {
            rotation_deg: 0.5,
            number: 0.005,
        }
    }
}

impl Tolerance {
    /// Whether rotation `a` is within the tolerance of `b`.
    #[must_use]
    pub fn rotations(&self, a: Option<Rotation>, b: Rotation) -> bool {
        a.is_some_and(|a| a.angle_to(&b).to_degrees() <= self.rotation_deg)
    }

    /// Whether `a` matches `b` entry by entry.
    #[must_use]
    pub fn numbers(&self, a: &[f64], b: &[f64]) -> bool {
        let size = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let allowed = self.number.max(self.number * size);
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= allowed)
    }

    /// Wider by `factor`: the generator keeps each mistake this far from
    /// the others, so that a rounded answer is still told apart.
    #[must_use]
    pub fn widened(&self, factor: f64) -> Self {
        Self {
            rotation_deg: self.rotation_deg * factor,
            number: self.number * factor,
        }
    }
}

/// How far off an answer is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Off {
    /// The angle between the answer's rotation and the right one, in degrees.
    Degrees(f64),
    /// The distance between the answer's numbers and the right ones
    /// (Euclidean: for a matrix, the Frobenius norm of the difference).
    Distance(f64),
}

impl Off {
    /// The number: degrees or a distance.
    #[must_use]
    pub fn value(self) -> f64 {
        match self {
            Self::Degrees(v) | Self::Distance(v) => v,
        }
    }

    /// The distance between two lists of numbers.
    #[must_use]
    pub fn between(a: &[f64], b: &[f64]) -> Self {
        Self::Distance(
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - y).powi(2))
                .sum::<f64>()
                .sqrt(),
        )
    }
}

/// A fact that explains a wrong answer beyond its diagnosis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Detail {
    /// The tests of a matrix: its columns' lengths, their dot products
    /// (x·y, y·z, z·x) and its determinant.
    MatrixTests {
        /// Column lengths.
        lengths: [f64; 3],
        /// Column dot products.
        dots: [f64; 3],
        /// The determinant.
        det: f64,
    },
    /// Both triples are right but the same one (up to whole turns).
    SameTriple,
}

impl fmt::Display for Detail {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let three = |v: &[f64; 3]| {
            v.iter()
                .map(|x| crate::format::fixed(*x, 3))
                .collect::<Vec<_>>()
                .join(", ")
        };
        match self {
            Self::MatrixTests { lengths, dots, det } => write!(
                f,
                "Its columns have lengths {}, their dot products are {}, and its determinant is {}.",
                three(lengths),
                three(dots),
                crate::format::fixed(*det, 3)
            ),
            Self::SameTriple => f.write_str(
                "Both triples are right, but they are the same triple: at gimbal lock, change θ₁ and θ₃ together to find another.",
            ),
        }
    }
}

/// The verdict on an answer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    /// Right within the tolerance.
    pub correct: bool,
    /// For a wrong answer, the first known mistake it fits, or
    /// [`Diagnosis::None`]; `None` for a right one.
    pub diagnosis: Option<Diagnosis>,
    /// How far off it is, where that has a measure (not for choices).
    pub off: Option<Off>,
    /// A fact beyond the diagnosis, where there is one.
    pub detail: Option<Detail>,
    /// The answer's rotation, where it has one: a UI draws it beside the
    /// right one, so that the student sees the mistake.
    pub answer_rotation: Option<Rotation>,
}

impl fmt::Display for Verdict {
    /// The English message: "Right." or the diagnosis, the detail and, for
    /// no known mistake, how far off it is.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.diagnosis {
            None => f.write_str("Right.")?,
            Some(diagnosis) => diagnosis.fmt(f)?,
        }
        if let Some(detail) = self.detail {
            write!(f, " {detail}")?;
        }
        if self.diagnosis == Some(Diagnosis::None) {
            match self.off {
                Some(Off::Degrees(d)) => {
                    write!(f, " It is {}° off.", crate::format::fixed(d, 1))?;
                }
                Some(Off::Distance(d)) => {
                    write!(f, " It is {} off.", crate::format::fixed(d, 3))?;
                }
                None => {}
            }
        }
        Ok(())
    }
}
