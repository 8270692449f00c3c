"""The Dask recipe (examples/python/bvh_corpus.py) on the bundled and the shared BVH files
with 2 worker processes: every file's row equals the single-process one."""

import importlib.util
import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
SHARED = ROOT.parent / "shared" / "data" / "bvh"


def load_example():
    spec = importlib.util.spec_from_file_location("bvh_corpus", ROOT / "examples" / "python" / "bvh_corpus.py")
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def test_dask_matches_one_process(tmp_path):
    from distributed import Client, LocalCluster

    corpus = tmp_path / "corpus"
    corpus.mkdir()
    for f in (ROOT / "data" / "bvh").glob("*.bvh"):
        shutil.copy(f, corpus / f.name)
    if SHARED.is_dir():
        for f in SHARED.glob("*.bvh"):
            shutil.copy(f, corpus / ("shared_" + f.name))
    else:
        print(f"{SHARED} is absent: running on the bundled files only")
    files = sorted(str(f) for f in corpus.glob("*.bvh"))
    m = load_example()
    single = m.run(files, str(tmp_path / "single"))
    with Client(LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)) as client:
        parallel = m.run(files, str(tmp_path / "dask"), client)
    assert len(parallel) == len(files)
    assert parallel == single
    ok = [r for r in parallel if not r["error"]]
    bad = [r for r in parallel if r["error"]]
    assert ok and all(r["glb_bytes"] > 0 for r in ok)
    assert {r["file"] for r in bad} >= {"bad_number.bvh", "truncated_hierarchy.bvh"}
    for r in ok:  # the glb files are the same bytes either way
        assert (tmp_path / "single" / r["glb"]).read_bytes() == (tmp_path / "dask" / r["glb"]).read_bytes()
    print(f"{len(files)} files, {len(ok)} read, {sum(r['frames'] for r in ok)} frames")
