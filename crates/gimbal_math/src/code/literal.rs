//! Numbers as code: every digit, in each language's spelling.

use glam::DMat3;

/// Every digit of `v` (the shortest text that reads back as the same
/// `f64`), `-0` as `0`, and a `.0` on whole numbers, so that it is a
/// floating-point literal in C++, JavaScript, Python, Rust, GLSL and WGSL.
pub(crate) fn literal(v: f64) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    format!("{v:?}")
}

/// `values` as literals joined by `, `.
pub(crate) fn literals(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| literal(*v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `values` as C# `float` literals (`0.5f`), joined by `, `.
pub(crate) fn float_literals(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{}f", literal(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The nine entries of `m` column by column.
pub(crate) fn columns(m: &DMat3) -> [f64; 9] {
    m.to_cols_array()
}

/// The nine entries of `m` row by row.
pub(crate) fn rows(m: &DMat3) -> [f64; 9] {
    m.transpose().to_cols_array()
}

/// The sixteen entries of `m`'s homogeneous 4 × 4 (no translation), row by row.
pub(crate) fn rows4(m: &DMat3) -> [f64; 16] {
    glam::DMat4::from_mat3(*m).transpose().to_cols_array()
}

/// The sixteen entries of `m`'s homogeneous 4 × 4, column by column.
pub(crate) fn columns4(m: &DMat3) -> [f64; 16] {
    glam::DMat4::from_mat3(*m).to_cols_array()
}

/// `values` in rows of `width`, each row `open … close`, rows joined by `between`.
pub(crate) fn grouped(
    values: &[f64],
    width: usize,
    open: &str,
    close: &str,
    between: &str,
) -> String {
    values
        .chunks(width)
        .map(|row| format!("{open}{}{close}", literals(row)))
        .collect::<Vec<_>>()
        .join(between)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_are_floats_with_every_digit() {
        assert_eq!(literal(1.0), "1.0");
        assert_eq!(literal(-0.0), "0.0");
        assert_eq!(literal(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(literal(1e-20), "1e-20");
        assert_eq!(float_literals(&[0.5, -1.0]), "0.5f, -1.0f");
    }
}
