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


def test_dask_matches_one_process(tmp_path, capsys):
    import pandas as pd

    corpus = tmp_path / "corpus"
    corpus.mkdir()
    for f in (ROOT / "data" / "bvh").glob("*.bvh"):
        shutil.copy(f, corpus / f.name)
    if SHARED.is_dir():
        for f in SHARED.glob("*.bvh"):
            shutil.copy(f, corpus / ("shared_" + f.name))
    else:
        print(f"{SHARED} is absent: running on the bundled files only")
    # A binary file named .bvh: its row names the file and what was wrong, not a codec.
    (corpus / "binary.bvh").write_bytes(bytes(range(256)) * 8)
    files = sorted(str(f) for f in corpus.glob("*.bvh"))
    m = load_example()
    single = m.run(files, str(tmp_path / "single"))
    # The recipe's own entry point: its LocalCluster and Client in context managers, closed
    # in order (no CommClosedError at shutdown), the table written as CSV.
    assert m.main([str(corpus), str(tmp_path / "dask"), "--workers", "2"]) == 0
    err = capsys.readouterr().err
    assert "CommClosedError" not in err and "Traceback" not in err
    table = pd.read_csv(tmp_path / "dask" / "corpus.csv", keep_default_na=False)
    parallel = table.to_dict("records")
    assert len(parallel) == len(files)
    by_file = {r["file"]: r for r in single}
    for r in parallel:
        mine = by_file[r["file"]]
        for k, v in mine.items():
            assert r[k] == v or (isinstance(v, float) and abs(r[k] - v) <= 1e-12 * abs(v)), (r["file"], k)
    ok = [r for r in single if not r["error"]]
    bad = {r["file"]: r for r in single if r["error"]}
    assert ok and all(r["glb_bytes"] > 0 for r in ok)
    assert set(bad) >= {"bad_number.bvh", "truncated_hierarchy.bvh", "binary.bvh"}
    assert bad["binary.bvh"]["error"].startswith("FileFormatError: ") and "binary.bvh:1:" in bad["binary.bvh"]["error"]
    # Read leniently, a file whose Frames: line disagrees with its data is not clean: its
    # warning is in the table.
    short = next(r for r in single if r["file"] == "short_motion.bvh")
    assert not short["error"] and "warning" in short["warnings"] and "Frames: 3" in short["warnings"]
    assert all(r["warnings"] == "" for r in ok if r["file"] in ("cmu_walk.bvh", "walk01.bvh"))
    for r in ok:  # the glb files are the same bytes either way
        assert (tmp_path / "single" / r["glb"]).read_bytes() == (tmp_path / "dask" / r["glb"]).read_bytes()
    print(f"{len(files)} files, {len(ok)} read, {sum(r['frames'] for r in ok)} frames")
