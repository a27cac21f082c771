"""The conformance contract once through Python: every preset on every bundled scene (static,
moving, the office map) keeps the same promises as the core's suite (crates/apfplan/tests/
conformance.rs), seen through the package's own API and JSON output."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import apfplan
from apfplan.catalogue import PRESETS, STATUSES

SCENES = sorted(apfplan.bundled_names())


@pytest.mark.parametrize("name", SCENES)
def test_every_preset_keeps_the_contract_on_a_bundled_scene(name):
    sc = apfplan.load(name)
    (lo, hi) = sc.bounds
    results = [apfplan.plan(sc, planner=p) for p in PRESETS]
    for preset, r in zip(PRESETS, results):
        where = f"{name} / {preset}: {r.status}"
        assert r.status in STATUSES, where
        path = r.path
        assert np.isfinite(path).all() and math.isfinite(r.path_length), where
        walked = path[:-1] if r.status == "collision" else path
        assert (walked >= lo - 1e-9).all() and (walked <= hi + 1e-9).all(), where
        if r.status != "collision":
            assert r.min_clearance >= 0.0, where
        if r.reached:
            assert tuple(path[-1]) == tuple(sc.goal), where
        d = r.to_dict()
        json.dumps(d, allow_nan=False)  # no NaN or infinity reaches an output
        again = apfplan.plan(sc, planner=preset)
        assert again.status == r.status and np.array_equal(again.path, path), where
