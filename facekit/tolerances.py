"""Numerical tolerances and physical defaults, in one place.

Lengths are metres unless a name says otherwise.
"""

from __future__ import annotations

#: A vertex that a blendshape moves by less than this is "not moved" by it [m].
MOVED_VERTEX_THRESHOLD = 0.5e-3

#: Faces with an area below this are degenerate [m^2].
DEGENERATE_FACE_AREA = 1e-14

#: Plausible size of a face's bounding-box diagonal when expressed in metres [m].
FACE_DIAGONAL_RANGE_M = (0.05, 1.0)

#: Default servo speed: seconds per 60 degrees (paper: 0.12 s / 60 deg).
SERVO_SECONDS_PER_60_DEG = 0.12

#: Default control rate [Hz] (paper: 25 Hz).
CONTROL_RATE_HZ = 25.0

#: Time within which every control point must cross its range [s] (paper: 40 ms).
RANGE_CROSSING_TIME_S = 0.040

#: Pulses this close are the same pulse [us]: far below the 1 us the servo protocol resolves,
#: far above float rounding of a ~1500 us value (the pulses at a command limit, computed twice).
PULSE_TOLERANCE_US = 1e-6

#: Coefficients real producers emit outside [0, 1] and that are clipped (with one summary line)
#: rather than refused: low-pass overshoot. A causal 5th-order Butterworth (the paper model's
#: inference filter) rings by up to ~13 % of a step on each side, and a step that already
#: starts near a bound adds to it: the paper model's own output reaches about -0.03 and 1.34.
#: A value beyond this band is not overshoot but a file for another scale (0..100) or a bug.
COEFFICIENT_OVERSHOOT_BAND = (-0.1, 1.4)

#: How far outside [0, 1] a coefficient may lie from floating-point rounding alone (e.g. linear
#: interpolation of two values at 1.0); ``strict`` checks accept this much.
COEFFICIENT_ROUNDING = 1e-9
