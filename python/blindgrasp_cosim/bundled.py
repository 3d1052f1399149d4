"""The FMUs bundled in the wheel (``scripts/wheel.sh``), read with importlib.resources.

The wheel carries the files of ``cargo xtask fmu``'s output directory as package
data under ``blindgrasp_cosim/fmus/``: ``BlindGraspController.fmu`` and
``HandObjectPlant.fmu`` (FMI 3.0), ``fmi2/BlindGraspController.fmu`` and
``fmi2/HandObjectPlant.fmu`` (FMI 2.0), ``BlindGraspPaper.ssp`` (the SSP 1.0
package of the FMI 2.0 pair) and any ``BlindGraspPaper-*.ssp``. Each FMU holds
the binaries of every platform it was built for (``binaries/<platform>/``); this
module does not look inside them.

A source or editable install (``pip install -e python``, ``PYTHONPATH=python``)
has no bundled FMUs: :func:`fmu_path` then raises :class:`FmusNotBundledError`
saying how to get them.

When the package is imported from a zip (the wheel itself on ``sys.path``), a
bundled file is not a file on disk; it is then copied once into a cache directory
(``$BLINDGRASP_COSIM_CACHE``, else ``$XDG_CACHE_HOME/blindgrasp_cosim``, else
``~/.cache/blindgrasp_cosim``) under the SHA-256 of its bytes, written to a
temporary file in the same directory and renamed into place, so two processes
extracting at once both end with the same complete file.
"""

from __future__ import annotations

import hashlib
import os
import pathlib
import tempfile
from importlib import resources

#: ``fmu_path`` names → file under ``fmus/``, per FMI version
_FMUS = {
    ("controller", 3): "BlindGraspController.fmu",
    ("plant", 3): "HandObjectPlant.fmu",
    ("controller", 2): "fmi2/BlindGraspController.fmu",
    ("plant", 2): "fmi2/HandObjectPlant.fmu",
}
#: the SSP 1.0 package (it holds the FMI 2.0 pair)
_SSP = "BlindGraspPaper.ssp"
NAMES = ("controller", "plant", "ssp")
_DATA_DIR = "fmus"

_HOW_TO_GET = (
    "install the wheel that carries them: `bash scripts/wheel.sh` in the project's "
    "checkout builds target/wheels/blindgrasp_cosim-<version>-py3-none-any.whl "
    "(from the FMUs of `cargo xtask fmu`), then `pip install` that file; or build the "
    "FMUs with `cargo xtask fmu` and pass their paths (target/fmu/BlindGraspController.fmu, "
    "target/fmu/HandObjectPlant.fmu) to run()/CoSimulation")


class FmusNotBundledError(FileNotFoundError):
    """This installation of ``blindgrasp_cosim`` carries no FMUs (a source or
    editable install); the message says how to get them."""


def _data_root():
    return resources.files(__package__).joinpath(_DATA_DIR)


def bundled_files() -> list[str]:
    """The bundled files, as paths relative to the bundle (``"fmi2/HandObjectPlant.fmu"``),
    sorted; empty for an installation without bundled FMUs."""
    root = _data_root()
    if not root.is_dir():
        return []
    out = []

    def walk(node, prefix):
        for child in node.iterdir():
            if child.is_dir():
                walk(child, f"{prefix}{child.name}/")
            elif child.name.endswith((".fmu", ".ssp")):
                out.append(f"{prefix}{child.name}")

    walk(root, "")
    return sorted(out)


def _relative_name(name: str, fmi_version: int | None) -> str:
    if not isinstance(name, str):
        raise TypeError(f"fmu_path: expected a name as str, got {name!r}")
    if fmi_version is not None and fmi_version not in (2, 3):
        raise ValueError(f"fmu_path: fmi_version must be 2, 3 or None, got {fmi_version!r}")
    if name in ("controller", "plant"):
        return _FMUS[(name, 3 if fmi_version is None else fmi_version)]
    if name == "ssp":
        if fmi_version == 3:
            raise ValueError("fmu_path('ssp'): the SSP package holds the FMI 2.0 FMUs; "
                             "use fmi_version=2 or leave it out")
        return _SSP
    # a bundled file by its name in the bundle, e.g. "BlindGraspPaper-margin.ssp"
    if fmi_version is None and name in bundled_files():
        return name
    listed = bundled_files()
    raise ValueError(
        f"fmu_path: unknown name {name!r}; use one of {', '.join(repr(n) for n in NAMES)}"
        + (f" or a bundled file name ({', '.join(listed)})" if listed else "")
        + " (fmi_version=2 for the FMI 2.0 builds of 'controller' and 'plant')")


def fmu_path(name: str, fmi_version: int | None = None) -> pathlib.Path:
    """The path of a bundled FMU or SSP file.

    ``name``: ``"controller"`` (BlindGraspController.fmu), ``"plant"``
    (HandObjectPlant.fmu), ``"ssp"`` (BlindGraspPaper.ssp), or a file name as listed
    by :func:`bundled_files` (``"BlindGraspPaper-<variant>.ssp"``).
    ``fmi_version``: 3 (default) for the FMI 3.0 builds, 2 for the FMI 2.0 builds
    (``fmi2/*.fmu``); the SSP holds the FMI 2.0 pair.

    Raises ``ValueError`` for an unknown name, :class:`FmusNotBundledError` when this
    installation carries no FMUs (source or editable install), ``FileNotFoundError``
    when the bundle lacks that one file.
    """
    rel = _relative_name(name, fmi_version)
    root = _data_root()
    if not root.is_dir():
        raise FmusNotBundledError(
            f"fmu_path({name!r}): this installation of blindgrasp_cosim "
            f"({pathlib.Path(__file__).parent}) carries no FMUs (a source or editable "
            f"install of python/ has none): {_HOW_TO_GET}")
    res = root.joinpath(*rel.split("/"))
    if not res.is_file():
        raise FileNotFoundError(
            f"fmu_path({name!r}): the bundled FMUs have no {rel} (bundled: "
            f"{', '.join(bundled_files()) or 'none'}); rebuild the wheel with scripts/wheel.sh")
    if isinstance(res, pathlib.Path):
        return res  # an ordinary installation: the file itself
    return _cached_copy(res, rel)


def _cache_dir() -> pathlib.Path:
    if os.environ.get("BLINDGRASP_COSIM_CACHE"):
        return pathlib.Path(os.environ["BLINDGRASP_COSIM_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return pathlib.Path(base) / "blindgrasp_cosim"


def _cached_copy(res, rel: str) -> pathlib.Path:
    """A file on disk with the bytes of ``res`` (a resource inside a zip): one copy per
    content, published by an atomic rename, so concurrent processes are safe."""
    data = res.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    target_dir = _cache_dir() / digest[:32]
    target = target_dir / rel.rsplit("/", 1)[-1]
    if target.is_file() and target.stat().st_size == len(data):
        return target
    target_dir.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target_dir, prefix=".part-", suffix=target.suffix)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, target)  # atomic: a reader sees no file or the whole one
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return target
