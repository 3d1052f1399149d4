"""python-can's ``udp_multicast`` bus, pinned to the loopback interface (the HIL
runner's `--bus udp[:PORT]`; used by the CAN bridge and by tests/hil).

A stock ``can.Bus(interface="udp_multicast")`` joins its group and sends
through the interface of the default route, i.e. onto the machine's network.
The HIL tests must stay on this machine, so :class:`LoopbackUdpMulticastBus`
subclasses python-can's own ``UdpMulticastBus`` and changes only the socket
set-up: the group is joined on 127.0.0.1 and datagrams are sent through
127.0.0.1 (``IP_MULTICAST_IF``) with TTL 1. The wire format, packing and
unpacking are python-can's (``can.interfaces.udp_multicast.utils``).

python-can delivers a node's own datagrams back to it. This bus sends from a
second socket bound to an ephemeral port and drops datagrams whose source
is that socket, so it never receives its own frames (as a real CAN
controller, and as the Rust ``UdpMulticastBus``).
"""

from __future__ import annotations

import select
import socket
import struct

import can
from can.interfaces.udp_multicast import bus as _udp
from can.interfaces.udp_multicast.utils import pack_message, unpack_message

DEFAULT_GROUP = _udp.UdpMulticastBus.DEFAULT_GROUP_IPv4  # 239.74.163.2
DEFAULT_PORT = 43113
LOOPBACK = "127.0.0.1"


class _LoopbackMulticast(_udp.GeneralPurposeUdpMulticastBus):
    def _create_socket(self, address_family):
        if address_family != socket.AF_INET:
            raise OSError("loopback bus supports IPv4 groups only")
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            if hasattr(socket, "SO_REUSEPORT"):
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
            self.timestamp_nanosecond = False
            sock.bind(("", self.port))
            mreq = socket.inet_aton(self.group) + socket.inet_aton(LOOPBACK)
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, mreq)
            tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(LOOPBACK))
            tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, struct.pack("@I", 1))
            tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
            tx.bind((LOOPBACK, 0))
        except OSError as error:
            sock.close()
            raise can.CanInitializationError("could not set up the loopback multicast bus") from error
        self._tx = tx
        self.own_address = tx.getsockname()
        return sock

    def send(self, data: bytes, timeout: float | None = None) -> None:
        try:
            sent = self._tx.sendto(data, (self.group, self.port))
        except OSError as error:
            raise can.CanOperationError("failed to send via socket") from error
        if sent < len(data):
            raise can.CanOperationError("short datagram write")

    def recv(self, timeout: float | None = None):
        import time

        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = None if deadline is None else max(0.0, deadline - time.monotonic())
            ready, _, _ = select.select([self._socket], [], [], left)
            if not ready:
                return None
            data, sender = self._socket.recvfrom(self.max_buffer)
            if sender == self.own_address:
                continue  # our own frame, looped back by the kernel
            return data, sender, time.time()

    def shutdown(self) -> None:
        super().shutdown()
        try:
            self._tx.close()
        except OSError:
            pass


class LoopbackUdpMulticastBus(_udp.UdpMulticastBus):
    """python-can ``UdpMulticastBus`` on 127.0.0.1, own frames not received."""

    def __init__(self, channel: str = DEFAULT_GROUP, port: int = DEFAULT_PORT, **kwargs):
        can.BusABC.__init__(self, channel, **kwargs)
        self._multicast = _LoopbackMulticast(channel, port, 1)
        self._can_protocol = can.CanProtocol.CAN_20


def open_bus(port: int = DEFAULT_PORT, group: str = DEFAULT_GROUP) -> LoopbackUdpMulticastBus:
    """The loopback bus used by the emulator and the tests."""
    return LoopbackUdpMulticastBus(channel=group, port=port)


__all__ = ["LoopbackUdpMulticastBus", "open_bus", "pack_message", "unpack_message", "DEFAULT_GROUP", "DEFAULT_PORT"]
