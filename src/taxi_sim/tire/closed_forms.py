"""The paper's section integrals in their expanded closed forms.

Wheel coordinates: u forward, v up, origin at the axle; one surface element
is the line v = m u + b (Eqs. 4, 8, 9), integrated from u1 to u2.  These are
the printed formulas, corrected where the print is wrong, and serve as the
reference the fast kernel in :mod:`taxi_sim.tire.pneumatic` is tested against
(both are tested against quadrature of the integrands).

Misprints corrected
-------------------
* Eq. 14 lacks the minus sign that Eq. 17 carries (dphi = -(v/R^2) du makes
  dV' = -(A_s0/R0) v Omega du); Eq. 17 is right as printed.
* Eq. 28 prints ``2b(u2 + u1)``; the integral of b is ``b(u2 - u1)``, so the
  bracket holds ``2b(u2 - u1)``.
* Eq. 21's constant 1.1045 is 45 pi / 128 = 1.104466... rounded.
"""

from __future__ import annotations

import numpy as np

#: Eq. 21's constant, exactly (the print rounds it to 1.1045).
CV_CONSTANT = 45.0 * np.pi / 128.0


def footprint_width_integral(m, b, u1, u2, R0):
    """Integral of W/W_t = 1 - (R/R0)^4 over u (Eqs. 5, 10, 11), so A_v = W_t x this [m]."""
    m2 = 1.0 + m * m
    return (u2 - u1) - (
        0.2 * m2 ** 2 * (u2 ** 5 - u1 ** 5)
        + m2 * m * b * (u2 ** 4 - u1 ** 4)
        + (2.0 / 3.0) * (1.0 + 3.0 * m * m) * b ** 2 * (u2 ** 3 - u1 ** 3)
        + 2.0 * m * b ** 3 * (u2 ** 2 - u1 ** 2)
        + b ** 4 * (u2 - u1)
    ) / R0 ** 4


def lost_volume_fraction(m, b, u1, u2, R0, Bt, CV):
    """V'_k / V_t of one section (Eq. 17)."""
    m2 = 1.0 + m * m
    a = R0 ** 2 - b ** 2
    poly = (
        (1.0 / 6.0) * m * m2 ** 2 * (u2 ** 6 - u1 ** 6)
        + 0.2 * b * m2 * (1.0 + 5.0 * m * m) * (u2 ** 5 - u1 ** 5)
        + 0.5 * m * (2.0 * m * m * b * b - m2 * (R0 ** 2 - 3.0 * b * b)) * (u2 ** 4 - u1 ** 4)
        + (2.0 / 3.0) * b * (2.0 * m * m * b * b - (1.0 + 3.0 * m * m) * a) * (u2 ** 3 - u1 ** 3)
        + 0.5 * m * a * (R0 ** 2 - 5.0 * b * b) * (u2 ** 2 - u1 ** 2)
        + b * a ** 2 * (u2 - u1)
    )
    return -CV * poly / (2.0 * np.pi * R0 ** 5 * (R0 - 0.5 * Bt))


def bottoming_integral(m, b, u1, u2, Rb):
    """F_b / C_b of one bottomed section (Eqs. 26, 28, with the 2b(u2 - u1) correction) [m^2]."""
    def s(u):
        return u * np.sqrt(Rb ** 2 - u ** 2) + Rb ** 2 * np.arcsin(u / Rb)

    return 0.5 * (m * (u2 ** 2 - u1 ** 2) + 2.0 * b * (u2 - u1) + s(u2) - s(u1))


def volume_constant(R0, Bt):
    """C_V from Eq. 21 (exact constant 45 pi / 128)."""
    beta = Bt / R0
    return (CV_CONSTANT * beta * (2.0 - beta)
            / ((1.0 + 0.375 * beta) * (1.0 - beta) * (2.0 * beta - beta ** 2) ** 2.5))


def flat_half_chord(R0, deflection):
    """Half the chord of the tire circle cut by a flat surface at ``deflection`` (Eq. 20)."""
    return np.sqrt(np.maximum(2.0 * R0 * deflection - deflection ** 2, 0.0))
