"""Opening a replay page in Debian's headless Chromium, from a file (no server, no
network): the page's status element (`--dump-dom`) and console errors. Shared by
tests/test_replay.py and the HIL tests (a `grasp-runner hil` recording's page)."""

from __future__ import annotations

import json
import os
import re
import subprocess
import tempfile
from html import unescape
from pathlib import Path

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
WINDOW = (1400, 860)


def chromium(tmp: Path, url: str, *extra: str, timeout=120) -> subprocess.CompletedProcess:
    assert Path(CHROMIUM).is_file(), (
        f"{CHROMIUM} not found: apt-get install chromium (.ci/run installs it)")
    profile = Path(tempfile.mkdtemp(prefix="chromium-", dir=tmp))
    args = [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu",
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
            "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--no-first-run", "--no-default-browser-check",
            "--disable-extensions", "--mute-audio", "--hide-scrollbars",
            f"--user-data-dir={profile}", f"--window-size={WINDOW[0]},{WINDOW[1]}",
            "--virtual-time-budget=15000", "--enable-logging=stderr", "--v=0",
            *extra, url]
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)


def page_status(tmp: Path, page: Path, t: float | None = None) -> tuple[dict, str]:
    url = page.resolve().as_uri() + (f"#t={t}" if t is not None else "")
    p = chromium(tmp, url, "--dump-dom")
    m = re.search(r'<pre id="replay-status"[^>]*>(.*?)</pre>', p.stdout, re.S)
    assert m, f"no status element in the DOM (chromium rc {p.returncode}):\n{p.stderr[-2000:]}"
    return json.loads(unescape(m.group(1))), p.stderr


def console_errors(stderr: str) -> list[str]:
    return [ln for ln in stderr.splitlines()
            if "CONSOLE" in ln and ("Uncaught" in ln or "rror" in ln)]
