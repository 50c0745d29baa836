"""Fitting every blendshape for one skinning, in forked worker processes where the OS forks.

Blendshapes are independent given the skinning, so :func:`fit_shapes` fits them, and
:func:`linearise_shapes` linearises them, in ``workers`` processes forked from this one (each
inherits the fitter through the pool's initializer, without pickling it); the results are
identical to a serial run. A moment fitter's fits also return each blendshape's moments
(:class:`~facekit.design.pose_fit.Moments`, which do not depend on the poses), so the
linearisation of the same skinning at the fitted poses reuses them and the reached
displacements: it builds no Jacobian and no moments, and runs in this process.
"""

from __future__ import annotations

import multiprocessing
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..errors import DesignError
from .pose_fit import Moments, ShapeFitter

FloatArray = NDArray[np.float64]


class ShapeFitJob(NamedTuple):
    """What every blendshape fit of one round shares.

    Attributes:
        fitter: the fitter for the current skinning.
        targets: (B, U, 3) target displacements [m].
        mapping: (6J, n) local poses per parameter (identity for free poses).
        lower, upper: (n,) parameter bounds.
        initial: (B, n) starting parameters per blendshape.
        steps: Gauss-Newton steps per fit.
    """

    fitter: ShapeFitter
    targets: FloatArray
    mapping: FloatArray
    lower: FloatArray
    upper: FloatArray
    initial: FloatArray
    steps: int


class ShapeFits(NamedTuple):
    """Every blendshape's fit.

    Attributes:
        parameters: (B, n) the fitted parameters (poses or commands).
        reached: (B, U, 3) the displacements they reach [m].
        moments: (B,) each blendshape's moments (a moment fitter), or None (the row form).
    """

    parameters: FloatArray
    reached: FloatArray
    moments: tuple[Moments, ...] | None = None


class LinearisationJob(NamedTuple):
    """What every blendshape's linearisation of one round shares.

    Attributes:
        fitter: the fitter for the current skinning.
        targets: (B, U, 3) target displacements [m].
        poses: (B, J, 6) each blendshape's local control-point poses [rad, m].
        moments: (B,) each blendshape's moments from a fit with the same fitter and targets
            (:attr:`ShapeFits.moments`), or None: computed in the linearisation.
        reached: (B, U, 3) the fitter's displacements at exactly ``poses`` (the
            :attr:`ShapeFits.reached` of the fits that ended there) [m], or None: computed in
            the linearisation.
    """

    fitter: ShapeFitter
    targets: FloatArray
    poses: FloatArray
    moments: tuple[Moments, ...] | None = None
    reached: FloatArray | None = None

    @classmethod
    def from_fits(
        cls, fitter: ShapeFitter, targets: FloatArray, mapping: FloatArray, fits: ShapeFits
    ) -> LinearisationJob:
        """The linearisation where ``fits`` ended: the poses ``mapping`` gives the fitted
        parameters (one product per shape, as the fits compute them: a matrix product of all
        shapes at once rounds differently) with the fits' moments and reached displacements,
        so nothing is computed a second time.

        Args:
            fitter: the fitter the fits used.
            targets: (B, U, 3) the targets they fitted [m].
            mapping: (6J, n) the local poses per parameter they used.
            fits: their result.

        Raises:
            DesignError: ``fits`` hold another number of shapes or parameters.
        """
        num_shapes = len(targets)
        if fits.parameters.shape != (num_shapes, mapping.shape[1]):
            raise DesignError(
                f"fits of {fits.parameters.shape} parameters do not match {num_shapes} targets "
                f"and a mapping of {mapping.shape[1]} parameters"
            )
        poses = np.stack([mapping @ p for p in fits.parameters])
        poses = poses.reshape(num_shapes, mapping.shape[0] // 6, 6)
        return cls(fitter, targets, poses, fits.moments, fits.reached)


#: The job of a forked worker, installed by :func:`_install_job` in the child only.
_worker_job: ShapeFitJob | LinearisationJob | None = None


def _install_job(job: ShapeFitJob | LinearisationJob) -> None:
    global _worker_job
    _worker_job = job


def _fit_in_worker(b: int) -> tuple[FloatArray, FloatArray, Moments | None]:
    assert isinstance(_worker_job, ShapeFitJob), "a worker runs only after _install_job"
    return _fit_one(_worker_job, b)


def _linearise_in_worker(b: int) -> tuple[FloatArray, FloatArray, float]:
    assert isinstance(_worker_job, LinearisationJob), "a worker runs only after _install_job"
    return _linearise_one(_worker_job, b)


def _linearise_one(job: LinearisationJob, b: int) -> tuple[FloatArray, FloatArray, float]:
    moments = None if job.moments is None else job.moments[b]
    reached = None if job.reached is None else job.reached[b]
    return job.fitter.linearise(b, job.targets[b], job.poses[b], moments, reached)


def _fit_one(job: ShapeFitJob, b: int) -> tuple[FloatArray, FloatArray, Moments | None]:
    fit = job.fitter.fit(
        b, job.targets[b], job.mapping, job.lower, job.upper, job.initial[b], job.steps
    )
    return fit.parameters, fit.reached, fit.moments


def fit_shapes(job: ShapeFitJob, workers: int) -> ShapeFits:
    """Fit every blendshape of ``job``, in ``workers`` forked processes when > 1.

    Args:
        job: the round's shared inputs.
        workers: processes (1: in this one; > 1 needs the ``fork`` start method).
    """
    shapes = range(len(job.targets))
    if workers > 1:
        context = multiprocessing.get_context("fork")
        with context.Pool(workers, initializer=_install_job, initargs=(job,)) as pool:
            results = pool.map(
                _fit_in_worker, shapes, chunksize=max(1, len(shapes) // (4 * workers))
            )
    else:
        results = [_fit_one(job, b) for b in shapes]
    moments = tuple(r[2] for r in results if r[2] is not None)
    return ShapeFits(
        np.stack([r[0] for r in results]),
        np.stack([r[1] for r in results]),
        moments if len(moments) == len(results) else None,
    )


def linearise_shapes(
    job: LinearisationJob, workers: int
) -> list[tuple[FloatArray, FloatArray, float]]:
    """Every blendshape's :meth:`~facekit.design.pose_fit.ShapeFitter.linearise` at its poses,
    in ``workers`` forked processes when > 1 (for
    :func:`~facekit.design.pose_fit.direction_problem`).

    A moment fitter's job that carries the fits' moments and reached displacements (what the
    design's command rounds give it) builds no Jacobian and no moments: O(J^2) a shape plus
    the cost's sum over the vertices, so it runs in this process whatever ``workers`` says (a
    fork would cost more than the work), with the same result.

    Args:
        job: the round's shared inputs.
        workers: processes (1: in this one; > 1 needs the ``fork`` start method).

    Returns:
        (B,) each blendshape's Hessian (6J, 6J), gradient (6J,) and cost.

    Raises:
        DesignError: the poses are not one (J, 6) block per target, or the moments not one
            per target.
    """
    num_points = len(job.fitter.pivots)
    if job.poses.shape != (len(job.targets), num_points, 6):
        raise DesignError(
            f"poses must be ({len(job.targets)}, {num_points}, 6) for {len(job.targets)} "
            f"targets and {num_points} control points, got {job.poses.shape}"
        )
    if job.moments is not None and len(job.moments) != len(job.targets):
        raise DesignError(
            f"{len(job.moments)} blendshape moments for {len(job.targets)} targets: "
            "give one per target (the fit's), or None"
        )
    if job.reached is not None and job.reached.shape != job.targets.shape:
        raise DesignError(
            f"reached must be {job.targets.shape} like the targets, got {job.reached.shape}"
        )
    shapes = range(len(job.targets))
    per_vertex = job.fitter.features is None or job.moments is None or job.reached is None
    if workers > 1 and per_vertex:
        context = multiprocessing.get_context("fork")
        with context.Pool(workers, initializer=_install_job, initargs=(job,)) as pool:
            return pool.map(
                _linearise_in_worker, shapes, chunksize=max(1, len(shapes) // (4 * workers))
            )
    return [_linearise_one(job, b) for b in shapes]
