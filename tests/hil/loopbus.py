"""Re-export of :mod:`blindgrasp_cosim.loopbus` (python-can's ``udp_multicast``
bus pinned to 127.0.0.1), which moved into the package so that the CAN bridge
(``python -m blindgrasp_cosim.canbridge``) ships in the wheel. The emulator and
the tests keep importing ``loopbus`` from here."""

from __future__ import annotations

import sys
from pathlib import Path

_PYTHON = str(Path(__file__).resolve().parents[2] / "python")
if _PYTHON not in sys.path:
    sys.path.insert(0, _PYTHON)

from blindgrasp_cosim.loopbus import (  # noqa: E402,F401
    DEFAULT_GROUP,
    DEFAULT_PORT,
    LOOPBACK,
    LoopbackUdpMulticastBus,
    open_bus,
    pack_message,
    unpack_message,
)

__all__ = ["LoopbackUdpMulticastBus", "open_bus", "pack_message", "unpack_message", "DEFAULT_GROUP",
           "DEFAULT_PORT", "LOOPBACK"]
