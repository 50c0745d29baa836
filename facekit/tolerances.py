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

#: A blendshape that moves a vertex farther than this many times the neutral mesh's
#: bounding-box diagonal is a broken export (a stray vertex, another file's units), not motion:
#: the largest human shapes move a few tenths of it (jawOpen 48 mm on FLAME's ~0.3 m).
SHAPE_REACH_LIMIT = 2.0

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

# --------------------------------------------------------------------------- float rounding
# Each constant below guards one kind of comparison against float rounding; the value is what
# the comparison has always used (changing one changes results).

#: Added before ``floor`` (subtracted before ``ceil``) of a value that is a whole number up to
#: float rounding: frames in a duration, ticks in an elapsed time, whole microseconds [-].
WHOLE_NUMBER_SLACK = 1e-9

#: Two frame rates closer than this are the same rate (no resampling) [Hz].
RATE_MATCH_HZ = 1e-9

#: Times (segment starts and ends, spare look-ahead) closer than this are equal [s].
TIME_SLACK_S = 1e-9

#: A servo delay within this of a whole number of control ticks is that many ticks [s].
TICK_SLACK_S = 1e-12

#: Commands (or simulated servo angles) closer than this are equal; a command this far past
#: its limit is still inside it [command units: rad or m].
COMMAND_SLACK = 1e-9

#: A solver's command this far past a bound (a rate bound, the neutral pose) is on it
#: [command units].
BOUND_SLACK = 1e-12

#: Floor of a divisor that may be zero (a norm, a peak, a weight total, an edge length) and of
#: an energy used as a weight: ``x / max(d, NONZERO_FLOOR)`` stays finite [the divisor's units].
NONZERO_FLOOR = 1e-12

#: Lengths below this are zero up to rounding (a displacement peak, a mirror mismatch) [m].
NEGLIGIBLE_LENGTH_M = 1e-9

#: Angle ranges narrower than this are empty (a joint that does not rotate) [rad].
NEGLIGIBLE_ANGLE_RAD = 1e-9

#: A reach-box extent below this is no reach at all (nothing to scale by) [rad or m].
NEGLIGIBLE_REACH = 1e-15
#: A reach that overshoots its bound by less than this fraction of the bound is inside it
#: (:func:`facekit.design.reach.solve_within_reach`; the solver's own feasibility is 1e-8) [-].
REACH_TOLERANCE = 1e-7

#: Added to an RMS amplitude before taking decibels, so digital silence is finite [-].
LOG_AMPLITUDE_FLOOR = 1e-12

#: A singular value below this fraction of the largest is zero (numerical rank) [-].
RELATIVE_RANK_TOLERANCE = 1e-9

#: An objective that grew by less than this fraction of itself did not grow [-].
RELATIVE_COST_SLACK = 1e-12

#: A box narrower than this pins its variable; BVLS is given this width instead of none [-].
PINNED_BOX_WIDTH = 1e-12

#: Convergence tolerance of scipy's BVLS in the design's box least squares [-].
BVLS_TOLERANCE = 1e-12

#: Ridge added to the coupling-gain Hessians, relative to their trace [-].
GAIN_RIDGE = 1e-9

#: Ridge added to a control point's pose metric, relative to its trace [-].
METRIC_RIDGE = 1e-12

#: Absolute ridge added to the Gram matrix of a control point's pose basis [m^2].
BASIS_RIDGE = 1e-15

#: Points of the default face's (u, v) chart closer than this coincide (margins, the midline)
#: [chart units, metres].
UV_COINCIDENT = 1e-9

#: Rounding slack of the default face's chart bounds and triangle areas [chart units].
UV_ROUNDING = 1e-12

#: Relative widening of a constant data series so that a plot's axis has a range [-].
PLOT_SPREAD_RELATIVE = 1e-9

#: A complex number whose imaginary part is below this is real (a filter's poles) [-].
COMPLEX_PART_SLACK = 1e-12

#: A gain below this (output per unit input: head rotation per servo rotation) is none [-].
NEGLIGIBLE_GAIN = 1e-9

#: A direction vector shorter than this has no direction (normalised by this instead) [-].
NEGLIGIBLE_DIRECTION = 1e-9
