"""What `make mutation` hands mutmut (tools/mutation_names.py): the mutants without a
verdict of each module, or the module's pattern before its first run, so that a second
run resumes the first instead of rerunning every mutant (mutmut reruns what it is named)."""

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("mutation_names",
                                               ROOT / "tools" / "mutation_names.py")
mutation_names = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mutation_names)


def test_a_run_resumes_at_the_mutants_without_a_verdict(tmp_path):
    meta = tmp_path / "src" / "dascs_repro" / "run" / "closed_loop.py.meta"
    meta.parent.mkdir(parents=True)
    meta.write_text(json.dumps({"exit_code_by_key": {
        "dascs_repro.run.closed_loop.x_f__mutmut_1": 1,       # killed
        "dascs_repro.run.closed_loop.x_f__mutmut_2": None,    # not run yet
        "dascs_repro.run.closed_loop.x_f__mutmut_3": 0,       # survived
        "dascs_repro.run.closed_loop.xǁLoopǁstep__mutmut_1": None}}))
    assert mutation_names.names_to_run(["run.closed_loop", "model.plant"], tmp_path) == [
        "dascs_repro.run.closed_loop.x_f__mutmut_2",
        "dascs_repro.run.closed_loop.xǁLoopǁstep__mutmut_1",
        "dascs_repro.model.plant.*"]                           # never run: its pattern
    meta.write_text(json.dumps({"exit_code_by_key": {
        "dascs_repro.run.closed_loop.x_f__mutmut_1": 1}}))
    assert mutation_names.names_to_run(["run.closed_loop"], tmp_path) == []   # all scored
