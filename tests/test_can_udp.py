"""The Rust UDP multicast backend against python-can's udp_multicast
interface, both ways, data, RTR and error frames.

Two variants:
* python-can's UdpMulticastBus pinned to loopback (tests/hil/loopbus.py),
  in this network namespace;
* stock ``can.Bus(interface="udp_multicast")``, unmodified, inside a private
  network namespace (``unshare -n``, only ``lo``, multicast routed to ``lo``),
  where its default-route behaviour cannot leave the machine. Skipped with a
  reason where unshare is not permitted.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import can
import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "hil"))
import loopbus  # noqa: E402
from rustbin import allegro_frames, unique_port  # noqa: E402

FRAMES = [
    can.Message(arbitration_id=0x180, data=bytes([1, 2, 3, 4, 5, 6, 7, 8]), is_extended_id=False),
    can.Message(arbitration_id=0x200, is_remote_frame=True, dlc=7, is_extended_id=False),
    can.Message(arbitration_id=0x220, is_remote_frame=True, dlc=8, is_extended_id=False),
    can.Message(arbitration_id=0x104, data=b"", is_extended_id=False),
    can.Message(arbitration_id=0x040, is_error_frame=True, data=bytes([0, 0x20, 0, 0, 0, 0, 0, 0]), is_extended_id=False),
    can.Message(arbitration_id=0x7FF, data=bytes([0xAA]), is_extended_id=False),
]


def expected_reply(m: can.Message) -> can.Message:
    if m.is_error_frame:
        return can.Message(arbitration_id=m.arbitration_id, is_error_frame=True, data=bytes(reversed(m.data)),
                           is_extended_id=False)
    if m.is_remote_frame:
        return can.Message(arbitration_id=m.arbitration_id, data=bytes(range(m.dlc)), is_extended_id=False)
    return can.Message(arbitration_id=m.arbitration_id ^ 0x400, data=bytes(reversed(m.data)), is_extended_id=False)


def exchange(bus: can.BusABC, port: int, group: str = loopbus.DEFAULT_GROUP) -> dict:
    """Run the Rust echo peer, send FRAMES from python-can, check both ways."""
    proc = subprocess.Popen(
        [allegro_frames(), "udp-echo", "--port", str(port), "--group", group,
         "--count", str(len(FRAMES)), "--timeout-s", "20"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    try:
        ready = json.loads(proc.stdout.readline())
        assert ready["ready"], ready
        replies = []
        for m in FRAMES:
            bus.send(m)
            r = bus.recv(10.0)
            # a stock bus also hears its own datagram: skip it
            while r is not None and r.equals(m, timestamp_delta=None, check_channel=False):
                r = bus.recv(10.0)
            assert r is not None, f"no reply to {m}"
            replies.append(r)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, err
    lines = [json.loads(x) for x in out.splitlines()]
    rx = [x["rx"] for x in lines if "rx" in x]
    done = [x for x in lines if "done" in x][0]
    # python-can -> Rust
    assert len(rx) == len(FRAMES)
    for m, r in zip(FRAMES, rx):
        assert r["id"] == m.arbitration_id
        assert r["rtr"] == m.is_remote_frame and r["err"] == m.is_error_frame
        assert r["dlc"] == m.dlc
        if not m.is_remote_frame:
            assert bytes.fromhex(r["data"]) == bytes(m.data)
    # Rust -> python-can
    for m, r in zip(FRAMES, replies):
        want = expected_reply(m)
        assert r.arbitration_id == want.arbitration_id, (m, r)
        assert r.is_remote_frame is False
        assert r.is_error_frame == want.is_error_frame
        assert r.dlc == want.dlc and bytes(r.data) == bytes(want.data), (m, r)
        assert r.is_extended_id is False and r.is_fd is False
    # Rust heard its own replies looped back and dropped them (the last one
    # may arrive after it stopped reading): none was taken for a python frame
    assert done["own_dropped"] >= len(FRAMES) - 1 and done["malformed"] == 0
    return done


def test_rust_udp_against_python_can_on_loopback():
    port = unique_port()
    bus = loopbus.open_bus(port)
    try:
        exchange(bus, port)
    finally:
        bus.shutdown()


INNER = "--inner-netns"


def test_rust_udp_against_stock_python_can_in_private_netns():
    if shutil.which("unshare") is None or shutil.which("ip") is None:
        pytest.skip("unshare/ip not available")
    probe = subprocess.run(["unshare", "-n", "true"], capture_output=True)
    if probe.returncode != 0:
        pytest.skip(f"cannot create a network namespace here: {probe.stderr.decode().strip()}")
    script = (
        "ip link set lo up && ip route add 224.0.0.0/4 dev lo && "
        f"exec {sys.executable} {Path(__file__).resolve()} {INNER}"
    )
    env = dict(os.environ, ALLEGRO_FRAMES=allegro_frames())
    r = subprocess.run(["unshare", "-n", "sh", "-c", script], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "stock python-can exchange ok" in r.stdout


def _inner():
    # Only lo exists in this namespace: the stock bus cannot reach any network.
    port = loopbus.DEFAULT_PORT
    bus = can.Bus(interface="udp_multicast", channel=loopbus.DEFAULT_GROUP, port=port)
    try:
        exchange(bus, port)
    finally:
        bus.shutdown()
    print("stock python-can exchange ok")


if __name__ == "__main__" and INNER in sys.argv:
    _inner()
