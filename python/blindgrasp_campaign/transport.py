"""What travels between the campaign's client and its workers, which share nothing but
the scheduler (no filesystem, no paths).

* **FMUs by content.** The client reads each FMU once (:func:`read_fmu`: its bytes and
  their SHA-256) and hands the blob to Dask as one task result, which Dask copies to a
  worker when a run there first needs it (and recomputes on another worker if the
  holder dies). A worker writes each blob once into its own cache,
  ``<cache>/fmu/<sha256>/<name>`` (:func:`local_fmu`: written to a temporary name,
  checked against the hash, renamed), and every later run there uses that file.
* **Every other input by content too** (:func:`local_text`): a run's scenario reading
  (TOML text made on the client) and a MuJoCo scene exported on the client, each
  written once into ``<cache>/inputs/`` under its hash.
* **Results held on the scheduler until stored.** A run leaves its result in the
  scheduler's metadata (:func:`hold_result`, under ``blindgrasp/<campaign key>/<run
  id>``) before its task returns; the client clears it once the row is on its disk
  (:func:`release_held`). A task the scheduler repeats (its worker died before the
  client fetched the result) returns the held result instead of running again, and a
  restarted client first stores what the runs of its predecessor left there
  (:func:`held_results`). The scheduler is the one place the client and the workers
  share, so this is as durable as the campaign's link to it.
* **The package on the worker must be the client's** (:func:`identity`): the version
  of ``python/pyproject.toml`` and a digest of the three packages' sources. The client
  compares every worker's before it submits anything, and each run compares again
  (a worker that joins later), refusing with :class:`WorkerMismatch`.

The worker's cache is ``$BLINDGRASP_WORKER_CACHE``, else
``<tempdir>/blindgrasp-worker-cache-<uid>``. ``$BLINDGRASP_EXECUTION_LOG`` (optional)
names a file where the worker appends ``start``/``done`` lines per run (for counting
executions in tests; the client's output directory is never written by a worker).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

PACKAGES = ("blindgrasp_campaign", "blindgrasp_cosim", "blindgrasp_mujoco")
PYTHON_DIR = Path(__file__).resolve().parents[1]
CACHE_ENV = "BLINDGRASP_WORKER_CACHE"
EXECUTION_LOG_ENV = "BLINDGRASP_EXECUTION_LOG"
#: FMUs larger than this are refused before anything is sent (the project's are ~10 MB)
MAX_FMU_BYTES = 1 << 30


class WorkerMismatch(RuntimeError):
    """A worker runs another version of the package than the client (or has none)."""


@dataclass(frozen=True)
class FmuBlob:
    """An FMU by content: its file name, the SHA-256 of its bytes, the bytes."""

    name: str
    sha256: str
    data: bytes

    def __repr__(self) -> str:  # never print 10 MB
        return f"FmuBlob({self.name!r}, sha256={self.sha256[:12]}..., {len(self.data)} bytes)"


def read_fmu(path) -> FmuBlob:
    """The blob of the FMU file ``path`` (client side); OSError/ValueError naming it."""
    p = Path(path)
    size = p.stat().st_size
    if size > MAX_FMU_BYTES:
        raise ValueError(f"{p}: {size} bytes, more than an FMU ({MAX_FMU_BYTES} at most)")
    data = p.read_bytes()
    return FmuBlob(p.name, hashlib.sha256(data).hexdigest(), data)


def _identity_of(blob: FmuBlob) -> FmuBlob:
    """The task that holds a blob in Dask (its result is the blob itself)."""
    return blob


class StoreError(OSError):
    """The client could not store a row or a file (a full disk, no permission): the
    message names the file; nothing half-written is left."""


def write_atomic(dest: Path, data: bytes) -> None:
    """``dest`` replaced by ``data`` in one rename, or :class:`StoreError` naming ``dest``
    with the temporary file removed (``dest`` keeps its old content, or stays absent)."""
    import threading

    tmp = dest.with_name(f".{dest.name}.{os.getpid()}.{threading.get_ident()}.tmp")
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, dest)
    except OSError as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise StoreError(e.errno, f"{dest}: cannot store it: {e.strerror or e}") from None


def worker_cache_dir() -> Path:
    d = os.environ.get(CACHE_ENV)
    if d:
        return Path(d)
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    return Path(tempfile.gettempdir()) / f"blindgrasp-worker-cache-{uid}"


def _write_once(dest: Path, data: bytes, sha256: str) -> Path:
    """``dest`` holding ``data`` (hash ``sha256``): kept if it is already there and
    whole, else checked and written whole (:func:`write_atomic`; a concurrent
    writer of the same content is harmless)."""
    if dest.is_file() and dest.stat().st_size == len(data):
        return dest
    dest.parent.mkdir(parents=True, exist_ok=True)
    if hashlib.sha256(data).hexdigest() != sha256:
        raise ValueError(f"{dest.name}: the received bytes do not have the hash "
                         f"{sha256[:12]}... they were sent with")
    write_atomic(dest, data)
    return dest


def local_fmu(blob: FmuBlob, cache: Path | None = None) -> str:
    """The worker's file of ``blob`` (written once per worker cache)."""
    cache = cache or worker_cache_dir()
    return str(_write_once(cache / "fmu" / blob.sha256 / blob.name, blob.data, blob.sha256))


def local_text(text: str, stem: str, suffix: str, cache: Path | None = None) -> str:
    """The worker's file of an input sent as text (``<stem>-<hash12><suffix>``)."""
    cache = cache or worker_cache_dir()
    data = text.encode("utf-8")
    sha = hashlib.sha256(data).hexdigest()
    return str(_write_once(cache / "inputs" / f"{stem}-{sha[:12]}{suffix}", data, sha))


_IDENTITY: dict | None = None


def identity() -> dict:
    """This process's package: its version and a digest of the sources of
    :data:`PACKAGES` (file names and bytes), computed once."""
    global _IDENTITY
    if _IDENTITY is None:
        import tomllib

        version = "unknown"
        try:
            with open(PYTHON_DIR / "pyproject.toml", "rb") as f:
                version = str(tomllib.load(f)["project"]["version"])
        except (OSError, KeyError, ValueError):
            pass
        h = hashlib.sha256()
        for pkg in PACKAGES:
            for p in sorted((PYTHON_DIR / pkg).glob("*.py")):
                h.update(f"{pkg}/{p.name}\0".encode())
                h.update(p.read_bytes())
        _IDENTITY = {"version": version, "digest": h.hexdigest()[:16]}
    return dict(_IDENTITY)


def describe(ident: dict) -> str:
    return f"version {ident.get('version')} (sources {ident.get('digest')})"


def check_identity(expected: dict | None) -> None:
    """:class:`WorkerMismatch` when this worker's :func:`identity` is not ``expected``."""
    if expected is None:
        return
    mine = identity()
    if mine != expected:
        raise WorkerMismatch(f"worker has blindgrasp_campaign {describe(mine)}, the client "
                             f"{describe(expected)}: install the client's version on every worker")


def log_execution(what: str, run_id: str) -> None:
    """A ``start``/``done`` line in ``$BLINDGRASP_EXECUTION_LOG`` if it is set
    (O_APPEND: whole lines from concurrent workers)."""
    path = os.environ.get(EXECUTION_LOG_ENV)
    if not path:
        return
    line = f"{what} {run_id} {os.getpid()} {time.time():.6f}\n".encode()
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        os.write(fd, line)
    finally:
        os.close(fd)


HOLD_ROOT = "blindgrasp-held"
#: marks a held result the client has stored (the scheduler's metadata has no delete)
STORED = "stored"


def _worker_client():
    from distributed import get_client

    return get_client()


def held_batch(key: str, batch: str) -> dict:
    """{run_id: result} a batch of ``key`` left on the scheduler (worker side)."""
    v = _worker_client().get_metadata([HOLD_ROOT, key, batch], default=None)
    return {k: r for k, r in v.items() if isinstance(r, dict)} if isinstance(v, dict) else {}


def hold_result(key: str, batch: str, run_id: str, res: dict) -> None:
    _worker_client().set_metadata([HOLD_ROOT, key, batch, run_id], res)


def held_results(client, key: str) -> dict:
    """{run_id: result} of ``key`` held on the scheduler and not stored yet (client)."""
    v = client.get_metadata([HOLD_ROOT, key], default={})
    out = {}
    for b in v.values() if isinstance(v, dict) else ():
        if isinstance(b, dict):
            out.update((k, r) for k, r in b.items() if isinstance(r, dict))
    return out


def held_batches(client, key: str) -> list[str]:
    """The batches of ``key`` whose results wait on the scheduler (client)."""
    v = client.get_metadata([HOLD_ROOT, key], default={})
    return [b for b, r in v.items() if isinstance(r, dict)] if isinstance(v, dict) else []


def release_held(client, key: str, batch: str) -> None:
    """The client stored a batch: its held results are dropped from the scheduler."""
    client.set_metadata([HOLD_ROOT, key, batch], STORED)


def campaign_key(spec_hash: str, out: Path) -> str:
    """The key of a campaign's held results: its spec (and the caller's FMU hashes in it)
    and the client's output directory (two clients of one spec writing to two places do
    not take each other's rows, nor a client with other FMUs the old ones')."""
    import socket

    where = f"{socket.gethostname()}:{Path(out).resolve()}"
    return f"{spec_hash}-{hashlib.sha256(where.encode()).hexdigest()[:12]}"
