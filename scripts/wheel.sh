#!/usr/bin/env bash
# Builds the wheel of the Python package blindgrasp_cosim (python/) with the FMUs
# bundled as package data, so that `pip install <wheel>` is all a user needs:
#
#   <target dir>/wheels/blindgrasp_cosim-<version>-py3-none-any.whl
#
# (<target dir> = ${CARGO_TARGET_DIR:-<repo>/target}). The FMUs are taken from
# $FMU_DIR (default <target dir>/fmu, written by `cargo xtask fmu`):
#   BlindGraspController.fmu, HandObjectPlant.fmu          FMI 3.0   (required)
#   fmi2/BlindGraspController.fmu, fmi2/HandObjectPlant.fmu FMI 2.0  (required)
#   BlindGraspPaper.ssp                                    SSP 1.0   (required)
#   BlindGraspPaper-*.ssp                                  SSP variants, if any
# (ClockedGain.fmu, the FMI layer's test fixture, is not a user's and stays out.)
# Whatever platforms' binaries the FMUs hold, they are copied as they are.
#
# Nothing is written into python/: the package is staged in
# <target dir>/wheel-build/ and built there with pip + setuptools of the
# project's .venv (requirements.txt pins setuptools), offline
# (--no-index --no-deps --no-build-isolation). The wheel is reproducible: the
# same sources and FMUs give the same bytes (file modes normalised, zip times
# from SOURCE_DATE_EPOCH, default 315532800 = 1980-01-01 as in the FMU zips).
# Works from any directory; honours CARGO_TARGET_DIR and FMU_DIR.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# A relative CARGO_TARGET_DIR is taken from the caller's directory, as cargo does.
if [[ -n "${CARGO_TARGET_DIR:-}" ]]; then
    CARGO_TARGET_DIR="$(mkdir -p "$CARGO_TARGET_DIR" && cd "$CARGO_TARGET_DIR" && pwd)"
fi
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
FMU_DIR="${FMU_DIR:-$TARGET/fmu}"
[[ -d "$FMU_DIR" ]] || {
    echo "wheel.sh: no FMU directory $FMU_DIR: build the FMUs with \`cargo xtask fmu\` (or set FMU_DIR)" >&2
    exit 1
}
FMU_DIR="$(cd "$FMU_DIR" && pwd)"
PY="$ROOT/.venv/bin/python"
STAGE="$TARGET/wheel-build"
OUT="$TARGET/wheels"

fail() { echo "wheel.sh: $*" >&2; exit 1; }

[[ -x "$PY" ]] || fail "no $PY: create the project's venv with scripts/venv.sh"
# setuptools builds wheels by itself from 70.1 on (before, it needed the `wheel` package)
"$PY" - <<'EOF' || fail "the .venv's setuptools cannot build this wheel: requirements.txt pins the one it needs; run scripts/venv.sh"
import sys
try:
    import setuptools
    from setuptools.command import bdist_wheel  # noqa: F401
except ImportError as e:
    sys.exit(f"wheel.sh: {e}")
v = tuple(int(x) for x in setuptools.__version__.split(".")[:2])
if v < (77, 0):
    sys.exit(f"wheel.sh: setuptools {setuptools.__version__} is older than 77")
EOF

# -- the files to bundle: required ones first, a missing one is an error ----------------
required=(BlindGraspController.fmu HandObjectPlant.fmu
          fmi2/BlindGraspController.fmu fmi2/HandObjectPlant.fmu
          BlindGraspPaper.ssp)
missing=()
for f in "${required[@]}"; do
    [[ -f "$FMU_DIR/$f" ]] || missing+=("$FMU_DIR/$f")
done
if ((${#missing[@]})); then
    printf 'wheel.sh: missing: %s\n' "${missing[@]}" >&2
    fail "build the FMUs with \`cargo xtask fmu\` (FMU_DIR=$FMU_DIR)"
fi
bundle=("${required[@]}")
shopt -s nullglob
for f in "$FMU_DIR"/BlindGraspPaper-*.ssp; do
    bundle+=("$(basename "$f")")
done
shopt -u nullglob

# -- stage a copy of the package (python/ stays untouched) ------------------------------
rm -rf "$STAGE"
mkdir -p "$STAGE/src/blindgrasp_cosim/fmus/fmi2" "$STAGE/dist" "$OUT"
install -m 644 "$ROOT/python/pyproject.toml" "$ROOT/python/README.md" "$STAGE/src/"
install -m 644 "$ROOT/LICENSE.txt" "$STAGE/src/LICENSE.txt"
for f in "$ROOT"/python/blindgrasp_cosim/*.py; do
    install -m 644 "$f" "$STAGE/src/blindgrasp_cosim/"
done
for f in "${bundle[@]}"; do
    install -m 644 "$FMU_DIR/$f" "$STAGE/src/blindgrasp_cosim/fmus/$f"
done
# the MuJoCo plant and its shipped scenes (the side-by-side needs a checkout's
# blindgrasp_campaign, so it stays out)
mkdir -p "$STAGE/src/blindgrasp_mujoco/scenes"
for f in "$ROOT"/python/blindgrasp_mujoco/*.py; do
    [[ "$(basename "$f")" == sidebyside.py ]] && continue
    install -m 644 "$f" "$STAGE/src/blindgrasp_mujoco/"
done
for f in "$ROOT"/python/blindgrasp_mujoco/scenes/*.json; do
    install -m 644 "$f" "$STAGE/src/blindgrasp_mujoco/scenes/"
done

# -- build ---------------------------------------------------------------------------------
export SOURCE_DATE_EPOCH="${SOURCE_DATE_EPOCH:-315532800}"
export PYTHONDONTWRITEBYTECODE=1
(
    cd "$STAGE/src"
    umask 022
    "$PY" -m pip wheel --quiet --no-index --no-deps --no-build-isolation \
        --disable-pip-version-check --no-cache-dir --wheel-dir "$STAGE/dist" .
) || fail "pip wheel failed (staged sources in $STAGE/src)"

shopt -s nullglob
built=("$STAGE"/dist/blindgrasp_cosim-*.whl)
shopt -u nullglob
((${#built[@]} == 1)) || fail "expected one wheel in $STAGE/dist, found ${#built[@]}"
name="$(basename "${built[0]}")"
[[ "$name" == *-py3-none-any.whl ]] || fail "unexpected wheel tag: $name"

# check what went in: every bundled file, byte for byte, and the package's modules
"$PY" - "${built[0]}" "$FMU_DIR" "${bundle[@]}" <<'EOF' || fail "the built wheel does not hold what was staged"
import hashlib, sys, zipfile
whl, fmu_dir, files = sys.argv[1], sys.argv[2], sys.argv[3:]
with zipfile.ZipFile(whl) as z:
    names = set(z.namelist())
    for f in files:
        arc = f"blindgrasp_cosim/fmus/{f}"
        if arc not in names:
            sys.exit(f"wheel.sh: {arc} is not in {whl}")
        with open(f"{fmu_dir}/{f}", "rb") as src:
            if hashlib.sha256(z.read(arc)).digest() != hashlib.sha256(src.read()).digest():
                sys.exit(f"wheel.sh: {arc} differs from {fmu_dir}/{f}")
    for m in ("__init__.py", "bundled.py", "cosim.py", "canbridge.py", "loopbus.py"):
        if f"blindgrasp_cosim/{m}" not in names:
            sys.exit(f"wheel.sh: blindgrasp_cosim/{m} is not in {whl}")
EOF

# publish: replace the previous wheel(s) of the package
rm -f "$OUT"/blindgrasp_cosim-*.whl
mv "${built[0]}" "$OUT/$name"
echo "wheel.sh: $OUT/$name ($(stat -c %s "$OUT/$name") bytes, sha256 $(sha256sum "$OUT/$name" | cut -d' ' -f1))"
echo "wheel.sh: bundled from $FMU_DIR: ${bundle[*]}"
