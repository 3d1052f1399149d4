"""The published campaign data (docs/studies/data) and the tables generated from it.

- the committed tables in docs/studies.md are what the committed data give
  (``python -m blindgrasp_campaign regenerate --check`` against the repo);
- a table edited by hand, or a changed parquet file, makes that check fail naming the
  study (on a copy of the committed data and page in a temporary directory);
- the committed figures are byte for byte what the committed data give (``--check
  --figures-too``), and a changed or missing figure fails that check naming it;
- the marker rewriting changes only the text between the markers and names a missing
  or misplaced marker;
- a figure breaks its lines at a failed run and marks it (never bridged).

The data are the full campaigns' (docs/studies.md says how they are made and published).
"""

import json
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from blindgrasp_campaign import regenerate as rg  # noqa: E402
from blindgrasp_campaign.__main__ import main as campaign_main  # noqa: E402

DATA = ROOT / "docs" / "studies" / "data"
DOCS = ROOT / "docs" / "studies.md"


def _require_data():
    missing = [s for s in rg.PUBLISHED if not (DATA / s / rg.RESULTS).is_file()]
    if missing:
        pytest.fail(f"{DATA}: no published data for {', '.join(missing)}: run the full campaigns "
                    "(scripts/campaign.sh STUDY --workers 2 --out out/campaign/STUDY), then "
                    "scripts/campaign.sh publish out/campaign/STUDY and "
                    "scripts/campaign.sh regenerate, and commit docs/studies/data")


# -- the markers ---------------------------------------------------------------------------

PAGE = """# title
before
<!-- generated:readings:begin -->
old table
<!-- generated:readings:end -->
between
<!-- generated:torque:begin -->
<!-- generated:torque:end -->
after
"""


def test_only_the_text_between_the_markers_is_rewritten():
    new = rg.replace_block(PAGE, "readings", "| a |\n|---|\n| 1 |")
    assert new == PAGE.replace("old table", "| a |\n|---|\n| 1 |")
    assert rg.block(new, "readings") == "| a |\n|---|\n| 1 |"
    assert rg.block(new, "torque") == ""
    # rewriting again with the same body changes nothing
    assert rg.replace_block(new, "readings", "| a |\n|---|\n| 1 |") == new
    new2 = rg.replace_block(new, "torque", "T")
    assert new2.startswith("# title\nbefore\n") and new2.endswith("T\n<!-- generated:torque:end -->\nafter\n")
    assert rg.marked_studies(new2) == ["readings", "torque"]


@pytest.mark.parametrize("page, words", [
    (PAGE.replace("<!-- generated:torque:end -->\n", ""), "no marker <!-- generated:torque:end -->"),
    (PAGE.replace("<!-- generated:torque:begin -->\n", ""), "no marker <!-- generated:torque:begin -->"),
    (PAGE + "<!-- generated:torque:begin -->\n", "appears 2 times"),
    ("<!-- generated:torque:end -->\n<!-- generated:torque:begin -->\n", "comes before"),
])
def test_a_missing_or_misplaced_marker_is_an_error_naming_it(page, words):
    with pytest.raises(rg.RegenerateError, match=words.replace("(", r"\(")):
        rg.replace_block(page, "torque", "x", "page.md")


def test_regenerate_names_a_missing_marker_and_a_marker_without_data(tmp_path, capsys):
    _require_data()
    data = tmp_path / "data"
    shutil.copytree(DATA, data)
    page = tmp_path / "studies.md"
    text = DOCS.read_text()
    page.write_text(text.replace(rg.begin_marker("torque"), "<!-- gone -->"))
    assert campaign_main(["regenerate", "--data", str(data), "--docs", str(page),
                          "--figures", str(tmp_path / "f")]) == 2
    assert "no marker <!-- generated:torque:begin -->" in capsys.readouterr().err
    assert page.read_text() == text.replace(rg.begin_marker("torque"), "<!-- gone -->")
    shutil.rmtree(data / "torque")
    page.write_text(text)
    assert campaign_main(["regenerate", "--data", str(data), "--docs", str(page), "--check"]) == 2
    assert "generated:torque:begin" in capsys.readouterr().err


# -- the committed tables ------------------------------------------------------------------

def test_the_committed_tables_are_what_the_committed_data_give():
    _require_data()
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"), MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, "-m", "blindgrasp_campaign", "regenerate", "--check"],
                       cwd=ROOT, capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stdout + p.stderr
    for s in rg.PUBLISHED:
        man = json.loads((DATA / s / rg.MANIFEST).read_text())
        assert man["study"] == s and man["rows"] > 0, man
        assert not man["campaign"].endswith("-small"), f"{s}: the published data are the small campaign's"


def test_the_committed_figures_are_what_the_committed_data_give():
    """Every figure in docs/studies/ is byte for byte the one the committed data give
    (``regenerate --check --figures-too``; the figures are reproducible: fixed SVG ids
    and metadata, the pinned matplotlib's rendering)."""
    _require_data()
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"), MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, "-m", "blindgrasp_campaign", "regenerate", "--check",
                        "--figures-too"], cwd=ROOT, capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "tables and figures of" in p.stdout, p.stdout


@pytest.fixture
def published(tmp_path):
    """A copy of the committed data and page (the test above checks that they agree)."""
    _require_data()
    # the repo's layout (the generated blocks link the data relative to the page)
    data, page = tmp_path / "docs" / "studies" / "data", tmp_path / "docs" / "studies.md"
    shutil.copytree(DATA, data)
    shutil.copyfile(DOCS, page)
    return data, page


def _check(data, page, study):
    return campaign_main(["regenerate", "--data", str(data), "--docs", str(page), "--check",
                          "--study", study])


def test_a_table_edited_by_hand_fails_the_check(published, capsys):
    data, page = published
    text = page.read_text()
    body = rg.block(text, "ts-sweep")
    lines = body.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("| ") and "---" not in ln and i > 3)
    lines[k] = lines[k].replace("True", "False", 1) if "True" in lines[k] else lines[k] + " x"
    page.write_text(rg.replace_block(text, "ts-sweep", "\n".join(lines)))
    before = page.read_text()
    capsys.readouterr()
    assert _check(data, page, "ts-sweep") == 1
    err = capsys.readouterr().err
    assert "the table of ts-sweep" in err and f"line {k + 1}" in err, err
    assert page.read_text() == before  # --check rewrites nothing


def test_a_changed_or_missing_figure_fails_the_figure_check(published, capsys, tmp_path):
    data, page = published
    figs = tmp_path / "figures"
    figs.mkdir()
    for ext in ("png", "svg"):
        shutil.copyfile(ROOT / "docs" / "studies" / f"ts_sweep.{ext}", figs / f"ts_sweep.{ext}")
    args = ["regenerate", "--data", str(data), "--docs", str(page), "--figures", str(figs),
            "--check", "--study", "ts-sweep"]
    assert campaign_main(args + ["--figures-too"]) == 0
    svg = figs / "ts_sweep.svg"
    svg.write_bytes(svg.read_bytes().replace(b"</svg>", b"<!-- edited --></svg>"))
    capsys.readouterr()
    assert campaign_main(args + ["--figures-too"]) == 1
    assert f"{svg} (differs)" in capsys.readouterr().err
    assert campaign_main(args) == 0  # the tables alone still agree
    (figs / "ts_sweep.png").unlink()
    assert campaign_main(args + ["--figures-too"]) == 1
    assert "ts_sweep.png (missing)" in capsys.readouterr().err
    # --figures-too without --check is refused (nothing rewritten)
    assert campaign_main([a for a in args if a != "--check"] + ["--figures-too"]) == 2
    assert b"<!-- edited -->" in svg.read_bytes()


def test_a_changed_parquet_fails_the_check(published, capsys, tmp_path):
    import pandas as pd

    data, page = published
    f = data / "torque" / rg.RESULTS
    df = pd.read_parquet(f)
    i = df.index[df["ok"]][0]
    df.loc[i, "time_above_mu_any"] = float(df.loc[i, "time_above_mu_any"]) + 0.5
    assert _check(data, page, "torque") == 0  # the committed table, before the change
    df.to_parquet(f, index=False)
    capsys.readouterr()
    assert _check(data, page, "torque") == 1
    assert "the table of torque" in capsys.readouterr().err
    # regenerating takes the new data in (only that block and figure), and the check passes
    figs = tmp_path / "figures"
    assert campaign_main(["regenerate", "--data", str(data), "--docs", str(page),
                          "--figures", str(figs), "--study", "torque"]) == 0
    assert (figs / "torque.png").stat().st_size > 0 and (figs / "torque.svg").is_file()
    assert sorted(p.name for p in figs.iterdir()) == ["torque.png", "torque.svg"]
    assert _check(data, page, "torque") == 0
    assert rg.block(page.read_text(), "readings") == rg.block(DOCS.read_text(), "readings")


# -- the figures ---------------------------------------------------------------------------

def test_a_failed_run_breaks_the_line_and_is_marked():
    from blindgrasp_campaign import studies

    plt = studies._plt()
    fig, ax = plt.subplots()
    line = studies._series(ax, [1, 2, 3, 4], [1.0, 2.0, 3.0, 4.0], [True, False, True, True],
                           marker="o", label="s")
    y = np.asarray(line.get_ydata(), float)
    assert np.isnan(y[1]) and np.isfinite(y[[0, 2, 3]]).all()  # NaN: the line breaks there
    marks = [ln for ln in ax.get_lines() if ln.get_gid() == "failed-run"]
    assert len(marks) == 1 and list(marks[0].get_xdata()) == [2.0]
    assert marks[0].get_marker() == "x" and marks[0].get_color() == line.get_color()
    studies._legend_panel(fig, ax)
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any(t.startswith("run failed: x in the bottom strip, in its series' colour") for t in texts)
    # the marks get a strip of their own below the data
    studies._failed_strip(ax)
    assert ax.get_ylim()[0] < 1.0 - 0.05 * 3.0
    plt.close(fig)
