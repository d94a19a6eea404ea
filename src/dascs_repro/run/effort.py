"""The control effort's high-frequency content and the adaptive gains' drift: what a
control engineer watches first when a loop slowly loses stability.

Each leg force is split by a zero-phase Butterworth high-pass filter (order
:data:`FILTER_ORDER`) at a cut-off frequency; its part above the cut-off is summarized as
an RMS per window. A loop that keeps its margins has a steady high-frequency effort; one
that is losing them shows the effort growing, at the 100-170 Hz of these loops' sampled
instability, long before the error grows (issue 23: 46 -> 79 N within 30 s, 528 N before
a divergence at 57 s, while |q_e| stayed below 0.19 mm).

Arrays have the samples on the first axis and the six legs on the last.
"""

from __future__ import annotations

import numpy as np

__all__ = ["FILTER_ORDER", "high_frequency", "windows", "window_rms", "window_means",
           "dominant_frequency"]

#: Order of the Butterworth high-pass (24 dB/octave: the 10 Hz servo band is attenuated
#: 4e-3-fold at a 40 Hz cut-off, 1e-4-fold at 50 Hz).
FILTER_ORDER = 4


def high_frequency(values: np.ndarray, sample_period: float, cutoff_hz: float) -> np.ndarray:
    """The part of ``values`` (shape (n, ...)) above ``cutoff_hz``, zero phase; zeros for a
    series too short to filter."""
    # Imported here, not at the top: scipy.signal takes 0.9 s to load, which a simulation
    # job that never filters (any run that does not fail) should not pay.
    from scipy.signal import butter, sosfiltfilt

    values = np.asarray(values, dtype=float)
    nyquist = 0.5 / sample_period
    if not 0.0 < cutoff_hz < nyquist:
        raise ValueError(f"cut-off {cutoff_hz} Hz must lie in (0, {nyquist:g}) Hz, the "
                         f"Nyquist frequency of the {sample_period:g} s sample period")
    sos = butter(FILTER_ORDER, cutoff_hz, btype="highpass", fs=1.0 / sample_period,
                 output="sos")
    if len(values) <= 3 * (2 * len(sos) + 1):  # sosfiltfilt's default padding
        return np.zeros_like(values)
    return sosfiltfilt(sos, values, axis=0)


def windows(t: np.ndarray, window: float) -> tuple[np.ndarray, int]:
    """Window number of each sample ([k w, (k+1) w) from t[0]) and the count of whole
    windows (a sample lasts t[1] - t[0])."""
    index = np.floor((t - t[0]) / window + 1e-9).astype(int)
    whole = int((t[-1] - t[0] + (t[1] - t[0])) / window + 1e-9) if len(t) > 1 else 0
    return index, whole


def window_rms(t: np.ndarray, values: np.ndarray, window: float) -> np.ndarray:
    """RMS of ``values`` over each whole window of ``window`` seconds, shape
    (n_windows, ...)."""
    index, whole = windows(np.asarray(t, dtype=float), window)
    return np.array([np.sqrt(np.mean(values[index == k] ** 2, axis=0)) for k in range(whole)])


def window_means(t: np.ndarray, values: np.ndarray, window: float) -> np.ndarray:
    """Mean of ``values`` over each whole window, shape (n_windows, ...)."""
    index, whole = windows(np.asarray(t, dtype=float), window)
    return np.array([np.mean(values[index == k], axis=0) for k in range(whole)])


def dominant_frequency(values: np.ndarray, sample_period: float) -> float:
    """The frequency (Hz) of the largest peak of the summed amplitude spectra of
    ``values`` (Hann window, mean removed), 0 Hz excluded; at least 3 samples."""
    values = np.asarray(values, dtype=float)
    if len(values) < 3:
        raise ValueError(f"a dominant frequency needs at least 3 samples, got {len(values)}")
    values = values - values.mean(axis=0)
    window = np.hanning(len(values)).reshape(-1, *([1] * (values.ndim - 1)))
    spectrum = np.abs(np.fft.rfft(values * window, axis=0))
    spectrum = spectrum.reshape(len(spectrum), -1).sum(axis=1)
    frequencies = np.fft.rfftfreq(len(values), sample_period)
    return float(frequencies[1 + int(np.argmax(spectrum[1:]))])
