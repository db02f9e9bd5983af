"""The one-sided amplitude spectrum of a sampled record, defined as trainbridge's
calcAmplitudeSpectrum (src/signal/spectrum.cpp) and its spectrum_POINT.csv:
DFT of the whole record (no window, no padding), |X_k| / N, doubled except at
0 Hz and Nyquist, so a sine of amplitude A at a bin frequency shows as A.
The one place the plotting tools compute a spectrum; use trainbridge's file
where it wrote one."""
import numpy as np


def amplitude(record, rate_hz):
    """Frequencies 0, rate/N, ... up to Nyquist (Hz) and the amplitudes (record's unit)."""
    x = np.asarray(record, dtype=float)
    n = len(x)
    if n == 0:
        raise ValueError("amplitude spectrum of an empty record")
    a = np.abs(np.fft.rfft(x)) / n
    single = np.zeros(len(a), bool)
    single[0] = True
    if n % 2 == 0:
        single[-1] = True
    a[~single] *= 2
    return np.fft.rfftfreq(n, 1 / rate_hz), a


def rate(time_s):
    """The sample rate of an evenly sampled time column, Hz (ValueError if uneven)."""
    dt = np.diff(time_s)
    if len(dt) == 0 or dt.max() > 1.001 * dt.min():
        raise ValueError("the time column is not evenly sampled")
    return 1 / dt.mean()
