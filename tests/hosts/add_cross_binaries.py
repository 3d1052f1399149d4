"""Development helper until `cargo xtask fmu` packages every platform (issue #26):
copy the FMUs of one directory into another and add the Windows and aarch64 Linux
binaries of a cross build to the copies.

    cargo build --release --target x86_64-pc-windows-gnu -p blind-grasp-controller-fmu \
        -p hand-object-plant-fmu -p blind-grasp-controller-fmi2 -p hand-object-plant-fmi2
    cargo build --release --target aarch64-unknown-linux-gnu -p ... (the same four)
    python tests/hosts/add_cross_binaries.py target/fmu /tmp/cross-fmu target
    FMU_DIR=/tmp/cross-fmu .venv/bin/pytest tests/test_windows.py tests/test_aarch64.py

FMI 3.0 <id>.fmu gets binaries/x86_64-windows/<id>.dll and binaries/aarch64-linux/<id>.so,
FMI 2.0 fmi2/<id>.fmu gets binaries/win64/<id>.dll (FMI 2.0 names no aarch64 platform).
A binary already in the FMU is replaced. Only for development: the tests read what
is packaged, whoever packaged it.
"""

from __future__ import annotations

import shutil
import sys
import zipfile
from pathlib import Path

MODELS = ("BlindGraspController", "HandObjectPlant")


def rewrite(src: Path, dst: Path, add: dict[str, Path]) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    tmp = dst.with_suffix(".tmp")
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zout:
        names = set()
        for info in zin.infolist():
            if info.filename in add:
                continue
            zout.writestr(info, zin.read(info.filename))
            names.add(info.filename)
        for name, path in sorted(add.items()):
            folder = name.rsplit("/", 1)[0] + "/"
            if folder not in names:
                zout.writestr(zipfile.ZipInfo(folder, (1980, 1, 1, 0, 0, 0)), b"")
                names.add(folder)
            info = zipfile.ZipInfo(name, (1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o755 << 16
            zout.writestr(info, path.read_bytes())
    tmp.replace(dst)


def main(src_dir: str, dst_dir: str, target_dir: str) -> None:
    src, dst, target = Path(src_dir), Path(dst_dir), Path(target_dir)
    win = target / "x86_64-pc-windows-gnu" / "release"
    arm = target / "aarch64-unknown-linux-gnu" / "release"
    if dst.resolve() != src.resolve():
        shutil.copytree(src, dst, dirs_exist_ok=True)
    for mid in MODELS:
        rewrite(src / f"{mid}.fmu", dst / f"{mid}.fmu", {
            f"binaries/x86_64-windows/{mid}.dll": win / f"{mid}.dll",
            f"binaries/aarch64-linux/{mid}.so": arm / f"lib{mid}.so",
        })
        rewrite(src / "fmi2" / f"{mid}.fmu", dst / "fmi2" / f"{mid}.fmu", {
            f"binaries/win64/{mid}.dll": win / f"{mid}_fmi2.dll",
        })
        print(f"{mid}: Windows and aarch64 binaries added in {dst}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
