#!/usr/bin/env bash
# Makes sure the system libraries the build needs are present, so that both
# commands (scripts/paper.sh, scripts/test.sh) work on a fresh machine.
#
# The one system library: libclang, which bindgen in the `fmi-sys` crate (the
# FMI importer of the Rust runner) loads at build time. fmi-sys 0.x has no
# option for pre-generated bindings, so libclang cannot be avoided. Found when
# any of these holds:
#   - $LIBCLANG_PATH points at a directory with libclang*.so*;
#   - the dynamic loader knows a libclang (ldconfig -p);
#   - a Debian libclang-dev / libclang-NN-dev package is installed.
# Otherwise it is installed with apt-get (Debian/Ubuntu): directly as root,
# through sudo (non-interactive) when that works, and else the script stops
# with the command to run.
#
# Also: python3-venv when the Python in use has no venv/ensurepip (Debian's
# system python3 splits them out; a pyenv-built Python has them).
#
# The other platforms of the FMUs (cargo xtask fmu builds each one this
# machine can, and names the others with the reason):
#   - the Rust standard library of each target (`rustup target add`);
#   - Debian's mingw-w64 (gcc-mingw-w64-x86-64), the linker of x86_64-windows;
#   - zig, the linker of the Linux (glibc 2.17) and macOS targets: PyPI's
#     ziglang and cargo-zigbuild, pinned in requirements.txt and installed
#     into .venv by scripts/venv.sh, not here.
# These are tried and, when they cannot be had (no rustup, no root), named
# with what to run; the build then leaves those platforms out.
# With --tests, also what the platform tests run: qemu-user and the aarch64
# cross gcc and libc (the aarch64 runner under qemu), wine64 (the Windows
# host under wine).
set -euo pipefail

# --- Rust targets of the other platforms ------------------------------------------
targets=(aarch64-unknown-linux-gnu x86_64-pc-windows-gnu aarch64-apple-darwin x86_64-apple-darwin)
if command -v rustup >/dev/null 2>&1; then
    installed="$(rustup target list --installed 2>/dev/null || true)"
    want=()
    for t in "${targets[@]}"; do
        grep -qx "$t" <<<"$installed" || want+=("$t")
    done
    if ((${#want[@]})); then
        echo "==> rustup target add ${want[*]}"
        rustup target add "${want[@]}" \
            || echo "setup-deps.sh: warning: rustup target add ${want[*]} failed;" \
                "cargo xtask fmu leaves those platforms out" >&2
    fi
else
    echo "setup-deps.sh: warning: no rustup: the Rust targets ${targets[*]} cannot be" \
        "added; cargo xtask fmu builds only the platforms whose standard library is there" >&2
fi

# libclang itself: libclang.so[.N] or libclang-N.so[.N] (what bindgen loads). Not
# libclang-cpp.so.N, the C++ library that LLVM packages install without libclang.
libclang_in() {
    compgen -G "$1/libclang.so*" >/dev/null || compgen -G "$1/libclang-[0-9]*.so*" >/dev/null
}

have_libclang() {
    if [[ -n "${LIBCLANG_PATH:-}" ]] && libclang_in "$LIBCLANG_PATH"; then
        return 0
    fi
    if command -v ldconfig >/dev/null 2>&1 && ldconfig -p 2>/dev/null | grep -q 'libclang\(-[0-9.]*\)\?\.so'; then
        return 0
    fi
    # (SETUP_DEPS_LLVM_GLOB: where Debian puts libclang; tests point it elsewhere)
    local d
    for d in ${SETUP_DEPS_LLVM_GLOB:-/usr/lib/llvm-*/lib}; do
        [[ -d "$d" ]] && libclang_in "$d" && return 0
    done
    return 1
}

installed_deb() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'
}

packages=()
have_libclang || packages+=(libclang-dev)
# The Windows linker: wanted, not required (without it x86_64-windows is left
# out, and the build says so).
optional=()
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || optional+=(gcc-mingw-w64-x86-64)
# `setup-deps.sh --tests` (scripts/test.sh): also what the tests run:
# Debian's chromium (the replay page test), libtbb12 (Ecos, tests/test_ecos.py),
# and the platform tests' tools.
if [[ "${1:-}" == "--tests" ]]; then
    for p in chromium libtbb12 qemu-user gcc-aarch64-linux-gnu libc6-dev-arm64-cross wine64; do
        installed_deb "$p" || packages+=("$p")
    done
    packages+=("${optional[@]}")
    optional=()
fi
if ! "${PYTHON:-python3}" -c 'import venv, ensurepip' >/dev/null 2>&1; then
    packages+=(python3-venv)
fi

if ((${#packages[@]} == 0 && ${#optional[@]} == 0)); then
    echo "setup-deps.sh: system packages present (libclang, python venv, mingw-w64${1:+, test packages})"
    exit 0
fi

SUDO=()
if [[ "$(id -u)" -ne 0 ]]; then
    if command -v sudo >/dev/null 2>&1 && sudo -n true >/dev/null 2>&1; then
        SUDO=(sudo -n)
    elif ((${#packages[@]} == 0)); then
        echo "setup-deps.sh: warning: cannot install ${optional[*]} (not root, no sudo):" \
            "x86_64-windows is left out of the FMUs; to build it:" >&2
        echo "    sudo apt-get install -y --no-install-recommends ${optional[*]}" >&2
        exit 0
    else
        echo "setup-deps.sh: missing system packages: ${packages[*]}" >&2
        echo "  they are needed to build (libclang: bindgen in the fmi-sys crate)." >&2
        echo "  Install them as root, e.g.:" >&2
        echo "    sudo apt-get install -y --no-install-recommends ${packages[*]}" >&2
        echo "  or point LIBCLANG_PATH at a directory holding libclang.so." >&2
        exit 1
    fi
fi
if ! command -v apt-get >/dev/null 2>&1; then
    if ((${#packages[@]} == 0)); then
        echo "setup-deps.sh: warning: no apt-get: install a mingw-w64 gcc for x86_64-windows" \
            "(x86_64-w64-mingw32-gcc); it is left out of the FMUs until then" >&2
        exit 0
    fi
    echo "setup-deps.sh: missing ${packages[*]} and no apt-get on this machine;" >&2
    echo "  install libclang with the system's package manager (or set LIBCLANG_PATH)." >&2
    exit 1
fi
all=("${packages[@]}" "${optional[@]}")
echo "==> apt-get install ${all[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update
if ! "${SUDO[@]}" apt-get install -y --no-install-recommends "${all[@]}"; then
    ((${#optional[@]})) && ((${#packages[@]} == 0)) || exit 1
    echo "setup-deps.sh: warning: apt-get install ${optional[*]} failed:" \
        "x86_64-windows is left out of the FMUs" >&2
    exit 0
fi
have_libclang || { echo "setup-deps.sh: libclang still not found after install" >&2; exit 1; }
