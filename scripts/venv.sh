#!/usr/bin/env bash
# Makes sure <repo>/.venv exists and matches requirements.txt.
# (Another venv: VENV_DIR=<dir> REQUIREMENTS=<file> VENV_IMPORTS="a, b", as
# scripts/bench-mujoco.sh does for .venv-mujoco.)
#
# The venv is (re)built when it is missing, broken, or when the sha256 of
# requirements.txt (and the Python version) differs from the one stored in
# .venv/.requirements.sha256 by the last successful install. The stamp is
# written only after pip succeeded, so an interrupted install is redone.
# Python: $PYTHON if set, else python3 (3.11 or newer: the project's one
# supported range, `requires-python` in python/pyproject.toml).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

PYTHON="${PYTHON:-python3}"
VENV="$ROOT/${VENV_DIR:-.venv}"
REQ="${REQUIREMENTS:-requirements.txt}"
IMPORTS="${VENV_IMPORTS:-fmpy, pytest, numpy}"
STAMP="$VENV/.requirements.sha256"
NAME="$(basename "$VENV")"

if ! command -v "$PYTHON" >/dev/null 2>&1; then
    echo "venv.sh: $PYTHON not found (set PYTHON=...)" >&2
    exit 1
fi
if ! "$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 11))'; then
    echo "venv.sh: $PYTHON is older than 3.11 (the supported range is Python >= 3.11)" >&2
    exit 1
fi

want="$( { cat "$REQ"; "$PYTHON" -c 'import sys; print(sys.version)'; } | sha256sum | cut -d' ' -f1)"
have="$(cat "$STAMP" 2>/dev/null || true)"

if [[ "$want" == "$have" ]] && "$VENV/bin/python" -c "import $IMPORTS" >/dev/null 2>&1; then
    echo "venv.sh: $NAME is up to date with $REQ"
    exit 0
fi

echo "venv.sh: creating $NAME from $REQ with $("$PYTHON" --version)"
rm -rf "$VENV"
"$PYTHON" -m venv "$VENV"
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-input \
    -r "$REQ"
"$VENV/bin/python" -c "import $IMPORTS"
echo "$want" >"$STAMP"
echo "venv.sh: $NAME ready"
