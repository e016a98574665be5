#!/usr/bin/env bash
# Rebuilds Gimbal's two fonts: subsets of DejaVu Sans and DejaVu Sans Mono
# (Debian's fonts-dejavu-core) cut to what a mathematics lab shows — Latin
# with German, Greek, punctuation, super- and subscripts, letterlike
# symbols, arrows, mathematical operators, technical and geometric shapes,
# ⚠ ✓ ✗ and ⟨ ⟩ — with fonttools' pyftsubset (pip install fonttools).
# The monospace face, for numbers, specs and code, keeps less: ASCII and
# Latin-1, Greek, punctuation, super- and subscripts and the operators; egui
# falls back to the proportional face for anything else (`src/fonts.rs`).
# No emoji: egui's default fonts (about 0.78 MB gzip) are not shipped.
# Run from this folder; the outputs are committed.
set -euo pipefail
src=/usr/share/fonts/truetype/dejavu
ranges="U+0020-007E,U+00A0-017F,U+0370-03FF,U+1D2C-1D6A,U+2000-206F,U+2070-209F,U+2100-214F,U+2190-21FF,U+2200-22FF,U+2300-23FF,U+25A0-25FF,U+26A0,U+2713-2717,U+27E6-27EF,U+2C7C,U+FFFD"
mono_ranges="U+0020-007E,U+00A0-00FF,U+0370-03FF,U+1D2C-1D6A,U+2000-206F,U+2070-209F,U+2200-22FF,U+FFFD"
for face in DejaVuSans DejaVuSansMono; do
  face_ranges=$ranges
  [ "$face" = DejaVuSansMono ] && face_ranges=$mono_ranges
  pyftsubset "$src/$face.ttf" --unicodes="$face_ranges" --layout-features='kern' \
    --no-hinting --desubroutinize --drop-tables+=FFTM --output-file="$face-gimbal.ttf"
done
ls -l ./*-gimbal.ttf
