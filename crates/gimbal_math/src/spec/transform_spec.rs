//! Transform factors and their products: `translate:1,2,3 * rotz:30`.

use super::numbers::{list, number, numbers, split_kind};
use super::{RotationSpec, SpecError};
use crate::affine;
use glam::{DMat4, DVec3};
use std::fmt;
use std::str::FromStr;

/// One factor of a transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TransformFactor {
    /// `translate:x,y,z`.
    Translate(DVec3),
    /// `scale:x,y,z`.
    Scale(DVec3),
    /// `shearx:dy,dz`.
    ShearX(f64, f64),
    /// `sheary:dx,dz`.
    ShearY(f64, f64),
    /// `shearz:dx,dy`, the lecture's.
    ShearZ(f64, f64),
    /// `rotx:deg`.
    RotX(f64),
    /// `roty:deg`.
    RotY(f64),
    /// `rotz:deg`.
    RotZ(f64),
    /// Any rotation spec.
    Rotation(RotationSpec),
}

impl FromStr for TransformFactor {
    type Err = SpecError;

    fn from_str(text: &str) -> Result<Self, SpecError> {
        let (kind, body) = split_kind(text)?;
        let k = kind.as_str();
        Ok(match k {
            "translate" => Self::Translate(DVec3::from_array(numbers(k, body, "x,y,z")?)),
            "scale" => Self::Scale(DVec3::from_array(numbers(k, body, "x,y,z")?)),
            "shearx" => {
                let [a, b] = numbers(k, body, "dy,dz")?;
                Self::ShearX(a, b)
            }
            "sheary" => {
                let [a, b] = numbers(k, body, "dx,dz")?;
                Self::ShearY(a, b)
            }
            "shearz" => {
                let [a, b] = numbers(k, body, "dx,dy")?;
                Self::ShearZ(a, b)
            }
            "rotx" | "roty" | "rotz" => {
                let [deg] = numbers(k, body, "degrees")?;
                match k {
                    "rotx" => Self::RotX(deg),
                    "roty" => Self::RotY(deg),
                    _ => Self::RotZ(deg),
                }
            }
            "quat" | "matrix" | "axis" | "rotvec" | "euler" => Self::Rotation(text.parse()?),
            other => {
                return Err(SpecError::UnknownKind {
                    kind: other.to_owned(),
                    transform: true,
                });
            }
        })
    }
}

impl fmt::Display for TransformFactor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Translate(v) => write!(f, "translate:{}", list(&v.to_array())),
            Self::Scale(v) => write!(f, "scale:{}", list(&v.to_array())),
            Self::ShearX(a, b) => write!(f, "shearx:{}", list(&[*a, *b])),
            Self::ShearY(a, b) => write!(f, "sheary:{}", list(&[*a, *b])),
            Self::ShearZ(a, b) => write!(f, "shearz:{}", list(&[*a, *b])),
            Self::RotX(d) => write!(f, "rotx:{}", number(*d)),
            Self::RotY(d) => write!(f, "roty:{}", number(*d)),
            Self::RotZ(d) => write!(f, "rotz:{}", number(*d)),
            Self::Rotation(r) => r.fmt(f),
        }
    }
}

impl TransformFactor {
    /// The factor's 4×4 matrix.
    ///
    /// # Errors
    /// A rotation spec that is no rotation.
    pub fn matrix(&self) -> Result<DMat4, SpecError> {
        Ok(match *self {
            Self::Translate(v) => affine::translation(v),
            Self::Scale(v) => affine::scale(v),
            Self::ShearX(a, b) => affine::shear_x(a, b),
            Self::ShearY(a, b) => affine::shear_y(a, b),
            Self::ShearZ(a, b) => affine::shear_z(a, b),
            Self::RotX(d) => affine::rotation_x(d.to_radians()),
            Self::RotY(d) => affine::rotation_y(d.to_radians()),
            Self::RotZ(d) => affine::rotation_z(d.to_radians()),
            Self::Rotation(r) => DMat4::from_mat3(r.rotation()?.0.matrix()),
        })
    }
}

/// A product of factors, in written order.
#[derive(Clone, Debug, PartialEq)]
pub struct TransformSpec(pub Vec<TransformFactor>);

impl FromStr for TransformSpec {
    type Err = SpecError;

    fn from_str(text: &str) -> Result<Self, SpecError> {
        if text.trim().is_empty() {
            return Err(SpecError::Empty);
        }
        let parts: Vec<&str> = text.split('*').collect();
        let count = parts.len();
        parts
            .iter()
            .enumerate()
            .map(|(i, part)| {
                let (position, of) = (i + 1, count);
                if part.trim().is_empty() {
                    return Err(SpecError::EmptyFactor { position, of });
                }
                part.parse().map_err(|error: SpecError| {
                    if count == 1 {
                        error
                    } else {
                        SpecError::InFactor {
                            position,
                            of,
                            text: part.trim().to_owned(),
                            error: Box::new(error),
                        }
                    }
                })
            })
            .collect::<Result<_, _>>()
            .map(Self)
    }
}

impl fmt::Display for TransformSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let texts: Vec<String> = self.0.iter().map(ToString::to_string).collect();
        f.write_str(&texts.join(" * "))
    }
}

impl TransformSpec {
    /// The product of the factors' matrices, in written order.
    ///
    /// # Errors
    /// A rotation factor that is no rotation (named with its position).
    pub fn matrix(&self) -> Result<DMat4, SpecError> {
        self.0
            .iter()
            .enumerate()
            .try_fold(DMat4::IDENTITY, |product, (i, factor)| {
                let m = factor.matrix().map_err(|error| SpecError::InFactor {
                    position: i + 1,
                    of: self.0.len(),
                    text: factor.to_string(),
                    error: Box::new(error),
                })?;
                Ok(product * m)
            })
    }
}
