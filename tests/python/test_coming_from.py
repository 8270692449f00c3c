"""docs/coming_from.md's Python block, run twice: as written (orient) and with scipy's import,
which is the one line a scipy user changes. Every name it defines must agree."""

import os
import pathlib
import re

import numpy as np
from numpy.testing import assert_allclose

ROOT = pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def test_the_python_block_gives_scipys_results():
    page = (ROOT / "docs" / "coming_from.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", page, re.S)
    assert len(blocks) == 1, "docs/coming_from.md should have one Python block"
    code = blocks[0]
    first, rest = code.split("\n", 1)
    assert first.startswith("from orient import"), first
    theirs = "from scipy.spatial.transform import Rotation, Slerp\n" + rest
    ours_ns, theirs_ns = {}, {}
    exec(compile(code, "docs/coming_from.md", "exec"), ours_ns)
    exec(compile(theirs, "docs/coming_from.md (with scipy)", "exec"), theirs_ns)
    names = [n for n in ours_ns if not n.startswith("__") and n not in ("Rotation", "Slerp")]
    assert set(names) >= {"r", "q", "v", "e", "m", "s"}
    assert type(ours_ns["r"]).__module__.startswith("orient")
    for n in names:
        a, b = ours_ns[n], theirs_ns[n]
        if hasattr(a, "as_quat"):
            a, b = a.as_quat(), b.as_quat()
            if np.dot(a, b) < 0:
                b = -b
        assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=1e-14, err_msg=n)
