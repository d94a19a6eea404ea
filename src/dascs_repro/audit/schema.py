"""JSON schemas of the paper data files under ``config/paper/`` (see its README.md).

Validated once when the paper is loaded (:func:`dascs_repro.audit.paper_data.load_paper`);
the checks then trust the data.
"""

from __future__ import annotations

__all__ = ["FILE_SCHEMAS"]

_STR = {"type": "string"}
_TEXT = {"type": "string", "minLength": 1}
_REF = {"type": "string", "pattern": r"^(table1|numbers|statements|table2):[^:]+(:[^:]+)?$",
        "description": "reference to a transcribed value, e.g. table1:base_radius"}
_DECIMAL = {"type": "string", "pattern": r"^-?[0-9]+(\.[0-9]+)?$",
            "description": "a number written as printed, e.g. '0.0860'"}
_SEVERITY = {"enum": ["minor", "major"]}
_IDS = {"type": "array", "items": _TEXT, "minItems": 1}
_EXPR_OR_MATRIX = {"oneOf": [_TEXT, {"type": "array", "minItems": 1,
                                     "items": {"type": "array", "items": _TEXT, "minItems": 1}}]}


def _obj(required: dict, optional: dict | None = None, description: str = "") -> dict:
    """Closed object schema: ``required`` and ``optional`` properties, nothing else."""
    schema = {"type": "object", "required": sorted(required),
              "properties": {**required, **(optional or {})}, "additionalProperties": False}
    if description:
        schema["description"] = description
    return schema


def _located(required: dict, optional: dict | None = None, description: str = "") -> dict:
    """Object with an ``id`` and a ``location`` in the paper."""
    return _obj({"id": _TEXT, "location": _TEXT, **required}, optional, description)


_TABLE1 = _obj({
    "caption": _TEXT, "location": _TEXT,
    "rows": {"type": "array",
             "items": _obj({"key": _TEXT, "label": _TEXT, "value": _DECIMAL, "unit": _STR})},
}, description="Table 1 of the paper, as printed")

_TEXT_FILE = _obj({}, {
    "lists": {"type": "array", "items": _located(
        {"what": _TEXT, "quantity": _TEXT, "unit": _STR,
         "values": {"type": "array", "items": _DECIMAL, "minItems": 1},
         "expected_count": {"type": "integer", "minimum": 1}, "count_basis": _TEXT,
         "quote": _TEXT},
        description="a list of numbers the text prints, one per leg")},
    "numbers": {"type": "array", "items": _located(
        {"what": _TEXT, "value": _DECIMAL, "unit": _STR, "quote": _TEXT})},
    "statements": {"type": "array", "items": _obj(
        {"id": _TEXT, "key": _TEXT, "reading": _TEXT},
        {"ref": _REF, "scale": _DECIMAL, "subtract": _REF, "value": _TEXT,
         "location": _TEXT, "quote": _TEXT, "severity": _SEVERITY, "subject": _TEXT,
         "position": _TEXT},
        description="one statement about `key`: a transcribed number (ref) or a reading (value)")},
    "restatements": {"type": "array", "items": _located(
        {"kind": {"enum": ["internal", "equation"]}, "severity": _SEVERITY, "what": _TEXT,
         "printed": _TEXT, "quote": _TEXT, "reference": _TEXT, "reference_location": _TEXT},
        {"reference_quote": _TEXT})},
    "index_ranges": {"type": "array", "items": _located(
        {"kind": {"enum": ["internal", "equation"]}, "severity": _SEVERITY, "family": _TEXT,
         "defined": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2},
         "defined_location": _TEXT,
         "mentioned": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2},
         "quote": _TEXT})},
})

_NUMERIC_CHECK = {"id": _TEXT, "severity": _SEVERITY, "location": _TEXT, "quote": _TEXT,
                  "printed": _TEXT, "expected": _TEXT}
_POSITIVE = {"type": "number", "exclusiveMinimum": 0}
_COUNT = {"type": "integer", "minimum": 1}
_CIRCLE = _obj({"radius": _REF, "height": _REF})

_EQUATIONS = _obj({}, {
    "identities": {"type": "array", "items": _located(
        {"kind": {"enum": ["internal", "equation"]}, "severity": _SEVERITY, "what": _TEXT,
         "derivation": _TEXT, "quote": _TEXT, "printed": _EXPR_OR_MATRIX,
         "reference": _EXPR_OR_MATRIX},
        {"definitions": {"type": "object", "additionalProperties": _TEXT},
         "corrected": _EXPR_OR_MATRIX})},
    "numeric_checks": _obj({}, {
        "geometry": _obj({k: _REF for k in ("base_radius", "platform_radius", "home_height",
                                            "base_offset_angle_deg",
                                            "platform_offset_angle_deg")},
                         description="Table 1's geometry, as plant.geometry keys"),
        "command_identity": _obj({**_NUMERIC_CHECK, "passed_id": _TEXT, "alpha": _POSITIVE,
                                  "beta": _POSITIVE}, {"note": _TEXT}),
        "joint_layout": _obj({"evidence_for": _TEXT, "location": _TEXT, "quote": _TEXT,
                              "max_condition_number": _POSITIVE, "circle_samples": _COUNT,
                              "circle": _CIRCLE}),
        "inverse_kinematics": _obj({**_NUMERIC_CHECK, "tolerance": _POSITIVE,
                                    "max_angle_deg": _POSITIVE, "random_poses": _COUNT}),
        "reference_model": _obj({**_NUMERIC_CHECK, "omega": _REF, "zeta": _REF,
                                 "random_Q": _COUNT}),
    }),
})

_ROWS = {"type": "array", "items": _TEXT, "minItems": 1}
_COLUMN_ROWS = _obj({"column": _TEXT, "rows": _ROWS})

_CHECKS = _obj({}, {
    "text_vs_table": {"type": "array", "items": _obj({"list": _TEXT, "column": _TEXT,
                                                       "rows": _ROWS})},
    "derived": {"type": "array", "items": _obj({
        "id": _TEXT, "list": _TEXT, "numerator": _COLUMN_ROWS, "denominator": _COLUMN_ROWS,
        "scale": _DECIMAL,
        "rounding_candidates": {"type": "array", "minItems": 1,
                                "items": {"enum": ["half_up", "half_even", "floor", "ceiling"]}},
    }, {"alternatives": _obj({"numerator": _TEXT, "denominator": _TEXT})})},
    "duplicates": _obj({"min_significant_digits": {"type": "integer", "minimum": 1},
                        "columns": _ROWS}),
    "leg_outliers": _obj({"factor": {"type": "number", "exclusiveMinimum": 1},
                          "columns": _ROWS,
                          "rows": {"type": "object", "minProperties": 1,
                                   "additionalProperties": _ROWS}}),
    "units": _obj({
        "printed": {"type": "object", "additionalProperties": _TEXT},
        "quantities": {"type": "object",
                       "additionalProperties": _obj({"dimension": _TEXT, "basis": _TEXT},
                                                     {"reading": _TEXT,
                                                      "severity": _SEVERITY})},
    }),
    "unit_readings": _obj({
        "id": _TEXT, "location": _TEXT, "rows": _ROWS, "columns": _ROWS,
        "legs": {"type": "array", "minItems": 1,
                 "items": {"type": "array", "items": _TEXT, "minItems": 2, "maxItems": 2}},
        "readings": {"type": "array", "minItems": 1,
                     "items": _obj({"name": _TEXT, "bound": _TEXT})},
        "circle": _CIRCLE,
    }, description="readings of a wrongly printed unit, each a bound from eq. (7)"),
    "physics": {"type": "array", "items": _obj({
        "id": _TEXT, "what": _TEXT, "formula": _TEXT,
        "inputs": {"type": "object", "additionalProperties": _REF}, "printed": _REF})},
    "setup": {"type": "object", "additionalProperties": _REF,
              "description": "run-config key (dotted path) -> the paper's value"},
})

_CLAIM_COMMON = {"id": _TEXT, "location": _TEXT, "statement": _TEXT, "reading": _TEXT,
                 "threshold_reason": _TEXT, "quantities": _ROWS}
_CONTROLLER_COLUMNS = {"type": "object", "additionalProperties": _TEXT}
_RMS_METRICS = {"type": "array", "minItems": 1, "items": {"type": "string", "pattern": "^rms"}}
_CLAIM = {"oneOf": [
    _obj({**_CLAIM_COMMON, "test": {"const": "compare"}, "lower": _TEXT, "higher": _TEXT,
          "metrics": _ROWS},
         {"paper_columns": {"type": "object", "additionalProperties": _CONTROLLER_COLUMNS}}),
    _obj({**_CLAIM_COMMON, "test": {"const": "compare_rss"}, "lower": _TEXT, "higher": _TEXT,
          "metrics": _RMS_METRICS}),
    _obj({**_CLAIM_COMMON, "test": {"const": "ratio"}, "numerator": _TEXT,
          "denominator": _TEXT, "metric": _TEXT, "min": _DECIMAL}, {"paper_columns": _CONTROLLER_COLUMNS}),
    _obj({**_CLAIM_COMMON, "test": {"const": "ratio"}, "numerator": _TEXT,
          "denominator": _TEXT, "metric": _TEXT, "paper_bound": {"enum": ["range", "lower"]},
          "paper_columns": _CONTROLLER_COLUMNS}),
    _obj({**_CLAIM_COMMON, "test": {"const": "settled"}, "controller": _TEXT,
          "expected": {"type": "boolean"}}),
    _obj({**_CLAIM_COMMON, "test": {"const": "settling_within"}, "controller": _TEXT,
          "bound": _REF}),
    _obj({**_CLAIM_COMMON, "test": {"const": "converges"}, "controller": _TEXT,
          "expected": {"type": "boolean"}, "criterion": {"const": "band"}}),
    _obj({**_CLAIM_COMMON, "test": {"const": "converges"}, "controller": _TEXT,
          "expected": {"type": "boolean"}, "criterion": {"enum": ["trend", "either"]},
          "max_tail_ratio": _DECIMAL}),
]}

_CLAIMS = _obj({"claims": {"type": "array", "items": _CLAIM}})

#: Evidence from the calibration record (docs/calibration_record.json) for an unstated
#: parameter: identifiability scans of named parameters, or the outcomes of one choice.
_CALIBRATION_EVIDENCE = _obj({}, {"scans": _IDS, "choice": _TEXT})
_NEEDED = _obj({"parameters": {"type": "array", "items": _located(
    {"name": _TEXT, "needed_by": _TEXT, "severity": _SEVERITY},
    {"stated_by": {"type": "array", "items": _REF, "minItems": 1},
     "absent_patterns": _IDS, "detail": _TEXT, "our_choice": _TEXT,
     "calibration": _CALIBRATION_EVIDENCE})}})

_PLACE = {"location": _TEXT, "quote": _TEXT}
_REASONING = _obj({}, {
    "reused_symbols": {"type": "array", "items": _obj(
        {"id": _TEXT, "symbol": _TEXT, "reason": _TEXT,
         "meanings": {"type": "array", "minItems": 2,
                      "items": _obj({"meaning": _TEXT, **_PLACE})}},
        {"severity": _SEVERITY}, description="a symbol and each meaning the paper gives it")},
    "citations": {"type": "array", "items": _obj(
        {"id": _TEXT, "what": _TEXT, "reason": _TEXT,
         "places": {"type": "array", "minItems": 1,
                    "items": _obj({"cited": _TEXT, "meant": _TEXT, "uses": _TEXT, **_PLACE})}},
        {"severity": _SEVERITY}, description="equation numbers an argument cites")},
    "undefined_symbols": {"type": "array", "items": _located(
        {"symbol": _TEXT, "quote": _TEXT, "meant": _TEXT, "reason": _TEXT,
         "defined": _IDS, "defined_location": _TEXT}, {"severity": _SEVERITY})},
    "gaps": {"type": "array", "items": _located(
        {"kind": {"enum": ["internal", "equation"]}, "severity": _SEVERITY, "quote": _TEXT,
         "step": _TEXT, "needs": _TEXT, "reason": _TEXT},
        description="a step whose support the paper does not give")},
    "unsupported_claims": {"type": "array", "items": _obj(
        {"id": _TEXT, "kind": {"enum": ["internal", "equation"]}, "severity": _SEVERITY,
         "claim": _TEXT, "support": _TEXT, "needs": _TEXT, "reason": _TEXT,
         "places": {"type": "array", "minItems": 1, "items": _obj(_PLACE)}},
        {"keyword": _TEXT},
        description="a claim of the paper and every place it is made, with what supports it")},
})

_FIGURE_NUMBERS = {"type": "array", "minItems": 1, "items": {"type": "integer", "minimum": 1}}
_FIGURES = _obj({"figures": {"type": "array", "items": _obj(
    {"number": {"type": "integer", "minimum": 1}, "caption": _TEXT,
     "caption_location": _TEXT, "shows": _TEXT,
     "descriptions": {"type": "array", "items": _obj({**_PLACE, "shows": _TEXT})}},
    {"severity": _SEVERITY, "reason": _TEXT},
    description="a figure: its caption, our reading of what the caption says it shows, "
                "and every sentence of the text that says what it shows")}}, {
    "transcription": _TEXT,
    "table2_statements": {"type": "array", "items": _located(
        {"figures": _FIGURE_NUMBERS, "quote": _TEXT, "statement": _TEXT, "rows": _ROWS,
         "statistics": {"type": "array", "minItems": 1, "items": {"enum": ["max", "mean"]}},
         "lower": _TEXT, "higher": _TEXT, "basis": _TEXT},
        {"much": _obj({"rows": _ROWS, "statistic": {"enum": ["max", "mean"]}, **_PLACE}),
         "severity": _SEVERITY, "reason": _TEXT},
        description="a statement about figures that Table 2's numbers can test")},
    "unchecked": {"type": "array", "items": _obj(
        {"figures": _FIGURE_NUMBERS, **_PLACE, "what": _TEXT, "why": _TEXT},
        {"claims": _IDS},
        description="a statement about an image that the transcription cannot check; "
                    "`claims`: the claims of claims.yaml that test it on our runs")},
    "quantities": {"type": "array", "items": _obj(
        {"name": _TEXT, "symbols": _IDS, "ours": _TEXT, **_PLACE},
        description="a quantity a figure plots: its name, its symbols as the "
                    "transcription writes them, our series' column prefix and the "
                    "sentence that defines it")},
})

#: Schema of each YAML file of the paper data, by file name.
FILE_SCHEMAS = {
    "table1.yaml": _TABLE1,
    "text_claims.yaml": _TEXT_FILE,
    "equations.yaml": _EQUATIONS,
    "checks.yaml": _CHECKS,
    "claims.yaml": _CLAIMS,
    "needed_parameters.yaml": _NEEDED,
    "reasoning.yaml": _REASONING,
    "figures.yaml": _FIGURES,
}
