"""Inverse kinematics: ARKit coefficients (or raw skin targets) -> actuator commands.

Per frame, with ``u`` the face actuators' commands (A,), ``y`` the skin target (3U,) and
``W`` the per-vertex region weights::

    minimise   1/2 || W^1/2 (d(u) - y) ||^2 + lambda/2 || u - u_ref ||^2
    subject to lower <= u <= upper                 (calibrated command limits)
               u in reach of the previous frame    (servo speed x one control tick)

``d(u) = L u + Psi h(u)`` is the *exact* skin (:mod:`facekit.runtime.skin_model`): linear in
translations, plus the rotation remainders ``h`` of the rotating control points: two features
(``sin t - t``, ``1 - cos t``) for a point that turns about one fixed axis, nine (the full
``exp([w]x) - I - [w]x``) for one that turns about several. Because ``y`` is the decoder's blend
``D c`` of reached blendshapes, every large product is formed once in :func:`build_ik`:
``H = L'WL + lambda I`` (A, A), ``L'WD`` (A, B), ``L'W Psi`` (A, F), ``Psi'W Psi`` (F, F),
``Psi'WD`` (F, B). A frame then costs a few small matrix products, whatever the vertex count.

The solver iterates projected Newton steps with the fixed metric ``H`` on the exact objective
(gradient through the exact rotations, backtracking on the exact objective), each step a small
box-constrained QP (:mod:`facekit.boxqp`). The QPs of a batch are solved together by its
primal-dual active-set method whose reduced inverses are cached per active set (speech
revisits few sets), with a bounded least-squares fallback (scipy BVLS) for the rare frame
where active sets cycle. Without
rotating control points one step is exact. The regulariser pulls towards ``u_ref``, the blend
``c @ blendshape_commands`` of the commands that reached the blendshapes, so a pure blendshape
is reached with the very commands the design found, and combinations stay well posed.

Neck actuators follow an optional head pose (yaw, pitch, roll [rad], the Live Link head
channels; pitch about the face's x axis, yaw about y, roll about z) and stay at 0 without one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import VERTEX_REGIONS
from ..boxqp import build_box_qp
from ..coefficients.values import check_values
from ..errors import RuntimeLayerError, require_choice
from ..kinematics import skew
from ..spec.model import RobotSpec
from ..spec.transmissions import Transmissions
from ..threads import one_blas_thread
from ..tolerances import BOUND_SLACK, COMMAND_SLACK, RELATIVE_COST_SLACK, RELATIVE_RANK_TOLERANCE
from .decoder import coefficient_columns
from .skin_model import SkinModel, remainder_gradient, rotation_terms

FloatArray = NDArray[np.float64]

#: QP solvers: ``active-set`` (vectorised, cached; BVLS fallback) or ``bvls`` (scipy, per frame).
IK_SOLVERS: tuple[str, ...] = ("active-set", "bvls")

#: Regulariser weight relative to the mean diagonal of ``L'WL`` [-].
DEFAULT_REGULARISATION = 1e-6

#: Newton steps per frame at most.
MAX_NEWTON_STEPS = 12

#: A frame has converged when a Newton step moves its actuated skin by less than this RMS [m]
#: (steps shrink ~5x each, so the frame is then within a few micrometres of its optimum).
STEP_TOLERANCE_M = 1e-5

#: Frames per rate-limit consistency check in batch mode.
_WINDOW = 512


class IKStatistics(NamedTuple):
    """What the solver has done since it was built.

    Attributes:
        frames: frames solved.
        newton_steps: largest number of Newton steps one frame took.
        qp_fallbacks: QPs that fell back to BVLS.
        rate_limited_frames: frames solved again because the servo speed limit bound.
    """

    frames: int
    newton_steps: int
    qp_fallbacks: int
    rate_limited_frames: int


#: Frames per block when the batch objective is evaluated [-].
EVALUATION_BLOCK_FRAMES = 1024


class _Terms(NamedTuple):
    """Per-frame linear terms of the objective (T frames)."""

    linear: FloatArray  # (T, A): L'W y + lambda u_ref
    rotation: FloatArray  # (T, 9R): Phi'W y
    reference: FloatArray  # (T, A): u_ref, inside the limits


@dataclass(frozen=True)
class IKProblem:
    """Everything :func:`build_ik` precomputes (face actuators only; A = face actuators).

    Attributes:
        face: (A,) indices of the face actuators among all actuators.
        neck: (N,) indices of the neck actuators.
        hessian: (A, A) ``L'WL + lambda I``.
        coefficient_map: (A, B) ``L'WD``.
        rotation_coupling: (A, F) ``L'W Psi`` (``Psi`` the remainder basis, see below).
        rotation_gram: (F, F) ``Psi'W Psi``.
        rotation_map: (F, B) ``Psi'WD``.
        reference_commands: (B, A) the spec's blendshape commands of the face actuators.
        regularisation: lambda.
        weighted_linear: (A, 3U) ``L'W`` (raw skin targets).
        weighted_rotation: (F, 3U) ``Psi'W`` (raw skin targets).
        axis_rates: (S, A) rotation angle [rad] per face command of each control point that
            rotates about one fixed axis; its remainder is ``(sin t - t) K + (1 - cos t) K^2``
            (``K`` the axis' cross matrix), two features.
        rotation_maps: (G, 3, A) world rotation vector per face command of each control point
            that rotates about several axes; nine remainder features each. ``F = 2S + 9G``.
        neck_from_head: (N, 3) least-squares neck commands per head rotation vector.
        columns: (B,) the spec's blendshape columns among the 51 coefficients.
        vertex_weights: (U,) region weight per vertex.
        actuated_weight: sum of the weights of vertices that some face actuator moves.
    """

    face: NDArray[np.int64]
    neck: NDArray[np.int64]
    hessian: FloatArray
    coefficient_map: FloatArray
    rotation_coupling: FloatArray
    rotation_gram: FloatArray
    rotation_map: FloatArray
    reference_commands: FloatArray
    regularisation: float
    weighted_linear: FloatArray
    weighted_rotation: FloatArray
    axis_rates: FloatArray
    rotation_maps: FloatArray
    neck_from_head: FloatArray
    columns: NDArray[np.int64]
    vertex_weights: FloatArray
    actuated_weight: float


def region_vertex_weights(spec: RobotSpec, region_weights: dict[str, float] | None) -> FloatArray:
    """(U,) per-vertex weights from per-region weights (regions not named weigh 1).

    Raises:
        InvalidChoiceError: a key is not a vertex region.
        RuntimeLayerError: a weight is negative or not finite.
    """
    weights = np.ones(len(spec.neutral))
    for region, value in (region_weights or {}).items():
        require_choice("region in region_weights", region, VERTEX_REGIONS)
        if not (np.isfinite(value) and value >= 0.0):
            raise RuntimeLayerError(
                f"region_weights[{region!r}] must be a finite weight >= 0, got {value!r}"
            )
        weights[spec.vertex_regions == region] = float(value)
    return weights


def _remainder_basis(
    skin: SkinModel, face: NDArray[np.int64]
) -> tuple[FloatArray, FloatArray, NDArray[np.int64]]:
    """Axis rates (S, A), the remainder basis ``Psi`` (3U, 2S + 9G) and the general points (G,).

    A control point whose actuators all turn it about one axis ``a`` (world rotation vector
    ``a t``, ``t`` linear in the commands) has the remainder ``(sin t - t) K + (1 - cos t) K^2``:
    two features instead of nine, and a sine and cosine per frame instead of a Rodrigues
    formula. Most skin handles are of this kind; the jaw and the eyeballs usually are not.
    """
    maps = skin.rotation_maps[:, :, face]  # (R, 3, A)
    blocks = skin.rotation_basis.reshape(len(skin.rotation_basis), skin.num_rotating, 9)
    rates, columns, general = [], [], []
    for r in range(skin.num_rotating):
        left, singular, right = np.linalg.svd(maps[r])
        if singular[0] == 0.0:
            continue
        if singular[1] <= RELATIVE_RANK_TOLERANCE * singular[0]:
            cross = skew(left[:, 0])
            rates.append(singular[0] * right[0])
            columns += [blocks[:, r] @ cross.ravel(), blocks[:, r] @ (cross @ cross).ravel()]
        else:
            general.append(r)
    basis = np.column_stack(
        [*columns, *(blocks[:, r] for r in general)] or [np.zeros((len(blocks), 0))]
    )
    return (
        np.array(rates).reshape(-1, len(face)),
        np.ascontiguousarray(basis),
        np.array(general, dtype=np.int64),
    )


def _build_problem(
    spec: RobotSpec, region_weights: dict[str, float] | None, regularisation: float
) -> IKProblem:
    if not (np.isfinite(regularisation) and regularisation > 0.0):
        raise RuntimeLayerError(f"regularisation must be > 0, got {regularisation!r}")
    face, neck = spec.face_actuator_indices, spec.neck_actuator_indices
    if len(face) == 0:
        raise RuntimeLayerError(f"robot {spec.name!r} has no face actuators to solve for")
    skin = SkinModel.from_spec(spec)
    vertex_weights = region_vertex_weights(spec, region_weights)
    w = np.repeat(vertex_weights, 3)
    linear = skin.linear[:, face]
    weighted_linear = np.ascontiguousarray(linear.T * w)
    axis_rates, remainder_basis, general = _remainder_basis(skin, face)
    weighted_rotation = np.ascontiguousarray(remainder_basis.T * w)
    basis = spec.blendshapes.reshape(len(spec.blendshape_names), -1).T  # (3U, B)
    gram = weighted_linear @ linear
    scale = float(np.trace(gram)) / len(face)
    if not scale > 0.0:
        raise RuntimeLayerError(
            f"robot {spec.name!r}: no face actuator moves any skin that region_weights "
            f"{region_weights} weighs; give some moved region a positive weight"
        )
    lam = regularisation * scale
    moved = np.any(linear.reshape(-1, 3, len(face)) != 0.0, axis=(1, 2))
    neck_rotation = np.array([spec.actuators[i].pose_per_unit[:3] for i in neck]).reshape(-1, 3)
    return IKProblem(
        face=face,
        neck=neck,
        hessian=gram + lam * np.eye(len(face)),
        coefficient_map=weighted_linear @ basis,
        rotation_coupling=weighted_linear @ remainder_basis,
        rotation_gram=weighted_rotation @ remainder_basis,
        rotation_map=weighted_rotation @ basis,
        reference_commands=spec.blendshape_commands[:, face],
        regularisation=lam,
        weighted_linear=weighted_linear,
        weighted_rotation=weighted_rotation,
        axis_rates=axis_rates,
        rotation_maps=skin.rotation_maps[general][:, :, face],
        neck_from_head=np.linalg.pinv(neck_rotation.T) if len(neck) else np.zeros((0, 3)),
        columns=coefficient_columns(spec),
        vertex_weights=vertex_weights,
        actuated_weight=float(vertex_weights[moved].sum()),
    )


class IKSolver:
    """Streaming and batch IK for one robot; build it with :func:`build_ik`.

    The solver carries the previous frame's commands (neutral after :meth:`reset`):
    :meth:`solve` warm-starts from them and limits the change to one tick of servo travel;
    :meth:`solve_batch` continues from the same state and gives the same result as T calls of
    :meth:`solve`, vectorised.
    """

    def __init__(
        self, spec: RobotSpec, problem: IKProblem, *, rate_limit: bool, solver: str
    ) -> None:
        self.spec = spec
        self.problem = problem
        self.rate_limit = rate_limit
        self.solver = solver
        self.transmissions = Transmissions.from_spec(spec)
        self._qp = build_box_qp(problem.hessian)
        self._qp_fallbacks = 0
        self._rotation_maps = problem.rotation_maps
        # fused products for the objective: u [H | L'W Psi] and h [Psi'W L | Psi'W Psi]
        self._command_products = np.hstack([problem.hessian, problem.rotation_coupling])
        self._remainder_products = np.hstack([problem.rotation_coupling.T, problem.rotation_gram])
        self._general_rates = np.ascontiguousarray(
            problem.rotation_maps.transpose(2, 0, 1).reshape(len(problem.face), -1)
        )  # (A, 3G)
        self._axis_rates = problem.axis_rates
        self._num_single = len(problem.axis_rates)
        self._num_rotating = len(problem.rotation_coupling.T)  # remainder features F
        # step' H step ~ sum of squared weighted skin changes, over the actuated vertices
        self._change_tolerance = STEP_TOLERANCE_M**2 * problem.actuated_weight
        self._previous = np.zeros(len(spec.actuators))
        self._frames = 0
        self._newton_steps = 0
        self._rate_limited = 0

    @property
    def num_actuators(self) -> int:
        """A, all actuators (face and neck)."""
        return len(self.spec.actuators)

    @property
    def previous(self) -> FloatArray:
        """(A,) the commands of the last solved frame."""
        return self._previous.copy()

    @property
    def statistics(self) -> IKStatistics:
        """Counters since the solver was built."""
        return IKStatistics(
            self._frames, self._newton_steps, self._qp_fallbacks, self._rate_limited
        )

    def reset(self, commands: FloatArray | None = None) -> None:
        """Forget the stream: the next frame starts from ``commands`` (default neutral)."""
        start = np.zeros(self.num_actuators) if commands is None else np.asarray(commands, float)
        if start.shape != (self.num_actuators,) or not np.all(np.isfinite(start)):
            raise RuntimeLayerError(f"reset commands must be ({self.num_actuators},) and finite")
        self._previous = self.transmissions.clamp(start)

    # ------------------------------------------------------------------ objective terms

    def _coefficient_terms(self, coefficients: FloatArray) -> _Terms:
        # the one value rule (a caller that checked already passes values in [0, 1])
        values = check_values(np.atleast_2d(coefficients), source="IK coefficients").values
        c = values[:, self.problem.columns]
        face = self.problem.face
        reference = np.clip(
            c @ self.problem.reference_commands,
            self.transmissions.lower[face],
            self.transmissions.upper[face],
        )
        linear = c @ self.problem.coefficient_map.T + self.problem.regularisation * reference
        return _Terms(linear, c @ self.problem.rotation_map.T, reference)

    def _target_terms(self, targets: FloatArray) -> _Terms:
        try:
            y = np.asarray(targets, dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise RuntimeLayerError(f"skin targets must be numbers: {error}") from None
        num_vertices = len(self.spec.neutral)
        if y.shape[-2:] != (num_vertices, 3) or y.ndim not in (2, 3):
            raise RuntimeLayerError(
                f"skin targets must be ({num_vertices}, 3) or (T, {num_vertices}, 3) metres, "
                f"got shape {y.shape}"
            )
        if not np.all(np.isfinite(y)):
            raise RuntimeLayerError("skin targets have NaN or infinite values")
        flat = y.reshape(-1, 3 * num_vertices)
        zeros = np.zeros((len(flat), len(self.problem.face)))
        return _Terms(
            flat @ self.problem.weighted_linear.T, flat @ self.problem.weighted_rotation.T, zeros
        )

    def _evaluate(self, u: FloatArray, terms: _Terms) -> tuple[FloatArray, FloatArray]:
        """Exact objective (up to a per-frame constant) (n,) and ``g = gradient - H u`` (n, A).

        ``g`` is the linear term of the Newton step's QP ``min 1/2 v'Hv + g'v`` (metric ``H``). Frames are
        independent here; they are evaluated :data:`EVALUATION_BLOCK_FRAMES` at a time, which
        keeps the (n, G, 3, 3) rotation terms in cache (2.5x faster on 20 000 frames).
        """
        if len(u) <= EVALUATION_BLOCK_FRAMES:
            return self._evaluate_block(u, terms)
        values, chains = [], []
        for start in range(0, len(u), EVALUATION_BLOCK_FRAMES):
            block = slice(start, start + EVALUATION_BLOCK_FRAMES)
            value, chain = self._evaluate_block(u[block], _Terms(*(t[block] for t in terms)))
            values.append(value)
            chains.append(chain)
        return np.concatenate(values), np.concatenate(chains)

    def _evaluate_block(self, u: FloatArray, terms: _Terms) -> tuple[FloatArray, FloatArray]:
        """:meth:`_evaluate` of one block of frames."""
        if not self._num_rotating:
            hu = u @ self.problem.hessian
            return np.einsum("ta,ta->t", 0.5 * hu - terms.linear, u), -terms.linear
        n, single, size = len(u), self._num_single, len(self.problem.face)
        products = u @ self._command_products  # (n, A + F): u H | u L'W Psi
        features = []
        if single:
            angle = u @ self._axis_rates.T  # (n, S)
            sine, cosine = np.sin(angle), np.cos(angle)
            features.append(np.stack([sine - angle, 1.0 - cosine], axis=-1).reshape(n, -1))
        if len(self._rotation_maps):
            vectors = (u @ self._general_rates).reshape(n, -1, 3)  # (n, G, 3) world rotations
            rotation, remainder, left = rotation_terms(vectors)
            features.append(remainder.reshape(n, -1))
        h = features[0] if len(features) == 1 else np.concatenate(features, axis=1)
        remainder_products = h @ self._remainder_products  # (n, A + F): h Psi'WL | h Psi'W Psi
        coupling, gram = remainder_products[:, :size], remainder_products[:, size:]
        value = np.einsum(
            "ta,ta->t", 0.5 * products[:, :size] - terms.linear + coupling, u
        ) + np.einsum("tr,tr->t", 0.5 * gram - terms.rotation, h)
        z = products[:, size:] + gram - terms.rotation  # d objective / d h
        g = coupling - terms.linear  # the QP's linear term: gradient - H u
        if single:
            pairs = z[:, : 2 * single].reshape(n, single, 2)
            g += (pairs[..., 0] * (cosine - 1.0) + pairs[..., 1] * sine) @ self._axis_rates
        if len(self._rotation_maps):
            weights = z[:, 2 * single :].reshape(n, -1, 3, 3)
            along = remainder_gradient(rotation, left, weights)  # (n, G, 3)
            g += along.reshape(n, -1) @ self._general_rates.T
        return value, g

    def _solve_face(
        self, terms: _Terms, lower: FloatArray, upper: FloatArray, warm: FloatArray
    ) -> FloatArray:
        """Face commands (n, A) minimising the exact objective in the boxes."""
        u = np.clip(warm, lower, upper)
        value, g = self._evaluate(u, terms)
        active = np.arange(len(u))
        steps = 0
        for steps in range(1, MAX_NEWTON_STEPS + 1):  # noqa: B007
            ua, lo, hi = u[active], lower[active], upper[active]
            if self.solver == "bvls":
                step = self._qp.solve_bvls(g, lo, hi)
            else:
                step = self._qp.solve(g, lo, hi, ua)
            v = step.x
            self._qp_fallbacks += step.bvls if self.solver != "bvls" else 0
            if not self._num_rotating:
                u[active] = v
                break
            delta = v - ua
            change = np.einsum("ta,ta->t", delta @ self.problem.hessian, delta)
            going = change > self._change_tolerance
            # a step below the tolerance ends the frame: taken without re-evaluating
            u[active[~going]] = v[~going]
            if not going.any():
                break
            active, ua, v, value = active[going], ua[going], v[going], value[going]
            v, value, g = self._backtrack(ua, v, value, _Terms(*(x[active] for x in terms)))
            u[active] = v
            moved = np.any(v != ua, axis=1)  # no descent even on a short step: done
            active, value, g = active[moved], value[moved], g[moved]
            if len(active) == 0:
                break
        self._newton_steps = max(self._newton_steps, steps)
        return u

    def _backtrack(
        self, u: FloatArray, v: FloatArray, value: FloatArray, terms: _Terms
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Halve steps that do not decrease the exact objective (4 times at most, else stay).

        Returns the accepted points with their objective values and QP terms.
        """
        new_value, new_g = self._evaluate(v, terms)
        out = v.copy()
        worse = np.nonzero(new_value > value + RELATIVE_COST_SLACK * np.abs(value))[0]
        step = 0.5
        while len(worse):
            sub = _Terms(*(x[worse] for x in terms))
            if step < 0.05:
                out[worse] = u[worse]
                new_value[worse], new_g[worse] = self._evaluate(u[worse], sub)
                break
            trial = u[worse] + step * (v[worse] - u[worse])
            trial_value, trial_g = self._evaluate(trial, sub)
            out[worse], new_value[worse], new_g[worse] = trial, trial_value, trial_g
            worse = worse[trial_value > value[worse] + RELATIVE_COST_SLACK * np.abs(value[worse])]
            step *= 0.5
        return out, new_value, new_g

    def _neck(self, head_pose: FloatArray | None, frames: int) -> FloatArray:
        """Neck commands (frames, N), inside the limits (zeros without a head pose)."""
        neck = self.problem.neck
        if head_pose is None or len(neck) == 0:
            return np.zeros((frames, len(neck)))
        pose = np.asarray(head_pose, dtype=np.float64).reshape(-1, 3)
        if len(pose) != frames or not np.all(np.isfinite(pose)):
            raise RuntimeLayerError(
                f"head_pose must be finite (yaw, pitch, roll) radians for each of {frames} "
                f"frame(s), got shape {np.shape(head_pose)}"
            )
        vectors = pose[:, [1, 0, 2]]  # (pitch about x, yaw about y, roll about z)
        commands = vectors @ self.problem.neck_from_head.T
        return np.clip(commands, self.transmissions.lower[neck], self.transmissions.upper[neck])

    def _assemble(self, face: FloatArray, neck: FloatArray) -> FloatArray:
        out = np.zeros((len(face), self.num_actuators))
        out[:, self.problem.face] = face
        out[:, self.problem.neck] = neck
        return self.transmissions.clamp(out)

    def _stream(self, terms: _Terms, neck: FloatArray) -> FloatArray:
        """One frame from the carried state, rate-limited: (A,)."""
        if self.rate_limit:
            low, high = self.transmissions.rate_bounds(self._previous)
        else:
            low, high = self.transmissions.lower, self.transmissions.upper
        face = self.problem.face
        u = self._solve_face(terms, low[None, face], high[None, face], self._previous[None, face])
        out = self._assemble(u, neck)[0]
        out[self.problem.neck] = np.clip(
            out[self.problem.neck], low[self.problem.neck], high[self.problem.neck]
        )
        self._previous = out
        self._frames += 1
        return out.copy()

    def _batch(self, terms: _Terms, neck: FloatArray) -> FloatArray:
        count = len(terms.linear)
        face = self.problem.face
        lower = np.broadcast_to(self.transmissions.lower[face], (count, len(face)))
        upper = np.broadcast_to(self.transmissions.upper[face], (count, len(face)))
        out = self._assemble(self._solve_face(terms, lower, upper, terms.reference), neck)
        if self.rate_limit:
            self._enforce_rates(out, terms, neck)
        self._previous = out[-1].copy()
        self._frames += count
        return out

    def _enforce_rates(self, out: FloatArray, terms: _Terms, neck: FloatArray) -> None:
        """Re-solve, as the stream would, the frames where the box-only solution is too fast."""
        previous = self._previous
        start = 0
        count = len(out)
        while start < count:
            stop = min(start + _WINDOW, count)
            chain = np.vstack([previous[None], out[start : stop - 1]])
            low, high = self.transmissions.rate_bounds(chain)
            fast = np.any(
                (out[start:stop] < low - BOUND_SLACK) | (out[start:stop] > high + BOUND_SLACK),
                axis=1,
            )
            if not fast.any():
                previous, start = out[stop - 1], stop
                continue
            k = start + int(np.argmax(fast))
            self._previous = out[k - 1].copy() if k > start else previous
            while k < count:
                box_only = out[k].copy()
                out[k] = self._stream(_Terms(*(x[k : k + 1] for x in terms)), neck[k : k + 1])
                self._frames -= 1
                self._rate_limited += 1
                k += 1
                if self._same_skin(out[k - 1], box_only):
                    break
            previous, start = out[k - 1], k

    def _same_skin(self, a: FloatArray, b: FloatArray) -> bool:
        """Whether two commands (A,) give the same skin to within the solver's tolerance."""
        if np.max(np.abs(a[self.problem.neck] - b[self.problem.neck]), initial=0.0) > COMMAND_SLACK:
            return False
        delta = a[self.problem.face] - b[self.problem.face]
        return float(delta @ self.problem.hessian @ delta) <= 4.0 * self._change_tolerance

    # ------------------------------------------------------------------ public

    def solve(self, coefficients: FloatArray, head_pose: FloatArray | None = None) -> FloatArray:
        """Commands for the next frame of a stream.

        Args:
            coefficients: (51,) in :data:`facekit.arkit.BLENDSHAPE_NAMES` order.
            head_pose: optional (3,) head yaw, pitch, roll [rad] for the neck.

        Returns:
            (A,) commands, inside the limits and (with ``rate_limit``) one tick of servo travel
            from the previous frame's.

        Raises:
            SafetyError: NaN, infinite or out-of-range coefficients (nothing is solved).
            RuntimeLayerError: wrong shapes.
        """
        if np.ndim(coefficients) != 1:
            raise RuntimeLayerError(
                f"solve takes one frame (51,); use solve_batch for (T, 51), got {np.shape(coefficients)}"
            )
        terms = self._coefficient_terms(coefficients)
        return self._stream(terms, self._neck(head_pose, 1))

    def solve_batch(
        self, coefficients: FloatArray, head_pose: FloatArray | None = None
    ) -> FloatArray:
        """Commands for T consecutive frames, continuing the stream (as T calls of :meth:`solve`).

        Args:
            coefficients: (T, 51).
            head_pose: optional (T, 3) yaw, pitch, roll [rad].

        Returns:
            (T, A) commands.
        """
        if np.ndim(coefficients) != 2:
            raise RuntimeLayerError(
                f"solve_batch takes (T, 51) coefficients, got shape {np.shape(coefficients)}"
            )
        with one_blas_thread():
            terms = self._coefficient_terms(coefficients)
            if len(terms.linear) == 0:
                return np.zeros((0, self.num_actuators))
            return self._batch(terms, self._neck(head_pose, len(terms.linear)))

    def solve_targets(
        self, skin_targets: FloatArray, head_pose: FloatArray | None = None
    ) -> FloatArray:
        """Commands for raw skin targets (displacements from neutral [m]).

        Args:
            skin_targets: (U, 3) for the next frame of the stream, or (T, U, 3) for T frames.
            head_pose: optional (3,) or (T, 3) yaw, pitch, roll [rad].

        Returns:
            (A,) or (T, A) commands.
        """
        terms = self._target_terms(skin_targets)
        neck = self._neck(head_pose, len(terms.linear))
        if np.ndim(skin_targets) == 2:
            return self._stream(terms, neck)
        with one_blas_thread():
            return self._batch(terms, neck)


def build_ik(
    spec: RobotSpec,
    *,
    region_weights: dict[str, float] | None = None,
    rate_limit: bool = True,
    solver: str = "active-set",
    regularisation: float = DEFAULT_REGULARISATION,
) -> IKSolver:
    """Precompute the IK of a robot.

    Args:
        spec: the robot.
        region_weights: weight of each vertex region's skin error (regions not named: 1).
        rate_limit: limit each frame's change to one control tick of servo travel.
        solver: one of :data:`IK_SOLVERS`.
        regularisation: weight of the pull towards the blendshape commands, relative to the
            mean diagonal of ``L'WL``.

    Returns:
        A solver at the neutral pose.

    Raises:
        InvalidChoiceError: unknown solver or region.
        RuntimeLayerError: weights or regularisation invalid, or no actuator moves weighted skin.
    """
    require_choice("IK solver", solver, IK_SOLVERS)
    with one_blas_thread():
        problem = _build_problem(spec, region_weights, regularisation)
    return IKSolver(spec, problem, rate_limit=bool(rate_limit), solver=solver)
