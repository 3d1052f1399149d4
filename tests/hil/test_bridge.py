"""The python-can CAN bridge (``python -m blindgrasp_cosim.canbridge``) without hardware.

1. python-can's ``virtual`` bus: the hand emulator (plant FMU, lockstep) on one
   end, the bridge on the other, ``grasp-runner hil --bus udp:PORT`` behind it:
   the e2e hold run of test_hil_e2e.py again, with the same outcome, and the
   latency the bridge adds;
2. an slcan adapter faked on a pseudo-terminal (python-can's ``slcan``
   interface on the pty's slave): a hold run through it, then the pty closed
   mid-run: the bridge stops with a message and status 3, the runner trips its
   watchdog, and the device saw no frame after the unplug;
3. a socketcand server faked on 127.0.0.1 (python-can's ``socketcand``):
   frames both ways, remote frames refused (socketcand's raw mode has none),
   the server killed mid-run: the same exit;
4. CONFIG towards the hand dropped (passed with ``--allow-config``), foreign
   ids filtered, a 20 000-frame flood counted without a crash, no SET_TORQUE
   frame duplicated; SIGTERM: a clean exit with the summary.

Tests 2 and 3 use the emulator's joint-space model and the runner's
``builtin:hold`` controller (no FMU); test 1 needs both FMUs (skipped without,
failed under REQUIRE_FMUS=1). The slcan interface needs pyserial
(requirements.txt): without it that test fails, saying so.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import can
import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(REPO / "python"))
from blindgrasp_cosim import canbridge, loopbus  # noqa: E402
from emulator import read_log, safe_stop_observed  # noqa: E402
from rustbin import grasp_runner, unique_port  # noqa: E402
from test_hil_e2e import E2E_SETS, REAL_MAP, Rig, fmus, paper_runner_args, plant_emulator_args  # noqa: E402

RIGS = HERE / "bridge_rigs.py"
PERIOD_MS = 3
BRIDGE = [sys.executable, "-m", "blindgrasp_cosim.canbridge"]
#: The runner's watchdog in the unplug runs (periods): loose, for a loaded machine.
UNPLUG_PERIODS = 60


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO / "python"), *filter(None, [env.get("PYTHONPATH")])])
    return env


def _json_lines(text: str) -> list[dict]:
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("{"):
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                pass
    return out


def _pick(lines, key):
    return next((x[key] for x in reversed(lines) if key in x), None)


def _runner(port, *args):
    # 1 s per INFORMATION/SERIAL reply (as test_hil_e2e.py): a loaded 2-core machine
    return subprocess.Popen([grasp_runner(), "hil", "--bus", f"udp:{port}", "--period-ms", str(PERIOD_MS),
                             "--reply-timeout-ms", "1000", *args],
                            cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _report(proc, timeout):
    out, err = proc.communicate(timeout=timeout)
    lines = _json_lines(out)
    return (lines[-1] if lines else {}), err


def _kill(*procs):
    for p in procs:
        if p is not None and p.poll() is None:
            p.kill()
            p.communicate()


def _torques(log):
    return [r for r in log if r["dir"] == "rx" and (r["name"] or "").startswith("SET_TORQUE")]


def _hold_args(*extra):
    return ["--controller", "builtin:hold", "--joint-map", str(REAL_MAP), *extra]


# -- 1. virtual bus: the e2e hold run through the bridge ------------------------------------------


def test_e2e_hold_through_the_bridge_on_a_virtual_bus(tmp_path):
    """test_hil_e2e.py's e2e run (the proposed law holds the paper object for 5 s of
    hand time, the plant FMU in the emulator) with the bridge between the hand and the
    runner, and the bridge's latency."""
    c, p = fmus()
    runner_exe = grasp_runner()
    port = unique_port()
    log, stats = tmp_path / "emu.jsonl", tmp_path / "stats.json"
    rig = subprocess.Popen([sys.executable, str(RIGS), "virtual", "--udp-port", str(port), "--stats", str(stats),
                            "--", "--log", str(log), "--exit-after-safe-stop", "--max-seconds", "300",
                            *plant_emulator_args(p)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    runner = None
    try:
        ready = json.loads(rig.stdout.readline() or "{}")
        assert ready.get("ready"), rig.stderr.read()
        assert runner_exe
        runner = _runner(port, *paper_runner_args(c, *E2E_SETS, "--duration", "5", "--report-latency"))
        r, err = _report(runner, 400)
        out, rig_err = rig.communicate(timeout=60)
    finally:
        _kill(runner, rig)
    lines = _json_lines(out)
    emu, br = _pick(lines, "summary"), _pick(lines, "canbridge")
    assert emu is not None and br is not None, out + rig_err
    # the outcome of test_hil_e2e.py::test_e2e_proposed_law_holds_the_paper_object_for_5_s
    assert r.get("stop_reason") == "completed", (r, err[-3000:])
    assert runner.returncode == 0
    assert r["cycles"] == 1667 and r["hand_time_s"] >= 5.0
    assert r["frames"]["corrupt"] == 0 and r["safe_stop_complete"]
    m = emu["model"]
    assert m["kind"] == "plant-fmu" and m["failed"] is None, m
    assert m["steps"] >= 1666 and m["t"] >= 4.99, m
    assert all(m["contact_valid"]), m
    assert m["max_displacement"] < 0.2, m
    elog = read_log(log)
    assert safe_stop_observed(elog) and emu["safe_stop_observed"]
    assert emu["lockstep_timeouts"] == 0, emu
    # the bridge: everything forwarded once, nothing dropped, every torque frame the hand
    # got is one the runner sent (4 per cycle + the safe stop's 4)
    up, down = br["up"], br["down"]
    assert br["failure"] is None, br
    for lane in (up, down):
        assert lane["queue_dropped"] == lane["send_failed"] == lane["config_dropped"] == 0, lane
        assert lane["filtered_total"] == 0, lane
        assert lane["forwarded"] == lane["received"], lane
    assert down["set_torque_in"] == down["set_torque_out"] == len(_torques(elog)) == 4 * r["cycles"] + 4, down
    assert up["forwarded"] >= 8 * r["cycles"]  # 4 POSITION + 4 TACTILE a cycle
    assert json.loads(stats.read_text())["canbridge"] == br
    # the same closed loop as without the bridge (lockstep: the hand's time is its cycle
    # count, so the run does not depend on timing): the same object motion, exactly
    direct = Rig(tmp_path, emu_args=plant_emulator_args(p),
                 runner_args=paper_runner_args(c, *E2E_SETS, "--duration", "5"), max_seconds=300)
    r0, emu0, _ = direct.finish(timeout=400)
    assert r0.get("stop_reason") == "completed" and r0["cycles"] == r["cycles"], r0
    for key in ("object_position", "max_displacement", "contact_valid", "steps"):
        assert emu0["model"][key] == m[key], (key, emu0["model"][key], m[key])
    lat_up, lat_down = up["latency_us"], down["latency_us"]
    assert lat_up["n"] == up["forwarded"] and lat_down["n"] == down["forwarded"]
    assert 0 <= lat_up["p50"] <= lat_up["p99"] <= lat_up["max"]
    assert 0 <= lat_down["p50"] <= lat_down["p99"] <= lat_down["max"]
    print(f"\nbridge (virtual bus, in the emulator's process) over {r['cycles']} cycles: "
          f"up (hand -> runner) p50 {lat_up['p50']} us, p99 {lat_up['p99']} us, max {lat_up['max']} us; "
          f"down (runner -> hand) p50 {lat_down['p50']} us, p99 {lat_down['p99']} us, max {lat_down['max']} us; "
          f"runner latency {r['latency_us']}; object max displacement {m['max_displacement']:.2e} m")


@pytest.mark.parametrize("cls", [0x40, 0x00], ids=["bus-off", "no-class"])
def test_adapter_error_frames_stop_the_runner_through_the_bridge(tmp_path, cls):
    """An error frame on the adapter (bus-off; or one without a SocketCAN class, as
    non-SocketCAN interfaces report them) reaches the runner, which stops with
    bus_error and sends the safe stop, which the bridge forwards to the hand."""
    runner_exe = grasp_runner()
    port = unique_port()
    log = tmp_path / "emu.jsonl"
    rig = subprocess.Popen([sys.executable, str(RIGS), "virtual", "--udp-port", str(port), "--",
                            "--log", str(log), "--exit-after-safe-stop", "--max-seconds", "60", "--tactile",
                            "--error-frame-at-cycle", "80", "--error-class", hex(cls)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    runner = None
    try:
        assert json.loads(rig.stdout.readline() or "{}").get("ready"), rig.stderr.read()
        assert runner_exe
        runner = _runner(port, *_hold_args("--periods-timeout", "40"))
        r, err = _report(runner, 60)
        out, rig_err = rig.communicate(timeout=60)
    finally:
        _kill(runner, rig)
    br = _pick(_json_lines(out), "canbridge")
    assert r.get("stop_reason") == "bus_error", (r, err[-2000:])
    assert 70 <= r["cycles"] <= 81, r
    up = br["up"]
    assert up["error_frames"] == 1, up
    # every frame from the adapter is forwarded, except those still queued when the
    # run ended (a loaded machine leaves a few in the lane at the stop): none filtered,
    # none failed, every one accounted for
    assert up["filtered_total"] == 0 and up["send_failed"] == 0 and up["config_dropped"] == 0, up
    assert up["received"] == up["forwarded"] + up["not_sent_at_stop"] + up["queue_dropped"], up
    assert up["forwarded"] >= 0.95 * up["received"], up
    assert safe_stop_observed(read_log(log))


# -- 2. slcan on a pseudo-terminal: frames both ways, then the unplug --------------------------------


def _require_pyserial():
    try:
        import serial  # noqa: F401
    except ImportError:
        pytest.fail("pyserial is not installed: python-can's slcan interface needs it "
                    "(requirements.txt pins it; rebuild the venv with scripts/venv.sh)")


def _unplug_run(tmp_path, kind, bridge_args, *, unplug_after_torques):
    """The emulator on a fake adapter, the bridge as its own process, the runner's hold
    controller; the adapter is pulled after some torque frames. Returns what each saw."""
    runner_exe = grasp_runner()
    port = unique_port()
    log = tmp_path / f"emu-{kind}.jsonl"
    rig = subprocess.Popen([sys.executable, str(RIGS), kind, "--unplug-after-torques", str(unplug_after_torques),
                            "--", "--log", str(log),
                            "--tactile", "--tactile-first",
                            "--lockstep", "--max-seconds", "60"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    bridge = runner = None
    try:
        where = json.loads(rig.stdout.readline() or "{}")
        assert where, rig.stderr.read()
        bridge = subprocess.Popen([*BRIDGE, *bridge_args(where), "--udp-port", str(port),
                                   "--stats", str(tmp_path / "stats.json"), "--log", str(tmp_path / "bridge.jsonl")],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
        ready = json.loads(bridge.stdout.readline() or "{}")
        assert ready.get("ready"), bridge.stderr.read()
        emu_ready = json.loads(rig.stdout.readline() or "{}")
        assert emu_ready.get("ready"), rig.stderr.read()
        runner = _runner(port, *_hold_args("--periods-timeout", str(UNPLUG_PERIODS)))
        assert runner_exe
        b_out, b_err = bridge.communicate(timeout=60)
        r, r_err = _report(runner, 60)
        rig_out, rig_err = rig.communicate(timeout=60)
    finally:
        _kill(runner, bridge, rig)
    rig_lines = _json_lines(rig_out)
    return dict(report=r, runner_rc=runner.returncode, runner_err=r_err, bridge_rc=bridge.returncode,
                bridge_err=b_err, bridge=_pick(_json_lines(b_out), "canbridge"), log=read_log(log),
                device=_pick(rig_lines, "device"), unplugged_at=_pick(rig_lines, "unplugged_at"),
                rig_err=rig_err, bridge_log=read_log(tmp_path / "bridge.jsonl"))


def _assert_unplug(res, what):
    r, br = res["report"], res["bridge"]
    # the bridge: a clear message, status 3, the summary line
    assert res["bridge_rc"] == 3, (res["bridge_rc"], res["bridge_err"])
    assert "stopped forwarding" in res["bridge_err"], res["bridge_err"]
    assert any(w in res["bridge_err"] for w in what), (what, res["bridge_err"])
    assert "watchdog" in res["bridge_err"] and "cannot reach the hand" in res["bridge_err"]
    assert br is not None and br["stop_reason"] == "adapter_gone", br
    assert any(w in br["failure"] for w in what), (what, br)
    # the runner: ran, then the watchdog tripped (no position set after the unplug) and
    # the safe stop was sent (onto the UDP bus: nobody forwards it any more)
    assert r.get("stop_reason") == "feedback_timeout", (r, res["runner_err"][-2000:])
    assert res["runner_rc"] == 3
    assert r["cycles"] >= 20, r
    # the hand: torque frames up to the unplug, none after it, and no safe stop
    torques = _torques(res["log"])
    assert len(torques) >= 4 * 20
    t_unplug = res["unplugged_at"]
    assert t_unplug is not None
    rx_after = [x for x in res["bridge_log"] if x.get("lane") == "down" and x.get("action") == "forwarded"
                and x["t"] > t_unplug + 0.05]
    assert rx_after == [], rx_after[:3]
    assert not safe_stop_observed(res["log"])
    # no frame forwarded after the failure; every torque frame the hand got came once
    # from the runner. The send at the unplug may raise after its bytes went out (slcan's
    # flush fails on the closed pty), so it counts apart; only that one send can fail
    d = br["down"]
    assert d["last_tx_unix_s"] <= br["stopped_unix_s"]
    assert d["set_torque_send_failed"] <= 1, d
    assert d["set_torque_out"] + d["set_torque_send_failed"] <= d["set_torque_in"], d
    assert len(torques) <= d["set_torque_out"] + d["set_torque_send_failed"], d
    return torques


def test_slcan_on_a_pty_passes_frames_and_the_unplug_stops_everything(tmp_path):
    _require_pyserial()
    res = _unplug_run(tmp_path, "slcan",
                      lambda w: ["--interface", "slcan", "--channel", w["tty"], "--bus-arg", "sleep_after_open=0"],
                      unplug_after_torques=4 * 60)
    # the reader sees the closed pty first (or, should the runner send first, the writer)
    torques = _assert_unplug(res, ("CAN adapter receive failed", "CAN adapter send failed"))
    dev = res["device"]
    # slcan: opened at 1 Mbit/s (S8), the runner's handshake and torques reached the hand
    assert dev["opened"] >= 1 and dev.get("bitrate_S8") == 1, dev
    assert dev["rx_set_torque"] == len(torques) >= 4 * 60, dev
    assert dev.get("rx_after_unplug", 0) == 0
    # the hand's frames reached the runner (its cycles came through the pty)
    assert res["report"]["cycles"] >= 55, res["report"]
    up, down = res["bridge"]["up"]["latency_us"], res["bridge"]["down"]["latency_us"]
    print(f"\nslcan: {res['report']['cycles']} cycles, {len(torques)} torque frames; the bridge stopped "
          f"{res['bridge']['stopped_unix_s'] - res['unplugged_at']:.3f} s after the unplug; runner: "
          f"{res['report']['stop_reason']} after {res['report'].get('tripped_after_ms')} ms; bridge latency "
          f"up p50 {up['p50']} / p99 {up['p99']} / max {up['max']} us, down p50 {down['p50']} / p99 {down['p99']} "
          f"/ max {down['max']} us")


# -- 3. socketcand on 127.0.0.1 -------------------------------------------------------------------


def _socketcand_args(w):
    return ["--interface", "socketcand", "--channel", "can0", "--bus-arg", "host=127.0.0.1",
            "--bus-arg", f"port={w['port']}"]


def test_socketcand_frames_both_ways_remote_frames_refused_and_the_kill(tmp_path):
    """socketcand's raw mode has no remote frames (python-can would send `< send 200 8  >`,
    which socketcand rejects): the bridge refuses them, so the runner's handshake (RTR
    INFORMATION) cannot pass; a UDP host of the test's own plays the runner here."""
    port = unique_port()
    log = tmp_path / "emu.jsonl"
    rig = subprocess.Popen([sys.executable, str(RIGS), "socketcand", "--", "--log", str(log),
                            "--tactile", "--tactile-first",
                            "--max-seconds", "60"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    bridge = host = None
    try:
        where = json.loads(rig.stdout.readline() or "{}")
        assert where.get("port"), rig.stderr.read()
        bridge = subprocess.Popen([*BRIDGE, *_socketcand_args(where), "--udp-port", str(port),
                                   "--log", str(tmp_path / "bridge.jsonl")],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
        assert json.loads(bridge.stdout.readline() or "{}").get("ready"), bridge.stderr.read()
        assert json.loads(rig.stdout.readline() or "{}").get("ready"), rig.stderr.read()
        host = loopbus.open_bus(port)
        host.send(can.Message(arbitration_id=0x200, is_remote_frame=True, dlc=8, is_extended_id=False))
        host.send(can.Message(arbitration_id=0x104, dlc=0, is_extended_id=False))  # SERVO_OFF
        host.send(can.Message(arbitration_id=0x204, data=bytes([3, 0, 0, 0, 0, 0, 0, 0]),
                              is_extended_id=False))  # SET_PERIOD: position every 3 ms
        host.send(can.Message(arbitration_id=0x100, dlc=0, is_extended_id=False))  # SERVO_ON
        positions, torques_sent, t_end = 0, 0, time.monotonic() + 30
        while positions < 200 and time.monotonic() < t_end:
            m = host.recv(0.5)
            if m is not None and 0x080 <= m.arbitration_id <= 0x08C and not m.is_error_frame:
                positions += 1
                if m.arbitration_id == 0x08C:  # a set is complete: answer with 4 torque frames
                    for f in range(4):
                        host.send(can.Message(arbitration_id=0x180 + 4 * f, data=bytes(8), is_extended_id=False))
                        torques_sent += 1
        assert positions >= 200, positions
        time.sleep(0.2)
        killed_at = time.time()
        rig.kill()
        rig.communicate(timeout=30)
        dead_at = time.time()  # SIGKILL is asynchronous: the server is gone by now
        b_out, b_err = bridge.communicate(timeout=30)
        # what the host still reads was forwarded before the bridge stopped
        late = 0
        while host.recv(0.3) is not None:
            late += 1
    finally:
        if host is not None:
            host.shutdown()
        _kill(bridge, rig)
    br = _pick(_json_lines(b_out), "canbridge")
    elog = read_log(log)
    rx = [x for x in elog if x["dir"] == "rx"]
    names = [x["name"] for x in rx]
    assert bridge.returncode == 3, b_err
    assert "stopped forwarding" in b_err and "socketcand server closed the connection" in b_err, b_err
    assert br["stop_reason"] == "adapter_gone" and br["stopped_unix_s"] >= killed_at, br
    assert br["stopped_unix_s"] >= dead_at - 0.5, (br["stopped_unix_s"], dead_at)
    assert br["up"]["last_tx_unix_s"] <= br["stopped_unix_s"] and br["down"]["last_tx_unix_s"] <= br["stopped_unix_s"]
    # down: the data frames arrived in order, the remote frame was refused (not sent)
    assert names[:3] == ["SERVO_OFF", "SET_PERIOD", "SERVO_ON"], names[:5]
    assert br["down"]["filtered"].get("remote_unsupported") == 1, br["down"]
    assert "INFORMATION" not in names
    assert len(_torques(elog)) == torques_sent == br["down"]["set_torque_out"] == br["down"]["set_torque_in"]
    # up: positions and tactile frames reached the host; torques were answered
    assert br["up"]["forwarded"] >= positions + late
    print(f"\nsocketcand: {positions} position frames up, {torques_sent} torque frames down; "
          f"bridge stopped {br['stopped_unix_s'] - killed_at:.3f} s after the kill: {br['failure']}")


def test_socketcand_cannot_carry_the_runners_handshake(tmp_path):
    """With socketcand the runner's handshake cannot pass (no remote frames): the
    runner exits 5 naming INFORMATION; the bridge counted the refused requests."""
    port = unique_port()
    rig = subprocess.Popen([sys.executable, str(RIGS), "socketcand", "--", "--max-seconds", "30"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    bridge = runner = None
    try:
        where = json.loads(rig.stdout.readline() or "{}")
        bridge = subprocess.Popen([*BRIDGE, *_socketcand_args(where), "--udp-port", str(port)],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
        assert json.loads(bridge.stdout.readline() or "{}").get("ready"), bridge.stderr.read()
        runner = _runner(port, *_hold_args())
        r, r_err = _report(runner, 60)
        bridge.send_signal(signal.SIGTERM)
        b_out, b_err = bridge.communicate(timeout=30)
    finally:
        _kill(runner, bridge, rig)
    assert runner.returncode == 5 and r["stop_reason"] == "handshake" and "INFORMATION" in r["detail"], r
    br = _pick(_json_lines(b_out), "canbridge")
    assert bridge.returncode == 0 and br["stop_reason"] == "signal SIGTERM", (b_err, br)
    assert br["down"]["filtered"].get("remote_unsupported", 0) >= 1, br["down"]
    assert "cannot send remote frames" in b_err, b_err


# -- 4. routing, flood, duplicates, signals (in-process bridge on a virtual bus) ---------------------


class _Pair:
    """An in-process bridge on a virtual bus: ``hand`` (the virtual side) and ``host``
    (the UDP side)."""

    def __init__(self, *args):
        self.port = unique_port()
        ch = f"pair-{os.getpid()}-{self.port}"
        self.bridge = canbridge.open_bridge(canbridge.parser().parse_args(
            ["--interface", "virtual", "--channel", ch, "--udp-port", str(self.port), *args]), quiet=True).start()
        self.hand = can.Bus(interface="virtual", channel=ch)
        self.host = loopbus.open_bus(self.port)

    def drain(self, bus, idle=0.3, limit=100_000):
        got = []
        while len(got) < limit:
            m = bus.recv(idle)
            if m is None:
                break
            got.append(m)
        return got

    def close(self):
        canbridge.finish(self.bridge)
        self.hand.shutdown()
        self.host.shutdown()
        return self.bridge.summary()


def _msg(i, data=bytes(8), **kw):
    return can.Message(arbitration_id=i, data=data, is_extended_id=kw.pop("ext", False), **kw)


@pytest.mark.parametrize("allow", [False, True])
def test_config_towards_the_hand_is_dropped_unless_allowed(allow, capfd):
    pair = _Pair(*(["--allow-config"] if allow else []))
    try:
        pair.host.send(_msg(0x1A0, bytes([1, 2, 3, 4, 5, 6, 7, 8])))
        pair.host.send(_msg(0x180))
        got = pair.drain(pair.hand)
    finally:
        s = pair.close()
    ids = [m.arbitration_id for m in got]
    if allow:
        assert ids == [0x1A0, 0x180] and bytes(got[0].data) == bytes([1, 2, 3, 4, 5, 6, 7, 8])
        assert s["down"]["config_dropped"] == 0 and s["down"]["config_forwarded"] == 1
    else:
        assert ids == [0x180]
        assert s["down"]["config_dropped"] == 1 and s["down"]["forwarded"] == 1


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_config_drop_is_logged_on_stderr_and_a_signal_stops_cleanly(tmp_path, sig):
    """The CLI path: a log line per dropped CONFIG frame; SIGTERM / SIGINT: the summary,
    status 0."""
    port = unique_port()
    bridge = subprocess.Popen([*BRIDGE, "--interface", "virtual", "--channel", "cfg", "--udp-port", str(port),
                               "--stats", str(tmp_path / "s.json")],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    try:
        assert json.loads(bridge.stdout.readline() or "{}").get("ready"), bridge.stderr.read()
        host = loopbus.open_bus(port)
        for _ in range(3):
            host.send(_msg(0x1A0))
        time.sleep(0.5)
        host.shutdown()
        bridge.send_signal(sig)
        out, err = bridge.communicate(timeout=30)
    finally:
        _kill(bridge)
    assert bridge.returncode == 0, err
    assert err.count("CONFIG frame 0x1a0 towards the hand dropped") == 3, err
    s = _pick(_json_lines(out), "canbridge")
    assert s["stop_reason"] == f"signal {sig.name}" and s["down"]["config_dropped"] == 3, s
    assert "Traceback" not in err, err
    assert json.loads((tmp_path / "s.json").read_text())["canbridge"] == s


def test_foreign_ids_are_filtered_and_counted_both_ways():
    pair = _Pair("--device-id", "1", "--tactile-id", "2")
    try:
        # host -> hand: device 1's torque passes; device 0's, an unknown id, a 29-bit id,
        # a position frame (wrong direction) and a remote frame on SET_TORQUE do not
        for m in [_msg(0x181), _msg(0x180), _msg(0x123), _msg(0x181, ext=True), _msg(0x081),
                  can.Message(arbitration_id=0x181, is_remote_frame=True, dlc=8, is_extended_id=False),
                  can.Message(arbitration_id=0x201, is_remote_frame=True, dlc=8, is_extended_id=False)]:
            pair.host.send(m)
        down = pair.drain(pair.hand)
        # hand -> host: device 1's position and sensor 2's tactile pass, the others do not
        for m in [_msg(0x081), _msg(0x080), _msg(0x542), _msg(0x540), _msg(0x7FF), _msg(0x081, ext=True),
                  _msg(0x1A1), can.Message(arbitration_id=0x40, is_error_frame=True, data=bytes(8))]:
            pair.hand.send(m)
        up = pair.drain(pair.host)
    finally:
        s = pair.close()
    assert [(m.arbitration_id, m.is_remote_frame) for m in down] == [(0x181, False), (0x201, True)]
    assert [(m.arbitration_id, m.is_error_frame) for m in up] == [(0x081, False), (0x542, False), (0x1A1, False),
                                                                   (0x40, True)]
    assert s["down"]["filtered"] == {"other_device": 1, "unknown_id": 1, "extended_id": 1, "wrong_direction": 1,
                                     "remote": 1}, s["down"]
    assert s["up"]["filtered"] == {"other_device": 1, "other_sensor": 1, "unknown_id": 1, "extended_id": 1}, s["up"]
    assert s["up"]["config_forwarded"] == 1 and s["up"]["error_frames"] == 1
    assert s["up"]["received"] == 8 and s["down"]["received"] == 7


def test_error_frames_go_up_with_their_class_or_as_bus_errors():
    pair = _Pair()
    try:
        pair.hand.send(can.Message(arbitration_id=0x40, is_error_frame=True, is_extended_id=True, data=bytes(8)))
        pair.hand.send(can.Message(arbitration_id=0, is_error_frame=True, data=b"\x00"))
        up = pair.drain(pair.host)
    finally:
        pair.close()
    assert [(m.arbitration_id, m.is_error_frame, m.is_extended_id, m.dlc) for m in up] == [
        (0x40, True, False, 8), (canbridge.CAN_ERR_BUSERROR, True, False, 8)]


def test_a_flood_is_counted_without_a_crash_and_no_torque_is_duplicated():
    """20 000 POSITION frames in a burst from the hand's side onto a slow host link
    (each UDP send 0.2 ms): the queue (64) fills, the rest is dropped and counted, every
    frame is accounted for, none comes twice; then the bridge forwards as before."""
    pair = _Pair("--queue-size", "64")
    n = 20_000
    udp_send = pair.bridge.udp.send

    def slow(msg, timeout=None):
        time.sleep(0.0002)
        udp_send(msg, timeout)

    pair.bridge.udp.send = slow
    try:
        t0 = time.monotonic()
        for k in range(n):
            pair.hand.send(_msg(0x080 + 4 * (k % 4), k.to_bytes(8, "little")))
        up = pair.drain(pair.host, idle=1.0)
        flood_s = time.monotonic() - t0
        pair.bridge.udp.send = udp_send
        # the bridge still forwards after the flood, both ways
        pair.hand.send(_msg(0x040, bytes(1)))
        after = pair.drain(pair.host, idle=1.0)
        # torque frames from the host: every one at most once, in order
        for k in range(500):
            pair.host.send(_msg(0x180 + 4 * (k % 4), k.to_bytes(8, "little")))
            if k % 50 == 49:
                time.sleep(0.01)  # the UDP socket's buffer: the host's own pace
        down = pair.drain(pair.hand, idle=1.0)
    finally:
        s = pair.close()
    u, d = s["up"], s["down"]
    assert u["received"] == n + 1
    assert u["forwarded"] + u["queue_dropped"] + u["not_sent_at_stop"] + u["send_failed"] == n + 1, u
    assert len(up) <= u["forwarded"]  # the kernel may drop datagrams the host reads late
    assert u["queue_max"] == 64 and u["queue_dropped"] > 0, u
    assert [m.arbitration_id for m in after] == [0x040], after[:3]
    seq = [int.from_bytes(bytes(m.data), "little") for m in up]
    assert seq == sorted(set(seq)), "a frame came twice or out of order"
    torque_seq = [int.from_bytes(bytes(m.data), "little") for m in down]
    assert torque_seq == sorted(set(torque_seq)), "a torque frame came twice or out of order"
    assert d["set_torque_out"] == len(down) <= d["set_torque_in"] <= 500, d
    assert d["set_torque_in"] == d["received"]
    print(f"\nflood: {n} frames in {flood_s:.2f} s: {u['forwarded']} forwarded, {u['queue_dropped']} dropped "
          f"(queue 64), {len(up)} read by the host; torque {d['set_torque_in']} in, {d['set_torque_out']} out")


def test_a_failed_send_is_counted_and_never_repeated():
    pair = _Pair("--max-send-failures", "3")
    calls = []
    real = pair.hand.__class__.send

    def flaky(msg, timeout=None):
        calls.append(bytes(msg.data))
        if len(calls) == 2:
            raise can.CanOperationError("transmit buffer full")
        return real(pair.bridge.adapter, msg, timeout)

    pair.bridge.adapter.send = flaky
    try:
        for k in range(4):
            pair.host.send(_msg(0x180, bytes([k] * 8)))
        got = pair.drain(pair.hand)
        # 3 failures in a row: the adapter counts as gone
        pair.bridge.adapter.send = lambda msg, timeout=None: (_ for _ in ()).throw(can.CanOperationError("bus off"))
        for k in range(3):
            pair.host.send(_msg(0x184, bytes([k] * 8)))
        assert pair.bridge.wait(5.0)
    finally:
        s = pair.close()
    assert calls == [bytes([k] * 8) for k in range(4)]  # the failed one was not sent again
    assert [bytes(m.data)[0] for m in got] == [0, 2, 3]
    assert s["down"]["send_failed"] == 4 and s["down"]["set_torque_out"] == 3 and s["down"]["set_torque_in"] == 7
    assert s["down"]["set_torque_send_failed"] == 4
    assert s["stop_reason"] == "adapter_gone" and "3 sends in a row failed" in s["failure"], s


def test_unknown_interface_exits_1_with_a_message():
    p = subprocess.run([*BRIDGE, "--interface", "no-such-interface", "--channel", "x"], capture_output=True,
                       text=True, timeout=60, env=_env())
    assert p.returncode == 1 and "cannot open no-such-interface:x" in p.stderr, p.stderr
