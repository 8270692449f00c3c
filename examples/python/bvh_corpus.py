"""Process a folder of BVH files in parallel with Dask: per file the info report (gimbal lock,
Euler jumps, the reader's warnings) and a .glb export, aggregated into one table (CSV, and Parquet when pyarrow is
installed).

    python3 examples/python/bvh_corpus.py FOLDER OUT_DIR [--workers 2] [--scheduler ADDRESS]

With --scheduler tcp://host:8786 the same code runs on a multi-machine Dask cluster: each
worker needs Debian's python3-dask and python3-distributed and the orient package installed
(scripts/python.sh), and FOLDER and OUT_DIR must be paths every worker can read and write
(a shared file system). Without it, a LocalCluster of --workers processes runs here.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys


def process(path: str, out_dir: str) -> dict:
    """One file: its info report as a flat row, and its glb written to out_dir. Errors become a
    row with the message (a bad file never stops the corpus)."""
    import orient.bvh

    row = {"file": os.path.basename(path)}
    try:
        b = orient.bvh.read(path, lenient=True)
        info = b.info()
        glb = os.path.join(out_dir, pathlib.Path(path).stem + ".glb")
        b.to_gltf(glb, overwrite=True)
        row.update(joints=info["joints"], frames=info["frames"], frame_time=info["frame_time"],
                   duration=info["duration"], frames_near_lock=info["frames_near_lock"],
                   discontinuities=info["discontinuities"], frames_filter_changes=info["frames_filter_changes"],
                   glb=os.path.basename(glb), glb_bytes=os.path.getsize(glb),
                   warnings="; ".join(b.warnings), error="")
    except Exception as e:  # noqa: BLE001 — reported per file, with the exception's type
        row.update(joints=0, frames=0, frame_time=0.0, duration=0.0, frames_near_lock=0, discontinuities=0,
                   frames_filter_changes=0, glb="", glb_bytes=0, warnings="", error=f"{type(e).__name__}: {e}")
    return row


def run(files, out_dir, client=None):
    """Rows for `files`, computed on `client` (a dask.distributed Client) or, with None, here."""
    os.makedirs(out_dir, exist_ok=True)
    if client is None:
        return [process(f, out_dir) for f in files]
    futures = client.map(process, files, out_dir=out_dir, pure=False)
    return client.gather(futures)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder")
    p.add_argument("out_dir")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--scheduler", help="address of a running Dask scheduler (default: a local cluster)")
    a = p.parse_args(argv)
    import pandas as pd
    from distributed import Client, LocalCluster

    files = sorted(str(f) for f in pathlib.Path(a.folder).glob("*.bvh"))
    if not files:
        print(f"{a.folder}: no .bvh files", file=sys.stderr)
        return 1
    if a.scheduler:
        with Client(a.scheduler) as client:
            rows = run(files, a.out_dir, client)
    else:
        # The cluster in its own context manager, closed after the client: no workers left
        # talking to a closed scheduler at exit.
        with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            rows = run(files, a.out_dir, client)
    table = pd.DataFrame(rows)
    table.to_csv(os.path.join(a.out_dir, "corpus.csv"), index=False)
    try:
        table.to_parquet(os.path.join(a.out_dir, "corpus.parquet"), index=False)
    except ImportError:
        pass  # no pyarrow: the CSV alone
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
