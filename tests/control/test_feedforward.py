"""The model-based baseline (dascs_repro.control.feedforward, not in the paper): the PID
plus the nominal inverse dynamics along the desired motion tracks the unloaded plant far
better than the same PID alone, and it refuses to run without its plan."""
import copy

import numpy as np
import pytest

from dascs_repro.config.resolve import run_config
from dascs_repro.control.registry import make_controller
from dascs_repro.run.closed_loop import run_closed_loop


#: A soft PID (the tuning's stage 3), where what the feedforward adds shows most.
SOFT_PID = {"kp": 111330.0, "ki": 111330.0, "kd": 354.0}


def _rms_mm(config, kind: str) -> float:
    cfg = copy.deepcopy(config)
    cfg["controllers"]["Probe"] = {"type": kind, **SOFT_PID}
    cfg["scenarios"]["paper"]["duration"] = 1.0   # before the payload (3 s)
    series, _ = run_closed_loop(run_config(cfg, "paper", "Probe"))
    qe = series[[f"qe{i}" for i in range(1, 7)]].to_numpy() * 1e3
    return float(np.sqrt(np.mean(qe**2)))


@pytest.mark.exudyn
def test_the_feedforward_removes_most_of_the_pid_error_on_the_nominal_plant(config):
    # measured on 3 s: RMS q_e 0.588 mm (PID) against 0.0048 mm (PID + feedforward): what
    # is left is the start-up and the solver, the model being the plant's
    pid, with_model = _rms_mm(config, "pid"), _rms_mm(config, "pid_feedforward")
    assert with_model < 0.05 * pid, (pid, with_model)


def test_without_its_plan_it_does_not_run():
    controller = make_controller({"type": "pid_feedforward", "kp": 1.0, "ki": 0.0, "kd": 0.0},
                                 None, 1e-3)
    with pytest.raises(RuntimeError, match="before prepare"):
        controller.step(0.0, *np.zeros((5, 6)))
