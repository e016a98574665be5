#!/usr/bin/env bash
# Rebuilds Gimbal's two fonts: subsets of DejaVu Sans and DejaVu Sans Mono
# (Debian's fonts-dejavu-core) cut to what a mathematics lab shows — Latin-1
# (German included), the Greek letters, the punctuation a text uses (dashes,
# quotes, primes, ‖), super- and subscripts (ᵀ and ᵢ ᵣ ᵤ ᵥ ᵦ ᵧ ᵨ ᵩ ᵪ too),
# ℝ ℕ ℤ ℚ ℂ, the simple arrows, the operators a lecture on rotations writes
# (∈ ∉ ∑ ∏ ∫ √ ∞ ≈ ≠ ≤ ≥ ⊂ ⊥ ⊗ ⋅ …), brackets, a few geometric shapes
# (▲ ▼ ○ ●), ⚠ ✓ ✗ and ⟨ ⟩ — with fonttools' pyftsubset (pip install
# fonttools). Every glyph costs bytes that 300 students download at once:
# add one when a text needs it (tests/glyphs.rs fails until the font has
# it). Cut from whole Unicode blocks to these lists, the two fonts shrank
# from 79 KB to 45 KB gzip (MATH, which egui does not read, dropped too).
# The monospace face, for numbers, specs and code, keeps less: ASCII and
# Latin-1, Greek, punctuation, super- and subscripts and the operators; egui
# falls back to the proportional face for anything else (`src/words/fonts.rs`).
# No emoji: egui's default fonts (about 0.78 MB gzip) are not shipped.
# Run from this folder; the outputs are committed.
set -euo pipefail
src=/usr/share/fonts/truetype/dejavu
# The letters, upper and lower case, and the variants ϑ ϕ ϵ.
greek="U+0391-03A1,U+03A3-03A9,U+03B1-03C9,U+03D1,U+03D5,U+03F5"
# Spaces, dashes, ‖, quotes (German „“ too), • † ‡, …, ‰, primes, ‹ ›, ⁄.
punct="U+2002-200B,U+2010-2016,U+2018-201E,U+2020-2022,U+2026,U+2030,U+2032-2034,U+2039-203A,U+2044,U+205F"
# The operators a number, a spec or a formula may hold.
ops="U+2200,U+2202-2203,U+2206-2209,U+220B,U+220F,U+2211-2213,U+2215,U+2217-221A,U+221D-2220,U+2223-222B,U+2245,U+2248,U+2260-2261,U+2264-2265,U+2282-2283,U+2286-2287,U+2295,U+2297,U+22A5,U+22C5,U+22EF"
ranges="U+0020-007E,U+00A0-00FF,$greek,U+1D40,U+1D62-1D6A,$punct,U+2070-209F,U+2102,U+2115,U+211A,U+211D,U+2124,U+2190-2199,U+21A6,U+21D0-21D5,$ops,U+2308-230B,U+25A0-25A1,U+25B2-25BD,U+25C6-25CF,U+26A0,U+2713-2717,U+27E6-27E9,U+2C7C,U+FFFD"
mono_ranges="U+0020-007E,U+00A0-00FF,$greek,U+1D40,U+1D62-1D6A,$punct,U+2070-209F,$ops,U+FFFD"
for face in DejaVuSans DejaVuSansMono; do
  face_ranges=$ranges
  [ "$face" = DejaVuSansMono ] && face_ranges=$mono_ranges
  pyftsubset "$src/$face.ttf" --unicodes="$face_ranges" --layout-features='kern' \
    --no-hinting --desubroutinize --drop-tables+=FFTM,MATH --output-file="$face-gimbal.ttf"
done
ls -l ./*-gimbal.ttf
