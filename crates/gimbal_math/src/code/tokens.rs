//! A library's printing as tokens: numbers, words, quoted strings and
//! punctuation, in order. Names such as `mat3x3` or `Float32Array(9)`
//! are words (and a typed array's length is left out), so that their
//! digits are never taken for numbers; `−` (U+2212, as slides print it)
//! is a minus.

/// One token of a printing.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Token {
    /// A number as written.
    Number(f64),
    /// A name: `mat3x3`, `Quaternion`, `i`, `nan`.
    Word(String),
    /// A quoted string: an Euler order such as `'XYZ'`.
    Quoted(String),
    /// Any other character that is not white space: `(`, `,`, `{`, `+`.
    Mark(char),
}

/// The tokens of `text`.
pub(crate) fn tokens(text: &str) -> Vec<Token> {
    let chars: Vec<char> = text
        .chars()
        .map(|c| if c == '−' { '-' } else { c })
        .collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let starts_number = c.is_ascii_digit()
            || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit))
            || ((c == '-' || c == '+')
                && chars
                    .get(i + 1)
                    .is_some_and(|n| n.is_ascii_digit() || *n == '.'));
        if c.is_whitespace() {
            i += 1;
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Token::Word(chars[start..i].iter().collect()));
        } else if c == '\'' || c == '"' {
            let start = i + 1;
            i = start;
            while i < chars.len() && chars[i] != c {
                i += 1;
            }
            out.push(Token::Quoted(
                chars[start..i.min(chars.len())].iter().collect(),
            ));
            i += 1;
        } else if starts_number {
            let start = i;
            i += 1;
            while i < chars.len() {
                let n = chars[i];
                let exponent_sign = (n == '-' || n == '+') && matches!(chars[i - 1], 'e' | 'E');
                let exponent = (n == 'e' || n == 'E')
                    && chars
                        .get(i + 1)
                        .is_some_and(|d| d.is_ascii_digit() || *d == '-' || *d == '+');
                if n.is_ascii_digit() || n == '.' || exponent_sign || exponent {
                    i += 1;
                } else {
                    break;
                }
            }
            let text: String = chars[start..i].iter().collect();
            match text.parse::<f64>() {
                Ok(value) => out.push(Token::Number(value)),
                Err(_) => out.push(Token::Word(text)),
            }
        } else {
            out.push(Token::Mark(c));
            i += 1;
        }
    }
    drop_typed_array_length(out)
}

/// `Float32Array(9) [ … ]`, as node prints a typed array: the `(9)` is its
/// length, not a number of the rotation.
fn drop_typed_array_length(mut tokens: Vec<Token>) -> Vec<Token> {
    if let [
        Token::Word(name),
        Token::Mark('('),
        Token::Number(_),
        Token::Mark(')'),
        ..,
    ] = tokens.as_slice()
        && name.ends_with("Array")
    {
        tokens.drain(1..4);
    }
    tokens
}

#[cfg(test)]
mod tests {
    use super::*;

    fn numbers(text: &str) -> Vec<f64> {
        tokens(text)
            .into_iter()
            .filter_map(|t| match t {
                Token::Number(v) => Some(v),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn names_keep_their_digits_and_numbers_their_exponents() {
        assert_eq!(
            numbers("dmat3x3((1.5, -2e-3, 0), (1E+2, .5, −0.25))"),
            [1.5, -0.002, 0.0, 100.0, 0.5, -0.25]
        );
        assert_eq!(
            numbers("Float32Array(4) [ 0, 1, 0, 0 ]"),
            [0.0, 1.0, 0.0, 0.0]
        );
        assert_eq!(numbers("-0.132431i + 0.119647j"), [-0.132431, 0.119647]);
        assert_eq!(
            tokens("[-0.2,0.3,0.5,\"ZYX\"]")[7],
            Token::Quoted("ZYX".into())
        );
        assert_eq!(tokens("nan")[0], Token::Word("nan".into()));
    }
}
