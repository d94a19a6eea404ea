"""The coupling readings of eq. (13) at the synchronization module's own boundary."""
import numpy as np
import pytest

from dascs_repro.synchronization import COUPLING_READINGS, coupling_difference


def test_unknown_reading_is_named_with_the_allowed_ones():
    with pytest.raises(ValueError, match=r"coupling reading 'printed' is not one of "
                                         r"\('consistent', 'literal'\)"):
        coupling_difference(np.zeros(6), "printed")
    assert COUPLING_READINGS == ("consistent", "literal")


def test_differences_run_along_the_legs_of_every_sample():
    """(n, 6) arrays: eps_i - eps_(i-1) within each row (legs on the last axis)."""
    eps = np.arange(12.0).reshape(2, 6) ** 2
    expected = eps - eps[:, [5, 0, 1, 2, 3, 4]]
    np.testing.assert_array_equal(coupling_difference(eps), expected)
    np.testing.assert_array_equal(coupling_difference(eps, "literal"),
                                  np.repeat(expected[:, 5:], 6, axis=1))
