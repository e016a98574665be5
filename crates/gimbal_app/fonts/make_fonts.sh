#!/usr/bin/env bash
# Rebuilds Gimbal's two fonts: subsets of DejaVu Sans and DejaVu Sans Mono
# (Debian's fonts-dejavu-core) cut to what a mathematics lab shows — Latin-1
# (German included), Greek, punctuation, super- and subscripts, letterlike
# symbols, the simple arrows, all mathematical operators, brackets and a
# few geometric shapes (▲ ▼ ○ ●), ⚠ ✓ ✗ and ⟨ ⟩ — with fonttools'
# pyftsubset (pip install fonttools). Every range costs bytes that 300
# students download at once: add one when a text needs it (tests/glyphs.rs
# says so).
# The monospace face, for numbers, specs and code, keeps less: ASCII and
# Latin-1, Greek, punctuation, super- and subscripts and the operators; egui
# falls back to the proportional face for anything else (`src/words/fonts.rs`).
# No emoji: egui's default fonts (about 0.78 MB gzip) are not shipped.
# Run from this folder; the outputs are committed.
set -euo pipefail
src=/usr/share/fonts/truetype/dejavu
ranges="U+0020-007E,U+00A0-00FF,U+0370-03FF,U+1D2C-1D6A,U+2000-206F,U+2070-209F,U+2100-214F,U+2190-21AF,U+21D0-21D5,U+2200-22FF,U+2308-230B,U+2329-232A,U+25A0-25A1,U+25B2-25BD,U+25C6-25CF,U+26A0,U+2713-2717,U+27E6-27EF,U+2C7C,U+FFFD"
# The operators a number, a spec or a formula in monospace may hold.
ops="U+2202,U+2206-2209,U+220F,U+2211-2213,U+2215,U+2217-221A,U+221E,U+2220,U+2223-2227,U+222B,U+2245,U+2248,U+2260-2261,U+2264-2265,U+2282-2283,U+2295,U+2297,U+22A5,U+22C5,U+22EF"
mono_ranges="U+0020-007E,U+00A0-00FF,U+0370-03FF,U+1D2C-1D6A,U+2000-206F,U+2070-209F,$ops,U+FFFD"
for face in DejaVuSans DejaVuSansMono; do
  face_ranges=$ranges
  [ "$face" = DejaVuSansMono ] && face_ranges=$mono_ranges
  pyftsubset "$src/$face.ttf" --unicodes="$face_ranges" --layout-features='kern' \
    --no-hinting --desubroutinize --drop-tables+=FFTM --output-file="$face-gimbal.ttf"
done
ls -l ./*-gimbal.ttf
