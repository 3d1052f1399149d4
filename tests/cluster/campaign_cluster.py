"""A Dask cluster of separate hosts on one machine, running the campaign CLI.

:class:`CampaignCluster` (in a :class:`cluster.netns.Lab`):

* host ``sched``: ``dask scheduler`` (no dashboard; ``worker-ttl`` short, so that a
  worker behind a dead link is dropped in seconds);
* hosts ``w1``, ``w2``: ``dask worker --nworkers 1 --nthreads 1`` each, in a working
  directory of its own and a mount namespace of its own in which the client's
  directory and the FMUs' source directory are empty tmpfs mounts: the worker cannot
  see the client's files. Its environment is minimal (PATH, HOME, LANG), plus
  ``PYTHONPATH`` (the project's python/), ``BLINDGRASP_WORKER_CACHE`` (its dir/cache)
  and ``BLINDGRASP_EXECUTION_LOG`` (its dir/executions.log);
* host ``client``: ``python -m blindgrasp_campaign --spec SPEC --scheduler
  tcp://SCHED:8786 --out CLIENT_ROOT/out --fmu-dir CLIENT_ROOT/fmu --no-progress``,
  CLIENT_ROOT holding a copy of the two FMUs.

:meth:`counts` counts what a campaign left: rows stored (``out/rows/*.json``), rows of
``out/results.parquet``, ``stored`` lines of the client's ``out/executions.log``, and the
``done`` lines of the workers' execution logs (a run done more than once was executed
twice). :meth:`close` kills every process and deletes the namespaces; the caller removes
``root``.
"""

from __future__ import annotations

import hashlib
import json
import os
import shlex
import shutil
import subprocess
import sys
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from .netns import Lab

REPO = Path(__file__).resolve().parents[2]
FMU_NAMES = ("BlindGraspController.fmu", "HandObjectPlant.fmu")
PORT = 8786
#: a worker silent for this long is removed by the scheduler (the scheduler checks
#: every ttl, so a dead link is noticed within about twice this)
WORKER_TTL = "5s"
#: the scheduler's connect timeout: a worker behind a dead link has a nanny, which the
#: scheduler asks to restart it before it gives up on it (the default 30 s)
SCHEDULER_CONNECT_TIMEOUT = "5s"


def minimal_env(**extra: str) -> dict:
    env = {k: os.environ[k] for k in ("PATH", "HOME", "LANG", "TMPDIR") if k in os.environ}
    env["PYTHONPATH"] = str(REPO / "python")
    env["PYTHONUNBUFFERED"] = "1"
    env.update(extra)
    return env


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@dataclass
class Execution:
    what: str  # start | done (a worker's log), stored (the client's)
    run_id: str
    pid: int | None
    t: float
    host: str


def read_log(path: Path, host: str) -> list[Execution]:
    """The lines of an execution log ([] if none): ``start|done RUN_ID PID TIME`` (a
    worker's) and ``stored RUN_ID TIME`` (the client's); a line of another shape is an
    error (the logs are written with O_APPEND, whole lines)."""
    if not path.is_file():
        return []
    out = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        f = line.split()
        if len(f) == 4:
            out.append(Execution(f[0], f[1], int(f[2]), float(f[3]), host))
        elif len(f) == 3:
            out.append(Execution(f[0], f[1], None, float(f[2]), host))
        else:
            raise ValueError(f"{path}:{n}: not an execution log line: {line!r}")
    return out


class CampaignCluster:
    def __init__(self, root: Path, fmu_dir: Path, workers=("w1", "w2"), hide: bool = True,
                 python: str = sys.executable):
        self.root = Path(root)
        self.fmu_src = Path(fmu_dir).resolve()
        self.worker_names = tuple(workers)
        self.hide = hide
        self.python = python
        self.lab = Lab()
        self.client_root = self.root / "client"
        self.out = self.client_root / "out"
        self.fmu_copy = self.client_root / "fmu"
        self.procs: dict[str, subprocess.Popen] = {}
        self._files = []

    # -- bring-up ------------------------------------------------------------------------

    def wdir(self, w: str) -> Path:
        return self.root / w

    def exec_log(self, w: str) -> Path:
        return self.wdir(w) / "executions.log"

    def cache(self, w: str) -> Path:
        return self.wdir(w) / "cache"

    @property
    def scheduler(self) -> str:
        return f"tcp://{self.lab.hosts['sched']}:{PORT}"

    def _popen(self, name: str, argv: list[str], env: dict, log: Path) -> subprocess.Popen:
        f = open(log, "ab")
        self._files.append(f)
        p = subprocess.Popen(argv, env=env, stdout=f, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL, cwd=self.root)
        self.procs[name] = p
        return p

    def start(self, timeout: float = 90.0) -> "CampaignCluster":
        missing = [n for n in FMU_NAMES if not (self.fmu_src / n).is_file()]
        if missing:
            raise FileNotFoundError(f"{missing} not in {self.fmu_src}: run `cargo xtask fmu`")
        for p in (self.root, REPO / "python"):
            if p.resolve().is_relative_to(self.fmu_src):
                raise ValueError(f"the FMU directory {self.fmu_src} holds {p}: the workers, "
                                 "which must not see the FMUs' directory, need it")
        self.fmu_copy.mkdir(parents=True)
        for n in FMU_NAMES:
            shutil.copyfile(self.fmu_src / n, self.fmu_copy / n)
        self.lab.up(["sched", "client", *self.worker_names])
        ttl = {"DASK_DISTRIBUTED__SCHEDULER__WORKER_TTL": WORKER_TTL}
        sched = self.lab.hosts["sched"]
        self._popen("sched", self.lab.argv("sched", [
            self.python, "-m", "distributed.cli.dask_scheduler", "--host", sched,
            "--port", str(PORT), "--no-dashboard"]),
            minimal_env(DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT=SCHEDULER_CONNECT_TIMEOUT, **ttl),
            self.root / "scheduler.log")
        self._wait_log(self.root / "scheduler.log", [f"tcp://{sched}:{PORT}"], timeout, "sched")
        for w in self.worker_names:
            d = self.wdir(w)
            (d / "scratch").mkdir(parents=True)
            hide = [self.client_root, self.fmu_src] if self.hide else []
            mounts = "".join(f"mount -t tmpfs tmpfs {shlex.quote(str(p))} && " for p in hide)
            worker = [self.python, "-m", "distributed.cli.dask_worker", self.scheduler,
                      "--name", w, "--host", self.lab.hosts[w], "--nworkers", "1",
                      "--nthreads", "1", "--no-dashboard", "--memory-limit", "0",
                      "--local-directory", str(d / "scratch")]
            script = f"{mounts}cd {shlex.quote(str(d))} && exec {shlex.join(worker)}"
            env = minimal_env(BLINDGRASP_WORKER_CACHE=str(self.cache(w)),
                              BLINDGRASP_EXECUTION_LOG=str(self.exec_log(w)), **ttl)
            self._popen(w, self.lab.argv(w, ["unshare", "--mount", "--propagation", "private",
                                             "sh", "-c", script]), env, d / "worker.log")
        self._wait_log(self.root / "scheduler.log",
                       [f"tcp://{self.lab.hosts[w]}:" for w in self.worker_names], timeout,
                       *self.worker_names, must=("Register worker",))
        return self

    def _wait_log(self, log: Path, needles, timeout, *watch, must=()):
        """Until every needle is on a line of ``log`` (holding every ``must``)."""
        t0 = time.monotonic()
        while True:
            lines = log.read_text(errors="replace").splitlines() if log.is_file() else []
            lines = [ln for ln in lines if all(m in ln for m in must)]
            if all(any(n in ln for ln in lines) for n in needles):
                return
            dead = [w for w in watch if self.procs[w].poll() is not None]
            if dead or time.monotonic() - t0 > timeout:
                raise RuntimeError(f"cluster bring-up: {needles} not in {log} after "
                                   f"{time.monotonic() - t0:.0f} s (exited: {dead})\n"
                                   + self.diagnostics())
            time.sleep(0.1)

    # -- the client ------------------------------------------------------------------

    def client_argv(self, spec: Path) -> list[str]:
        return self.lab.argv("client", [
            self.python, "-m", "blindgrasp_campaign", "--spec", str(spec),
            "--scheduler", self.scheduler, "--out", str(self.out),
            "--fmu-dir", str(self.fmu_copy), "--no-progress", "--connect-timeout", "60"])

    def start_client(self, spec: Path, n: int = 1) -> subprocess.Popen:
        """The client in its namespace; ``ip netns exec`` execs it, so the Popen's pid is
        the client's python process (SIGKILL kills the client itself)."""
        return self._popen(f"client{n}", self.client_argv(spec), minimal_env(),
                           self.root / f"client{n}.log")

    def client_log(self, n: int = 1) -> str:
        p = self.root / f"client{n}.log"
        return p.read_text(errors="replace") if p.is_file() else ""

    # -- looking at it ---------------------------------------------------------------

    def stored_rows(self) -> set[str]:
        d = self.out / "rows"
        return {p.stem for p in d.glob("*.json") if not p.name.startswith(".")} if d.is_dir() else set()

    def wait_rows(self, n: int, proc: subprocess.Popen, timeout: float = 120.0) -> set[str]:
        """Until ``n`` rows are stored (the campaign still running); the stored set."""
        t0 = time.monotonic()
        while True:
            have = self.stored_rows()
            if len(have) >= n:
                return have
            if proc.poll() is not None:
                raise RuntimeError(f"client exited ({proc.returncode}) with {len(have)} rows "
                                   f"stored, before {n}\n" + self.diagnostics())
            if time.monotonic() - t0 > timeout:
                raise RuntimeError(f"{len(have)} rows after {timeout} s\n" + self.diagnostics())
            time.sleep(0.02)

    def executions(self) -> list[Execution]:
        """Every line of the workers' execution logs, and of the client's out/executions.log."""
        ex = []
        for w in self.worker_names:
            ex += read_log(self.exec_log(w), w)
        ex += read_log(self.out / "executions.log", "client")
        return ex

    def worker_view(self, w: str) -> dict:
        """What worker ``w`` sees of the client's directory, through its own mount
        namespace (nsenter): the mount's fstype and the names it lists."""
        pid = self.procs[w].pid
        r = subprocess.run(["nsenter", "-t", str(pid), "-m", "sh", "-c",
                            f"findmnt -n -o FSTYPE --target {shlex.quote(str(self.client_root))}; "
                            f"ls -A {shlex.quote(str(self.client_root))}"],
                           capture_output=True, text=True, timeout=30)
        if r.returncode != 0:
            raise RuntimeError(f"nsenter into {w} (pid {pid}): {r.stderr.strip()}")
        lines = r.stdout.splitlines()
        return {"fstype": lines[0].strip() if lines else "", "names": lines[1:]}

    def cached_fmus(self, w: str) -> dict:
        """{FMU name: True if ``w``'s cache holds it by content}: a file with its bytes, or
        a path naming its sha256 (an FMU unpacked under its hash)."""
        cache = self.cache(w)
        paths = list(cache.rglob("*")) if cache.is_dir() else []
        got = {}
        for n in FMU_NAMES:
            src = self.fmu_copy / n
            h, size = sha256(src), src.stat().st_size
            got[n] = any(h in str(p.relative_to(cache)) for p in paths) or any(
                p.is_file() and p.stat().st_size == size and sha256(p) == h for p in paths)
        return got

    def counts(self, run_ids: list[str]) -> dict:
        """What the campaign left, per run: stored (rows/*.json), parquet rows, the
        client's ``stored`` lines, the workers' ``done`` lines."""
        import pandas as pd

        rows = self.stored_rows()
        pq = self.out / "results.parquet"
        frame = pd.read_parquet(pq) if pq.is_file() else pd.DataFrame({"run_id": [], "ok": []})
        table = frame["run_id"].tolist()
        failed = sorted(frame.loc[~frame["ok"].astype(bool), "run_id"])
        ex = self.executions()
        done = Counter(e.run_id for e in ex if e.what == "done")
        started = Counter(e.run_id for e in ex if e.what == "start")
        stored_lines = Counter(e.run_id for e in ex if e.what == "stored")
        in_table = Counter(table)
        want = set(run_ids)
        return {
            "runs": len(run_ids),
            "rows": len(rows),
            "rows_foreign": sorted(rows - want),
            "parquet_rows": len(table),
            "parquet_once": sum(1 for r in run_ids if in_table[r] == 1),
            "failed": failed,  # rows with ok = False (their error in results.parquet)
            "stored_lines": sum(stored_lines.values()),
            "stored_once": sum(1 for r in run_ids if r in rows and in_table[r] == 1
                               and stored_lines[r] == 1),
            "stored_more": sorted(r for r in run_ids if stored_lines[r] > 1),
            "done_lines": sum(done.values()),
            "executed_once": sum(1 for r in run_ids if done[r] == 1),
            "run_twice": sorted(r for r in run_ids if done[r] > 1),
            # a run started again (its first execution killed, or repeated)
            "started_twice": sorted(r for r in run_ids if started[r] > 1),
            "never_done": sorted(r for r in run_ids if done[r] == 0),
            "lost": sorted(r for r in run_ids if r not in rows),
            "done_by_host": dict(Counter(e.host for e in ex if e.what == "done")),
        }

    def diagnostics(self, tail: int = 25) -> str:
        parts = []
        for log in [self.root / "scheduler.log", *(self.wdir(w) / "worker.log" for w in self.worker_names),
                    *sorted(self.root.glob("client*.log"))]:
            if log.is_file():
                lines = log.read_text(errors="replace").splitlines()[-tail:]
                parts.append(f"--- {log.name} (last {tail} lines)\n" + "\n".join(lines))
        return "\n".join(parts)

    # -- cleanup ---------------------------------------------------------------------

    def close(self) -> None:
        try:
            self.lab.close()  # SIGKILL to every process in the namespaces, then delete
        finally:
            for p in self.procs.values():
                if p.poll() is None:
                    p.kill()
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    pass
            for f in self._files:
                f.close()
            self._files.clear()


def spec_text(name: str, n: int = 24, t_end: float = 2.0) -> str:
    """A campaign of ``n`` runs: a grid over the friction-cone margin ε, paper-sim defaults."""
    eps = [round(0.2 + 0.1 * i, 3) for i in range(n)]
    return (f'name = "{name}"\nseed = 7\n[base]\nt_end = {t_end}\n'
            f"[grid]\nepsilon = {json.dumps(eps)}\n")


def run_ids(spec: Path) -> list[str]:
    sys.path.insert(0, str(REPO / "python"))
    from blindgrasp_campaign.spec import load

    return [r.run_id for r in load(spec).expand()]
