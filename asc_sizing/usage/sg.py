"""Savitzky-Golay derivative of a uniformly sampled signal (steering rate, lateral jerk).

A least-squares polynomial of degree ``order`` is fitted to the ``2h + 1`` samples centred on
each sample; its slope at the centre is the derivative. For a centred window the slope is one
fixed linear combination of the samples, so the whole derivative is a single correlation.

The window is a trade between bias and noise: :func:`gain` is the amplitude ratio of the
estimated to the true derivative of a sine, :func:`noise_gain` the factor from white angle noise
to derivative noise, and :func:`window_for_bandwidth` the widest window whose bias at a given
frequency stays within a bound (A. Savitzky, M. J. E. Golay, *Analytical Chemistry* 36 (1964)
1627-1639, for the filter itself).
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


def gain(n: int, order: int, f, dt: float):
    """Amplitude ratio of the Savitzky-Golay derivative to the true derivative of a sine.

    For ``x = sin(2 pi f t)`` the centred estimate at a sample is
    ``D = (2/dt) sum_{k=1..h} c_k sin(2 pi f k dt)`` (the weights are odd, ``c_{-k} = -c_k``),
    against the true amplitude ``2 pi f``; so ``R(f) = D/(2 pi f)`` [-], 1 at low frequency. For
    a cubic fit ``1 - R`` grows as ``(2 pi f h dt)^4/504`` in the continuous limit (about 1/390 for
    the short discrete windows), for a quintic as the sixth power.

    Parameters
    ----------
    n : int
        Odd window length [samples]
    order : int
        Degree of the fitted polynomial [-]
    f : float or ndarray
        Frequency of the sine [Hz], > 0
    dt : float
        Sample interval [s]

    Returns
    -------
    float or ndarray
        R(f) [-], the shape of ``f``
    """
    c = derivative_coefficients(n, order)
    h = n // 2
    w = 2.0 * np.pi * np.asarray(f, dtype=float)
    k = np.arange(1, h + 1) * dt
    D = (2.0 / dt) * np.sin(np.multiply.outer(w, k)) @ c[h + 1 :]
    return D / w


def noise_gain(n: int, order: int, dt: float) -> float:
    """Standard deviation of the derivative per unit standard deviation of white sample noise:
    ``G = sqrt(sum_k c_k^2)/dt`` [1/s] (``sigma_omega = G sigma_delta``).

    Parameters
    ----------
    n : int
        Odd window length [samples]
    order : int
        Degree of the fitted polynomial [-]
    dt : float
        Sample interval [s]

    Returns
    -------
    float
        Noise gain G [1/s]
    """
    c = derivative_coefficients(n, order)
    return float(np.sqrt(np.sum(c * c))) / dt


def window_for_bandwidth(dt: float, f_max: float, max_bias: float, order: int) -> tuple[int, bool]:
    """The widest window whose derivative bias at ``f_max`` is at most ``max_bias``.

    Windows of ``order + 2``, ``order + 4``, ... samples are tried in turn (the bias grows with
    the window) while ``|1 - R(f_max)| <= max_bias`` (:func:`gain`); the widest that meets it is
    returned. The widest window has the least noise (:func:`noise_gain`) for the bias allowed.

    Parameters
    ----------
    dt : float
        Sample interval [s]
    f_max : float
        Highest frequency of the signal content to be read without bias [Hz]
    max_bias : float
        Largest allowed ``|1 - R(f_max)|`` [-]
    order : int
        Degree of the fitted polynomial [-]

    Returns
    -------
    n : int
        Window length [samples], odd; the shortest window when none meets the bound
    met : bool
        Whether the bound is met (False: the sample rate is too low for ``f_max``)
    """
    first = order + 2 if order % 2 == 1 else order + 1
    n, met = first, False
    while n <= 4001:
        if abs(1.0 - float(gain(n, order, f_max, dt))) > max_bias:
            break
        met = True
        n += 2
    return (n - 2 if met else first), met
