"""Non-dominated designs."""

from __future__ import annotations

import numpy as np

from service.studies.pareto import nondominated


def test_nondominated_keeps_the_front_and_one_of_equal_rows():
    g = np.array([[1.0, 5.0], [2.0, 3.0], [2.0, 4.0], [3.0, 1.0], [1.0, 5.0 + 1e-14],
                  [4.0, 4.0]])
    assert nondominated(g).tolist() == [True, True, False, True, False, False]
