"""The configured Newton settings do not set the numbers.

The paper scenario, both controllers, 10 s: the metrics of the configured solve against
those of a converged one (Newton tolerances 1e-11 relative, 1e-13 absolute). Their gap is
the Newton-termination error of the configured settings; it must use at most a quarter
of every baseline tolerance (tests/baselines/tolerances.yaml), so that the rest of the
budget is left for machine-to-machine rounding. Measured with the default config:
0.06 of a tolerance at most; ``newton_relative_tolerance`` 1e-6 would use 0.23-0.28 and
fail.
"""
import copy

import pytest

from dascs_repro.pipeline.baselines import OK, compare_tables, read_tolerances
from dascs_repro.analysis.metrics import compute_metrics
from dascs_repro.config.resolve import run_config
from dascs_repro.run.closed_loop import run_closed_loop

from conftest import ROOT

pytestmark = [pytest.mark.exudyn, pytest.mark.slow, pytest.mark.acceptance]

CONVERGED = {"newton_relative_tolerance": 1e-11, "newton_absolute_tolerance": 1e-13}
#: Share of a baseline tolerance the Newton-termination error may use.
BUDGET = 0.25


def _metrics(config, controller):
    rc = run_config(config, "paper", controller)
    series, _ = run_closed_loop(rc)
    return compute_metrics(series, rc["payload"]["time"], **config["metrics"])


@pytest.mark.parametrize("controller", ["SMRAC", "DASCS"])
def test_configured_newton_settings_stay_within_a_quarter_of_the_baseline_tolerances(
        config, controller):
    converged = copy.deepcopy(config)
    converged["solver"] |= CONVERGED
    key = f"paper/{controller}"
    cells = compare_tables({key: _metrics(converged, controller)},
                           {key: _metrics(config, controller)},
                           read_tolerances(ROOT / "tests" / "baselines" / "tolerances.yaml"))
    assert (cells["status"] == OK).all(), cells[cells["status"] != OK].to_string()
    numeric = cells["difference"].notna()  # NaN on both sides (no settling) is equal
    used = (cells.loc[numeric, "difference"].abs() / cells.loc[numeric, "tolerance"]).to_numpy()
    assert len(used) >= 15 * 9 and used.max() <= BUDGET, (  # 15 rows x 9 peak/average stats
        f"the configured Newton settings move a metric by {used.max():.2f} of its tolerance")
