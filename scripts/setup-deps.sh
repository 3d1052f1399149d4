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
set -euo pipefail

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

packages=()
have_libclang || packages+=(libclang-dev)
# `setup-deps.sh --tests` (scripts/test.sh): also what the Python tests run,
# Debian's chromium (the replay page test) and libtbb12 (Ecos, tests/test_ecos.py).
if [[ "${1:-}" == "--tests" ]]; then
    for p in chromium libtbb12; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' \
            || packages+=("$p")
    done
fi
if ! "${PYTHON:-python3}" -c 'import venv, ensurepip' >/dev/null 2>&1; then
    packages+=(python3-venv)
fi

if ((${#packages[@]} == 0)); then
    echo "setup-deps.sh: system packages present (libclang, python venv${1:+, test packages})"
    exit 0
fi

SUDO=()
if [[ "$(id -u)" -ne 0 ]]; then
    if command -v sudo >/dev/null 2>&1 && sudo -n true >/dev/null 2>&1; then
        SUDO=(sudo -n)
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
    echo "setup-deps.sh: missing ${packages[*]} and no apt-get on this machine;" >&2
    echo "  install libclang with the system's package manager (or set LIBCLANG_PATH)." >&2
    exit 1
fi
echo "==> apt-get install ${packages[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update
"${SUDO[@]}" apt-get install -y --no-install-recommends "${packages[@]}"
have_libclang || { echo "setup-deps.sh: libclang still not found after install" >&2; exit 1; }
