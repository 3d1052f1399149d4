"""Golden-frame tests: frames the Rust encoder (allegro-can) produces decode
with cantools and the shipped DBC to the same signal values, cantools
encodes the same bytes, and frames cantools encodes decode in Rust."""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

import cantools
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "hil"))
from rustbin import REPO, allegro_frames  # noqa: E402

DBC = REPO / "can" / "dbc"


@pytest.fixture(scope="module")
def db():
    d = cantools.database.load_file(str(DBC / "allegro_v4.dbc"))
    d.add_dbc_file(str(DBC / "tactile.dbc"))
    return d


@pytest.fixture(scope="module")
def golden():
    out = subprocess.run([allegro_frames(), "golden"], check=True, capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines()]


def rust_decode(frames: list[dict]) -> list[dict]:
    inp = "".join(json.dumps(f) + "\n" for f in frames)
    out = subprocess.run([allegro_frames(), "decode"], input=inp, check=True, capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines()]


def close(a: float, b: float, tol: float) -> bool:
    return abs(a - b) <= tol


def test_golden_covers_every_message(golden, db):
    names = {g["message"] for g in golden}
    assert names == {m.name for m in db.messages}
    assert any(g["rtr"] and g["message"] == "INFORMATION" for g in golden)
    assert any(g["rtr"] and g["message"] == "SERIAL" for g in golden)
    # CONFIG is neither encoded nor described
    assert all(g["id"] != 0x1A0 for g in golden)
    assert all(m.frame_id != 0x1A0 for m in db.messages)


def test_rust_frames_decode_with_cantools(golden, db):
    checked = 0
    for g in golden:
        m = db.get_message_by_frame_id(g["id"])
        assert m.name == g["message"], g
        if g["rtr"]:
            # RTR request on the reply's id, asking for the reply's length
            assert g["dlc"] == m.length and g["data"] == ""
            continue
        data = bytes.fromhex(g["data"])
        assert len(data) == m.length == g["dlc"], g
        dec = m.decode(data, decode_choices=False, scaling=True)
        assert set(dec) == set(g["signals"]), g
        for k, v in g["signals"].items():
            sig = m.get_signal_by_name(k)
            assert close(dec[k], v, abs(sig.scale) * 1e-6 + 1e-12), (g["debug"], k, dec[k], v)
        checked += 1
    assert checked >= 30


def test_cantools_encodes_the_same_bytes(golden, db):
    for g in golden:
        if g["rtr"]:
            continue
        m = db.get_message_by_frame_id(g["id"])
        data = m.encode(g["signals"], scaling=True, strict=True) if m.signals else b""
        assert data.hex() == g["data"], g["debug"]


def test_known_bytes():
    # independent of both codecs: the layouts of can/README.md spelled out
    frames = [
        dict(id=0x180, rtr=False, dlc=8, data="7800a30200000000"),
        dict(id=0x08C, rtr=False, dlc=8, data="0080ffff00000100"),
        dict(id=0x204, rtr=False, dlc=8, data="0300000000000000"),
        dict(id=0x200, rtr=False, dlc=7, data="0004020400e11f"),
        dict(id=0x548, rtr=False, dlc=8, data="d2042efe10270107"),
    ]
    out = rust_decode(frames)
    assert out[0]["message"] == "SET_TORQUE_F1" and out[0]["signals"]["Duty1"] == 120
    assert out[0]["signals"]["Duty2"] == 675
    assert out[1]["signals"]["Joint1"] == pytest.approx(-32768 * 333.3 / 65536)
    assert out[1]["signals"]["Joint4"] == pytest.approx(333.3 / 65536)
    assert out[2]["signals"]["PositionPeriod"] == 3
    assert out[3]["signals"] == dict(HwVersion=0x400, FwVersion=0x402, HandType=0, PalmTemperature=-31, Status=0x1F)
    t = out[4]["signals"]
    assert out[4]["message"] == "TACTILE_F3"
    assert (t["PfcX"], t["PfcY"], t["PfcZ"]) == pytest.approx((0.01234, -0.00466, 0.1))
    assert (t["Valid"], t["Seq"]) == (1, 7)


def test_cantools_frames_decode_in_rust(db):
    rng = random.Random(6)
    frames, expected = [], []
    for m in db.messages:
        for _ in range(5):
            sig = {}
            for s in m.signals:
                lo, hi = s.minimum, s.maximum
                if s.scale == 1 and s.offset == 0:
                    sig[s.name] = rng.randint(int(lo), int(hi))
                else:
                    raw = rng.randint(round((lo - s.offset) / s.scale), round((hi - s.offset) / s.scale))
                    sig[s.name] = raw * s.scale + s.offset
            data = m.encode(sig, scaling=True, strict=True) if m.signals else b""
            frames.append(dict(id=m.frame_id, rtr=False, dlc=len(data), data=data.hex()))
            expected.append((m, sig))
    out = rust_decode(frames)
    assert len(out) == len(expected)
    for (m, sig), o in zip(expected, out):
        assert o["ok"], (m.name, o)
        assert o["message"] == m.name
        assert set(o["signals"]) == set(sig), m.name
        for k, v in sig.items():
            assert close(o["signals"][k], v, abs(m.get_signal_by_name(k).scale) * 1e-6 + 1e-12), (m.name, k)
    # RTR requests decode as requests
    out = rust_decode([dict(id=0x200, rtr=True, dlc=7, data=""), dict(id=0x220, rtr=True, dlc=8, data="")])
    assert [o["debug"] for o in out] == ["InformationRequest", "SerialRequest"]


def test_rust_rejects_truncated_and_config_frames(db):
    m = db.get_message_by_name("POSITION_F2")
    data = m.encode({f"Joint{j}": 1.0 for j in range(1, 5)})
    out = rust_decode([
        dict(id=m.frame_id, rtr=False, dlc=6, data=data[:6].hex()),
        dict(id=0x1A0, rtr=False, dlc=6, data="000000000000"),
        dict(id=0x54C, rtr=False, dlc=8, data="0000000000000200"),
    ])
    assert not out[0]["ok"] and "DLC 6" in out[0]["error"]
    assert not out[1]["ok"] and "CONFIG" in out[1]["error"]
    assert not out[2]["ok"] and "reserved" in out[2]["error"]
