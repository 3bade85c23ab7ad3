#!/usr/bin/env python3
"""scripts/plane_long.py's comparisons on synthetic points: when both stay below the threshold,
the window and the saving; no comparison when either ends above it, in either order; and which
w_e = 0 points a coupled point is compared with."""
import os
import sys
import types
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import numpy as np  # noqa: E402

import plane_long as L  # noqa: E402

T = np.linspace(0.0, 100.0, 101)


def point(variant, family, baseline, c, epb, horizon=100.0, wind=0.0):
    """A point whose collision fraction is c(t) with a zero CI and whose energy per bit is epb."""
    zeros = np.zeros_like(T)
    return types.SimpleNamespace(
        variant=variant, family=family, baseline=baseline, key="mfg.gamma", value=10.0,
        horizon=horizon, wind=wind, t=T,
        series={"collision_fraction": (np.asarray(c, float), zeros),
                "energy_per_bit_swarm": (np.full_like(T, epb), zeros + 1e-9)})


class EqualReliability(unittest.TestCase):
    def test_window_starts_at_the_later_crossing(self):
        p = point("gust", "gust", False, np.where(T < 40, 0.01, 0.001), 59e-9)
        b = point("gust_baseline", "gust", True, np.where(T < 20, 0.01, 0.0005), 62e-9)
        m = L.equal_reliability(p, b, 0.005)
        self.assertEqual(m["from_s"], 40.0)
        self.assertAlmostEqual(m["saving"], 1 - 59 / 62)
        self.assertEqual(m["against"], "gust_baseline")

    def test_none_when_either_ends_above_in_either_order(self):
        below = point("gust", "gust", False, np.where(T < 40, 0.01, 0.001), 59e-9)
        above = point("literal_baseline", "literal", True, np.full_like(T, 0.04), 58e-9)
        self.assertIsNone(L.equal_reliability(below, above, 0.005))
        self.assertIsNone(L.equal_reliability(above, below, 0.005))
        # above once more at the end: not "staying below"
        late = point("gust", "gust", False, np.where((T < 40) | (T > 95), 0.01, 0.001), 59e-9)
        self.assertIsNone(L.equal_reliability(late, below, 0.005))


class Pairs(unittest.TestCase):
    def test_own_baseline_first_else_the_other_models(self):
        c = np.full_like(T, 0.001)
        gust = point("gust", "gust", False, c, 59e-9)
        gust_b = point("gust_baseline", "gust", True, c, 62e-9)
        coll = point("collision", "collision", False, c, 58e-9)
        lit_b = point("literal_baseline", "literal", True, c, 58e-9)
        longer = point("gust_baseline", "gust", True, c, 62e-9, horizon=200.0)
        points = [gust, gust_b, coll, lit_b, longer]
        own = [(gust, gust_b)]  # what reliability_pairs finds for configs equal but for w_e
        cross = L.cross_pairs(points, own)
        self.assertEqual([(p.variant, b.variant, b.horizon) for p, b in cross],
                         [("collision", "gust_baseline", 100.0), ("collision", "literal_baseline", 100.0)])


if __name__ == "__main__":
    unittest.main()
