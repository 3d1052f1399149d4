"""``python -m cluster [--fmu-dir DIR] [--no-hide] [SCENARIO ...]`` (from tests/; as root):
bring up a cluster of separate hosts (tests/cluster), run each scenario (clean, kill,
link, restart; default all) on a fresh cluster, print its counts; remove everything.
Exit status 0 if every run of every scenario was stored exactly once, 1 otherwise,
2 if namespaces cannot be made here."""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

from .campaign_cluster import REPO, CampaignCluster
from .netns import unavailable
from .scenarios import SCENARIOS, summary


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="cluster-netns", description=__doc__)
    ap.add_argument("scenarios", nargs="*", default=[],
                    help=f"some of {list(SCENARIOS)} (default: all)")
    ap.add_argument("--fmu-dir", default=None, help="the FMUs (default $FMU_DIR or target/fmu)")
    ap.add_argument("--no-hide", action="store_true",
                    help="do not hide the client's files from the workers (diagnosing the "
                         "cluster itself: the campaign then also works with a shared filesystem)")
    ap.add_argument("--json", action="store_true", help="print each scenario's counts as JSON")
    a = ap.parse_args(argv)
    bad = [s for s in a.scenarios if s not in SCENARIOS]
    if bad:
        ap.error(f"unknown scenario(s) {bad}: choose from {list(SCENARIOS)}")
    why = unavailable()
    if why:
        print(f"cluster-netns: cannot make network namespaces here: {why}", file=sys.stderr)
        return 2
    sys.path.insert(0, str(REPO / "tests"))
    from conftest import locate_fmu_dir

    fmu_dir = Path(a.fmu_dir) if a.fmu_dir else locate_fmu_dir()
    ok = True
    for name in a.scenarios or list(SCENARIOS):
        root = Path(tempfile.mkdtemp(prefix=f"cluster-{name}-"))
        cl = CampaignCluster(root, fmu_dir, hide=not a.no_hide)
        t0 = time.monotonic()
        try:
            cl.start()
            up = time.monotonic() - t0
            res = SCENARIOS[name](cl)
            good = (res["rc"] == 0 and res["stored_once"] == res["runs"] and not res["lost"]
                    and not res["failed"])
            ok &= good
            print(f"{summary(res)} bring_up_s={up:.1f} -> {'OK' if good else 'FAILED'}", flush=True)
            if a.json:
                print(json.dumps({k: v for k, v in res.items() if isinstance(v, (int, float, str, list))},
                                 default=str))
            if not good:
                print(cl.diagnostics(), file=sys.stderr)
        except Exception as e:
            ok = False
            print(f"{name}: error: {e}", file=sys.stderr)
        finally:
            cl.close()
            shutil.rmtree(root, ignore_errors=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
