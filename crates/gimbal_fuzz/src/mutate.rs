//! Mutations for the tests' short pass: the kinds libFuzzer starts with
//! (bytes flipped, inserted, removed, duplicated; pieces of other inputs
//! spliced in; tokens of the grammar inserted), from a fixed seed, so that a
//! failure repeats.

/// Pieces of every door's grammar: mutations that insert them reach past
/// the first check of a parser.
const TOKENS: &[&str] = &[
    "euler:",
    "ZYX",
    "zxz",
    "quat:",
    "axis:",
    "rotvec:",
    "matrix:",
    "translate:",
    "scale:",
    "shearz:",
    "rotx:",
    " * ",
    "lesson=",
    "rotation=",
    "&",
    "=",
    "#",
    "%",
    "%FF",
    ",",
    ".",
    "-",
    "e308",
    "e-320",
    "1e999",
    "NaN",
    "inf",
    "0",
    "90",
    "180",
    "−",
    "\u{0}",
    "\n",
    "\"",
    "{",
    "}",
    "[",
    "]",
    ":",
    "\"gimbal_scene\":1",
    "\"state\":{",
    "exercise=",
    "seed=",
    "student,link,answer\n",
    "\"round\":",
    "gimbal/v1/",
    "/presence/",
    "/answers/",
    "t=",
    "ghosts=",
    "decimals=",
    "stack=",
    "camera=",
    "lang=de",
];

/// A small, fast, seeded generator (xorshift64*).
pub struct Mutator(u64);

impl Mutator {
    /// Seeded: the same seed mutates the same way.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self(seed | 1)
    }

    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// A number below `n` (`n` > 0).
    fn below(&mut self, n: usize) -> usize {
        usize::try_from(self.next() % n as u64).unwrap_or(0)
    }

    /// `input` changed by one to eight mutations, some drawing on `pool`.
    #[must_use]
    pub fn mutate(&mut self, input: &[u8], pool: &[Vec<u8>]) -> Vec<u8> {
        let mut out = input.to_vec();
        for _ in 0..=self.below(8) {
            let at = self.below(out.len() + 1);
            match self.below(7) {
                0 if !out.is_empty() => {
                    let i = self.below(out.len());
                    out[i] ^= 1 << self.below(8);
                }
                1 => out.insert(at, self.next() as u8),
                2 if at < out.len() => {
                    let end = (at + 1 + self.below(8)).min(out.len());
                    out.drain(at..end);
                }
                3 => {
                    let token = TOKENS[self.below(TOKENS.len())].as_bytes();
                    out.splice(at..at, token.iter().copied());
                }
                4 if !pool.is_empty() => {
                    let other = &pool[self.below(pool.len())];
                    let from = self.below(other.len() + 1);
                    let end = (from + self.below(32)).min(other.len());
                    out.splice(at..at, other[from..end].iter().copied());
                }
                5 if at < out.len() => {
                    let end = (at + 1 + self.below(16)).min(out.len());
                    let piece = out[at..end].to_vec();
                    out.splice(at..at, piece);
                }
                _ => {
                    let digit = b"0123456789.-e,"[self.below(14)];
                    out.insert(at, digit);
                }
            }
        }
        out
    }
}
