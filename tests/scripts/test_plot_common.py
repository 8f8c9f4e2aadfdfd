"""scripts/plot_common.py: how an adaptive diagram's points not run are filled."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from plot_common import adaptive_cells, cell_fill, nearest_fill  # noqa: E402

NAN = np.nan


class CellFill(unittest.TestCase):
    def test_a_point_takes_its_cells_corners_not_a_nearer_run_across_a_boundary(self):
        # rows 0-2 x columns 0-4; the left cell [0, 2] x [0, 2] kept (its corners 0), the
        # right one split into cells one step wide: its run (1, 2), on the shared edge, is 1
        g = np.array([[0, NAN, 0, 1, 1],
                      [NAN, NAN, 1, 1, 1],
                      [0, NAN, 0, 1, 1]], dtype=float)
        missing = ~np.isfinite(g)
        cells = [(0, 2, 0, 2), (0, 1, 2, 3), (1, 2, 2, 3), (0, 1, 3, 4), (1, 2, 3, 4)]
        filled = cell_fill(g, missing, cells, True)
        # every point not run in the kept cell takes its corners' label, 0
        self.assertEqual([filled[r, c] for r, c in np.argwhere(missing)], [0, 0, 0, 0])
        # the nearest run gives (1, 1) the edge run's 1 (one cell away; the corners are two)
        self.assertEqual(nearest_fill(g, missing)[1, 1], 1)

    def test_corners_that_no_longer_agree_leave_the_point_undetermined(self):
        g = np.array([[0, NAN, 1]], dtype=float)
        filled = cell_fill(g, ~np.isfinite(g), [(0, 0, 0, 2)], True)
        self.assertTrue(np.isnan(filled[0, 1]))
        # a number takes its nearest corner's value
        v = np.array([[2.0, NAN, NAN, 5.0]])
        self.assertEqual(list(cell_fill(v, ~np.isfinite(v), [(0, 0, 0, 3)], False)[0]), [2.0, 2.0, 5.0, 5.0])

    def test_the_cells_are_read_in_the_diagrams_orientation(self):
        class Sweep:  # what snakesweep.open gives: the cells as an array over the grids of cell_axes
            adaptive_cells = np.array([[0, 2, 0, 4], [2, 4, 0, 4]])
            cell_axes = ["a", "k"]

        class Plain:
            adaptive_cells = None
            cell_axes = []

        self.assertEqual(adaptive_cells(Sweep, "k", "a"), [(0, 2, 0, 4), (2, 4, 0, 4)])  # rows a, columns k
        self.assertEqual(adaptive_cells(Sweep, "a", "k"), [(0, 4, 0, 2), (0, 4, 2, 4)])  # rows k
        self.assertIsNone(adaptive_cells(Sweep, "k", "slope"))
        self.assertIsNone(adaptive_cells(Plain, "k", "a"))


if __name__ == "__main__":
    unittest.main()
