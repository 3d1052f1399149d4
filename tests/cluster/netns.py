"""Separate hosts on one machine: Linux network namespaces on a private switch.

:class:`Lab` makes one network namespace per host plus one holding a bridge (the
switch); each host is cabled to the switch by a veth pair (``eth0`` in the host,
``<host>`` on the switch), gets an address of the lab's own subnet and its loopback up.
Nothing is added to the namespace the caller runs in: every interface is created
directly inside the lab's namespaces, so the addresses cannot clash with the machine's.

:meth:`Lab.close` kills every process left in the lab's namespaces and deletes them
(safe to call twice, and after a half-made lab). Needs root and ``ip`` (iproute2);
:func:`unavailable` says why a lab cannot be made here (None if it can).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass, field

IP = "ip"


def _ip(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    r = subprocess.run([IP, *args], capture_output=True, text=True, timeout=30)
    if check and r.returncode != 0:
        raise RuntimeError(f"`ip {' '.join(args)}` failed ({r.returncode}): {r.stderr.strip()}")
    return r


def unavailable() -> str | None:
    """Why network namespaces cannot be made here (None if they can): ip, unshare,
    nsenter missing, not root, or ``ip netns add`` refused."""
    for tool in (IP, "unshare", "nsenter", "mount"):
        if shutil.which(tool) is None:
            return f"`{tool}` not found (Debian: iproute2, util-linux, mount)"
    if os.geteuid() != 0:
        return "not root: `ip netns add` needs CAP_SYS_ADMIN"
    probe = f"bgprobe{os.getpid()}"
    r = _ip("netns", "add", probe, check=False)
    if r.returncode != 0:
        return f"`ip netns add` refused: {r.stderr.strip()}"
    _ip("netns", "del", probe, check=False)
    return None


def pids(ns: str) -> list[int]:
    """The pids of every process in network namespace ``ns`` (``ip netns pids``)."""
    r = _ip("netns", "pids", ns, check=False)
    return [int(x) for x in r.stdout.split()] if r.returncode == 0 else []


def kill_all(ns: str, sig: int = signal.SIGKILL) -> list[int]:
    """``ip netns pids NS | xargs kill -SIG``: returns the pids signalled."""
    got = pids(ns)
    for p in got:
        try:
            os.kill(p, sig)
        except ProcessLookupError:
            pass
    return got


@dataclass
class Lab:
    """Hosts ``name -> address`` on one switch, subnet ``prefix.0/24``."""

    tag: str = field(default_factory=lambda: f"bg{os.getpid()}")
    prefix: str = "10.231.1"
    hosts: dict = field(default_factory=dict)  # name -> address
    _made: list = field(default_factory=list)  # namespaces, in creation order

    @property
    def switch(self) -> str:
        return f"{self.tag}-sw"

    def ns(self, host: str) -> str:
        return f"{self.tag}-{host}"

    def _add_ns(self, name: str) -> None:
        _ip("netns", "add", name)
        self._made.append(name)
        _ip("-n", name, "link", "set", "lo", "up")

    def up(self, hosts: list[str]) -> "Lab":
        """The switch and one namespace per host in ``hosts`` (addresses .11, .12, ...)."""
        if not self._made:
            self._add_ns(self.switch)
            _ip("-n", self.switch, "link", "add", "br0", "type", "bridge")
            _ip("-n", self.switch, "link", "set", "br0", "up")
        for host in hosts:
            addr = f"{self.prefix}.{11 + len(self.hosts)}"
            ns = self.ns(host)
            self._add_ns(ns)
            # both ends made inside their namespaces: no name in the caller's namespace
            _ip("link", "add", "eth0", "netns", ns, "type", "veth",
                "peer", "name", host, "netns", self.switch)
            _ip("-n", self.switch, "link", "set", host, "master", "br0")
            _ip("-n", self.switch, "link", "set", host, "up")
            _ip("-n", ns, "addr", "add", f"{addr}/24", "dev", "eth0")
            _ip("-n", ns, "link", "set", "eth0", "up")
            self.hosts[host] = addr
        return self

    def argv(self, host: str, argv: list[str]) -> list[str]:
        """``argv`` run inside ``host``'s network namespace (``ip netns exec``)."""
        return [IP, "netns", "exec", self.ns(host), *argv]

    def link(self, host: str, up: bool) -> None:
        """Plug or unplug ``host``'s cable at the switch: its packets are dropped, none
        of its sockets sees an error (a dead link, noticed only by timeouts)."""
        _ip("-n", self.switch, "link", "set", host, "up" if up else "down")

    def kill_host(self, host: str) -> list[int]:
        """SIGKILL every process of ``host`` (a host that dies); returns their pids."""
        return kill_all(self.ns(host))

    def close(self) -> None:
        """Kill every process in the lab's namespaces, then delete them."""
        for name in reversed(self._made):
            for _ in range(50):
                if not kill_all(name):
                    break
                time.sleep(0.1)
        for name in reversed(self._made):
            _ip("netns", "del", name, check=False)
        self._made.clear()
        self.hosts.clear()

    def leftovers(self) -> list[str]:
        """The lab's namespaces still listed by ``ip netns`` (for the cleanup check)."""
        r = _ip("netns", "list", check=False)
        return [ln.split()[0] for ln in r.stdout.splitlines()
                if ln.split() and ln.split()[0].startswith(self.tag + "-")]
