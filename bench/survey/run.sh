#!/bin/bash
# Robustness survey of matmesh's medial axis engine (font glyphs as SVG, CAD plates as DXF).
# usage: bench/survey/run.sh /path/to/matmesh [OUTDIR]
#   OUTDIR defaults to $SURVEY_DIR/runs/<date-time> (SURVEY_DIR: build-survey/ at the project root); it gets
#   results/{glyphs,plates}.tsv, results/summary.txt, results/judged.tsv, results/reduced/ and repro/
#   (README.md + reduced reproducers + handmade/).
# Inputs are generated once (deterministic: same fonts, same seeds) into $SURVEY_DIR/inputs: about 2,900
# glyphs of 7 DejaVu fonts as SVG, 360 CAD plates as DXF (fillets, slots, holes near the tolerance). Takes
# about 3 minutes. Not part of the test run (it needs the fonts and Python packages below).
# Needs /usr/bin/python3 with fontTools, numpy and shapely and the DejaVu fonts (Debian: python3-fonttools
# python3-numpy python3-shapely fonts-dejavu-core fonts-dejavu-extra).
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 /path/to/matmesh [OUTDIR]" >&2; exit 2; }
BIN="$(readlink -f "$1")"
[ -x "$BIN" ] || { echo "not executable: $1" >&2; exit 2; }
SURVEY_DIR="${SURVEY_DIR:-$HERE/../../build-survey}"
OUT="${2:-$SURVEY_DIR/runs/$(date +%Y%m%d-%H%M%S)}"
PY=/usr/bin/python3
JOBS="${JOBS:-2}"           # never more than 2 on this machine
TIMEOUT="${TIMEOUT:-60}"
IN="$SURVEY_DIR/inputs"
export SURVEY_INPUTS="$IN"
mkdir -p "$OUT/results"
if [ ! -f "$IN/glyphs/manifest.tsv" ]; then "$PY" "$HERE/gen_glyphs.py" "$IN/glyphs"; fi
if [ ! -f "$IN/plates/manifest.tsv" ]; then "$PY" "$HERE/gen_plates.py" "$IN/plates" 360 1; fi
echo "binary: $BIN" | tee "$OUT/results/binary.txt"
echo "== glyphs ($(($(wc -l < "$IN/glyphs/manifest.tsv") - 1)) files)"
"$PY" "$HERE/runner.py" "$BIN" "$OUT/results/glyphs.tsv" "$IN/glyphs/manifest.tsv" --jobs "$JOBS" --timeout "$TIMEOUT"
echo "== plates ($(($(wc -l < "$IN/plates/manifest.tsv") - 1)) files)"
"$PY" "$HERE/runner.py" "$BIN" "$OUT/results/plates.tsv" "$IN/plates/manifest.tsv" --jobs "$JOBS" --timeout "$TIMEOUT"
"$PY" "$HERE/analyze.py" "$OUT/results" "$IN" > /dev/null
"$PY" "$HERE/make_repros.py" "$BIN" "$OUT/results" "$OUT/repro" > /dev/null
"$PY" "$HERE/make_handmade.py" "$BIN" "$OUT/repro/handmade" > /dev/null
cat "$OUT/results/summary.txt"
echo "results: $OUT/results   reproducers: $OUT/repro/README.md, $OUT/repro/handmade/README.md"
