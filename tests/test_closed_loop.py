"""Closed loop on the Stewart plant: the paper scenario, shortened to 4 s (payload at 3 s)."""
import copy

import numpy as np
import pytest

from dascs_repro.simulate import TIME_SERIES_COLUMNS, run_closed_loop, run_config

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def short_paper(config):
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 4.0
    return cfg


@pytest.mark.parametrize("controller", ["SMRAC", "DASCS"])
def test_paper_scenario_closed_loop(short_paper, controller):
    rc = run_config(short_paper, "paper", controller)
    series, meta = run_closed_loop(rc)
    assert list(series.columns) == list(TIME_SERIES_COLUMNS) and len(series) == 4000
    assert np.all(np.isfinite(series.to_numpy()))
    qe = series[[f"qe{i}" for i in range(1, 7)]].to_numpy()
    # bounded: the 40 kg payload at 3 s moves the legs by well under 1 mm (paper: ~3-6 mm)
    assert 1e-5 < np.abs(qe).max() < 1e-3
    after = series["t"].to_numpy() >= 3.0
    assert np.abs(qe[after]).max() > 2 * np.abs(qe[~after][-1000:]).max()  # the payload shows
    # eps column is eq. (7) of the logged errors
    qd = series[[f"qd{i}" for i in range(1, 7)]].to_numpy()
    eps = qe / qd - np.roll(qe / qd, -1, axis=1)
    np.testing.assert_allclose(series[[f"eps{i}" for i in range(1, 7)]].to_numpy(), eps,
                               rtol=0, atol=1e-15)
    assert meta["solver_statistics"]["dof"] == 6
    again, _ = run_closed_loop(rc)
    assert again.equals(series)  # deterministic to the last bit
