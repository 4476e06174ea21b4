"""Savitzky-Golay derivative of a uniformly sampled signal (steering rate, lateral jerk).

A least-squares polynomial of degree ``order`` is fitted to the ``2h + 1`` samples centred on
each sample; its slope at the centre is the derivative. For a centred window the slope is one
fixed linear combination of the samples, so the whole derivative is a single correlation.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np


def window_samples(window: float, dt: float) -> int:
    """Odd number of samples ``2h + 1`` closest to a window of ``window`` seconds at step ``dt``.

    Parameters
    ----------
    window : window length [s]
    dt : sample interval [s]

    Returns
    -------
    number of samples in the window (odd, at least 5) [-]
    """
    h = max(2, int(round(window / dt / 2.0)))
    return 2 * h + 1


@lru_cache(maxsize=16)
def _coefficients(n: int, order: int) -> tuple[float, ...]:
    h = n // 2
    k = np.arange(-h, h + 1, dtype=float)
    V = np.vander(k, order + 1, increasing=True)  # columns 1, k, k^2, ...
    # least squares: p = pinv(V) @ x ; the slope at k = 0 is p[1]
    return tuple(np.linalg.pinv(V)[1])


def derivative_coefficients(n: int, order: int) -> np.ndarray:
    """Weights ``c`` with ``x'(t_i) * dt = sum_k c[k] * x[i - h + k]`` for a window of ``n`` samples.

    Parameters
    ----------
    n : odd window length [samples], ``n > order``
    order : degree of the fitted polynomial [-] (1 or more)

    Returns
    -------
    coefficient array of length ``n`` [1/sample]
    """
    if n % 2 != 1 or n <= order or order < 1:
        raise ValueError(f"need an odd window longer than the polynomial order, got n={n}, order={order}")
    return np.array(_coefficients(n, order))


def savgol_derivative(x: np.ndarray, dt: float, coefficients: np.ndarray) -> np.ndarray:
    """Derivative of ``x`` at the samples whose whole window lies inside ``x``.

    The centred derivative weights are odd (``c[h + k] = -c[h - k]``), so the sum is taken over
    differences of mirrored samples: ``h`` multiply-adds per sample.

    Parameters
    ----------
    x : samples, uniformly spaced [any unit]
    dt : sample interval [s]
    coefficients : from :func:`derivative_coefficients`, length ``2h + 1``

    Returns
    -------
    derivative at samples ``h .. len(x) - h - 1`` (``len(x) - 2h`` values) [unit of x per s]
    """
    h = coefficients.size // 2
    n = x.size - 2 * h
    out = np.zeros(max(n, 0))
    if n <= 0:
        return out
    for k in range(1, h + 1):
        out += coefficients[h + k] * (x[h + k : h + k + n] - x[h - k : h - k + n])
    out *= 1.0 / dt
    return out


def savgol_at(x: np.ndarray, dt: float, coefficients: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """:func:`savgol_derivative` at the output positions ``idx`` only (sample ``idx + h`` of ``x``).

    Returns
    -------
    derivative at those samples [unit of x per s]
    """
    h = coefficients.size // 2
    centre = idx + h
    out = np.zeros(idx.size)
    for k in range(1, h + 1):
        out += coefficients[h + k] * (x[centre + k] - x[centre - k])
    out *= 1.0 / dt
    return out
