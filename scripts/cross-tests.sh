#!/usr/bin/env bash
# The cargo side of the cross-platform checks (issue #26), for scripts/test.sh
# (before pytest: tests/test_aarch64.py uses the aarch64 grasp-runner built here;
# tests/test_windows.py builds its own C hosts):
#
#   1. aarch64-unknown-linux-gnu: grasp-runner --release, the binary
#      tests/test_aarch64.py runs under qemu against the packaged FMUs;
#   2. aarch64-unknown-linux-gnu: the FMU crates' cdylibs, then their test
#      suites (the ones that load a cdylib through fmu/testkit) under
#      qemu-aarch64 (the runner of .cargo/config.toml), both --release: they
#      share the runner's dependencies (clarabel, nalgebra, fmi...) instead
#      of a second, debug build of them;
#   3. x86_64-pc-windows-gnu: clippy of fmi-layer (its Windows branch, DllMain),
#      allegro-can (the UDP bus's WSAPoll, the SocketCAN refusal) and grasp-master
#      (Ctrl-C through SetConsoleCtrlHandler);
#   4. x86_64-pc-windows-gnu: grasp-runner --release, the binary
#      tests/test_windows_runner.py runs under wine64 (HIL against the emulator,
#      the paper co-simulation against the Linux runner's CSV).
#
# The release cross builds of the FMUs themselves are `cargo xtask fmu`'s.
# Needs (Debian): gcc-aarch64-linux-gnu, libc6-dev-arm64-cross, qemu-user,
# gcc-mingw-w64-x86-64, libclang-dev (bindgen of fmi-sys, also for Windows: it
# takes mm_malloc.h from mingw-w64 gcc's own include directory, see below); rustup targets
# aarch64-unknown-linux-gnu and x86_64-pc-windows-gnu.
#
# Skipped under qemu (SKIP below):
# - load_unload_cycles_keep_memory_flat (5 crates) and clocked-gain's
#   instantiate_free_1000_times_and_8_threads_without_growth: they measure the
#   resident set, which qemu-user's cache of translated code inflates (about
#   45 KB a dlopen; +2.2 MB for the 8 threads' second round, limit 2 MB); the
#   guest's heap stays flat: tests/test_aarch64.py checks the aarch64
#   libraries' load/unload cycles on glibc's heap (mallinfo2) instead;
# - plant-fmi2's fmi_crate_loads_both_fmi2_builds_and_closes_the_loop: FMI 2.0
#   names no aarch64 Linux platform (the fmi crate looks in binaries/linux64/,
#   which holds the x86_64 build).
# Works from any directory; honours CARGO_TARGET_DIR.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ -n "${CARGO_TARGET_DIR:-}" ]]; then
    CARGO_TARGET_DIR="$(mkdir -p "$CARGO_TARGET_DIR" && cd "$CARGO_TARGET_DIR" && pwd)"
    export CARGO_TARGET_DIR
fi
cd "$ROOT"

step() { printf '\n==> %s\n' "$*"; }
need() {
    command -v "$1" >/dev/null 2>&1 || { echo "cross-tests.sh: $1 not found: install the Debian package $2" >&2; exit 1; }
}
need aarch64-linux-gnu-gcc gcc-aarch64-linux-gnu
need qemu-aarch64 qemu-user
need x86_64-w64-mingw32-gcc gcc-mingw-w64-x86-64
SYSROOT=/usr/aarch64-linux-gnu
[[ -e "$SYSROOT/lib/ld-linux-aarch64.so.1" ]] || {
    echo "cross-tests.sh: $SYSROOT/lib/ld-linux-aarch64.so.1 missing: install libc6-dev-arm64-cross" >&2
    exit 1
}
for t in aarch64-unknown-linux-gnu x86_64-pc-windows-gnu; do
    rustup target list --installed 2>/dev/null | grep -qx "$t" || {
        echo "cross-tests.sh: rustup target $t missing: rustup target add $t" >&2
        exit 1
    }
done

export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
# bindgen (fmi-sys) parses the C headers for the target: the cross sysroot's
export BINDGEN_EXTRA_CLANG_ARGS_aarch64_unknown_linux_gnu="${BINDGEN_EXTRA_CLANG_ARGS_aarch64_unknown_linux_gnu:---sysroot=$SYSROOT}"
# for Windows, libclang reads mingw-w64's headers, whose malloc.h includes the
# compiler's mm_malloc.h, which libclang does not find on its own
export BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu="${BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu:--isystem $(x86_64-w64-mingw32-gcc -print-file-name=include)}"

ARM=aarch64-unknown-linux-gnu
SKIP=(--skip load_unload_cycles_keep_memory_flat
      --skip instantiate_free_1000_times_and_8_threads_without_growth
      --skip fmi_crate_loads_both_fmi2_builds_and_closes_the_loop)
FMU_CRATES=(-p clocked-gain-fmu -p blind-grasp-controller-fmu -p hand-object-plant-fmu
            -p blind-grasp-controller-fmi2 -p hand-object-plant-fmi2)

t0=$SECONDS
step "$ARM: cargo build --release -p grasp-runner (for tests/test_aarch64.py)"
cargo build --release --target "$ARM" -p grasp-runner

step "$ARM: cargo build --release ${FMU_CRATES[*]} (the cdylibs the tests load)"
cargo build --release --target "$ARM" "${FMU_CRATES[@]}"

step "$ARM: cargo test --release ${FMU_CRATES[*]} under qemu-aarch64"
cargo test --release --no-fail-fast --target "$ARM" "${FMU_CRATES[@]}" -- "${SKIP[@]}"

WIN=x86_64-pc-windows-gnu
step "$WIN: cargo clippy -p fmi-layer -p allegro-can -p grasp-master -- -D warnings"
cargo clippy --target "$WIN" -p fmi-layer -p allegro-can -p grasp-master -- -D warnings

step "$WIN: cargo build --release -p grasp-runner (for tests/test_windows_runner.py)"
t1=$SECONDS
cargo build --release --target "$WIN" -p grasp-runner
echo "the Windows runner: $((SECONDS - t1)) s"

step "cross tests passed ($((SECONDS - t0)) s)"
