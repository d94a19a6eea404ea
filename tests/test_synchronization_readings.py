"""The coupling readings of eq. (13) at the synchronization module's own boundary."""
import numpy as np
import pytest

from dascs_repro.synchronization import COUPLING_READINGS, coupling_difference


def test_unknown_reading_is_named_with_the_allowed_ones():
    with pytest.raises(ValueError, match=r"coupling reading 'printed' is not one of "
                                         r"\('consistent', 'literal'\)"):
        coupling_difference(np.zeros(6), "printed")
    assert COUPLING_READINGS == ("consistent", "literal")
