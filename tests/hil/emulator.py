#!/usr/bin/env python3
"""Allegro Hand v4 emulator on python-can's UDP multicast bus (loopback).

Speaks the v4 protocol with cantools and the DBC files shipped in
``can/dbc/`` (none of this project's Rust code is used), simulates the hand
with a :class:`hand_model.HandModel`, injects faults on request and logs
every frame it observes.

Behaviour:
  * RTR INFORMATION -> INFORMATION (hw/fw version, hand type, palm
    temperature, status byte = servo bit | injected fault bits);
  * RTR SERIAL -> SERIAL;
  * SET_PERIOD -> position/IMU/temperature/status report periods (0 stops);
  * SERVO_ON / SERVO_OFF (off zeroes the torques);
  * SET_TORQUE -> duty per joint, tau = duty / duty_per_nm while servo on;
  * every position period: steps the model, sends POSITION finger 1..4 and
    (``--tactile``) TACTILE finger 1..4 with one sequence number;
  * CONFIG (0x1A0) is logged and counted, never acted on.

Models (``--model``): ``joint-space`` (default, hand_model.JointSpaceModel)
or ``plant-fmu``: the HandObjectPlant FMU through fmpy
(plant_fmu_model.PlantFmuModel; ``--plant-fmu PATH --scenario paper-sim
--joint-map examples/hil/paper_sim_joint_map.toml``), which also implies
``--tactile --tactile-first``.

Timing: the first position set after SET_PERIOD reports the initial state;
every later one first steps the model by one period with the torques
received. ``--lockstep`` makes the hand wait (at most
``--lockstep-timeout-ms``) for the 4 SET_TORQUE frames answering a position
set before it steps and sends the next one, so a host on a loaded machine
sees the same sequence a real-time bus would give (the hand's time is
cycles x period either way). ``--tactile-first`` sends a sample's TACTILE
frames just before the POSITION frames of the same instant.

Faults, scheduled on the command line (by position cycle) or sent as JSON
lines on stdin (``--control stdin``):
  {"cmd": "stop_feedback"} / {"cmd": "resume_feedback"}
  {"cmd": "corrupt", "count": 3, "mode": "garbage"|"truncate"}
  {"cmd": "delay", "ms": 20, "count": 5}
  {"cmd": "status_bits", "bits": 2}
  {"cmd": "error_frame", "class": 64}
  {"cmd": "quit"}

Log (``--log FILE``): one JSON object per frame, ``{"t", "dir": "rx"|"tx",
"id", "rtr", "err", "dlc", "data" (hex), "name", "signals"}``; a summary
JSON line is printed on stdout at exit.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import os
import random
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import can
import cantools

sys.path.insert(0, str(Path(__file__).resolve().parent))
import loopbus  # noqa: E402
from hand_model import JointSpaceModel  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
DBC_DIR = REPO / "can" / "dbc"


def load_dbs(dbc_dir: Path = DBC_DIR):
    return (
        cantools.database.load_file(str(dbc_dir / "allegro_v4.dbc")),
        cantools.database.load_file(str(dbc_dir / "tactile.dbc")),
    )


@dataclass
class Faults:
    """Fault state; mutate under ``HandEmulator.lock``."""

    feedback_stopped: bool = False
    corrupt_left: int = 0
    corrupt_mode: str = "garbage"
    delay_s: float = 0.0
    delay_left: int = 0
    status_bits: int = 0
    error_frames: list = field(default_factory=list)
    # scheduled by cycle index: list of (cycle, command dict)
    schedule: list = field(default_factory=list)


class HandEmulator:
    def __init__(
        self,
        bus: can.BusABC,
        model=None,
        *,
        device: int = 0,
        hw_version: int = 0x0400,
        fw_version: int = 0x0402,
        hand: int = 0,
        serial: bytes = b"SAH040E1",
        duty_per_nm: float = 1200.0,
        tactile: bool = False,
        log_path: str | None = None,
        exit_after_safe_stop: bool = False,
        seed: int = 1,
        tactile_first: bool = False,
        lockstep: bool = False,
        lockstep_timeout_s: float = 1.0,
        freeze_model: bool = False,
        keep_log: int | None = None,
    ):
        self.bus = bus
        self.model = model or JointSpaceModel()
        self.db, self.db_tactile = load_dbs()
        self.device = device
        self.info = dict(HwVersion=hw_version, FwVersion=fw_version, HandType=hand, PalmTemperature=31)
        self.serial = serial.ljust(8, b"\0")[:8]
        self.duty_per_nm = duty_per_nm
        self.tactile = tactile
        self.tactile_first = tactile_first
        self.lockstep = lockstep
        self.lockstep_timeout_s = lockstep_timeout_s
        self.torques_since_tx: set[int] = set()
        self.position_tx_at: float | None = None  # monotonic, for lockstep
        self.model_started = False
        self.freeze_model = freeze_model
        self.lockstep_timeouts = 0
        self.malformed = 0  # datagrams that were not frames: counted, ignored
        self.exit_after_safe_stop = exit_after_safe_stop
        self.rng = random.Random(seed)
        self.lock = threading.Lock()
        self.faults = Faults()
        self.servo_on = False
        self.periods = dict(PositionPeriod=0, ImuPeriod=0, TemperaturePeriod=0, StatusPeriod=0)
        self.duty = [[0] * 4 for _ in range(4)]
        self.cycle = 0
        self.tactile_seq = 0
        self.stop = threading.Event()
        self.counts = dict(rx=0, tx=0, config_seen=0, corrupt_sent=0, delayed=0, unknown=0)
        self.log_file = open(log_path, "w") if log_path else None
        # every frame, or the last keep_log of them (long runs: memory stays flat;
        # the safe-stop check needs only the tail)
        self.log = [] if keep_log is None else collections.deque(maxlen=keep_log)
        self.max_abs_duty = 0
        self.t0 = time.monotonic()
        self.last_position_tx: float | None = None
        self.pending: list[tuple[float, can.Message]] = []  # delayed frames
        self._by_id = {m.frame_id: (m, self.db) for m in self.db.messages}
        self._by_id.update({m.frame_id: (m, self.db_tactile) for m in self.db_tactile.messages})
        self.safe_stop_at: float | None = None

    # -- frames -------------------------------------------------------
    def _id(self, name: str) -> int:
        db = self.db_tactile if name.startswith("TACTILE") else self.db
        return db.get_message_by_name(name).frame_id + self.device

    def _encode(self, name: str, signals: dict) -> can.Message:
        db = self.db_tactile if name.startswith("TACTILE") else self.db
        m = db.get_message_by_name(name)
        data = m.encode(signals, scaling=True, strict=True) if m.signals else b""
        return can.Message(arbitration_id=m.frame_id + self.device, data=data, is_extended_id=False)

    def _record(self, direction: str, msg: can.Message):
        rec = dict(
            t=time.monotonic() - self.t0,
            dir=direction,
            id=msg.arbitration_id,
            rtr=bool(msg.is_remote_frame),
            err=bool(msg.is_error_frame),
            dlc=msg.dlc,
            data=bytes(msg.data).hex(),
            name=None,
            signals=None,
        )
        base = msg.arbitration_id - self.device
        if not msg.is_error_frame and base in self._by_id:
            m, _ = self._by_id[base]
            rec["name"] = m.name
            if not msg.is_remote_frame and len(msg.data) == m.length:
                try:
                    rec["signals"] = m.decode(bytes(msg.data), decode_choices=False)
                except Exception:  # noqa: BLE001 - logged as undecodable
                    rec["signals"] = None
        self.log.append(rec)
        if direction == "rx" and rec["signals"] and (rec["name"] or "").startswith("SET_TORQUE"):
            self.max_abs_duty = max(self.max_abs_duty, *(abs(d) for d in rec["signals"].values()))
        if self.log_file:
            self.log_file.write(json.dumps(rec) + "\n")
            self.log_file.flush()
        return rec

    def send(self, msg: can.Message):
        self.bus.send(msg)
        self.counts["tx"] += 1
        self._record("tx", msg)

    # -- host frames ---------------------------------------------------
    def handle(self, msg: can.Message):
        self.counts["rx"] += 1
        rec = self._record("rx", msg)
        if msg.is_error_frame:
            return
        if msg.arbitration_id == 0x1A0 + self.device:
            self.counts["config_seen"] += 1
            return
        name = rec["name"]
        if msg.is_remote_frame:
            if name == "INFORMATION":
                with self.lock:
                    status = (1 if self.servo_on else 0) | self.faults.status_bits
                self.send(self._encode("INFORMATION", dict(self.info, Status=status)))
            elif name == "SERIAL":
                self.send(self._encode("SERIAL", {f"Serial{i}": b for i, b in enumerate(self.serial)}))
            return
        sig = rec["signals"]
        if name == "SERVO_ON" and msg.dlc == 0:
            self.servo_on = True
        elif name == "SERVO_OFF" and msg.dlc == 0:
            self.servo_on = False
            self.duty = [[0] * 4 for _ in range(4)]
            self._check_safe_stop()
        elif name == "SET_PERIOD" and sig is not None:
            self.periods = {k: int(v) for k, v in sig.items()}
        elif name and name.startswith("SET_TORQUE_F") and sig is not None:
            f = int(name[-1]) - 1
            self.duty[f] = [int(sig[f"Duty{j + 1}"]) for j in range(4)]
            self.torques_since_tx.add(f)
        else:
            self.counts["unknown"] += 1

    def _check_safe_stop(self):
        if safe_stop_observed(self.log, self.device) and self.safe_stop_at is None:
            self.safe_stop_at = time.monotonic() - self.t0
            if self.exit_after_safe_stop:
                self.stop.set()

    # -- faults ---------------------------------------------------------
    def command(self, c: dict):
        cmd = c.get("cmd")
        with self.lock:
            f = self.faults
            if cmd == "stop_feedback":
                f.feedback_stopped = True
            elif cmd == "resume_feedback":
                f.feedback_stopped = False
            elif cmd == "corrupt":
                f.corrupt_left = int(c.get("count", 1))
                f.corrupt_mode = c.get("mode", "garbage")
            elif cmd == "delay":
                f.delay_s = float(c.get("ms", 10)) / 1000.0
                f.delay_left = int(c.get("count", 1))
            elif cmd == "status_bits":
                f.status_bits = int(c.get("bits", 0)) & 0x1E
            elif cmd == "error_frame":
                f.error_frames.append(int(c.get("class", 0x40)))
            elif cmd == "quit":
                self.stop.set()
            else:
                raise ValueError(f"unknown command {c!r}")

    # -- periodic reports -----------------------------------------------
    def _position_frames(self) -> list[can.Message]:
        q = self.model.joint_angles()
        out = []
        for f in range(4):
            sig = {}
            for j in range(4):
                deg = math.degrees(q[4 * f + j])
                sig[f"Joint{j + 1}"] = max(-166.65, min(166.6449, deg))
            out.append(self._encode(f"POSITION_F{f + 1}", sig))
        return out

    def _tactile_frames(self) -> list[can.Message]:
        contacts = self.model.contacts()
        if contacts is None:
            return []
        self.tactile_seq = (self.tactile_seq + 1) % 256
        out = []
        for f, (p, valid) in enumerate(contacts):
            sig = dict(PfcX=p[0], PfcY=p[1], PfcZ=p[2], Valid=1 if valid else 0, Seq=self.tactile_seq)
            out.append(self._encode(f"TACTILE_F{f + 1}", sig))
        return out

    def _corrupt(self, msg: can.Message, mode: str) -> can.Message:
        self.counts["corrupt_sent"] += 1
        if mode == "truncate":
            return can.Message(arbitration_id=msg.arbitration_id, data=bytes(msg.data[:5]), is_extended_id=False)
        data = bytes(self.rng.randrange(256) for _ in range(len(msg.data)))
        return can.Message(arbitration_id=msg.arbitration_id, data=data, is_extended_id=False)

    def tick(self, dt: float):
        # scheduled faults
        for cyc, c in [s for s in self.faults.schedule if s[0] == self.cycle]:
            self.command(c)
        tau = [0.0] * 16
        if self.servo_on:
            tau = [self.duty[j // 4][j % 4] / self.duty_per_nm for j in range(16)]
        if self.model_started and not self.freeze_model:
            self.model.step(tau, dt)
        self.model_started = True
        with self.lock:
            f = self.faults
            errors, f.error_frames = f.error_frames, []
            stopped = f.feedback_stopped
            status_bits = f.status_bits
        for cls in errors:
            self.send(can.Message(arbitration_id=cls, is_error_frame=True, data=bytes(8), is_extended_id=False))
        if status_bits and self.periods.get("StatusPeriod", 0) == 0:
            # fault bits are pushed even when STATUS reports are off
            self.send(self._encode("STATUS", _status_signals(status_bits | (1 if self.servo_on else 0))))
        if not stopped:
            frames = self._position_frames()
            with self.lock:
                if f.corrupt_left > 0:
                    k = self.rng.randrange(4)
                    frames[k] = self._corrupt(frames[k], f.corrupt_mode)
                    f.corrupt_left -= 1
            if self.tactile:
                tactile = self._tactile_frames()
                frames = tactile + frames if self.tactile_first else frames + tactile
            with self.lock:
                delay = 0.0
                if f.delay_left > 0:
                    delay = f.delay_s
                    f.delay_left -= 1
            if delay > 0:
                self.counts["delayed"] += len(frames)
                due = time.monotonic() + delay
                self.pending.extend((due, m) for m in frames)
            else:
                for m in frames:
                    self.send(m)
                self.last_position_tx = time.monotonic() - self.t0
            self.torques_since_tx = set()
            self.position_tx_at = time.monotonic()
        self.cycle += 1

    def _flush_pending(self):
        now = time.monotonic()
        due = [p for p in self.pending if p[0] <= now]
        self.pending = [p for p in self.pending if p[0] > now]
        for _, m in due:
            self.send(m)
            self.last_position_tx = time.monotonic() - self.t0

    # -- main loop --------------------------------------------------------
    def run(self, max_seconds: float | None = None):
        timers = {}  # report name -> next due (monotonic)
        end = None if max_seconds is None else time.monotonic() + max_seconds
        last_position_step = time.monotonic()
        while not self.stop.is_set():
            now = time.monotonic()
            if end is not None and now >= end:
                break
            for key in ("PositionPeriod", "StatusPeriod", "TemperaturePeriod", "ImuPeriod"):
                p = self.periods.get(key, 0)
                if p <= 0:
                    timers.pop(key, None)
                elif key not in timers:
                    timers[key] = now + p / 1000.0
            blocked_until = None
            if (self.lockstep and "PositionPeriod" in timers and self.servo_on
                    and self.position_tx_at is not None and len(self.torques_since_tx) < 4):
                limit = self.position_tx_at + self.lockstep_timeout_s
                if now < limit:
                    blocked_until = limit
                elif timers["PositionPeriod"] <= now:
                    self.lockstep_timeouts += 1
            due = [k for k, t in timers.items() if t <= now
                   and not (k == "PositionPeriod" and blocked_until is not None)]
            for k in due:
                period = self.periods[k] / 1000.0
                timers[k] = max(timers[k] + period, now + period / 4)
                if k == "PositionPeriod":
                    self.tick(period)
                    last_position_step = now
                elif k == "StatusPeriod":
                    with self.lock:
                        bits = self.faults.status_bits
                    self.send(self._encode("STATUS", _status_signals(bits | (1 if self.servo_on else 0))))
                elif k == "TemperaturePeriod":
                    for f in range(4):
                        self.send(self._encode(f"TEMPERATURE_F{f + 1}", {f"Temp{j + 1}": 35 for j in range(4)}))
                elif k == "ImuPeriod":
                    self.send(self._encode("IMU", dict(QuatW=16384, QuatX=0, QuatY=0, QuatZ=0)))
            self._flush_pending()
            waits = [t for k, t in timers.items() if not (k == "PositionPeriod" and blocked_until is not None)]
            waits += [p[0] for p in self.pending]
            if blocked_until is not None:
                waits.append(blocked_until)
            timeout = 0.05 if not waits else max(0.0, min(min(waits) - time.monotonic(), 0.05))
            msg = self._recv(timeout)
            while msg is not None:
                self.handle(msg)
                msg = self._recv(0.0)
        del last_position_step

    def _recv(self, timeout: float):
        """One frame from the bus, or None. A datagram that is not a python-can
        frame (garbage, a truncated msgpack map, unknown keys) is counted in
        ``malformed`` and ignored: one bad datagram must not end the emulator."""
        try:
            return self.bus.recv(timeout)
        except can.CanOperationError as e:
            if isinstance(e.__cause__, OSError):
                raise
            self.malformed += 1
            return None

    def summary(self) -> dict:
        model = self.model.summary() if hasattr(self.model, "summary") else None
        return dict(
            model=model,
            malformed=self.malformed,
            lockstep_timeouts=self.lockstep_timeouts,
            counts=self.counts,
            cycles=self.cycle,
            servo_on=self.servo_on,
            periods=self.periods,
            last_position_tx=self.last_position_tx,
            safe_stop_at=self.safe_stop_at,
            safe_stop_observed=safe_stop_observed(self.log, self.device),
            max_abs_duty=self.max_abs_duty,
        )


def _status_signals(bits: int) -> dict:
    names = ["ServoOn", "JointOverTemp", "Throttling", "JointCommTimeout", "PalmOverTemp"]
    return {n: (bits >> k) & 1 for k, n in enumerate(names)}


def safe_stop_observed(log: list[dict], device: int = 0) -> bool:
    """True when the received frames end with the safe stop: zero torque on
    all 4 fingers, then SET_PERIOD all zero, then SERVO_OFF, with no non-zero
    torque or SERVO_ON after the zero-torque frames began."""
    rx = [r for r in list(log) if r["dir"] == "rx" and r["name"]]
    # the last point from which all torques were zero
    start = None
    for i, r in enumerate(rx):
        if r["name"].startswith("SET_TORQUE"):
            zero = r["signals"] is not None and all(v == 0 for v in r["signals"].values())
            if not zero:
                start = None
            elif start is None:
                start = i
        elif r["name"] == "SERVO_ON" and not r["rtr"]:
            start = None
    if start is None:
        return False
    zeroed, period_off = set(), False
    for r in rx[start:]:
        n = r["name"]
        if n.startswith("SET_TORQUE"):
            if period_off:
                return False
            zeroed.add(n)
        elif n == "SET_PERIOD" and r["signals"] and all(v == 0 for v in r["signals"].values()):
            period_off = len(zeroed) == 4
        elif n == "SERVO_OFF" and period_off:
            return True
    return False


def read_log(path: str | os.PathLike) -> list[dict]:
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def main(argv=None, bus: can.BusABC | None = None) -> int:
    """The emulator's command line; ``bus``: a python-can bus to speak on instead
    of the loopback UDP bus of ``--port`` (e.g. a ``virtual`` bus behind the CAN
    bridge, tests/hil/test_bridge.py)."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--port", type=int, default=loopbus.DEFAULT_PORT)
    ap.add_argument("--group", default=loopbus.DEFAULT_GROUP)
    ap.add_argument("--device-id", type=int, default=0, choices=range(4))
    ap.add_argument("--hand", type=int, default=0, help="0 right, 1 left")
    ap.add_argument("--fw-version", type=lambda s: int(s, 0), default=0x0402)
    ap.add_argument("--hw-version", type=lambda s: int(s, 0), default=0x0400)
    ap.add_argument("--duty-per-nm", type=float, default=1200.0)
    ap.add_argument("--tactile", action="store_true", help="send TACTILE frames with every position set")
    ap.add_argument("--log", help="JSONL log of every frame")
    ap.add_argument("--max-seconds", type=float, default=60.0)
    ap.add_argument("--exit-after-safe-stop", action="store_true")
    ap.add_argument("--control", choices=["none", "stdin"], default="none")
    ap.add_argument("--stop-feedback-at-cycle", type=int)
    ap.add_argument("--corrupt-at-cycle", type=int)
    ap.add_argument("--corrupt-count", type=int, default=1)
    ap.add_argument("--corrupt-mode", choices=["garbage", "truncate"], default="truncate")
    ap.add_argument("--delay-at-cycle", type=int)
    ap.add_argument("--delay-ms", type=float, default=20.0)
    ap.add_argument("--delay-count", type=int, default=1)
    ap.add_argument("--status-bits-at-cycle", type=int)
    ap.add_argument("--status-bits", type=lambda s: int(s, 0), default=0x08)
    ap.add_argument("--error-frame-at-cycle", type=int)
    ap.add_argument("--error-class", type=lambda s: int(s, 0), default=0x40)
    ap.add_argument("--model", choices=["joint-space", "plant-fmu"], default="joint-space")
    ap.add_argument("--plant-fmu", help="HandObjectPlant.fmu (with --model plant-fmu)")
    ap.add_argument("--scenario", default="paper-sim", help="plant scenario (name or file)")
    ap.add_argument("--joint-map", default=str(REPO / "examples" / "hil" / "paper_sim_joint_map.toml"),
                    help="joint-mapping file shared with the runner (plant-fmu model)")
    ap.add_argument("--friction-enforced", choices=["default", "true", "false"], default="default")
    ap.add_argument("--plant-set", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--tactile-first", action="store_true")
    ap.add_argument("--lockstep", action="store_true",
                    help="wait for the 4 torque frames of a set before the next one")
    ap.add_argument("--lockstep-timeout-ms", type=float, default=1000.0)
    ap.add_argument("--keep-log", type=int, metavar="N",
                    help="keep only the last N frames in memory (long runs); default all")
    ap.add_argument("--freeze-model", action="store_true",
                    help="never step the model: the hand reports its initial state (e.g. the grasp) "
                         "every cycle (latency benchmark: every controller tick then solves its QP)")
    a = ap.parse_args(argv)

    model = None
    if a.model == "plant-fmu":
        if not a.plant_fmu:
            ap.error("--model plant-fmu needs --plant-fmu PATH")
        from plant_fmu_model import PlantFmuModel

        params = {}
        for kv in a.plant_set:
            k, _, v = kv.partition("=")
            try:
                params[k.strip()] = float(v)
            except ValueError:
                params[k.strip()] = v.strip()
        fe = None if a.friction_enforced == "default" else a.friction_enforced == "true"
        model = PlantFmuModel(a.plant_fmu, a.joint_map, scenario=a.scenario, friction_enforced=fe,
                              parameters=params)
        a.tactile = True
        a.tactile_first = True

    if bus is None:
        bus = loopbus.open_bus(a.port, a.group)
    emu = HandEmulator(
        bus, model, device=a.device_id, hand=a.hand, fw_version=a.fw_version, hw_version=a.hw_version,
        duty_per_nm=a.duty_per_nm, tactile=a.tactile, log_path=a.log,
        exit_after_safe_stop=a.exit_after_safe_stop, tactile_first=a.tactile_first,
        lockstep=a.lockstep, lockstep_timeout_s=a.lockstep_timeout_ms / 1000.0,
        freeze_model=a.freeze_model, keep_log=a.keep_log,
    )
    s = emu.faults.schedule
    if a.stop_feedback_at_cycle is not None:
        s.append((a.stop_feedback_at_cycle, {"cmd": "stop_feedback"}))
    if a.corrupt_at_cycle is not None:
        s.append((a.corrupt_at_cycle, {"cmd": "corrupt", "count": a.corrupt_count, "mode": a.corrupt_mode}))
    if a.delay_at_cycle is not None:
        s.append((a.delay_at_cycle, {"cmd": "delay", "ms": a.delay_ms, "count": a.delay_count}))
    if a.status_bits_at_cycle is not None:
        s.append((a.status_bits_at_cycle, {"cmd": "status_bits", "bits": a.status_bits}))
    if a.error_frame_at_cycle is not None:
        s.append((a.error_frame_at_cycle, {"cmd": "error_frame", "class": a.error_class}))
    if a.control == "stdin":
        def reader():
            for line in sys.stdin:
                if line.strip():
                    try:
                        emu.command(json.loads(line))
                    except (ValueError, json.JSONDecodeError) as e:
                        print(json.dumps({"control_error": str(e)}), flush=True)
            emu.stop.set()
        threading.Thread(target=reader, daemon=True).start()
    import signal

    signal.signal(signal.SIGTERM, lambda *_: emu.stop.set())
    print(json.dumps({"ready": True, "port": a.port}), flush=True)
    try:
        emu.run(max_seconds=a.max_seconds)
    except KeyboardInterrupt:
        pass
    finally:
        print(json.dumps({"summary": emu.summary()}), flush=True)
        bus.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
