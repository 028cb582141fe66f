"""The stick window's entry on a step's dense output (kernels.window.entry), on steps with closed-form rates.

A step whose seven stages all have the same derivative c has the dense output y + h c x exactly
(Shampine's interpolant reproduces a straight line), so a strut's stroke rate on it is
s'(x) = s'_0 + h c x and its entry into the window |s'| <= STICK_VELOCITY is at
x = (s'_0 - STICK_VELOCITY) / (-h c) for a rate falling from above.
"""

import numpy as np
import pytest

from taxi_sim.kernels import dopri, strut, window

NA, NS = 2, 3            # airframe coordinates, struts
N = NA + NS              # positions (= velocities)
T = np.array([[1.0, 0.5], [1.0, -0.5], [0.0, 0.0]])   # strut rows of the airframe's motion (A2)
V = strut.STICK_VELOCITY


def _step(rates0, slopes, h=1e-3):
    """(y, K, y_new): stroke rates rates0 [m/s] at the start, changing at slopes [m/s^2], airframe at rest."""
    y = np.zeros(2 * N)
    y[N + NA:] = rates0
    K = np.zeros((7, 2 * N))
    K[:, N + NA:] = slopes
    y_new = y + h * K[0]
    return y, K, y_new, h


def _out(rates0):
    return np.array([strut.WINDOW_OUT_UP if r > 0 else strut.WINDOW_OUT_DOWN for r in rates0], dtype=np.int64)


def test_the_entry_of_a_falling_rate_is_found_where_the_line_meets_the_window():
    rates0, slopes = np.array([0.02, -0.03, 0.5]), np.array([-40.0, 10.0, 0.0])
    y, K, y_new, h = _step(rates0, slopes)
    x, who = window.entry(T, y, h, K, dopri.DP_P, y_new, _out(rates0), 1e-8, 1e-6)
    exact = [(0.02 - V) / (40.0 * h), (0.03 - V) / (10.0 * h)]   # struts 0 and 1 (strut 2 stays out)
    assert who == int(np.argmin(exact))
    assert x == pytest.approx(min(exact), abs=1e-9)


def test_no_entry_when_every_rate_stays_outside():
    rates0, slopes = np.array([0.02, -0.03, 0.5]), np.array([-10.0, 10.0, -100.0])  # 0.01, -0.02, 0.4 at the end
    y, K, y_new, h = _step(rates0, slopes)
    x, who = window.entry(T, y, h, K, dopri.DP_P, y_new, _out(rates0), 1e-8, 1e-6)
    assert x > 1.0 and who == -1


def test_a_rate_already_on_the_window_switches_at_the_start():
    rates0 = np.array([V + 1e-12, 0.5, 0.5])
    y, K, y_new, h = _step(rates0, np.array([-10.0, 0.0, 0.0]))
    x, who = window.entry(T, y, h, K, dopri.DP_P, y_new, _out(rates0), 1e-8, 1e-6)
    assert (x, who) == (0.0, 0)


def test_a_dip_into_the_window_and_out_again_is_not_missed():
    # s'(x) = 0.006 - 0.002 sin(pi x)-like dip: a quadratic through 0.006 at both ends, 0.004 at the middle
    h = 1e-3
    y = np.zeros(2 * N)
    y[N + NA:] = [0.006, 0.5, 0.5]
    # dense output of the quadratic rate r(x) = 0.006 - 0.008 x (1 - x): derivative r'(t) = (-0.008 + 0.016 x) / h
    # sampled by Shampine's interpolant from its stages (it reproduces quadratics): stage values r'(c_s)
    c = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
    K = np.zeros((7, 2 * N))
    K[:, N + NA] = (-0.008 + 0.016 * c) / h
    y_new = y.copy()
    win = _out(y[N + NA:])
    x, who = window.entry(T, y, h, K, dopri.DP_P, y_new, win, 1e-8, 1e-6)
    # first root of 0.006 - 0.008 x (1 - x) = V: x = (1 - sqrt(1 - 4 (0.006 - V) / 0.008)) / 2
    exact = (1 - np.sqrt(1 - 4 * (0.006 - V) / 0.008)) / 2
    assert who == 0
    assert x == pytest.approx(exact, abs=1e-6)


def test_the_window_sides_and_the_marks():
    y, K, y_new, h = _step(np.array([0.02, -0.0049, -0.3]), np.zeros(3))
    win = np.zeros(NS, dtype=np.int64)
    wst = np.zeros((2, NS), dtype=np.int64)
    wst[window.W_OF_F] = -1
    assert window.set_windows(T, y, win, wst, 1e-8, 1e-6)
    assert list(win) == [strut.WINDOW_OUT_UP, strut.WINDOW_IN, strut.WINDOW_OUT_DOWN]
    wst[window.W_OF_F] = win
    assert not window.set_windows(T, y, win, wst, 1e-8, 1e-6)
    wst[window.W_PENDING, 2] = 1          # marked: inside from this step on, whatever its rate
    assert window.set_windows(T, y, win, wst, 1e-8, 1e-6) and win[2] == strut.WINDOW_IN
