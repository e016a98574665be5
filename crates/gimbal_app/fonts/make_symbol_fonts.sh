#!/usr/bin/env bash
# Rebuilds the two small fallback fonts that give egui's default fonts the
# lecture's symbols (subscripts, primes, ᵀ, ‖, arrows, ∈, ⚠, Greek): subsets
# of Debian's DejaVu Sans and DejaVu Sans Mono (fonts-dejavu-core), made with
# fonttools' pyftsubset (pip install fonttools). Run from this folder.
set -euo pipefail
ranges="U+00B0-00B7,U+00D7,U+0391-03C9,U+1D40,U+2010-2027,U+2030-205E,U+2070-209C,U+2190-21FF,U+2200-22FF,U+2C7C,U+26A0"
for face in DejaVuSans DejaVuSansMono; do
  pyftsubset "/usr/share/fonts/truetype/dejavu/$face.ttf" --unicodes="$ranges" \
    --layout-features='' --no-hinting --desubroutinize --output-file="${face}-symbols.ttf"
done
ls -l ./*-symbols.ttf
