#!/usr/bin/env python3
"""The hand emulator behind the CAN bridge, on three kinds of fake adapter
(tests/hil/test_bridge.py):

    python tests/hil/bridge_rigs.py virtual --udp-port P [--stats F] [--bridge-log F] -- EMULATOR ARGS
        python-can's ``virtual`` bus: the emulator on one end, the bridge
        (blindgrasp_cosim.canbridge, in this process) on the other, the runner's
        UDP bus behind the bridge;
    python tests/hil/bridge_rigs.py slcan [--unplug-after-torques N] -- EMULATOR ARGS
        an slcan device on a pseudo-terminal: prints {"tty": SLAVE PATH}; the
        bridge runs as its own process (--interface slcan --channel SLAVE PATH);
        after N SET_TORQUE frames the device is unplugged (the pty closed);
    python tests/hil/bridge_rigs.py socketcand -- EMULATOR ARGS
        a socketcand server on 127.0.0.1: prints {"port": PORT}, waits for one
        client (the bridge: --interface socketcand --channel can0
        --bus-arg host=127.0.0.1 --bus-arg port=PORT), then serves the emulator
        in raw mode; the test kills this process to pull the plug.

Each fake device speaks its protocol as the real one does (slcan: the Lawicel
ASCII commands python-can sends; socketcand: the raw-mode subset python-can
uses, a `< send >` whose data bytes do not match its DLC rejected as
socketcand rejects it) and counts what it saw. Output: the emulator's JSON
lines, then {"device": {...}} (and {"canbridge": {...}} for virtual).
"""

from __future__ import annotations

import argparse
import collections
import errno
import json
import os
import select
import signal
import socket
import sys
import threading
import time
import tty
from pathlib import Path

import can

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1] / "python"))
import emulator  # noqa: E402


def _emit(obj: dict):
    print(json.dumps(obj), flush=True)


class _DeviceBus(can.BusABC):
    """Common part: a queue of frames received from the host, counters, the
    unplug (after which nothing is received or sent, and the process is asked
    to stop after ``linger_s``)."""

    def __init__(self, channel: str, unplug_after_torques: int | None = None, linger_s: float = 1.5):
        super().__init__(channel=channel)
        self.rxq: collections.deque[can.Message] = collections.deque()
        self.stats = collections.Counter()
        self.unplug_after_torques = unplug_after_torques
        self.linger_s = linger_s
        self.unplugged_at: float | None = None
        self.last_torque_rx_at: float | None = None

    def _deliver(self, msg: can.Message):
        if self.unplugged_at is not None:
            self.stats["rx_after_unplug"] += 1  # cannot happen: the link is closed
            return
        self.stats["rx_frames"] += 1
        if (msg.arbitration_id & ~3) in (0x180, 0x184, 0x188, 0x18C) and not msg.is_remote_frame:
            self.stats["rx_set_torque"] += 1
            self.last_torque_rx_at = time.time()
        self.rxq.append(msg)

    def _maybe_unplug(self):
        n = self.unplug_after_torques
        if n is not None and self.unplugged_at is None and self.stats["rx_set_torque"] >= n:
            self.unplug()

    def unplug(self):
        self.unplugged_at = time.time()
        self._close_link()
        _emit({"unplugged_at": self.unplugged_at, "rx_set_torque": self.stats["rx_set_torque"]})
        threading.Timer(self.linger_s, lambda: os.kill(os.getpid(), signal.SIGTERM)).start()

    def _close_link(self):
        raise NotImplementedError

    def summary(self) -> dict:
        return dict(self.stats, unplugged_at=self.unplugged_at, last_torque_rx_at=self.last_torque_rx_at)


class SlcanDevice(_DeviceBus):
    """An slcan (Lawicel) adapter on the master side of a pseudo-terminal."""

    def __init__(self, **kw):
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)  # no echo, no CR translation: a USB CDC port
        os.set_blocking(self.master, False)
        self.path = os.ttyname(self.slave)
        super().__init__(channel=self.path, **kw)
        self.buf = bytearray()
        self.opened = False

    def _close_link(self):
        for fd in (self.master, self.slave):
            try:
                os.close(fd)
            except OSError:
                pass
        self.master = self.slave = -1

    def _write(self, data: bytes):
        if self.master < 0:
            return False
        try:
            os.write(self.master, data)
            return True
        except BlockingIOError:
            self.stats["tx_overrun"] += 1
            return False

    def _command(self, cmd: str):
        s = self.stats
        s["commands"] += 1
        c = cmd[:1]
        if cmd == "" or c in "SsCLO":
            if c in "OL":
                self.opened = True
                s["opened"] += 1
            elif c == "C":
                self.opened = False
            elif c == "S":
                s[f"bitrate_{cmd}"] += 1
            self._write(b"\r")
        elif c == "F":
            self._write(b"F00\r")
        elif c == "V":
            self._write(b"V1013\r")
        elif c == "N":
            self._write(b"NFAKE\r")
        elif c in "tTrR":
            try:
                ext = c in "TR"
                n = 8 if ext else 3
                ident = int(cmd[1:1 + n], 16)
                dlc = int(cmd[1 + n])
                data = b"" if c in "rR" else bytes.fromhex(cmd[2 + n:2 + n + 2 * dlc])
                if not 0 <= dlc <= 8 or (c in "tT" and len(data) != dlc):
                    raise ValueError(cmd)
            except (ValueError, IndexError):
                s["bad_frames"] += 1
                self._write(b"\a")
                return
            if not self.opened:
                s["frames_while_closed"] += 1
                self._write(b"\a")
                return
            self._deliver(can.Message(arbitration_id=ident, is_extended_id=ext, is_remote_frame=c in "rR",
                                      dlc=dlc, data=data, timestamp=time.time()))
            self._write(b"Z\r" if ext else b"z\r")
        else:
            s["unknown_commands"] += 1
            self._write(b"\a")

    def _recv_internal(self, timeout):
        if self.rxq:
            return self.rxq.popleft(), False
        if self.master < 0:
            time.sleep(0.05 if timeout is None else min(timeout, 0.05))
            return None, False
        r, _, _ = select.select([self.master], [], [], timeout)
        if r:
            try:
                self.buf += os.read(self.master, 4096)
            except OSError as e:
                if e.errno not in (errno.EIO, errno.EAGAIN):
                    raise
            while b"\r" in self.buf:
                line, _, rest = bytes(self.buf).partition(b"\r")
                self.buf = bytearray(rest)
                self._command(line.decode("ascii", "replace"))
            self._maybe_unplug()
        if self.rxq:
            return self.rxq.popleft(), False
        return None, False

    def send(self, msg, timeout=None):
        if self.master < 0 or not self.opened:
            self.stats["tx_not_sent"] += 1
            return
        if msg.is_error_frame:
            self.stats["tx_error_frames_dropped"] += 1  # slcan has no error frames
            return
        if msg.is_remote_frame:
            line = f"r{msg.arbitration_id:03X}{msg.dlc:d}\r"
        else:
            line = f"t{msg.arbitration_id:03X}{msg.dlc:d}{bytes(msg.data).hex().upper()}\r"
        if self._write(line.encode()):
            self.stats["tx_frames"] += 1

    def shutdown(self):
        super().shutdown()
        self._close_link()


class SocketcandServer(_DeviceBus):
    """A socketcand server (raw mode) for one client on 127.0.0.1."""

    def __init__(self, bus_name: str = "can0", **kw):
        self.lsock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.lsock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.lsock.bind(("127.0.0.1", 0))
        self.lsock.listen(1)
        self.port = self.lsock.getsockname()[1]
        self.bus_name = bus_name
        self.client: socket.socket | None = None
        self.buf = ""
        super().__init__(channel=f"socketcand:{self.port}", **kw)

    def _expect(self, text: str, timeout: float):
        self.client.settimeout(timeout)
        got = self.client.recv(256).decode("ascii")
        if got != text:
            raise RuntimeError(f"socketcand handshake: expected {text!r}, got {got!r}")

    def accept(self, timeout: float = 60.0):
        self.lsock.settimeout(timeout)
        self.client, _ = self.lsock.accept()
        self.client.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.client.sendall(b"< hi >")
        self._expect(f"< open {self.bus_name} >", timeout)
        self.client.sendall(b"< ok >")
        self._expect("< rawmode >", timeout)
        self.client.sendall(b"< ok >")
        self.client.setblocking(False)
        self.stats["handshakes"] += 1

    def _close_link(self):
        for s in (self.client, self.lsock):
            if s is not None:
                s.close()
        self.client = None

    def _element(self, el: str):
        parts = el[1:-1].split()
        if parts[:1] == ["echo"]:
            self.client.sendall(el.encode())
            return
        if parts[:1] != ["send"] or len(parts) < 3:
            self.stats["unknown_commands"] += 1
            self.client.sendall(b"< error unknown command >")
            return
        try:
            ident, dlc = int(parts[1], 16), int(parts[2])
            data = bytes(int(x, 16) for x in parts[3:])
        except ValueError:
            self.stats["syntax_errors"] += 1
            return
        if dlc > 8 or len(data) != dlc:
            # socketcand: "Syntax error in send command", nothing sent (e.g. a remote
            # frame from python-can, `< send 200 8  >`: raw mode has no RTR)
            self.stats["syntax_errors"] += 1
            return
        self._deliver(can.Message(arbitration_id=ident, is_extended_id=len(parts[1]) == 8, dlc=dlc, data=data,
                                  timestamp=time.time()))

    def _recv_internal(self, timeout):
        if self.rxq:
            return self.rxq.popleft(), False
        if self.client is None:
            time.sleep(0.05 if timeout is None else min(timeout, 0.05))
            return None, False
        r, _, _ = select.select([self.client], [], [], timeout)
        if r:
            try:
                chunk = self.client.recv(4096)
            except (BlockingIOError, InterruptedError):
                chunk = None
            if chunk == b"":
                self.stats["client_closed"] += 1
                self._close_link()
                return None, False
            if chunk:
                self.buf += chunk.decode("ascii", "replace")
                while ">" in self.buf:
                    start = self.buf.find("<")
                    end = self.buf.find(">")
                    if start < 0 or start > end:
                        self.buf = self.buf[end + 1:]
                        continue
                    self._element(self.buf[start:end + 1])
                    self.buf = self.buf[end + 1:]
        if self.rxq:
            return self.rxq.popleft(), False
        return None, False

    def send(self, msg, timeout=None):
        if self.client is None:
            self.stats["tx_not_sent"] += 1
            return
        t = time.time()
        secs, usecs = int(t), int((t - int(t)) * 1e6)
        if msg.is_error_frame:
            line = f"< error {msg.arbitration_id:03X} {secs}.{usecs:06d} >"
        elif msg.is_remote_frame:
            self.stats["tx_remote_dropped"] += 1  # socketcand does not forward RTR frames ("TODO")
            return
        else:
            line = f"< frame {msg.arbitration_id:03X} {secs}.{usecs:06d} {bytes(msg.data).hex().upper()} >"
        try:
            self.client.sendall(line.encode())
            self.stats["tx_frames"] += 1
        except BlockingIOError:
            self.stats["tx_overrun"] += 1
        except OSError:
            self.stats["tx_failed"] += 1

    def shutdown(self):
        super().shutdown()
        self._close_link()


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    emu_args = []
    if "--" in argv:
        i = argv.index("--")
        argv, emu_args = argv[:i], argv[i + 1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", choices=["virtual", "slcan", "socketcand"])
    ap.add_argument("--udp-port", type=int)
    ap.add_argument("--stats")
    ap.add_argument("--bridge-log")
    ap.add_argument("--bridge-arg", action="append", default=[])
    ap.add_argument("--unplug-after-torques", type=int)
    a = ap.parse_args(argv)

    if a.kind == "virtual":
        from blindgrasp_cosim import canbridge

        sys.setswitchinterval(canbridge.SWITCH_INTERVAL_S)  # as the bridge's command line does
        channel = f"bridge-rig-{os.getpid()}"
        bargs = ["--interface", "virtual", "--channel", channel, "--udp-port", str(a.udp_port), *a.bridge_arg]
        if a.bridge_log:
            bargs += ["--log", a.bridge_log]
        bridge = canbridge.open_bridge(canbridge.parser().parse_args(bargs)).start()
        hand_bus = can.Bus(interface="virtual", channel=channel)
        try:
            emulator.main(emu_args, bus=hand_bus)
        finally:
            code = canbridge.finish(bridge, a.stats)
        return code

    if a.kind == "slcan":
        dev = SlcanDevice(unplug_after_torques=a.unplug_after_torques)
        _emit({"tty": dev.path})
    else:
        dev = SocketcandServer()
        _emit({"port": dev.port})
        dev.accept()
    try:
        emulator.main(emu_args, bus=dev)
    finally:
        _emit({"device": dev.summary()})
    return 0


if __name__ == "__main__":
    sys.exit(main())
