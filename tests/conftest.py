"""Hypothesis profiles: deterministic under CI, exploring at random elsewhere.

Under CI (the environment variable ``CI`` set, as ``.ci/run`` does) every property test
runs the same derandomized examples on every run, without an example database, so a green
CI run is reproducible. Locally the default profile draws new examples each run; pass
``--hypothesis-seed=N`` to replay one. The tests set only ``max_examples`` and ``deadline``
themselves, so the profile decides randomness.
"""

from __future__ import annotations

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
settings.register_profile("explore", print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else "explore")
