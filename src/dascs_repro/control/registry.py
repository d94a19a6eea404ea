"""The built-in controller types and the factory that builds a controller from its config
entry (:mod:`dascs_repro.control.contract`: every controller is built as
``build(params, sample_period)``).

The class of a controller of one's own (``type: python:<module>:<Class>``) is found by the
config layer (:func:`dascs_repro.config.plugins.load_class`), which the caller passes as
``load``: control loads no files.
"""

from __future__ import annotations

from collections.abc import Callable

from dascs_repro.control.adaptive_law import AdaptiveLaw
from dascs_repro.control.contract import is_external
from dascs_repro.control.controllers import DASCS, PID, SMRAC
from dascs_repro.control.feedforward import PIDFeedforward
from dascs_repro.control.reference_model import omega_weights

__all__ = ["BUILT_IN", "CONTROLLER_TYPES", "adaptive_law", "controller_params",
           "make_controller"]


def adaptive_law(common: dict, sample_period: float) -> AdaptiveLaw:
    """The law of eqs. (15)/(25) from the gains common to the adaptive controllers: their
    rates times ``adaptation_rate_scale`` (1 when absent)."""
    scale = float(common.get("adaptation_rate_scale", 1.0))
    rates = {key: {g: scale * float(v) for g, v in common[key].items()}
             for key in ("integral_rates", "proportional_rates")}
    rm = common["reference_model"]
    P2, P3 = omega_weights(rm["omega"], rm["zeta"], common["lyapunov_Q"])
    return AdaptiveLaw(P2, P3, common["initial_gains"], rates["integral_rates"],
                       rates["proportional_rates"], sample_period, common.get("leakage"))


def _dascs(params: dict, sample_period: float) -> DASCS:
    return DASCS(adaptive_law(params["common"], sample_period), params["alpha"],
                 params["beta"], params.get("coupling_reading", "consistent"))


#: The built-in controller types, each built as ``build(params, sample_period)`` as the
#: contract builds a class of one's own: the paper's two schemes, DASCS's ablation, which
#: admits alpha = 0 or beta = 0 (outside the paper's "positive" constants), a fixed-gain
#: PID (not in the paper: the baseline that shows what adaptation adds), and the PID plus
#: the nominal inverse dynamics fed forward (not in the paper: the model-based baseline,
#: :mod:`dascs_repro.control.feedforward`). The adaptive ones read the common gains from
#: ``params["common"]``.
BUILT_IN = {
    "smrac": lambda params, ts: SMRAC(adaptive_law(params["common"], ts)),
    "dascs": _dascs,
    "dascs_ablation": _dascs,
    "pid": lambda params, ts: PID(params["kp"], params["ki"], params["kd"], ts),
    "pid_feedforward": lambda params, ts: PIDFeedforward(params["kp"], params["ki"],
                                                         params["kd"], ts),
}


#: Controller types of the config besides ``python:<module>:<Class>``.
CONTROLLER_TYPES = tuple(BUILT_IN)


def controller_params(controller_cfg: dict, common_cfg: dict | None) -> dict:
    """The ``params`` a controller is built with: its entry's keys but ``type``, and the
    common gains as ``common`` when it uses them."""
    params = {k: v for k, v in controller_cfg.items() if k != "type"}
    return params if common_cfg is None else {**params, "common": common_cfg}


def make_controller(controller_cfg: dict, common_cfg: dict | None, sample_period: float,
                    load: Callable[[str], type] | None = None):
    """Build a controller from its config entry and, for the adaptive ones, the gains
    common to them (``controllers.common``): ``BUILT_IN[type]``, or for a ``python:``
    type the class ``load(type)`` gives (the run passes
    :func:`dascs_repro.config.plugins.load_class`), called as ``(params, sample_period)``
    (:func:`controller_params`)."""
    kind = controller_cfg["type"]
    if is_external(kind):
        if load is None:
            raise ValueError(f"controller type {kind!r} is a class of one's own: building it "
                             "needs load (dascs_repro.config.plugins.load_class)")
        build = load(kind)
    elif kind in BUILT_IN:
        build = BUILT_IN[kind]
    else:
        raise ValueError(f"controller type {kind!r} is not one of {CONTROLLER_TYPES} or "
                         "python:<module>:<Class>")
    return build(controller_params(controller_cfg, common_cfg), sample_period)
