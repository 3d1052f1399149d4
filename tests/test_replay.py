"""The replay page (`grasp-runner replay`, runner/replay/src/lib.rs + viewer/) in a real
browser: Debian's headless Chromium opens the generated page from a file (no
server, no network), the test reads the page's status (`--dump-dom`) and takes
screenshots (`--screenshot`).

What is checked:

- the paper run (proposed law, ε = 0.3, bonded contacts, the paper job's settings),
  1.2 s of it: the page loads with no error, the hand and the object are drawn
  (their screen boxes hold their colours, not the background), the screenshots at
  t = 0 and t = 1 s differ, and mostly where the object moved;
- a frame where a contact is in tension (f_n < 0) is labelled as such;
- bad input: missing columns and non-finite values give a clear error, or a page
  that marks the gap (never a blank page);
- a 15 s recording's page stays under 5 MB;
- the paper job writes one page per run into OUT_DIR/replay/;
- the committed bundle `viewer/dist/replay.js` is what `npm ci && npm run build`
  makes from `viewer/package-lock.json` (needs `npm`, which `.ci/run` installs).

Screenshots are kept in ``$REPLAY_SHOTS`` if set (for looking at them).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from pagecheck import WINDOW
from pagecheck import chromium as _chromium
from pagecheck import console_errors as _console_errors
from pagecheck import page_status as _status

ROOT = Path(__file__).resolve().parent.parent
PAPER_SET = ["--set", "joint_limit_tolerance=-1"]


def _runner() -> Path:
    if os.environ.get("GRASP_RUNNER"):
        return Path(os.environ["GRASP_RUNNER"])
    cargo = shutil.which("cargo")
    assert cargo, "cargo not found (or set GRASP_RUNNER)"
    subprocess.run([cargo, "build", "-q", "-p", "grasp-runner"], cwd=ROOT, check=True)
    tdir = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not tdir.is_absolute():
        tdir = ROOT / tdir
    return tdir / "debug" / "grasp-runner"


def _shot(tmp: Path, page: Path, t: float, name: str) -> np.ndarray:
    from PIL import Image

    out = tmp / f"{name}.png"
    p = _chromium(tmp, page.resolve().as_uri() + f"#t={t}", f"--screenshot={out}")
    assert out.is_file(), f"no screenshot (rc {p.returncode}):\n{p.stderr[-2000:]}"
    keep = os.environ.get("REPLAY_SHOTS")
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        shutil.copy(out, Path(keep) / out.name)
    return np.asarray(Image.open(out).convert("RGB")).astype(int)


def _hue_mask(img: np.ndarray, rgb: tuple[int, int, int], tol: float = 0.06) -> np.ndarray:
    """Pixels whose hue is near that of `rgb` and that are saturated (not grey)."""
    import colorsys

    h0 = colorsys.rgb_to_hsv(*(c / 255 for c in rgb))[0]
    x = img / 255.0
    mx, mn = x.max(axis=2), x.min(axis=2)
    sat = np.where(mx > 0, (mx - mn) / np.maximum(mx, 1e-9), 0)
    r, g, b = x[..., 0], x[..., 1], x[..., 2]
    d = np.maximum(mx - mn, 1e-9)
    h = np.where(mx == r, ((g - b) / d) % 6, np.where(mx == g, (b - r) / d + 2, (r - g) / d + 4)) / 6
    dh = np.minimum(abs(h - h0), 1 - abs(h - h0))
    return (dh < tol) & (sat > 0.35) & (mx > 0.2)


def _in_box(mask: np.ndarray, box, pad=0) -> int:
    x0, y0, x1, y1 = box
    H, W = mask.shape
    x0, y0 = max(0, x0 - pad), max(0, y0 - pad)
    x1, y1 = min(W, x1 + pad), min(H, y1 + pad)
    return int(mask[y0:y1, x0:x1].sum())


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory, fmu_dir):
    """1.2 s of the paper run (law 2 proposed, ε = 0.3, bonded contacts) and its page."""
    tmp = tmp_path_factory.mktemp("replay")
    csv = tmp / "law2-proposed-no-slip.csv"
    runner = _runner()
    subprocess.run([str(runner), "run", "--fmu-dir", str(fmu_dir), "--law", "2",
                    "--scenario", "paper-sim", "--friction-enforced", "false",
                    "--t-end", "1.2", "--out", str(csv), *PAPER_SET], check=True, cwd=ROOT)
    page = tmp / "paper.html"
    p = subprocess.run([str(runner), "replay", str(csv), "-o", str(page)],
                       check=True, cwd=ROOT, capture_output=True, text=True)
    assert "wrote" in p.stdout
    return tmp, csv, page


def test_paper_page_draws_hand_and_object_and_shows_the_motion(paper_run):
    tmp, csv, page = paper_run
    size = page.stat().st_size
    st0, err0 = _status(tmp, page, 0)
    st1, err1 = _status(tmp, page, 1.0)
    for st, err in ((st0, err0), (st1, err1)):
        assert st["ready"], st
        assert st["errors"] == [], st["errors"]
        assert not any("WebGL" in w for w in st["warnings"]), st["warnings"]
        assert _console_errors(err) == []
    assert st0["t"] == pytest.approx(0.0)
    assert st1["t"] == pytest.approx(1.0, abs=0.01)
    img0 = _shot(tmp, page, 0, "paper-t0")
    img1 = _shot(tmp, page, 1.0, "paper-t1")
    assert img0.shape == img1.shape == (WINDOW[1], WINDOW[0], 3)
    # Hand and object drawn: their screen boxes hold their colours.
    hand = _hue_mask(img0, (0x3F, 0x6F, 0xB5))
    obj = _hue_mask(img0, (0xE8, 0x89, 0x1A))
    hb, ob = st0["boxes"]["hand"], st0["boxes"]["object"]
    assert _in_box(hand, hb) > 500, "hand colour not found in the hand's screen box"
    assert _in_box(obj, ob) > 2000, "object colour not found in the object's screen box"
    # The 3D view changed between t = 0 and 1 s, and mostly where the object was or went.
    view = np.zeros(hand.shape, bool)
    view[40:WINDOW[1] - 50, : WINDOW[0] - 440] = True  # the 3D canvas, not the curves panel
    diff = (np.abs(img1 - img0).sum(axis=2) > 60) & view
    n_diff = int(diff.sum())
    assert n_diff > 300, f"only {n_diff} pixels changed between t = 0 and t = 1 s"
    ob1 = st1["boxes"]["object"]
    assert ob1 != ob, "the object's screen box did not move"
    # The object's silhouette moved, and object-coloured pixels are a large share of the change.
    obj1 = _hue_mask(img1, (0xE8, 0x89, 0x1A))
    moved = int((obj ^ obj1)[view].sum())
    assert moved > 3000, f"the object's silhouette changed by {moved} px only"
    at_obj = int((diff & (obj | obj1)).sum())
    assert at_obj > 0.3 * n_diff, f"{at_obj} of {n_diff} changed pixels are object-coloured"
    union = np.zeros_like(diff)
    for b in (ob, ob1):
        union[max(b[1], 0):b[3], max(b[0], 0):b[2]] = True
    near = int((diff & union).sum())
    assert near > 0.5 * n_diff, f"{near} of {n_diff} changed pixels lie where the object is"
    print(f"page {size / 1e6:.2f} MB; {n_diff} px changed, {near} in the object's boxes, "
          f"{at_obj} object-coloured; silhouette change {moved} px; object box {ob} -> {ob1}")


def test_tension_frame_is_labelled(paper_run):
    """The proposed law with ε = 0.3 pulls on a contact right after the step
    (the README's 'Fig. 7c does not reproduce'): that frame is marked."""
    tmp, csv, page = paper_run
    header = csv.read_text().split("\n", 1)[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    t = data[:, header.index("time")]
    fn = np.stack([data[:, header.index(f"plant.contact_force[{3 * i + 2}]")] for i in range(3)], 1)
    tense = np.argwhere(fn < 0)
    assert len(tense), "no tick with f_n < 0 in the first 1.2 s (the README says there is one)"
    k, i = tense[0]
    st, err = _status(tmp, page, float(t[k]))
    assert st["errors"] == []
    c = st["contacts"][i]
    assert c["tension"] and c["fn"] < 0, st["contacts"]
    _shot(tmp, page, float(t[k]), "paper-tension")
    print(f"tension: contact {i + 1} at t = {t[k]:.3f} s, f_n = {fn[k, i]:.3f} N")


def _write(path: Path, header: list[str], rows) -> Path:
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    return path


def test_bad_input_is_an_error_or_a_marked_gap(paper_run):
    tmp, csv, _ = paper_run
    runner = _runner()
    header = csv.read_text().split("\n", 1)[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)[:200]

    def replay(src: Path):
        return subprocess.run([str(runner), "replay", str(src), "-o", str(src.with_suffix(".html"))],
                              cwd=ROOT, capture_output=True, text=True)

    # no joint angles: a clear error naming what is missing, no page
    keep = [j for j, c in enumerate(header) if not c.startswith("plant.q[")]
    src = _write(tmp / "no-q.csv", [header[j] for j in keep], data[:, keep])
    p = replay(src)
    assert p.returncode != 0 and "no joint angles" in p.stderr, p.stderr
    assert not src.with_suffix(".html").exists()
    # a truncated array (p_fc with 8 of 9 entries): an error naming the column
    drop = header.index("plant.p_fc[8]")
    keep = [j for j in range(len(header)) if j != drop]
    src = _write(tmp / "short-pfc.csv", [header[j] for j in keep], data[:, keep])
    p = replay(src)
    assert p.returncode != 0 and "plant.p_fc[..] has 8 entries, 9 expected" in p.stderr, p.stderr
    # a non-number cell: an error with the line
    src = tmp / "text.csv"
    lines = csv.read_text().splitlines()[:5]
    cells = lines[3].split(",")
    cells[2] = "oops"
    lines[3] = ",".join(cells)
    src.write_text("\n".join(lines) + "\n")
    p = replay(src)
    assert p.returncode != 0 and ":4: not a number: oops" in p.stderr, p.stderr
    # non-finite q and object pose: a page that marks the gap and still draws the rest
    bad = data.copy()
    bad[50:60, header.index("plant.q[4]")] = np.nan
    bad[100:110, header.index("plant.object_position[0]")] = np.inf
    src = _write(tmp / "gaps.csv", header, bad)
    p = replay(src)
    assert p.returncode == 0, p.stderr
    page = src.with_suffix(".html")
    st, err = _status(tmp, page, float(data[55, 0]))
    assert st["errors"] == [] and _console_errors(err) == []
    dom = _chromium(tmp, page.resolve().as_uri() + f"#t={data[55, 0]}", "--dump-dom").stdout
    assert "gap: joint angles not finite (hand hidden)" in dom
    assert "object position not finite" in dom
    assert st["boxes"]["hand"] is None, "the hand is hidden in the gap"
    assert st["boxes"]["object"] is not None, "the object is still drawn"
    img = _shot(tmp, page, float(data[55, 0]), "gap")
    assert _in_box(_hue_mask(img, (0xE8, 0x89, 0x1A)), st["boxes"]["object"]) > 2000
    # only time and q (a minimal recording): a page with the hand and the notes
    keep = [j for j, c in enumerate(header) if c == "time" or c.startswith("plant.q[")]
    src = _write(tmp / "minimal.csv", [header[j] for j in keep], data[:, keep])
    assert replay(src).returncode == 0
    st, err = _status(tmp, src.with_suffix(".html"), 0)
    assert st["ready"] and st["errors"] == [] and st["boxes"]["hand"] is not None


def test_page_size_of_a_15_s_run_stays_under_5_mb(paper_run):
    """A 15 s run (5000 ticks) is made from the 1.2 s recording repeated with shifted
    time (same columns and value ranges), so no 15 s simulation runs here."""
    tmp, csv, _ = paper_run
    header = csv.read_text().split("\n", 1)[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    ti = header.index("time")
    n = len(data)
    reps = -(-5001 // n)
    big = np.concatenate([data] * reps)[:5001]
    big[:, ti] = np.arange(5001) * 0.003
    src = _write(tmp / "law2-proposed-15s.csv", header, big)
    p = subprocess.run([str(_runner()), "replay", str(src)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    size = src.with_suffix(".html").stat().st_size
    print(f"15 s page: {size / 1e6:.2f} MB")
    assert size < 5e6


def test_committed_bundle_matches_a_fresh_build(tmp_path):
    npm = shutil.which("npm")
    assert npm, "npm not found: apt-get install npm (.ci/run installs it)"
    work = tmp_path / "viewer"
    work.mkdir()
    for f in ("package.json", "package-lock.json"):
        shutil.copy(ROOT / "viewer" / f, work / f)
    shutil.copytree(ROOT / "viewer" / "src", work / "src")
    local = ROOT / "viewer" / "node_modules"
    if local.is_dir():  # a developer's install: reuse it (same lock file)
        (work / "node_modules").symlink_to(local)
    else:
        subprocess.run([npm, "ci", "--no-audit", "--no-fund"], cwd=work, check=True)
    subprocess.run([npm, "run", "-s", "build"], cwd=work, check=True)
    fresh = (work / "dist" / "replay.js").read_bytes()
    committed = (ROOT / "viewer" / "dist" / "replay.js").read_bytes()
    assert fresh == committed, ("viewer/dist/replay.js is stale: run `npm ci && npm run build` "
                                "in viewer/ and commit it")


def test_paper_job_writes_one_page_per_run(tmp_path, fmu_dir):
    out = tmp_path / "paper"
    subprocess.run([str(_runner()), "paper", "--fmu-dir", str(fmu_dir), "--out", str(out),
                    "--t-end", "0.3", "--laws", "1,2", "--friction", "off",
                    "--margin-study", "1.5"], check=True, cwd=ROOT, capture_output=True)
    pages = sorted(p.name for p in (out / "replay").glob("*.html"))
    assert pages == ["law1-conventional-gfo-no-slip.html", "law2-proposed-eps1.5-no-slip.html",
                     "law2-proposed-no-slip.html"]
    st, err = _status(tmp_path, out / "replay" / "law2-proposed-eps1.5-no-slip.html", 0.1)
    assert st["ready"] and st["errors"] == [] and _console_errors(err) == []
    html = (out / "replay" / "law2-proposed-eps1.5-no-slip.html").read_text()
    assert "\\u03b5 = 1.5 N (margin study)" in html or "\u03b5 = 1.5 N (margin study)" in html


def test_experiments_job_writes_one_page_per_run(tmp_path, fmu_dir):
    """The experiments job (Section IV-B, scale 1) writes a page next to each CSV, and
    the page draws the real-size hand with the run's object and Table II's settings."""
    out = tmp_path / "experiments"
    p = subprocess.run([str(_runner()), "experiments", "--fmu-dir", str(fmu_dir), "--out",
                        str(out), "--t-end", "0.06"], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr[-3000:]
    csvs = sorted(c.stem for c in out.glob("*.csv"))
    pages = sorted(c.stem for c in (out / "replay").glob("*.html"))
    assert csvs and pages == csvs
    page = out / "replay" / "box-proposed-rotate.html"
    st, err = _status(tmp_path, page, 0.03)
    assert st["ready"] and st["errors"] == [] and _console_errors(err) == []
    assert st["boxes"]["hand"] is not None and st["boxes"]["object"] is not None, st
    html = page.read_text()
    for label in ("experiment-box", "Table II", "1.25 N"):
        assert label in html, label


def test_python_master_recording_replays(tmp_path, fmu_dir):
    """The fmpy master records the runner's columns, so its CSV replays the same way."""
    import sys

    sys.path.insert(0, str(ROOT / "python"))
    import blindgrasp_cosim as bc

    r = bc.run(fmu_dir / "BlindGraspController.fmu", fmu_dir / "HandObjectPlant.fmu",
               scenario="paper-sim", law="proposed", friction_enforced=False, t_end=0.15,
               controller_parameters=bc.PAPER_CONTROLLER_PARAMETERS)
    csv = tmp_path / "python-master.csv"
    r.to_csv(csv)
    page = tmp_path / "python-master.html"
    p = subprocess.run([str(_runner()), "replay", str(csv), "-o", str(page), "--law", "2"],
                       cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    st, err = _status(tmp_path, page, 0.1)
    assert st["ready"] and st["errors"] == [] and _console_errors(err) == []
    assert st["boxes"]["hand"] and st["boxes"]["object"]
    assert len(st["contacts"]) == 3
