"""Published campaign data and the tables and figures generated from it.

Layout (``docs/studies/data`` by default)::

    <data>/<study>/results.parquet   the study's full campaign, one row per run
    <data>/<study>/campaign.json     its manifest: study, campaign name, spec and its
                                     hash, project version, commit, date, row counts

``publish`` copies a finished campaign's ``results.parquet`` in and writes the manifest;
``regenerate`` rebuilds every study's table and figure from the committed files: each
table goes into the docs page between the markers ``<!-- generated:STUDY:begin -->``
and ``<!-- generated:STUDY:end -->`` (only the text between them is rewritten), each
figure into the figures directory as ``<stem>.png`` / ``<stem>.svg``. With ``check`` it
rewrites nothing and reports the first table that differs from what the data give (and,
with ``check_figures``, the first figure that is not byte for byte the one built from the
data).
Every generated block names its parquet file with its SHA-256, so a changed parquet is a
changed table.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import tomllib
from pathlib import Path

from . import studies
from .engine import SPEC_FILE
from .run import REPO

DATA_DIR = REPO / "docs" / "studies" / "data"
DOCS_PAGE = REPO / "docs" / "studies.md"
FIGURES_DIR = REPO / "docs" / "studies"
RESULTS = "results.parquet"
MANIFEST = "campaign.json"
#: the studies whose data are published (each has a block in the docs page)
PUBLISHED = ("readings", "ts-sweep", "tactile", "tactile-boundary", "torque",
             "tactile-knee-paper", "tactile-knee-allegro", "mass-fine", "readings-fe",
             "palm-frames", "object-offset")


class RegenerateError(Exception):
    """A missing or duplicated marker, a data directory that is not a study's, a
    missing file: the message names it."""


def begin_marker(study: str) -> str:
    return f"<!-- generated:{study}:begin -->"


def end_marker(study: str) -> str:
    return f"<!-- generated:{study}:end -->"


def _span(text: str, study: str, where: str) -> tuple[int, int]:
    """(start, end) of the text between the study's markers (exactly one of each, in order)."""
    b, e = begin_marker(study), end_marker(study)
    for m in (b, e):
        n = text.count(m)
        if n == 0:
            raise RegenerateError(f"{where}: no marker {m}")
        if n > 1:
            raise RegenerateError(f"{where}: marker {m} appears {n} times")
    i, j = text.index(b) + len(b), text.index(e)
    if j < i:
        raise RegenerateError(f"{where}: marker {e} comes before {b}")
    return i, j


def block(text: str, study: str, where: str = "the page") -> str:
    """The text between the study's markers (without the surrounding newlines)."""
    i, j = _span(text, study, where)
    return text[i:j].strip("\n")


def replace_block(text: str, study: str, body: str, where: str = "the page") -> str:
    """``text`` with only the text between the study's markers replaced by ``body``."""
    i, j = _span(text, study, where)
    return text[:i] + "\n" + body.strip("\n") + "\n" + text[j:]


def marked_studies(text: str) -> list[str]:
    """The studies that have a begin marker in ``text``, in page order."""
    out, pos, head = [], 0, "<!-- generated:"
    while (k := text.find(head, pos)) >= 0:
        end = text.find(":begin -->", k)
        nl = text.find("\n", k)
        if end >= 0 and (nl < 0 or end < nl):
            out.append(text[k + len(head):end])
        pos = k + len(head)
    return out


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def project_version() -> str:
    with open(REPO / "Cargo.toml", "rb") as f:
        return str(tomllib.load(f).get("workspace", {}).get("package", {}).get("version", "unknown"))


def project_commit() -> str:
    """``git rev-parse HEAD`` of the checkout (``+dirty`` with uncommitted changes), or
    ``unknown`` outside a git checkout."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO,
                               capture_output=True, text=True, check=True).stdout.strip()
        return head + ("+dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def publish(out_dir, data_dir=DATA_DIR, study: str | None = None) -> Path:
    """Copy a finished campaign (``out_dir/results.parquet``, its ``campaign.json``) to
    ``data_dir/<study>/`` with a manifest. ``study`` defaults to the campaign's name
    without ``-small``; it must be one of :data:`PUBLISHED`."""
    import pandas as pd

    out_dir = Path(out_dir)
    src = out_dir / RESULTS
    if not src.is_file():
        raise RegenerateError(f"{src}: no such file (run the campaign first)")
    try:
        spec = json.loads((out_dir / SPEC_FILE).read_text())
    except (OSError, ValueError) as e:
        raise RegenerateError(f"{out_dir / SPEC_FILE}: not a campaign's spec file ({e})") from None
    name = str(spec.get("name", ""))
    study = study or studies.study_key(name)
    if study not in PUBLISHED:
        raise RegenerateError(f"{out_dir}: campaign {name!r} is not a published study "
                              f"(one of {', '.join(PUBLISHED)}); give the study")
    df = pd.read_parquet(src)
    dest = Path(data_dir) / study
    dest.mkdir(parents=True, exist_ok=True)
    tmp = dest / f".{RESULTS}.{os.getpid()}.tmp"
    shutil.copyfile(src, tmp)
    os.replace(tmp, dest / RESULTS)
    manifest = {
        "study": study, "campaign": name, "spec_hash": spec.get("spec_hash"),
        "spec": spec.get("spec"), "project_version": project_version(),
        "commit": project_commit(),
        "date": _dt.datetime.fromtimestamp(src.stat().st_mtime, _dt.timezone.utc)
        .strftime("%Y-%m-%dT%H:%M:%SZ"),
        "rows": int(len(df)), "failed": int((~df["ok"].astype(bool)).sum()),
        "engines": sorted(str(e) for e in df["engine"].dropna().unique()) if "engine" in df else [],
        "results_sha256": _sha256(dest / RESULTS),
    }
    (dest / MANIFEST).write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    return dest


def data_studies(data_dir) -> list[str]:
    """The studies with data in ``data_dir`` (sub-directories holding results.parquet), in
    :data:`PUBLISHED` order; a sub-directory that is not a published study, or lacks its
    manifest, is an error."""
    data_dir = Path(data_dir)
    if not data_dir.is_dir():
        raise RegenerateError(f"{data_dir}: no data directory")
    found = []
    for d in sorted(p for p in data_dir.iterdir() if p.is_dir()):
        if d.name not in PUBLISHED:
            raise RegenerateError(f"{d}: not a published study (one of {', '.join(PUBLISHED)})")
        for f in (RESULTS, MANIFEST):
            if not (d / f).is_file():
                raise RegenerateError(f"{d / f}: missing")
        found.append(d.name)
    if not found:
        raise RegenerateError(f"{data_dir}: no study's data (<study>/{RESULTS})")
    return [s for s in PUBLISHED if s in found]


def generated(study: str, data_dir, figures_dir, link_base: Path) -> str:
    """The generated block of ``study``: a line naming the data, then the analysis'
    tables; the figure is written into ``figures_dir``."""
    import pandas as pd

    d = Path(data_dir) / study
    df = pd.read_parquet(d / RESULTS)
    man = json.loads((d / MANIFEST).read_text())
    stem = studies.figure_stem(study)
    with tempfile.TemporaryDirectory(prefix="regenerate-") as tmp:
        text = studies.ANALYSES[study](df, Path(tmp), stem)
        Path(figures_dir).mkdir(parents=True, exist_ok=True)
        for ext in ("png", "svg"):
            shutil.copyfile(Path(tmp) / f"{stem}.{ext}", Path(figures_dir) / f"{stem}.{ext}")
    rel = os.path.relpath(d / RESULTS, link_base)
    head = (f"_Generated by `python -m blindgrasp_campaign regenerate` from [{rel}]({rel}) "
            f"(sha256 {_sha256(d / RESULTS)[:16]}; {len(df)} runs, "
            f"{int((~df['ok'].astype(bool)).sum())} failed; campaign {man.get('campaign')!r}, "
            f"version {man.get('project_version')}, commit {str(man.get('commit'))[:12]}, "
            f"{man.get('date')}). Do not edit by hand._")
    return head + "\n\n" + text.strip("\n")


def regenerate(data_dir=DATA_DIR, docs=DOCS_PAGE, figures_dir=FIGURES_DIR,
               check: bool = False, only=None, check_figures: bool = False) -> tuple[int, str]:
    """Rebuild every study's table (into ``docs`` between its markers) and figure (into
    ``figures_dir``) from ``data_dir``. Returns (0, what was done), or with ``check``
    (nothing rewritten, figures built in a temporary directory) (1, the first study
    whose table differs); with ``check_figures`` too, (1, the first figure in
    ``figures_dir`` that is not byte for byte the one built from the data (the figures
    are reproducible: fixed SVG ids and metadata, the pinned matplotlib's own
    rendering)). ``only``: these studies alone (each must have data).
    :class:`RegenerateError` for a missing marker, a marker without data, or a bad data
    directory."""
    docs = Path(docs)
    if not docs.is_file():
        raise RegenerateError(f"{docs}: no such file")
    text = docs.read_text()
    have = data_studies(data_dir)
    if only:
        missing = [s for s in only if s not in have]
        if missing:
            raise RegenerateError(f"{Path(data_dir) / missing[0]}: no data of study {missing[0]!r}")
        have = [s for s in have if s in only]
    extra = [s for s in marked_studies(text) if s not in have and not only]
    if extra:
        raise RegenerateError(f"{docs}: marker {begin_marker(extra[0])} has no data in "
                              f"{Path(data_dir) / extra[0]}")
    new = text
    with tempfile.TemporaryDirectory(prefix="regenerate-figures-") as scratch:
        figs = Path(scratch) if check else Path(figures_dir)
        for s in have:
            _span(text, s, str(docs))  # a missing marker fails before any work
        for s in have:
            body = generated(s, data_dir, figs, docs.parent)
            if check:
                old = block(text, s, str(docs))
                if old != body:
                    return 1, f"{docs}: the table of {s} is not what {Path(data_dir) / s / RESULTS} " \
                              f"gives: {_first_difference(old, body)} (run regenerate without --check)"
                if check_figures and (bad := _figure_difference(s, figs, Path(figures_dir))):
                    return 1, f"{bad}: not what {Path(data_dir) / s / RESULTS} gives (run " \
                              "regenerate without --check)"
            new = replace_block(new, s, body, str(docs))
    if check:
        what = "tables and figures" if check_figures else "tables"
        return 0, f"{docs}: the {what} of {', '.join(have)} are what the data give"
    if new != text:
        tmp = docs.with_name(f".{docs.name}.{os.getpid()}.tmp")
        tmp.write_text(new)
        os.replace(tmp, docs)
    return 0, (f"{docs}: tables of {', '.join(have)} regenerated"
               + ("" if new != text else " (unchanged)") + f"; figures in {figures_dir}")


def _figure_difference(study: str, built: Path, committed: Path) -> str | None:
    """The first committed figure file of ``study`` (png, svg) that is missing or differs
    from the one built from the data, as "path (why)", or None."""
    stem = studies.figure_stem(study)
    for ext in ("png", "svg"):
        c = committed / f"{stem}.{ext}"
        if not c.is_file():
            return f"{c} (missing)"
        if c.read_bytes() != (built / f"{stem}.{ext}").read_bytes():
            return f"{c} (differs)"
    return None


def _first_difference(old: str, new: str) -> str:
    a, b = old.splitlines(), new.splitlines()
    for k in range(max(len(a), len(b))):
        x = a[k] if k < len(a) else "<end>"
        y = b[k] if k < len(b) else "<end>"
        if x != y:
            return f"line {k + 1} of the block is {x[:120]!r}, the data give {y[:120]!r}"
    return "they differ"
