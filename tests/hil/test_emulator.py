"""The Python hand emulator against the Rust host side (allegro-can's
HandSession, Watchdog, handshake and safe stop via ``allegro-frames host``)
on the loopback UDP bus. Timing on this machine is not real time: deadlines
are loose, sequences are checked exactly."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from emulator import read_log, safe_stop_observed  # noqa: E402
from rustbin import allegro_frames, unique_port  # noqa: E402

EMULATOR = HERE / "emulator.py"
PERIOD_MS = 3


class Rig:
    def __init__(self, tmp_path: Path, emu_args=(), host_args=()):
        # built (cargo, possibly minutes on a fresh target) before the emulator starts:
        # its --max-seconds clock must not run during a build
        host_exe = allegro_frames()
        self.port = unique_port()
        self.log = tmp_path / f"emu-{self.port}.jsonl"
        self.emu = subprocess.Popen(
            [sys.executable, str(EMULATOR), "--port", str(self.port), "--log", str(self.log),
             "--exit-after-safe-stop", "--max-seconds", "60", *emu_args],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )
        ready = json.loads(self.emu.stdout.readline() or "{}")
        assert ready.get("ready"), self.emu.stderr.read()
        self.host = subprocess.Popen(
            # 1 s per reply (default 500 ms): the emulator can be slow on a loaded machine
            [host_exe, "host", "--port", str(self.port), "--period-ms", str(PERIOD_MS),
             "--reply-timeout-ms", "1000", *host_args],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )

    def finish(self, timeout=60):
        try:
            out, err = self.host.communicate(timeout=timeout)
            emu_out, emu_err = self.emu.communicate(timeout=timeout)
        finally:
            for p in (self.host, self.emu):
                if p.poll() is None:
                    p.kill()
        lines = [json.loads(x) for x in out.splitlines() if x.strip()]
        host = lines[-1] if lines else {}
        assert "stop_reason" in host, out + err
        emu = [json.loads(x) for x in emu_out.splitlines() if x.strip()][-1]["summary"]
        return host, emu, read_log(self.log), lines


def rx_names(log):
    return [(r["name"], r["rtr"]) for r in log if r["dir"] == "rx"]


def test_handshake_cycles_and_safe_stop(tmp_path):
    rig = Rig(tmp_path, host_args=["--cycles", "150", "--watchdog-periods", "40", "--hold-gain", "0.5"])
    host, emu, log, lines = rig.finish()
    assert host["stop_reason"] == "requested", host
    assert host["cycles"] == 150 and host["corrupt"] == 0 and host["safe_stop_complete"]
    assert lines[0]["hand"]["serial"] == "SAH040E1" and lines[0]["hand"]["fw"] == 0x0402
    names = rx_names(log)
    assert names[:5] == [("SERVO_OFF", False), ("INFORMATION", True), ("SERIAL", True),
                         ("SET_PERIOD", False), ("SERVO_ON", False)]
    set_period = [r for r in log if r["dir"] == "rx" and r["name"] == "SET_PERIOD"][0]
    assert set_period["signals"]["PositionPeriod"] == PERIOD_MS
    # replies were sent by the emulator only after the requests
    tx = [r["name"] for r in log if r["dir"] == "tx"]
    assert tx[:2] == ["INFORMATION", "SERIAL"]
    assert tx.count("POSITION_F1") >= 150
    torque = [n for n, _ in names if n.startswith("SET_TORQUE")]
    assert len(torque) == 150 * 4 + 4
    assert safe_stop_observed(log)
    assert emu["safe_stop_observed"] and not emu["servo_on"]
    assert all(v == 0 for v in emu["periods"].values())
    print(f"host latency on loopback (position set complete -> 4 torque frames sent): {host['latency_us']}")


def test_feedback_stop_trips_watchdog_and_safe_stop_is_observed(tmp_path):
    wd_periods = 30  # 90 ms
    rig = Rig(tmp_path, emu_args=["--stop-feedback-at-cycle", "60"],
              host_args=["--cycles", "100000", "--watchdog-periods", str(wd_periods)])
    host, emu, log, _ = rig.finish()
    assert host["stop_reason"] == "feedback_timeout", host
    deadline_ms = wd_periods * PERIOD_MS
    assert host["watchdog_timeout_ms"] == deadline_ms
    assert deadline_ms <= host["tripped_after_ms"] <= deadline_ms + 250, host
    assert safe_stop_observed(log)
    # measured on the emulator's side: last position set sent -> first
    # SET_PERIOD(0) of the safe stop received
    first_stop = next(r["t"] for r in log if r["dir"] == "rx" and r["name"] == "SET_PERIOD"
                      and r["t"] > emu["last_position_tx"] and not any(r["signals"].values()))
    gap_ms = (first_stop - emu["last_position_tx"]) * 1e3
    assert deadline_ms * 0.8 <= gap_ms <= deadline_ms + 500, gap_ms
    assert host["cycles"] <= 61


def test_truncated_frames_are_counted_and_ignored(tmp_path):
    rig = Rig(tmp_path, emu_args=["--corrupt-at-cycle", "30", "--corrupt-count", "5", "--corrupt-mode", "truncate"],
              host_args=["--cycles", "120", "--watchdog-periods", "40", "--hold-gain", "0.5"])
    host, emu, log, _ = rig.finish()
    assert host["stop_reason"] == "requested", host
    assert emu["counts"]["corrupt_sent"] == 5
    assert host["corrupt"] == 5 and host["cycles"] == 120
    assert safe_stop_observed(log)


def test_garbage_frames_are_gated_without_a_torque_jump(tmp_path):
    rig = Rig(tmp_path, emu_args=["--corrupt-at-cycle", "30", "--corrupt-count", "5", "--corrupt-mode", "garbage"],
              host_args=["--cycles", "120", "--watchdog-periods", "40", "--hold-gain", "0.5",
                         "--max-step-rad", "0.2"])
    host, emu, log, _ = rig.finish()
    assert host["stop_reason"] == "requested", host
    assert host["implausible"] >= 4, host  # random payloads, right DLC
    # a garbage angle taken at face value would command up to 0.7 N m
    # (hundreds of duty); the PD hold of a still hand stays near zero
    assert emu["max_abs_duty"] < 20, emu
    assert safe_stop_observed(log)


@pytest.mark.parametrize(
    "emu_args, reason",
    [
        (["--status-bits-at-cycle", "40", "--status-bits", "0x08"], "status_fault"),
        (["--error-frame-at-cycle", "40", "--error-class", "0x40"], "bus_error"),
        (["--delay-at-cycle", "40", "--delay-ms", "400", "--delay-count", "1000"], "feedback_timeout"),
    ],
)
def test_faults_stop_the_host_with_safe_stop(tmp_path, emu_args, reason):
    rig = Rig(tmp_path, emu_args=emu_args, host_args=["--cycles", "100000", "--watchdog-periods", "40"])
    host, emu, log, _ = rig.finish()
    assert host["stop_reason"] == reason, host
    assert 30 <= host["cycles"] <= 41
    assert safe_stop_observed(log)


def test_short_delays_are_tolerated(tmp_path):
    rig = Rig(tmp_path, emu_args=["--delay-at-cycle", "30", "--delay-ms", "15", "--delay-count", "3"],
              host_args=["--cycles", "100", "--watchdog-periods", "40"])
    host, emu, log, _ = rig.finish()
    assert host["stop_reason"] == "requested", host
    assert emu["counts"]["delayed"] == 12
    assert safe_stop_observed(log)


def test_sigterm_sends_safe_stop(tmp_path):
    rig = Rig(tmp_path, host_args=["--cycles", "100000", "--watchdog-periods", "40"])
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        if rig.log.exists() and sum(1 for line in open(rig.log) if '"SERVO_ON"' in line) >= 1:
            break
        time.sleep(0.05)
    time.sleep(0.3)
    rig.host.send_signal(signal.SIGTERM)
    host, emu, log, _ = rig.finish()
    assert host["stop_reason"] == "signal", host
    assert host["cycles"] > 10
    assert safe_stop_observed(log) and emu["safe_stop_observed"]


def test_wrong_hand_is_rejected_before_servo_on(tmp_path):
    # the host does not check the hand side by default; a silent hand is the
    # case it must refuse: the emulator on another port answers nothing.
    port = unique_port()
    p = subprocess.run([allegro_frames(), "host", "--port", str(port), "--reply-timeout-ms", "100"],
                       capture_output=True, text=True, timeout=30)
    assert p.returncode == 2, p.stdout + p.stderr
    out = json.loads(p.stdout.splitlines()[-1])
    assert out["stop_reason"] == "handshake" and "INFORMATION" in out["error"]
    assert out["safe_stop_sent"] == 6


def test_emulator_counts_and_ignores_malformed_datagrams(tmp_path):
    """One bad datagram used to end the emulator: now it is counted and ignored."""
    import socket
    import struct

    import can
    import loopbus
    from can.interfaces.udp_multicast.utils import pack_message

    port = unique_port()
    emu = subprocess.Popen(
        [sys.executable, str(EMULATOR), "--port", str(port), "--max-seconds", "30"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    try:
        assert json.loads(emu.stdout.readline() or "{}").get("ready"), emu.stderr.read()
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(loopbus.LOOPBACK))
        tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, struct.pack("@I", 1))
        tx.bind((loopbus.LOOPBACK, 0))
        good = pack_message(can.Message(arbitration_id=0x200, is_remote_frame=True,
                                        is_extended_id=False, dlc=0))
        bad = [b"\xff\x00garbage", good[: len(good) // 2], b"", b"\x81\xa3foo\x01"]
        for d in bad:
            tx.sendto(d, (loopbus.DEFAULT_GROUP, port))
        time.sleep(0.3)
        assert emu.poll() is None, emu.stderr.read()
        # still serving: an INFORMATION request after the garbage gets no crash
        tx.sendto(good, (loopbus.DEFAULT_GROUP, port))
        time.sleep(0.3)
        assert emu.poll() is None, emu.stderr.read()
        emu.send_signal(signal.SIGTERM)
        out, err = emu.communicate(timeout=20)
    finally:
        if emu.poll() is None:
            emu.kill()
    assert emu.returncode == 0, err
    summary = [json.loads(x) for x in out.splitlines() if x.strip()][-1]["summary"]
    assert summary["malformed"] == len(bad), summary
