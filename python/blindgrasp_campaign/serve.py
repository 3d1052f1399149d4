"""The client of ``grasp-runner serve``: a long-lived runner process that takes one run
per request, keeps the FMUs loaded between runs and answers with the recording as raw
float64 values (no CSV file, no process per run).

Protocol (runner/cli/src/serve.rs): a request is one line of JSON ``{"args": [...]}``,
the arguments of ``grasp-runner run`` without ``--out``; the answer is one JSON line,
``{"ok": true, "columns": [...], "rows": N, "wall_s": x, "load_s": y}`` followed by
``N * len(columns)`` little-endian float64 values (row-major), or ``{"ok": false,
"error": "..."}`` where ``grasp-runner run`` would have failed (a completed run that
``run`` fails afterwards, for a controller that rejected most ticks, is answered with its
recording and a ``verdict``).

:func:`server_for` keeps one server per worker process and thread, started on first
use and started again after it died. A server that dies during a run makes that run a
``RuntimeError`` naming its exit status and the tail of its stderr; one that does not
answer within the run's timeout (``max(60 s, 20 x t_end)``) is killed, and the run is a
``RuntimeError`` too. Either way the next run gets a fresh server.
"""

from __future__ import annotations

import atexit
import json
import os
import subprocess
import tempfile
import threading
import time

import numpy as np

#: the server's answer header is one line of at most this many bytes
MAX_HEADER_BYTES = 16 << 20
#: the answer pipe's capacity asked for (Linux: /proc/sys/fs/pipe-max-size, 1 MiB by default)
PIPE_BYTES = 1 << 20
#: the stderr kept for an error message
STDERR_TAIL = 2000


def run_timeout(args) -> float:
    """The time a run of ``args`` may take: max(60 s, 20 x its ``--t-end``)."""
    t_end = 15.0
    for i, a in enumerate(args[:-1]):
        if a == "--t-end":
            try:
                t_end = float(args[i + 1])
            except ValueError:
                pass
    return max(60.0, 20.0 * t_end)


class RunnerServer:
    """One ``grasp-runner serve`` process. :meth:`run` sends one run and returns its
    :class:`blindgrasp_cosim.Results`; :meth:`close` ends the server (end of input)."""

    def __init__(self, runner, env=None):
        self.runner = str(runner)
        self._stderr = tempfile.TemporaryFile(prefix="grasp-runner-serve-")
        self.proc = subprocess.Popen([self.runner, "serve"], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=self._stderr, env=env)
        self._buf = bytearray()
        self.runs = 0
        _widen_pipe(self.proc.stdout.fileno())

    # -- state ------------------------------------------------------------------------

    def alive(self) -> bool:
        return self.proc.poll() is None

    def stderr_tail(self, n: int = STDERR_TAIL) -> str:
        try:
            self._stderr.seek(0, os.SEEK_END)
            size = self._stderr.tell()
            self._stderr.seek(max(0, size - n))
            return self._stderr.read().decode("utf-8", "replace").strip()
        except (OSError, ValueError):
            return ""

    def _died(self, during: str) -> RuntimeError:
        try:
            rc = self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.kill()
            rc = self.proc.returncode
        return RuntimeError(f"grasp-runner serve ({self.runner}) exited with status {rc} "
                            f"{during}: {self.stderr_tail()[-400:]}")

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()

    def close(self, timeout: float = 10.0) -> None:
        """End of input: the server exits (killed if it does not within ``timeout``)."""
        try:
            if self.proc.stdin and not self.proc.stdin.closed:
                self.proc.stdin.close()
        except OSError:
            pass
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.kill()
        if self.proc.stdout:
            self.proc.stdout.close()
        self._stderr.close()

    # -- reading with a deadline -------------------------------------------------------

    def _wait_readable(self, deadline: float) -> None:
        if os.name == "posix":
            import select

            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.proc.stdout.fileno()], [], [], left)[0]:
                raise TimeoutError

    def _line(self, deadline: float) -> bytes | None:
        """The next line of stdout (without its newline); None at end of file."""
        start = 0
        while True:
            i = self._buf.find(b"\n", start)
            if i >= 0:
                line = bytes(self._buf[:i])
                del self._buf[:i + 1]
                return line
            start = len(self._buf)
            if start > MAX_HEADER_BYTES:
                raise ValueError(f"an answer header over {MAX_HEADER_BYTES} bytes")
            self._wait_readable(deadline)
            chunk = os.read(self.proc.stdout.fileno(), 1 << 16)
            if not chunk:
                return None
            self._buf += chunk

    def _exact(self, n: int, deadline: float) -> bytearray | None:
        """The next ``n`` bytes of stdout (writable, read into place); None at end of
        file."""
        out = bytearray(n)
        have = min(n, len(self._buf))
        out[:have] = self._buf[:have]
        del self._buf[:have]
        view = memoryview(out)
        fd = self.proc.stdout.fileno()
        while have < n:
            self._wait_readable(deadline)
            if hasattr(os, "readv"):
                k = os.readv(fd, [view[have:]])
            else:  # Windows: no readv (and no select on pipes: no timeout there)
                chunk = os.read(fd, min(n - have, 1 << 20))
                k = len(chunk)
                view[have:have + k] = chunk
            if k == 0:
                return None
            have += k
        return out

    # -- one run ------------------------------------------------------------------------

    def run(self, args, timeout: float | None = None):
        """The :class:`blindgrasp_cosim.Results` of ``grasp-runner run ARGS`` (``args``
        without ``--out``). Raises ``RuntimeError`` for a failed run (the runner's
        reason), a server that died (its status and stderr) or no answer within
        ``timeout`` (default :func:`run_timeout`; the server is killed)."""
        from blindgrasp_cosim import Results

        if not self.alive():
            raise self._died("before the run")
        timeout = run_timeout(args) if timeout is None else timeout
        deadline = time.monotonic() + timeout
        request = json.dumps({"args": [str(a) for a in args]}).encode() + b"\n"
        try:
            self.proc.stdin.write(request)
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            raise self._died("before it read the run") from None
        try:
            line = self._line(deadline)
            if line is None:
                raise self._died("during the run")
            head = json.loads(line)
            if not head.get("ok"):
                raise RuntimeError(f"grasp-runner: {head.get('error', 'failed (no reason given)')}")
            columns, rows = head["columns"], int(head["rows"])
            data = self._exact(8 * rows * len(columns), deadline)
            if data is None:
                raise self._died("while sending the recording")
        except TimeoutError:
            self.kill()
            raise RuntimeError(f"grasp-runner serve ({self.runner}): no answer within "
                               f"{timeout:g} s; killed (stderr: {self.stderr_tail()[-400:]})") from None
        except ValueError as e:  # not JSON: the stream is lost, so is the server
            self.kill()
            raise RuntimeError(f"grasp-runner serve ({self.runner}): a bad answer ({e}); "
                               "killed") from None
        self.runs += 1
        values = np.frombuffer(data, dtype="<f8").reshape(rows, len(columns))
        r = Results(columns, values)
        r.wall_s = float(head.get("wall_s", float("nan")))
        r.load_s = float(head.get("load_s", float("nan")))
        # a completed run `grasp-runner run` would fail (the controller rejected or failed
        # most ticks): recorded all the same, as the fmpy master records it
        r.verdict = head.get("verdict")
        return r


def _widen_pipe(fd: int) -> None:
    """The answer pipe at ``PIPE_BYTES`` where Linux allows it: a 15 s run's recording
    (11.7 MB) then crosses in a dozen hand-overs between the two processes instead of
    about 180 of the default 64 KiB, each a wait for the other side to be scheduled
    (on a busy machine it doubled a run's time)."""
    import fcntl

    if hasattr(fcntl, "F_SETPIPE_SZ"):
        try:
            fcntl.fcntl(fd, fcntl.F_SETPIPE_SZ, PIPE_BYTES)
        except OSError:  # above /proc/sys/fs/pipe-max-size: the default stays
            pass


# -- one server per worker process and thread ---------------------------------------------

_SERVERS: dict = {}
_LOCK = threading.Lock()


def _key(runner, env):
    return (os.getpid(), threading.get_ident(), str(runner),
            None if env is None else tuple(sorted(env.items())))


def server_for(runner, env=None) -> RunnerServer:
    """The server of this process and thread for ``runner`` in ``env``: started on first
    use, and again if it has died (a server for another runner or environment of this
    thread is closed first)."""
    key = _key(runner, env)
    with _LOCK:
        s = _SERVERS.get(key)
        if s is not None and s.alive():
            return s
        if s is not None:
            s.close(timeout=1.0)
        for k in [k for k in _SERVERS if k[:2] == key[:2]]:
            _SERVERS.pop(k).close()
        s = RunnerServer(runner, env)
        _SERVERS[key] = s
        return s


def run_on_server(runner, env, args, timeout: float | None = None):
    """:meth:`RunnerServer.run` on :func:`server_for`; a server that failed this run other
    than by the run's own error is dropped, so the next run starts a fresh one."""
    s = server_for(runner, env)
    try:
        return s.run(args, timeout)
    finally:
        if not s.alive():
            with _LOCK:
                if _SERVERS.get(_key(runner, env)) is s:
                    _SERVERS.pop(_key(runner, env))
            s.close(timeout=1.0)


@atexit.register
def close_all() -> None:
    """Ends every server of this process (at exit)."""
    with _LOCK:
        servers = [s for k, s in _SERVERS.items() if k[0] == os.getpid()]
        _SERVERS.clear()
    for s in servers:
        s.close()
