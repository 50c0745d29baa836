"""Fitting every blendshape for one skinning, in forked worker processes where the OS forks.

Blendshapes are independent given the skinning, so :func:`fit_shapes` fits them in
``workers`` processes forked from this one (each inherits the fitter through the pool's
initializer, without pickling it); the results are identical to a serial run.
"""

from __future__ import annotations

import multiprocessing
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from .pose_fit import ShapeFitter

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
    """

    parameters: FloatArray
    reached: FloatArray


#: The job of a forked worker, installed by :func:`_install_job` in the child only.
_worker_job: ShapeFitJob | None = None


def _install_job(job: ShapeFitJob) -> None:
    global _worker_job
    _worker_job = job


def _fit_in_worker(b: int) -> tuple[FloatArray, FloatArray]:
    assert _worker_job is not None, "a worker runs only after _install_job"
    return _fit_one(_worker_job, b)


def _fit_one(job: ShapeFitJob, b: int) -> tuple[FloatArray, FloatArray]:
    fit = job.fitter.fit(
        b, job.targets[b], job.mapping, job.lower, job.upper, job.initial[b], job.steps
    )
    return fit.parameters, fit.reached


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
    return ShapeFits(np.stack([r[0] for r in results]), np.stack([r[1] for r in results]))
