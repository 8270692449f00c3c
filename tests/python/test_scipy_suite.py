"""scipy's own rotation tests, run against orient with only the import changed.

The test files come from the installed scipy (Debian's python3-scipy ships them) and are
copied into a temporary directory at test time with `from scipy.spatial.transform import`
replaced by `from orient import`; nothing of scipy's is kept in this repository. The tests of
scipy's private spline helpers (`_rotation_spline` functions) test scipy itself and are not run.
"""

import importlib.util
import os
import pathlib
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

HERE = pathlib.Path(__file__).parent
FILES = ["test_rotation.py", "test_rotation_spline.py", "test_rotation_groups.py"]
# Tests that exercise scipy's private helpers, imported from scipy itself.
SCIPY_PRIVATE = {"test_angular_rate_to_rotvec_conversions", "test_angular_rate_nonlinear_term",
                 "test_create_block_3_diagonal_matrix"}


def known_failures():
    out = {}
    for line in (HERE / "scipy_known_failures.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            test, reason = line.split(" -- ", 1)
            out[test.strip()] = reason.strip()
    return out


@pytest.fixture(scope="module")
def scipy_results(tmp_path_factory):
    spec = importlib.util.find_spec("scipy.spatial.transform.tests")
    assert spec is not None, "scipy's tests are not installed (Debian's python3-scipy ships them)"
    src = pathlib.Path(spec.submodule_search_locations[0])
    work = tmp_path_factory.mktemp("scipy_suite")
    for name in FILES:
        text = (src / name).read_text()
        changed, n = re.subn(r"^from scipy\.spatial\.transform import ", "from orient import ", text, flags=re.M)
        assert n == 1, f"{name}: expected one public import of scipy.spatial.transform, found {n}"
        (work / name).write_text(changed)
    report = work / "report.xml"
    deselect = []
    for t in SCIPY_PRIVATE:
        deselect += ["--deselect", f"test_rotation_spline.py::{t}"]
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", f"--junitxml={report}",
                           *deselect, *FILES], cwd=work, capture_output=True, text=True, env=os.environ.copy())
    assert report.exists(), proc.stdout + proc.stderr
    cases = {}
    for case in ET.parse(report).getroot().iter("testcase"):
        name = f"{case.get('classname').split('.')[-1]}.py::{case.get('name')}"
        failed = case.find("failure") is not None or case.find("error") is not None
        skipped = case.find("skipped") is not None
        cases[name] = "skipped" if skipped else ("failed" if failed else "passed")
    print(f"scipy's suite against orient: {sum(v == 'passed' for v in cases.values())} of {len(cases)} passed")
    return cases


def test_the_suite_ran(scipy_results):
    # 339 tests in scipy 1.10's three files, less the 3 of its private helpers.
    assert len(scipy_results) >= 300


def test_failures_are_exactly_the_documented_ones(scipy_results):
    failed = {t for t, r in scipy_results.items() if r == "failed"}
    known = set(known_failures())
    assert failed - known == set(), "new failures of scipy's tests"
    assert known - failed == set(), "documented failures that now pass: remove them from scipy_known_failures.txt"


def test_nothing_is_skipped(scipy_results):
    assert [t for t, r in scipy_results.items() if r == "skipped"] == []


def test_docs_list_every_failure():
    docs = (HERE.parents[1] / "docs" / "python.md").read_text()
    for test in known_failures():
        assert test.split("::")[1] in docs, f"docs/python.md does not explain {test}"
