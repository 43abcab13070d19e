"""Numerically safe kernels shared by the closed forms.

Every TR-10 closed form can be written as its drag-free value times a factor
that tends to 1 as drag vanishes.  Writing them that way keeps them exact at
β = ∞ (C_D = 0), accurate at β = 1e9 where the textbook form cancels
catastrophically, and finite for large arguments where cosh overflows.

With z = x² (signed: z < 0 stands for x = i·y),

* ``psi(z)``  = tanh(x)/x      (tan(y)/y for z < 0),  → 1 as z → 0
* ``phi(z)``  = 2·ln cosh(x)/x² (−2·ln cos(y)/y² for z < 0), → 1 as z → 0
* ``log1p_ratio(u)`` = ln(1+u)/u,  → 1 as u → 0
* ``atan_ratio(w)``  = atan(w)/w,  → 1 as w → 0

None of them emits a numpy warning for inputs in their domain.
"""

import numpy as np

_LN2 = float(np.log(2.0))
# Below these |z| (resp. u, w) the Taylor series is used: its truncation error
# there is < 1e-18 while the direct form would lose digits to cancellation.
_Z_SERIES = 1e-6
_U_SERIES = 1e-8
_W_SERIES = 1e-5


def _psi_phi_nonneg(z):
    """psi and phi for z >= 0 without fancy indexing (the hot path)."""
    small = z < _Z_SERIES
    x = np.sqrt(np.where(small, 1.0, z))
    e = np.exp(-2.0 * x)  # in (0, 1): never overflows
    tanh_x = (1.0 - e) / (1.0 + e)
    lncosh = x - _LN2 + np.log1p(e)  # ln cosh x, exact for large x
    psi = np.where(small, 1.0 - z / 3.0 + (2.0 / 15.0) * z * z, tanh_x / x)
    phi = np.where(small, 1.0 - z / 6.0 + z * z / 45.0, 2.0 * lncosh / (x * x))
    return psi, phi


def _psi_phi_neg(z):
    """psi and phi for z < 0 (y = √−z must stay below π/2)."""
    y2 = -z
    small = y2 < _Z_SERIES
    y = np.sqrt(np.where(small, 1.0, y2))
    sin_half = np.sin(0.5 * y)
    ln_cos = np.log1p(-2.0 * sin_half * sin_half)  # ln cos y without cancellation
    psi = np.where(small, 1.0 - z / 3.0 + (2.0 / 15.0) * z * z, np.tan(y) / y)
    phi = np.where(small, 1.0 - z / 6.0 + z * z / 45.0, -2.0 * ln_cos / (y * y))
    return psi, phi


def psi_phi(z):
    """Return (psi(z), phi(z)) for a float or array z; see the module docstring."""
    z = np.asarray(z, dtype=float)
    if z.ndim == 0:
        psi, phi = (_psi_phi_nonneg if z >= 0 else _psi_phi_neg)(z)
        return psi[()], phi[()]
    neg = z < 0
    if not neg.any():
        return _psi_phi_nonneg(z)
    psi = np.empty_like(z)
    phi = np.empty_like(z)
    pos = ~neg
    psi[pos], phi[pos] = _psi_phi_nonneg(z[pos])
    psi[neg], phi[neg] = _psi_phi_neg(z[neg])
    return psi, phi


def log1p_ratio(u):
    """ln(1+u)/u for u >= 0, equal to 1 at u = 0."""
    u = np.asarray(u, dtype=float)
    small = u < _U_SERIES
    safe = np.where(small, 1.0, u)
    return np.where(small, 1.0 - 0.5 * u, np.log1p(safe) / safe)


def atan_ratio(w):
    """atan(w)/w for w >= 0, equal to 1 at w = 0."""
    w = np.asarray(w, dtype=float)
    small = w < _W_SERIES
    safe = np.where(small, 1.0, w)
    return np.where(small, 1.0 - w * w / 3.0, np.arctan(safe) / safe)
