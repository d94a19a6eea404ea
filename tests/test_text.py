"""Text output (dascs_repro.text): the numbers of every generated page in their three
styles, Markdown tables and sha256 tags, each pinned to the form the records hold."""

from __future__ import annotations

import hashlib
import json
import math

import pytest

from dascs_repro.text import PLAIN, markdown_table, sha256_digest, significant, value_range


@pytest.mark.parametrize("value, shown", [
    (0.08257, "0.0826"), (0.09, "0.0900"), (111.4, "111"), (1234.0, "1230"), (9.996, "10.0"),
    (-0.5, "-0.500"), (0.0, "0"), (2.5e-5, "2.50e-05"), (6.068, "6.07"), (1.5e6, "1.50e+06")])
def test_table2_style_keeps_trailing_zeros_and_goes_scientific_outside_1e_4_to_1e6(value, shown):
    assert significant(value) == shown


@pytest.mark.parametrize("value, shown", [
    (0.0560, "0.0560"), (1.351, "1.35"), (243.3, "243"), (4.8, "4.80"), (0.09996, "0.100"),
    (1234.0, "1234"), (0.0, "0"), (2.5e-5, "0.0000250"), (1.5e6, "1500000"),
    (math.nan, "–"), (math.inf, "–"), (None, "–")])
def test_the_summaries_style_is_never_scientific_and_keeps_integer_digits(value, shown):
    assert significant(value, 3, **PLAIN) == shown


@pytest.mark.parametrize("value", [0.0, -0.0, 0.08257, 0.09, 111.4, 1234.0, 12345.6, 9.99996,
                                   -0.5, 2.5e-5, 1e-5, 6.068, 1.5e6, 123456789.0, math.nan,
                                   math.inf, -math.inf])
@pytest.mark.parametrize("digits", [3, 4])
def test_the_general_style_is_python_s_g(value, digits):
    assert significant(value, digits, scientific=(-4, digits), trailing_zeros=False) == \
        f"{value:.{digits}g}"


def test_value_range():
    assert value_range([0.2, 0.1, math.nan]) == "0.100–0.200"
    assert value_range([1.0001, 1.0002]) == "1.00"
    assert value_range([2.0, 3.0], unit=" s") == "2.00–3.00 s"
    assert value_range([]) == "–"
    assert value_range([1234.0, 2e-5], style={}) == "2.00e-05–1230"


def test_markdown_table():
    assert markdown_table(["a", "b"], [["1", "2"], ["3", "4"]]) == \
        ["| a | b |", "|---|---|", "| 1 | 2 |", "| 3 | 4 |"]
    assert markdown_table(["a", "b", "c"], [], ["left", None, "right"]) == \
        ["| a | b | c |", "|:---|---|---:|"]


def test_sha256_digest_in_the_forms_the_records_hold():
    value = {"b": [1, 2.5], "a": "x"}
    canonical = json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)
    assert sha256_digest(value, json_options={"sort_keys": True, "separators": (",", ":"),
                                              "allow_nan": False}) == \
        "sha256:" + hashlib.sha256(canonical.encode()).hexdigest()
    assert sha256_digest("quoted\n", digits=12) == \
        "sha256:" + hashlib.sha256(b"quoted\n").hexdigest()[:12]
    assert sha256_digest(value, prefix="", json_options={"sort_keys": True}) == \
        hashlib.sha256(json.dumps(value, sort_keys=True).encode()).hexdigest()
