"""Hypothesis profiles for the property tests (test_differential.py, test_single.py): "ci", the
default (a fixed seed, a bounded number of examples, no deadline, no example database written
anywhere), and "long" (ORIENT_HYPOTHESIS_PROFILE=long: 20× the examples, random seeds;
docs/python.md gives the command)."""

import os

from hypothesis import HealthCheck, settings

settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.register_profile("long", max_examples=1200, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.load_profile(os.environ.get("ORIENT_HYPOTHESIS_PROFILE", "ci"))
