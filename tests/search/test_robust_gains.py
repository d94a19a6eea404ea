"""The config's gains survive what a real servo loop meets (issue "Gains that survive").

Every controller of the paper scenario, with the gains of config/config.yaml, on every
member of the tuning's robustness set (the paper scenario; a start at rest; at rest with
twice the sample period; 90 s of 3 um / 3 mm/s sensor noise at twice the sample period;
60 s of a 1.5 ms actuator lag) and two more runs: the README's worked example (no
payload, a start at rest) and 60 s at the nominal sample period. Each run must finish
and must not grow (config tuning.growth_check: max |q_e|, the forces above
metrics.effort_cutoff_hz and the drift of k0, k1 over its last two 5 s windows).
"""
from concurrent.futures import ProcessPoolExecutor

import pytest

from dascs_repro.search.objective import member_scenarios, run_member

pytestmark = [pytest.mark.exudyn, pytest.mark.slow, pytest.mark.acceptance]

#: Acceptance runs beyond the robustness set, as overrides of the tuning scenario.
EXTRA = {
    "worked_example": {"payload": None, "initial_condition": "rest"},
    "sixty_seconds": {"duration": 60.0},
}


def _run(args):
    return run_member(*args)


def test_config_gains_survive_the_robustness_set_and_long_runs(config):
    base = config["scenarios"][config["tuning"]["scenario"]]
    scenarios = member_scenarios(config) | {name: {**base, **overrides}
                                            for name, overrides in EXTRA.items()}
    controllers = base["controllers"]
    # The longest runs first, so that neither worker is left with a long one at the end.
    jobs = sorted(((config, name, scenario, c) for c in controllers
                   for name, scenario in scenarios.items()),
                  key=lambda job: -job[2]["duration"])
    with ProcessPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(_run, jobs))
    failed = [f"{c} {r.name}: {r.failure}" for (_, _, _, c), r in zip(jobs, results) if not r.ok]
    assert not failed, "\n".join(failed)
    for (_, name, scenario, _), result in zip(jobs, results):
        assert len(result.window_max_mm) == int(scenario["duration"] // 5)
