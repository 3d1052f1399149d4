"""A bridge between any python-can CAN adapter and the HIL runner's loopback UDP bus.

``grasp-runner hil --bus udp[:PORT]`` speaks python-can's ``udp_multicast`` wire
format on 127.0.0.1 (:mod:`blindgrasp_cosim.loopbus`). This module puts an
Allegro Hand v4 behind any adapter python-can drives (PCAN, Kvaser, Vector,
NI-CAN, IXXAT, slcan, gs_usb, socketcand, SocketCAN, virtual, ...) on that bus::

    python -m blindgrasp_cosim.canbridge --interface pcan --channel PCAN_USBBUS1 \\
        [--bitrate 1000000] [--udp-port 43113] [--device-id 0] [--tactile-id 0] \\
        [--allow-config] [--stats FILE] [--log FILE] [--bus-arg KEY=VALUE]...

Two lanes, one per direction:

* **up** (adapter -> UDP): the hand's frames of ``--device-id`` (STATUS,
  POSITION, IMU, TEMPERATURE, INFORMATION, SERIAL; CONFIG too, so that the
  runner sees it and stops), the tactile frames of ``--tactile-id`` and the
  adapter's error frames (as python-can error frames with the SocketCAN error
  class in ``arbitration_id``, which the runner's session stops on);
* **down** (UDP -> adapter): the host's frames for that device (SERVO_ON,
  SERVO_OFF, SET_TORQUE, SET_PERIOD, the RTR requests of INFORMATION and
  SERIAL); CONFIG (0x1A0 + id, writes the hand's permanent memory) only with
  ``--allow-config``, otherwise dropped, counted and logged.

Everything else (another device's or sensor's ids, unknown ids, 29-bit ids,
CAN FD, remote frames other than the two requests, frames going the wrong
way) is not forwarded and is counted by reason. The adapter gets receive
filters for exactly the frames of the up lane (in hardware or the kernel where
the interface supports it, otherwise python-can filters in software and the
bridge counts what it rejects).

Each lane: a reader thread receives, timestamps and classifies; a frame goes
out at once when nothing is queued ahead of it, otherwise into a bounded queue
(``--queue-size``) drained by the lane's writer thread; a full queue drops the
frame (counted). A frame is sent at most once: a failed send is counted and
logged, never retried. Latency (received on one side -> sent on the other, in
microseconds) is measured per lane. At exit one JSON summary line goes to
stdout (and to ``--stats``).

The adapter going away (its receive or send raises, the device closes, a
socketcand server closes the connection, or ``--max-send-failures`` sends in a
row fail) stops both lanes at once: the bridge exits with a message on stderr
and status 3. The runner then stops by its watchdog (feedback timeout); its
safe-stop frames cannot reach the hand any more (wire a hardware e-stop).

Exit status: 0 stopped by SIGINT / SIGTERM (or :meth:`Bridge.stop`), 1 the
adapter or the UDP bus could not be opened, 2 usage error, 3 the adapter (or
the UDP side) failed while running.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import os
import queue
import signal
import socket
import sys
import threading
import time
from array import array
from typing import Callable

import can

from . import loopbus

DEFAULT_BITRATE = 1_000_000
DEFAULT_QUEUE = 1024
#: sys.setswitchinterval of the command line (and of a process hosting a bridge).
SWITCH_INTERVAL_S = 0.0005

# -- Allegro v4 ids (can/README.md, "CAN ids"): id = (message_id << 2) | device_id --------------
STATUS, IMU, INFORMATION, SERIAL, CONFIG = 0x040, 0x0C0, 0x200, 0x220, 0x1A0
POSITION = (0x080, 0x084, 0x088, 0x08C)
TEMPERATURE = (0x0E0, 0x0E4, 0x0E8, 0x0EC)
SERVO_ON, SERVO_OFF, SET_PERIOD = 0x100, 0x104, 0x204
SET_TORQUE = (0x180, 0x184, 0x188, 0x18C)
TACTILE = (0x540, 0x544, 0x548, 0x54C)  # ((0x150 + finger) << 2) | sensor_id

HAND_TO_HOST = (STATUS, *POSITION, IMU, *TEMPERATURE, INFORMATION, SERIAL)
HOST_TO_HAND = (SERVO_ON, SERVO_OFF, *SET_TORQUE, SET_PERIOD)
HOST_REQUESTS = (INFORMATION, SERIAL)  # RTR on the reply's id
ALLEGRO_BASES = frozenset((*HAND_TO_HOST, *HOST_TO_HAND, CONFIG))

#: SocketCAN's CAN_ERR_BUSERROR: the class given to an adapter error frame that
#: carries no SocketCAN error class (python-can interfaces other than socketcan
#: report error frames with arbitration_id 0, which the runner would take for a
#: warning and ignore).
CAN_ERR_BUSERROR = 0x080
ERROR_CLASS_MASK = 0x1FFF_FFFF

#: Exit statuses.
EXIT_STOPPED, EXIT_OPEN_FAILED, EXIT_USAGE, EXIT_FAILED = 0, 1, 2, 3

#: Latency histogram: 1 us bins up to this bound, exact maximum above.
_HIST_US = 50_000
#: A direct send (received -> sent) slower than this hands the lane to its writer
#: thread until its queue is empty: the reader then only receives and queues.
_SLOW_SEND_NS = 2_000_000


class AdapterGone(Exception):
    """The CAN adapter (or the UDP side) can no longer be used."""


# -- what goes where -----------------------------------------------------------------------------


class Routing:
    """The frames each lane forwards for one hand (``device``) and one tactile
    sensor (``tactile``)."""

    def __init__(self, device: int = 0, tactile: int = 0, allow_config: bool = False):
        if not 0 <= device <= 3 or not 0 <= tactile <= 3:
            raise ValueError("device id and tactile id are 0..3")
        self.device, self.tactile, self.allow_config = device, tactile, allow_config
        self.config_id = CONFIG | device
        self._up = frozenset([b | device for b in (*HAND_TO_HOST, CONFIG)] + [t | tactile for t in TACTILE])
        self._down = frozenset(b | device for b in HOST_TO_HAND)
        self._requests = frozenset(b | device for b in HOST_REQUESTS)
        self._torque = frozenset(t | device for t in SET_TORQUE)

    def up_ids(self) -> list[int]:
        """Data-frame ids the up lane forwards (the adapter's receive filters)."""
        return sorted(self._up)

    def can_filters(self) -> list[dict]:
        return [{"can_id": i, "can_mask": 0x7FF, "extended": False} for i in self.up_ids()]

    def _foreign(self, msg: can.Message) -> str:
        """Why a standard data or remote frame is not ours."""
        i = msg.arbitration_id
        if 0x540 <= i <= 0x54F:
            return "other_sensor" if (i & 3) != self.tactile or (i & ~3) not in TACTILE else "wrong_direction"
        if (i & ~3) in ALLEGRO_BASES:
            return "other_device" if (i & 3) != self.device else "wrong_direction"
        return "unknown_id"

    def up(self, msg: can.Message) -> str | None:
        """None: forward to the host; else the reason it is not."""
        if msg.is_error_frame:
            return None
        if msg.is_fd:
            return "fd"
        if msg.is_extended_id:
            return "extended_id"
        if msg.is_remote_frame:
            return "remote"
        if msg.arbitration_id in self._up:
            return None
        return self._foreign(msg)

    def down(self, msg: can.Message) -> str | None:
        """None: forward to the hand; ``"config"``: CONFIG without
        ``allow_config``; else the reason it is not forwarded."""
        if msg.is_error_frame:
            return "error_frame"
        if msg.is_fd:
            return "fd"
        if msg.is_extended_id:
            return "extended_id"
        i = msg.arbitration_id
        if msg.is_remote_frame:
            if i in self._requests:
                return None
            return "remote"
        if i == self.config_id:
            return None if self.allow_config else "config"
        if i in self._down:
            return None
        return self._foreign(msg)

    def is_torque(self, msg: can.Message) -> bool:
        return (not msg.is_remote_frame and not msg.is_error_frame and not msg.is_extended_id
                and msg.arbitration_id in self._torque)


def normalise(msg: can.Message) -> can.Message:
    """The frame as it goes out: standard, classic CAN, no channel. An error
    frame keeps its SocketCAN error class (``CAN_ERR_BUSERROR`` if it has none)
    as an 11-bit-frame error frame, which is what the runner's UDP transport
    decodes (it drops 29-bit frames)."""
    if msg.is_error_frame:
        cls = msg.arbitration_id & ERROR_CLASS_MASK
        data = bytes(msg.data[:8]).ljust(8, b"\0")
        return can.Message(timestamp=msg.timestamp, arbitration_id=cls or CAN_ERR_BUSERROR,
                           is_extended_id=False, is_error_frame=True, dlc=8, data=data)
    if msg.is_remote_frame:
        return can.Message(timestamp=msg.timestamp, arbitration_id=msg.arbitration_id, is_extended_id=False,
                           is_remote_frame=True, dlc=msg.dlc)
    return can.Message(timestamp=msg.timestamp, arbitration_id=msg.arbitration_id, is_extended_id=False,
                       dlc=len(msg.data), data=bytes(msg.data))


# -- measurements ----------------------------------------------------------------------------------


class LatencyHistogram:
    """Latencies in microseconds: 1 us bins up to 50 ms (constant memory), exact
    maximum and mean; percentiles by nearest rank."""

    def __init__(self):
        self.bins = array("Q", bytes(8 * (_HIST_US + 1)))
        self.n = 0
        self.total = 0
        self.max = 0

    def add(self, us: int):
        us = max(0, us)
        self.bins[min(us, _HIST_US)] += 1
        self.n += 1
        self.total += us
        self.max = max(self.max, us)

    def percentile(self, p: float) -> int | None:
        if self.n == 0:
            return None
        rank = max(1, math.ceil(p * self.n))
        seen = 0
        for us, k in enumerate(self.bins):
            seen += k
            if seen >= rank:
                return self.max if us == _HIST_US else us
        return self.max

    def summary(self) -> dict:
        if self.n == 0:
            return dict(n=0, p50=None, p99=None, max=None, mean=None)
        return dict(n=self.n, p50=self.percentile(0.5), p99=self.percentile(0.99), max=self.max,
                    mean=round(self.total / self.n, 1))


class LaneStats:
    """Counters of one direction. ``received`` = ``forwarded`` + ``filtered``
    (all reasons) + ``config_dropped`` + ``queue_dropped`` + ``send_failed`` +
    ``not_sent_at_stop`` once the lane has stopped."""

    def __init__(self):
        self.received = 0
        self.forwarded = 0
        self.filtered: collections.Counter[str] = collections.Counter()
        self.config_dropped = 0
        self.config_forwarded = 0
        self.queue_dropped = 0
        self.send_failed = 0
        self.not_sent_at_stop = 0
        self.malformed = 0
        self.error_frames = 0
        self.torque_in = 0
        self.torque_out = 0
        self.torque_send_failed = 0
        self.queue_max = 0
        self.first_rx: float | None = None
        self.last_rx: float | None = None
        self.last_tx: float | None = None
        self.latency = LatencyHistogram()

    def summary(self) -> dict:
        return dict(received=self.received, forwarded=self.forwarded, filtered=dict(self.filtered),
                    filtered_total=sum(self.filtered.values()), config_dropped=self.config_dropped,
                    config_forwarded=self.config_forwarded, queue_dropped=self.queue_dropped,
                    send_failed=self.send_failed, not_sent_at_stop=self.not_sent_at_stop,
                    malformed=self.malformed, error_frames=self.error_frames,
                    set_torque_in=self.torque_in, set_torque_out=self.torque_out,
                    set_torque_send_failed=self.torque_send_failed, queue_max=self.queue_max,
                    first_rx_unix_s=self.first_rx, last_rx_unix_s=self.last_rx, last_tx_unix_s=self.last_tx,
                    latency_us=self.latency.summary())


class FrameLog:
    """``--log``: one JSON line per frame (and per event), written by its own
    thread from a bounded queue (a full queue drops the line, counted)."""

    def __init__(self, path: str | None, size: int = 65536):
        self.dropped = 0
        self._q: queue.Queue | None = None
        if path is None:
            return
        self._file = open(path, "w", encoding="utf-8")
        self._q = queue.Queue(maxsize=size)
        self._thread = threading.Thread(target=self._run, name="canbridge-log", daemon=True)
        self._thread.start()

    @property
    def enabled(self) -> bool:
        return self._q is not None

    def frame(self, t: float, lane: str, msg: can.Message, action: str, **extra):
        """One frame's line (built only when logging)."""
        if self._q is not None:
            self.put(_frame_rec(t, lane, msg, action, **extra))

    def put(self, rec: dict):
        if self._q is None:
            return
        try:
            self._q.put_nowait(rec)
        except queue.Full:
            self.dropped += 1

    def _run(self):
        while True:
            rec = self._q.get()
            if rec is None:
                break
            self._file.write(json.dumps(rec, separators=(",", ":")) + "\n")
            if self._q.empty():
                self._file.flush()
        self._file.flush()

    def close(self):
        if self._q is None:
            return
        self._q.put(None)
        self._thread.join(timeout=10)
        self._file.close()
        self._q = None


def _frame_rec(t: float, lane: str, msg: can.Message, action: str, **extra) -> dict:
    return dict(t=t, lane=lane, id=msg.arbitration_id, ext=bool(msg.is_extended_id), rtr=bool(msg.is_remote_frame),
                err=bool(msg.is_error_frame), dlc=msg.dlc, data=bytes(msg.data).hex(), action=action, **extra)


# -- the adapter's liveness -------------------------------------------------------------------


def _gone_probe(bus: can.BusABC) -> Callable[[], str | None] | None:
    """A check for an adapter whose receive does not raise when it goes away:
    python-can's socketcand bus returns ``None`` forever once the server has
    closed the TCP connection. Returns a function giving the reason it is gone
    (or None), or None if the interface needs none (its recv/send raise)."""
    sock = getattr(bus, "_SocketCanDaemonBus__socket", None)
    if isinstance(sock, socket.socket):
        def probe() -> str | None:
            try:
                data = sock.recv(1, socket.MSG_PEEK | socket.MSG_DONTWAIT)
            except (BlockingIOError, InterruptedError):
                return None
            except OSError as e:
                return f"socketcand connection failed: {e}"
            return "the socketcand server closed the connection" if data == b"" else None

        return probe
    return None


def _is_device_error(e: BaseException) -> bool:
    """A send error that means the device is gone, not a full queue or a
    timeout: an OSError (serial port, socket) behind python-can's error."""
    seen = set()
    while e is not None and id(e) not in seen:
        seen.add(id(e))
        if isinstance(e, OSError) and not isinstance(e, (TimeoutError, BlockingIOError)):
            return True
        if isinstance(e, can.CanInitializationError):
            return True
        e = e.__cause__ or e.__context__
    return False


# -- one direction ------------------------------------------------------------------------------


class Lane:
    """One direction: ``src`` -> ``dst``."""

    def __init__(self, bridge: Bridge, name: str, src: can.BusABC, dst: can.BusABC, src_side: str,
                 dst_side: str, classify: Callable[[can.Message], str | None], queue_size: int,
                 probe: Callable[[], str | None] | None = None):
        self.b, self.name, self.src, self.dst = bridge, name, src, dst
        self.src_side, self.dst_side = src_side, dst_side
        self.classify = classify
        self.probe = probe
        self.stats = LaneStats()
        self.capacity = queue_size
        self.queue: collections.deque = collections.deque()
        self.cond = threading.Condition()
        self.send_lock = threading.Lock()
        self.consecutive_send_failures = 0
        #: True after a slow direct send, until the writer has emptied the queue
        self.backlog = False
        self.threads = [threading.Thread(target=self._guard(self._read), name=f"canbridge-{name}-rx", daemon=True),
                        threading.Thread(target=self._guard(self._write), name=f"canbridge-{name}-tx", daemon=True)]

    def _guard(self, fn):
        def run():
            try:
                fn()
            except AdapterGone as e:
                self.b.fail(str(e))
            except BaseException as e:  # noqa: BLE001 - any crash of a lane stops the bridge
                self.b.fail(f"{self.name} lane crashed: {type(e).__name__}: {e}")

        return run

    def start(self):
        for t in self.threads:
            t.start()

    def join(self, timeout: float):
        for t in self.threads:
            t.join(timeout)

    # reader --------------------------------------------------------------------------------------
    def _read(self):
        st, b = self.stats, self.b
        last_probe = time.monotonic()
        while not b.stopping.is_set():
            try:
                msg = self.src.recv(timeout=b.poll_s)
            except can.CanOperationError as e:
                if self.name == "down" and not _is_device_error(e):
                    st.malformed += 1  # a datagram that is not a python-can frame
                    continue
                raise AdapterGone(f"{self.src_side} receive failed: {e}") from e
            except Exception as e:  # noqa: BLE001 - the interface's own errors (OSError, usb, serial...)
                raise AdapterGone(f"{self.src_side} receive failed: {type(e).__name__}: {e}") from e
            t_ns = time.perf_counter_ns()
            if msg is None:
                if self.probe is not None and (reason := self.probe()):
                    raise AdapterGone(f"{self.src_side}: {reason}")
                continue
            if self.probe is not None and time.monotonic() - last_probe > 0.1:
                last_probe = time.monotonic()
                if reason := self.probe():
                    raise AdapterGone(f"{self.src_side}: {reason}")
            if b.stopping.is_set():
                break
            now = time.time()
            st.received += 1
            if st.first_rx is None:
                st.first_rx = now
            st.last_rx = now
            if msg.is_error_frame:
                st.error_frames += 1
            torque = self.name == "down" and self.b.routing.is_torque(msg)
            if torque:
                st.torque_in += 1
            why = self.classify(msg)
            if why == "config":
                st.config_dropped += 1
                b.event(f"CONFIG frame {msg.arbitration_id:#05x} towards the hand dropped "
                        f"(--allow-config not given): {bytes(msg.data).hex() or '-'}", count=st.config_dropped)
                b.log.frame(now, self.name, msg, "dropped:config")
                continue
            if why is not None:
                st.filtered[why] += 1
                b.log.frame(now, self.name, msg, f"filtered:{why}")
                continue
            if msg.arbitration_id == b.routing.config_id and not msg.is_error_frame and not msg.is_remote_frame:
                st.config_forwarded += 1
                b.event(f"CONFIG frame {msg.arbitration_id:#05x} forwarded ({self.name}): "
                        f"{bytes(msg.data).hex() or '-'}", count=st.config_forwarded)
            self._submit(normalise(msg), t_ns, now, torque)

    def count_bus_filtered(self, msg: can.Message):
        """A frame python-can's software filter of the adapter rejected (reader thread)."""
        now = time.time()
        self.stats.received += 1
        if self.stats.first_rx is None:
            self.stats.first_rx = now
        self.stats.last_rx = now
        why = self.classify(msg) or "bus_filter"
        self.stats.filtered[why] += 1
        self.b.log.frame(now, self.name, msg, f"filtered:{why}")

    def _submit(self, msg: can.Message, t_ns: int, now: float, torque: bool):
        """Send at once if nothing is queued or in flight and the destination keeps up;
        otherwise queue (bounded) for the writer thread, so that the reader goes on
        receiving (and counting) while the destination is slow."""
        item = (msg, t_ns, now, torque)
        if self.send_lock.acquire(blocking=False):
            try:
                with self.cond:
                    direct = not self.queue and not self.backlog
                    if not direct:
                        self._enqueue(item)
                if direct:
                    self._send(item)
                    if time.perf_counter_ns() - t_ns > _SLOW_SEND_NS:
                        self.backlog = True  # the writer thread sends until the queue is empty
            finally:
                self.send_lock.release()
        else:
            with self.cond:
                self._enqueue(item)

    def _enqueue(self, item):
        """Under ``self.cond``."""
        if len(self.queue) >= self.capacity:
            self.stats.queue_dropped += 1
            self.b.log.frame(item[2], self.name, item[0], "dropped:queue_full")
            if self.stats.queue_dropped == 1 or self.stats.queue_dropped % 1000 == 0:
                self.b.event(f"{self.name} lane: queue full ({self.capacity} frames), "
                             f"{self.stats.queue_dropped} dropped so far")
            return
        self.queue.append(item)
        self.stats.queue_max = max(self.stats.queue_max, len(self.queue))
        self.cond.notify()

    # writer --------------------------------------------------------------------------------------
    def _write(self):
        b = self.b
        while True:
            with self.cond:
                while not self.queue and not b.stopping.is_set():
                    self.cond.wait(0.1)
                if b.stopping.is_set():
                    self.stats.not_sent_at_stop += len(self.queue)
                    self.queue.clear()
                    return
            with self.send_lock:
                with self.cond:
                    item = self.queue.popleft() if self.queue else None
                if item is not None:
                    self._send(item)
                with self.cond:
                    if not self.queue:
                        self.backlog = False

    def _send(self, item):
        """Under ``self.send_lock``: one send, never repeated."""
        msg, t_ns, now, torque = item
        st, b = self.stats, self.b
        if b.stopping.is_set():
            st.not_sent_at_stop += 1
            return
        try:
            self.dst.send(msg, timeout=b.send_timeout_s)
        except Exception as e:  # noqa: BLE001 - every interface has its own errors
            st.send_failed += 1
            if torque:
                # a send that raised may still have put the frame on the wire (slcan writes
                # the line, then a flush fails when the device goes away): counted apart
                st.torque_send_failed += 1
            self.consecutive_send_failures += 1
            b.log.frame(now, self.name, msg, "send_failed", error=f"{type(e).__name__}: {e}")
            b.event(f"{self.name} lane: send to the {self.dst_side} failed, frame {msg.arbitration_id:#05x} "
                    f"not re-sent: {type(e).__name__}: {e}", count=st.send_failed)
            if _is_device_error(e):
                raise AdapterGone(f"{self.dst_side} send failed: {type(e).__name__}: {e}") from e
            if self.consecutive_send_failures >= b.max_send_failures:
                raise AdapterGone(f"{self.dst_side}: {self.consecutive_send_failures} sends in a row failed "
                                  f"(last: {type(e).__name__}: {e})") from e
            return
        t_tx = time.perf_counter_ns()
        self.consecutive_send_failures = 0
        st.forwarded += 1
        if torque:
            st.torque_out += 1
        us = (t_tx - t_ns) // 1000
        st.latency.add(us)
        st.last_tx = time.time()
        b.log.frame(now, self.name, msg, "forwarded", latency_us=us)


# -- the bridge ------------------------------------------------------------------------------------


class Bridge:
    """The two lanes between ``adapter`` (a python-can bus on the hand's CAN)
    and ``udp`` (the runner's loopback bus). :meth:`start`, then :meth:`wait`
    or :meth:`stop`; :meth:`summary` at any time."""

    def __init__(self, adapter: can.BusABC, udp: can.BusABC, routing: Routing, *, describe: str = "adapter",
                 queue_size: int = DEFAULT_QUEUE, send_timeout_s: float = 0.1, max_send_failures: int = 10,
                 log_path: str | None = None, poll_s: float = 0.05, quiet: bool = False):
        if queue_size < 1 or max_send_failures < 1:
            raise ValueError("queue size and max send failures must be >= 1")
        self.adapter, self.udp, self.routing, self.describe = adapter, udp, routing, describe
        self.send_timeout_s, self.max_send_failures, self.poll_s = send_timeout_s, max_send_failures, poll_s
        self.quiet = quiet
        self.stopping = threading.Event()
        self.failure: str | None = None
        self.stop_reason: str | None = None
        self.log = FrameLog(log_path)
        self.events: collections.Counter[str] = collections.Counter()
        self._fail_lock = threading.Lock()
        self.started_at: float | None = None
        self.stopped_at: float | None = None
        self.up = Lane(self, "up", adapter, udp, "CAN adapter", "UDP bus", routing.up, queue_size,
                       probe=_gone_probe(adapter))
        #: python-can's socketcand interface writes a remote frame as `< send ID DLC >`
        #: without data bytes, which socketcand rejects (its raw mode has no remote frames)
        self.remote_ok = type(adapter).__name__ != "SocketCanDaemonBus"
        self.down = Lane(self, "down", udp, adapter, "UDP bus", "CAN adapter", self._down, queue_size)
        if not self.remote_ok:
            self.event(f"{describe} cannot send remote frames: the runner's RTR requests (INFORMATION, "
                       "SERIAL) are not forwarded, so its handshake cannot pass through this adapter")
        # python-can's software receive filter: count what it rejects, let error frames through
        if getattr(adapter, "_filters", None) is not None:
            orig = adapter._matches_filters

            def matches(msg: can.Message, _orig=orig, _lane=self.up) -> bool:
                if msg.is_error_frame or _orig(msg):
                    return True
                _lane.count_bus_filtered(msg)
                return False

            adapter._matches_filters = matches  # instance attribute, read by BusABC.recv

    def _down(self, msg: can.Message) -> str | None:
        why = self.routing.down(msg)
        if why is None and msg.is_remote_frame and not self.remote_ok:
            n = self.down.stats.filtered["remote_unsupported"] + 1
            self.event(f"remote frame {msg.arbitration_id:#05x} not forwarded: {self.describe} cannot send "
                       "remote frames", count=n)
            return "remote_unsupported"
        return why

    def event(self, text: str, count: int = 1):
        """A log line on stderr (the first 20 of a kind, then every 1000th) and in ``--log``."""
        self.log.put(dict(t=time.time(), event=text))
        if not self.quiet and (count <= 20 or count % 1000 == 0):
            print(f"canbridge: {text}", file=sys.stderr, flush=True)

    def fail(self, reason: str):
        with self._fail_lock:
            if self.failure is None and not self.stopping.is_set():
                self.failure = reason
                self.stop_reason = "adapter_gone"
                self.stopped_at = time.time()
        self.stopping.set()
        with self.up.cond:
            self.up.cond.notify_all()
        with self.down.cond:
            self.down.cond.notify_all()

    def start(self) -> Bridge:
        self.started_at = time.time()
        self.up.start()
        self.down.start()
        return self

    def stop(self, reason: str = "stopped"):
        with self._fail_lock:
            if not self.stopping.is_set():
                self.stop_reason = reason
                self.stopped_at = time.time()
        self.stopping.set()

    def wait(self, timeout: float | None = None) -> bool:
        return self.stopping.wait(timeout)

    def close(self, timeout: float = 2.0):
        """Stop (if running), join the lanes, shut both buses down, close the log."""
        self.stop()
        for lane in (self.up, self.down):
            with lane.cond:
                lane.cond.notify_all()
        self.up.join(timeout)
        self.down.join(timeout)
        for bus in (self.adapter, self.udp):
            try:
                bus.shutdown()
            except Exception:  # noqa: BLE001 - a gone adapter may fail to close too
                pass
        self.log.close()

    def summary(self) -> dict:
        return dict(
            adapter=self.describe, device_id=self.routing.device, tactile_id=self.routing.tactile,
            allow_config=self.routing.allow_config, stop_reason=self.stop_reason, failure=self.failure,
            started_unix_s=self.started_at, stopped_unix_s=self.stopped_at,
            up=self.up.stats.summary(), down=self.down.stats.summary(), log_dropped=self.log.dropped,
        )


# -- command line ----------------------------------------------------------------------------------


def _value(text: str):
    low = text.lower()
    if low in ("true", "false"):
        return low == "true"
    if low in ("none", "null"):
        return None
    for conv in (lambda s: int(s, 0), float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text


def _bus_arg(text: str) -> tuple[str, object]:
    key, sep, val = text.partition("=")
    if not sep or not key.strip():
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    return key.strip(), _value(val.strip())


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m blindgrasp_cosim.canbridge",
        description="Bridge a python-can CAN adapter to grasp-runner hil's loopback UDP bus "
                    "(--bus udp[:PORT]) for one Allegro Hand v4.")
    ap.add_argument("--interface", required=True,
                    help="python-can interface: pcan, kvaser, vector, nican, ixxat, slcan, gs_usb, socketcand, "
                         "socketcan, virtual, ...")
    ap.add_argument("--channel", required=True, help="the interface's channel (PCAN_USBBUS1, 0, /dev/ttyACM0, can0...)")
    ap.add_argument("--bitrate", type=int, default=DEFAULT_BITRATE,
                    help="CAN bitrate in bit/s (default 1000000, the Allegro's); 0: do not pass one "
                         "(SocketCAN: set it with `ip link`)")
    ap.add_argument("--bus-arg", type=_bus_arg, action="append", default=[], metavar="KEY=VALUE",
                    help="extra keyword argument of can.Bus (repeatable), e.g. host=... port=29536 "
                         "(socketcand), sleep_after_open=0 (slcan); numbers and true/false are converted")
    ap.add_argument("--udp-port", type=int, default=loopbus.DEFAULT_PORT,
                    help=f"the runner's UDP port (grasp-runner hil --bus udp:PORT; default {loopbus.DEFAULT_PORT})")
    ap.add_argument("--udp-group", default=loopbus.DEFAULT_GROUP, help=argparse.SUPPRESS)
    ap.add_argument("--device-id", type=int, default=0, choices=range(4), help="the hand's device id (default 0)")
    ap.add_argument("--tactile-id", type=int, default=0, choices=range(4),
                    help="the tactile sensor id (frames 0x540 + 4 finger + id; default 0)")
    ap.add_argument("--allow-config", action="store_true",
                    help="forward CONFIG (0x1A0 + id) towards the hand; it writes the hand's permanent memory")
    ap.add_argument("--stats", metavar="FILE", help="also write the JSON summary to FILE at exit")
    ap.add_argument("--log", metavar="FILE", help="one JSON line per frame (lane, id, data, action, latency)")
    ap.add_argument("--queue-size", type=int, default=DEFAULT_QUEUE,
                    help=f"frames queued per direction before drops (default {DEFAULT_QUEUE})")
    ap.add_argument("--send-timeout-ms", type=float, default=100.0,
                    help="timeout of one send (default 100 ms)")
    ap.add_argument("--max-send-failures", type=int, default=10,
                    help="sends in a row that may fail before the adapter counts as gone (default 10)")
    return ap


def open_bridge(a: argparse.Namespace, *, quiet: bool = False) -> Bridge:
    """The adapter and the UDP bus as ``a`` says, and the bridge over them
    (not started). Raises ``can.CanError`` / ``OSError`` / ``ValueError`` if one
    cannot be opened."""
    routing = Routing(a.device_id, a.tactile_id, a.allow_config)
    kwargs = dict(a.bus_arg)
    if a.bitrate:
        kwargs.setdefault("bitrate", a.bitrate)
    adapter = can.Bus(interface=a.interface, channel=a.channel, can_filters=routing.can_filters(), **kwargs)
    try:
        udp = loopbus.open_bus(a.udp_port, a.udp_group)
    except BaseException:
        adapter.shutdown()
        raise
    return Bridge(adapter, udp, routing, describe=f"{a.interface}:{a.channel}", queue_size=a.queue_size,
                  send_timeout_s=a.send_timeout_ms / 1000.0, max_send_failures=a.max_send_failures,
                  log_path=a.log, quiet=quiet)


def finish(bridge: Bridge, stats_path: str | None = None) -> int:
    """Close the bridge, print the summary line (and write it to ``stats_path``);
    the exit status."""
    bridge.close()
    s = bridge.summary()
    line = json.dumps({"canbridge": s}, separators=(",", ":"))
    print(line, flush=True)
    if stats_path:
        with open(stats_path, "w", encoding="utf-8") as f:
            f.write(line + "\n")
    if bridge.failure is not None:
        up, down = s["up"], s["down"]
        print(f"canbridge: stopped forwarding: {bridge.failure}. Forwarded {up['forwarded']} frames up and "
              f"{down['forwarded']} down. The runner's watchdog stops its run (feedback timeout); its safe-stop "
              f"frames cannot reach the hand through this bridge.", file=sys.stderr, flush=True)
        return EXIT_FAILED
    return EXIT_STOPPED


def main(argv=None) -> int:
    ap = parser()
    a = ap.parse_args(argv)
    if a.queue_size < 1 or a.max_send_failures < 1 or a.send_timeout_ms <= 0 or a.bitrate < 0:
        ap.error("--queue-size and --max-send-failures must be >= 1, --send-timeout-ms > 0, --bitrate >= 0")
    stop_sig: list[int] = []

    def on_signal(sig, _frame):
        stop_sig.append(sig)
        if bridge is not None:
            bridge.stop(f"signal {signal.Signals(sig).name}")

    bridge = None
    # the lanes and the log thread share the GIL: a thread woken by a frame waits at
    # most this long for a busy one (Python's default is 5 ms)
    sys.setswitchinterval(SWITCH_INTERVAL_S)
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    try:
        bridge = open_bridge(a)
    except Exception as e:  # noqa: BLE001 - every interface has its own errors (drivers, usb, serial)
        print(f"canbridge: cannot open {a.interface}:{a.channel} (or UDP port {a.udp_port}): "
              f"{type(e).__name__}: {e}", file=sys.stderr, flush=True)
        return EXIT_OPEN_FAILED
    if stop_sig:
        bridge.stop(f"signal {signal.Signals(stop_sig[0]).name}")
    bridge.start()
    print(json.dumps({"ready": True, "adapter": bridge.describe, "udp_port": a.udp_port,
                      "device_id": a.device_id, "tactile_id": a.tactile_id, "pid": os.getpid()}), flush=True)
    while not bridge.wait(0.2):
        pass
    return finish(bridge, a.stats)


if __name__ == "__main__":
    sys.exit(main())
