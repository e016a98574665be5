//! The data an exercise gives, each named and written in the text format,
//! so that the command line, the JSON and a UI read the same thing.

use super::tasks::rows;
use crate::euler::EulerSequence;
use crate::spec::numbers;
use crate::spec::{RotationSpec, TransformFactor, TransformSpec};
use glam::{DMat3, DVec3};
use std::fmt;

/// One given value.
#[derive(Clone, Debug, PartialEq)]
pub enum GivenValue {
    /// A rotation: `axis:…`, `matrix:…`, `quat:…`.
    Rotation(RotationSpec),
    /// A 3 × 3 matrix that may be no rotation, written `matrix:…` row by row.
    Matrix(DMat3),
    /// An Euler convention, e.g. `ZYX`.
    Convention(EulerSequence),
    /// A product of transforms, e.g. `translate:1,0,0 * rotz:90`.
    Stack(TransformSpec),
    /// One transform factor.
    Factor(TransformFactor),
    /// A point, direction or vector, `x,y,z`.
    Vector(DVec3),
    /// A number, e.g. `t`.
    Number(f64),
    /// Matrices along a path, `matrix:…;matrix:…`.
    Path(Vec<DMat3>),
    /// A depth range, `gl` ([−1, 1]) or `zero` ([0, 1]), as `gimbal view
    /// --depth` and links write it.
    Depth(crate::view::DepthRange),
}

/// A given value and its name (`rotation`, `convention`, `stack`, `p`, …).
#[derive(Clone, Debug, PartialEq)]
pub struct Given {
    /// The name, as the JSON keys it.
    pub name: &'static str,
    /// The value.
    pub value: GivenValue,
}

impl Given {
    /// `value`, named `name`.
    #[must_use]
    pub fn new(name: &'static str, value: GivenValue) -> Self {
        Self { name, value }
    }
}

/// `x` rounded to 14 decimals, and `-0` as `0`: the given data and answers
/// as people read them, without the last bits' noise (`0.4999999999999999`)
/// that no exercise depends on.
#[must_use]
pub fn tidy(x: f64) -> f64 {
    let rounded = (x * 1e14).round() / 1e14;
    if rounded == 0.0 { 0.0 } else { rounded }
}

/// Numbers joined by commas, tidied.
pub(crate) fn list(values: &[f64]) -> String {
    let tidied: Vec<f64> = values.iter().map(|&x| tidy(x)).collect();
    numbers::list(&tidied)
}

impl fmt::Display for GivenValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Rotation(spec) => spec.fmt(f),
            Self::Matrix(m) => write!(f, "matrix:{}", list(&rows(m))),
            Self::Convention(seq) => seq.fmt(f),
            Self::Stack(stack) => stack.fmt(f),
            Self::Factor(factor) => factor.fmt(f),
            Self::Vector(v) => f.write_str(&list(&v.to_array())),
            Self::Number(t) => f.write_str(&list(&[*t])),
            Self::Path(matrices) => {
                let parts: Vec<String> = matrices
                    .iter()
                    .map(|m| format!("matrix:{}", list(&rows(m))))
                    .collect();
                f.write_str(&parts.join(";"))
            }
            Self::Depth(crate::view::DepthRange::NegativeOneToOne) => f.write_str("gl"),
            Self::Depth(crate::view::DepthRange::ZeroToOne) => f.write_str("zero"),
        }
    }
}
