//! The angle-recovery formulas of each Euler convention, read off its
//! symbolic matrix ([`SymbolicMatrix`]) rather than typed in 24 times.
//!
//! Every convention's matrix has one entry that is a single factor of the
//! middle angle: `±s₂` for Tait–Bryan sequences (`XYZ`: `r₁₃ = s₂`), `c₂` for
//! proper Euler ones (`ZXZ`: `r₃₃ = c₂`). The rest of that entry's row holds
//! `±c₂s₃, ±c₂c₃` (or `±s₂s₃, ±s₂c₃`), and the rest of its column the same
//! with angle 1 (or the two swap places). So, for Tait–Bryan:
//!
//! ```text
//! θ₂ = atan2(±r_ij, √(r_ik² + r_il²))        θ₂ ∈ [−90°, 90°]
//! ```
//!
//! and for proper Euler `θ₂ = atan2(√(r_ik² + r_il²), r_ij)`, `θ₂ ∈ [0°, 180°]`;
//! the outer angles are `atan2` of the signed pair that holds their sine and
//! cosine. Only `atan2` and a square root: no `asin` or `acos` that could see
//! a value past ±1. At gimbal lock the row and column vanish and the outer
//! formulas read `atan2(0, 0)`: they cannot tell θ₁ from θ₃.

use crate::euler::EulerSequence;
use crate::symbolic::{Factor, Polynomial, SymbolicMatrix};
use glam::DMat3;

/// A matrix entry with a sign: `sign · r[row][col]` (0-based indices).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SignedEntry {
    /// Row, 0-based.
    pub row: usize,
    /// Column, 0-based.
    pub col: usize,
    /// +1 or −1.
    pub sign: i32,
}

impl SignedEntry {
    fn value(self, m: &DMat3) -> f64 {
        f64::from(self.sign) * m.row(self.row)[self.col]
    }

    /// `r₁₃` or `−r₂₃` (1-based, as on a slide).
    fn text(self) -> String {
        const SUB: [char; 4] = ['₀', '₁', '₂', '₃'];
        let minus = if self.sign < 0 { "−" } else { "" };
        format!("{minus}r{}{}", SUB[self.row + 1], SUB[self.col + 1])
    }
}

/// How one outer angle is read: `atan2(sine, cosine)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OuterFormula {
    /// The entry that equals `(c₂ or s₂) · sₖ`.
    pub sine: SignedEntry,
    /// The entry that equals `(c₂ or s₂) · cₖ`.
    pub cosine: SignedEntry,
}

/// The three recovery formulas of one convention.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RecoveryFormulas {
    /// The convention.
    pub sequence: EulerSequence,
    /// The entry that is `±s₂` (Tait–Bryan) or `c₂` (proper).
    pub pivot: SignedEntry,
    /// The other two entries of the pivot's row (for the square root).
    pub row_rest: [(usize, usize); 2],
    /// θ₁ and θ₃, in that order.
    pub outer: [OuterFormula; 2],
}

/// The single term `coefficient · factor` of `p`, if it is one.
fn single(p: &Polynomial) -> Option<(i32, &[Factor])> {
    match p.0.as_slice() {
        [term] => Some((term.coefficient, term.factors.as_slice())),
        _ => None,
    }
}

impl RecoveryFormulas {
    /// The formulas of `sequence`, derived from its symbolic matrix.
    ///
    /// ```
    /// # use gimbal_math::euler::EulerSequence;
    /// # use gimbal_math::euler_formulas::RecoveryFormulas;
    /// let f = RecoveryFormulas::of(EulerSequence::parse("XYZ").unwrap());
    /// assert_eq!(f.texts()[1], "θ₂ = atan2(r₁₃, √(r₁₁² + r₁₂²))");
    /// assert_eq!(f.texts()[0], "θ₁ = atan2(−r₂₃, r₃₃)");
    /// ```
    #[must_use]
    pub fn of(sequence: EulerSequence) -> Self {
        let symbolic = SymbolicMatrix::of(sequence);
        let middle = if sequence.is_proper() {
            Factor::Cos(2)
        } else {
            Factor::Sin(2)
        };
        let mut pivot = None;
        for (r, row) in symbolic.rows.iter().enumerate() {
            for (c, entry) in row.iter().enumerate() {
                if let Some((coefficient, [factor])) = single(entry)
                    && *factor == middle
                {
                    pivot = Some(SignedEntry {
                        row: r,
                        col: c,
                        sign: coefficient.signum(),
                    });
                }
            }
        }
        let pivot = pivot.expect("every convention's matrix has its middle-angle entry");
        let others = |i: usize| -> [usize; 2] {
            match i {
                0 => [1, 2],
                1 => [0, 2],
                _ => [0, 1],
            }
        };
        let row_entries = others(pivot.col).map(|c| (pivot.row, c));
        let col_entries = others(pivot.row).map(|r| (r, pivot.col));
        let formula_of = |entries: [(usize, usize); 2]| -> (u8, OuterFormula) {
            let mut sine = None;
            let mut cosine = None;
            let mut angle = 0;
            for (r, c) in entries {
                let (coefficient, factors) =
                    single(&symbolic.rows[r][c]).expect("the pivot's row and column are monomials");
                for factor in factors {
                    let entry = SignedEntry {
                        row: r,
                        col: c,
                        sign: coefficient.signum(),
                    };
                    match *factor {
                        Factor::Sin(k) if k != 2 => (sine, angle) = (Some(entry), k),
                        Factor::Cos(k) if k != 2 => (cosine, angle) = (Some(entry), k),
                        _ => {}
                    }
                }
            }
            (
                angle,
                OuterFormula {
                    sine: sine.expect("a sine entry"),
                    cosine: cosine.expect("a cosine entry"),
                },
            )
        };
        let (row_angle, row_formula) = formula_of(row_entries);
        let (_, col_formula) = formula_of(col_entries);
        let outer = if row_angle == 1 {
            [row_formula, col_formula]
        } else {
            [col_formula, row_formula]
        };
        Self {
            sequence,
            pivot,
            row_rest: row_entries,
            outer,
        }
    }

    /// θ₁, θ₂, θ₃ (radians) of the rotation matrix `m` by these formulas.
    /// Away from gimbal lock they equal [`crate::rotation::Rotation::euler`]'s angles.
    #[must_use]
    pub fn evaluate(&self, m: &DMat3) -> [f64; 3] {
        let [(r1, c1), (r2, c2)] = self.row_rest;
        let rest = m.row(r1)[c1].hypot(m.row(r2)[c2]);
        let pivot = self.pivot.value(m);
        let middle = if self.sequence.is_proper() {
            rest.atan2(pivot)
        } else {
            pivot.atan2(rest)
        };
        let outer = |f: &OuterFormula| f.sine.value(m).atan2(f.cosine.value(m));
        [outer(&self.outer[0]), middle, outer(&self.outer[1])]
    }

    /// The formulas as text, θ₁, θ₂, θ₃ in that order.
    #[must_use]
    pub fn texts(&self) -> [String; 3] {
        const SUB: [char; 4] = ['₀', '₁', '₂', '₃'];
        let [(r1, c1), (r2, c2)] = self.row_rest;
        let root = format!(
            "√(r{}{}² + r{}{}²)",
            SUB[r1 + 1],
            SUB[c1 + 1],
            SUB[r2 + 1],
            SUB[c2 + 1]
        );
        let middle = if self.sequence.is_proper() {
            format!("θ₂ = atan2({root}, {})", self.pivot.text())
        } else {
            format!("θ₂ = atan2({}, {root})", self.pivot.text())
        };
        let outer = |k: u8, f: &OuterFormula| {
            format!(
                "θ{} = atan2({}, {})",
                SUB[usize::from(k)],
                f.sine.text(),
                f.cosine.text()
            )
        };
        [outer(1, &self.outer[0]), middle, outer(3, &self.outer[1])]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::Rotation;

    #[test]
    fn formulas_agree_with_the_conversion_away_from_lock() {
        let angles: [[f64; 3]; 3] = [[0.37, -1.21, 2.44], [-2.9, 0.4, 0.05], [1.0, 1.5, -3.0]];
        for seq in EulerSequence::ALL {
            let formulas = RecoveryFormulas::of(seq);
            for a in angles {
                // Bring the middle angle into this convention's range first.
                let a = if seq.is_proper() {
                    [a[0], a[1].abs(), a[2]]
                } else {
                    a
                };
                let rotation = Rotation::from_euler(seq, a).expect("finite");
                let expected = rotation.euler(seq).angles_rad;
                let got = formulas.evaluate(&rotation.matrix());
                for (g, e) in got.iter().zip(expected) {
                    assert!((g - e).abs() < 1e-12, "{seq}: {got:?} vs {expected:?}");
                }
            }
        }
    }

    #[test]
    fn proper_euler_reads_the_cosine_entry() {
        let f = RecoveryFormulas::of(EulerSequence::parse("ZXZ").expect("valid"));
        assert_eq!(f.texts()[1], "θ₂ = atan2(√(r₃₁² + r₃₂²), r₃₃)");
    }

    #[test]
    fn at_lock_the_outer_formulas_read_zero_over_zero() {
        let seq = EulerSequence::parse("XYZ").expect("valid");
        let m = seq.matrix([0.3, std::f64::consts::FRAC_PI_2, 0.2]);
        let f = RecoveryFormulas::of(seq);
        for outer in f.outer {
            assert!(outer.sine.value(&m).abs() < 1e-15 && outer.cosine.value(&m).abs() < 1e-15);
        }
    }
}
