#!/usr/bin/env bash
# THE test command (README): every test, Rust and Python, with its own set-up.
#
#   0. system libraries (libclang for bindgen; scripts/setup-deps.sh)
#   1. .venv from the pinned requirements.txt (scripts/venv.sh)
#   2. cargo fmt --all --check
#   3. cargo clippy --workspace --all-targets -- -D warnings
#   4. cargo xtask fmu          (release build + <target dir>/fmu/*.fmu;
#                                before cargo test: Rust tests load the FMUs)
#   5. cargo build --workspace (the cdylibs the importer tests load), cargo test --workspace
#   6. scripts/cross-tests.sh (the aarch64 runner and the FMU test suites under
#      qemu-aarch64; clippy of the layer's Windows branch)
#   7. .venv/bin/pytest tests/ (with the Windows host under wine, the aarch64
#      runner under qemu, the wheel in a clean venv)
#
# Stops at the first failing step with a non-zero exit. Works from any
# directory; honours CARGO_TARGET_DIR and FMU_DIR.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# A relative CARGO_TARGET_DIR is taken from the caller's directory, as cargo does.
if [[ -n "${CARGO_TARGET_DIR:-}" ]]; then
    CARGO_TARGET_DIR="$(mkdir -p "$CARGO_TARGET_DIR" && cd "$CARGO_TARGET_DIR" && pwd)"
    export CARGO_TARGET_DIR
fi
cd "$ROOT"

# Each step names the disk left: a full disk otherwise shows up as a wall of
# unrelated test errors (fixtures that cannot unpack an FMU).
# Each also names the time since the command started (the whole must stay under an
# hour on a fresh 2-core machine; the figures say which step grew).
step() {
    printf '\n==> %s   [disk free: %s, %d min %02d s in]\n' "$*" \
        "$(df -h --output=avail "${CARGO_TARGET_DIR:-$ROOT}" 2>/dev/null | tail -1 | tr -d ' ')" \
        $((SECONDS / 60)) $((SECONDS % 60))
}
export FMU_DIR="${FMU_DIR:-${CARGO_TARGET_DIR:-$ROOT/target}/fmu}"
# The FMUs are packaged before the tests run: a test that cannot find one fails.
export REQUIRE_FMUS=1

step "system libraries"
bash scripts/setup-deps.sh --tests

step "python environment"
bash scripts/venv.sh

step "cargo fmt --all --check"
cargo fmt --all --check

step "cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings

step "cargo xtask fmu --check-reproducible"
cargo xtask fmu --check-reproducible

# `cargo test` links the FMU crates' rlibs but does not rebuild their cdylibs,
# which the importer tests load from <target dir>/debug: build them first.
step "cargo build --workspace"
cargo build --workspace

step "cargo test --workspace"
cargo test --workspace

step "cross-platform cargo steps (aarch64 under qemu, Windows clippy)"
bash scripts/cross-tests.sh

step ".venv/bin/pytest tests/ (FMU_DIR=$FMU_DIR)"
.venv/bin/pytest tests/

step "all tests passed"
