"""The package's surface: every public name documented and typed, help() reads like scipy's,
and the package imports from outside the tree when installed."""

import inspect
import os
import pathlib
import subprocess
import sys

import orient
import orient.anim
import orient.bvh
import orient.gltf

PKG = pathlib.Path(orient.__file__).parent


def public(obj):
    for name, member in inspect.getmembers(obj):
        if not name.startswith("_") and (inspect.isfunction(member) or inspect.ismethod(member)
                                         or isinstance(member, property)):
            yield name, member


def test_every_public_name_has_a_docstring():
    missing = []
    for mod in (orient, orient.bvh, orient.gltf, orient.anim):
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if inspect.ismodule(obj) or isinstance(obj, str):
                continue
            if not (obj.__doc__ or "").strip():
                missing.append(f"{mod.__name__}.{name}")
            if inspect.isclass(obj):
                for m, member in public(obj):
                    doc = member.__doc__ if not isinstance(member, property) else member.fget.__doc__
                    if not (doc or "").strip() and not isinstance(member, property):
                        missing.append(f"{mod.__name__}.{name}.{m}")
    assert missing == []


def test_help_reads_like_scipys():
    doc = orient.Rotation.from_euler.__doc__
    for word in ("Parameters", "seq", "angles", "degrees", "Returns", "intrinsic", "extrinsic"):
        assert word in doc


def test_stubs_are_shipped():
    for stub in ("__init__.pyi", "bvh.pyi", "gltf.pyi", "anim.pyi", "ik.pyi", "conventions.pyi", "py.typed"):
        assert (PKG / stub).exists(), stub
    text = (PKG / "__init__.pyi").read_text()
    for name in ("class Rotation", "def from_euler", "def align_vectors", "class Slerp", "class RotationSpline"):
        assert name in text


def test_imports_from_any_directory(tmp_path):
    out = subprocess.run([sys.executable, "-c", "import orient; print(orient.__version__)"], cwd=tmp_path,
                         capture_output=True, text=True, env=os.environ.copy())
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == orient.__version__


def test_readme_and_docs_examples_run(monkeypatch):
    # The Python blocks of README.md's tour and docs/python.md's opening run as written (from
    # the repository root, where their paths point), and the README's comment about the lock
    # flags is true.
    import re
    import warnings

    root = pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
    monkeypatch.chdir(root)
    readme = (root / "README.md").read_text()
    block = re.search(r"### Python\n.*?```python\n(.*?)```", readme, re.S).group(1)
    scope = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        exec(compile(block, "README.md", "exec"), scope)
    assert scope["locked"].tolist() == [False, True]
    assert scope["tf"].shape == (2,) and scope["tf"].as_dual_quat().shape == (2, 8)
    docs = (root / "docs" / "python.md").read_text()
    first = re.search(r"```python\n(.*?)```", docs, re.S).group(1)
    exec(compile(first, "docs/python.md", "exec"), {})
