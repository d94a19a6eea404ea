"""The gain-selection procedure (dascs_repro.tuning) on functions with known minima."""
import numpy as np

from dascs_repro.tuning import coordinate_search, objective


def test_coordinate_search_finds_the_grid_minimum_of_a_separable_bowl():
    # J = sum (log10 x - log10 x*)^2 with x* on the multiplier grid around the start.
    target = {"a": 30.0, "b": 0.01, "c": 1.0}
    calls = []

    def evaluate_many(points):
        calls.append(len(points))
        return [sum((np.log10(p[k]) - np.log10(target[k])) ** 2 for k in target) for p in points]

    best, best_j, history = coordinate_search(evaluate_many, {"a": 1.0, "b": 1.0, "c": 1.0},
                                              ("a", "b", "c"), (0.1, 0.3, 3.0, 10.0), passes=6)
    assert best["c"] == 1.0 and np.isclose(best["a"], 30.0) and np.isclose(best["b"], 0.01)
    assert best_j < 1e-20
    # pass 1 reaches a = 10, b = 0.1; pass 2 the minimum; pass 3 improves nothing and ends
    # it; the incumbent (factor 1) is never simulated again
    assert sum(calls) == len(history) == 1 + 3 * 3 * 4


def test_coordinate_search_keeps_the_start_when_nothing_is_better():
    best, best_j, _ = coordinate_search(lambda pts: [0.0 if p["x"] == 2.0 else 1.0 for p in pts],
                                        {"x": 2.0}, ("x",), (0.5, 1.0, 2.0), passes=2)
    assert best == {"x": 2.0} and best_j == 0.0


def test_objective_is_mean_leg_rms_in_mm():
    import pandas as pd

    t = np.linspace(0, 1, 1001)
    frame = pd.DataFrame({f"qe{i}": np.full_like(t, i * 1e-3) for i in range(1, 7)})
    assert np.isclose(objective(frame), np.mean(np.arange(1, 7)))
