"""What `make mutation` hands mutmut (tools/mutation_names.py, tools/mutmut_state.py): the
mutants without a verdict of each module, every mutant of a function changed since its
mutants were made (by pattern), or the module's pattern before its first run, so that a
second run resumes the first instead of rerunning every mutant (mutmut reruns what it is
named)."""

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import mutation_names  # noqa: E402  (a script's module, beside it in tools/)
import mutmut_state  # noqa: E402

TODAY = '''def f(x):
    return x + 1


class Loop:
    def step(self, k):
        return k * 2
'''
#: mutmut's copy of the module as it was: f unchanged, Loop.step changed since.
COPIED = '''def x_f__mutmut_orig(x):
    return x + 1


class Loop:
    def xǁLoopǁstep__mutmut_orig(self, k):
        return k * 3
'''


def _layout(tmp_path, verdicts):
    root, mutants = tmp_path / "repo", tmp_path / "repo" / "mutants"
    for folder, text in ((root, TODAY), (mutants, COPIED)):
        path = folder / mutmut_state.module_path("run.closed_loop")
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    meta = mutants / (mutmut_state.module_path("run.closed_loop") + ".meta")
    meta.write_text(json.dumps({"exit_code_by_key": verdicts}))
    return root, mutants


def test_a_run_resumes_at_the_mutants_without_a_verdict_and_the_changed_functions(tmp_path):
    m = "dascs_repro.run.closed_loop."
    root, mutants = _layout(tmp_path, {
        m + "x_f__mutmut_1": 1,                  # killed
        m + "x_f__mutmut_2": None,               # not run yet
        m + "x_f__mutmut_3": 0,                  # survived
        m + "xǁLoopǁstep__mutmut_1": 1})         # scored, but of the old step
    assert mutmut_state.stale_functions("run.closed_loop", mutants, root) == ["xǁLoopǁstep"]
    assert mutation_names.names_to_run(["run.closed_loop", "model.plant"], mutants, root) == [
        m + "x_f__mutmut_2",
        m + "xǁLoopǁstep__mutmut_*",            # changed: all its mutants again
        "dascs_repro.model.plant.*"]             # never run: its pattern


def test_nothing_is_named_when_every_mutant_has_its_verdict(tmp_path):
    root, mutants = _layout(tmp_path, {"dascs_repro.run.closed_loop.x_f__mutmut_1": 1})
    (mutants / mutmut_state.module_path("run.closed_loop")).write_text(
        COPIED.replace("k * 3", "k * 2"))        # nothing changed since
    assert mutation_names.names_to_run(["run.closed_loop"], mutants, root) == []


def test_a_fresh_checkout_with_the_verdicts_only_resumes_at_the_unscored(tmp_path):
    """docs/mutation_progress/ holds the .meta files, not mutmut's mutated copies: without
    them nothing can be told stale, and the unscored mutants are what is left."""
    root, mutants = _layout(tmp_path, {"dascs_repro.run.closed_loop.x_f__mutmut_1": 1,
                                       "dascs_repro.run.closed_loop.xǁLoopǁstep__mutmut_1": None})
    (mutants / mutmut_state.module_path("run.closed_loop")).unlink()
    assert mutation_names.names_to_run(["run.closed_loop"], mutants, root) == [
        "dascs_repro.run.closed_loop.xǁLoopǁstep__mutmut_1"]


def test_a_mutant_names_its_function_and_class():
    assert mutmut_state.qualified("dascs_repro.run.closed_loop.x__check_state__mutmut_8") == (
        None, "_check_state")
    assert mutmut_state.qualified("xǁGainTraceǁ__init____mutmut_9") == ("GainTrace", "__init__")
