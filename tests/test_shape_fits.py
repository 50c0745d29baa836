"""Blendshape fits and linearisations in forked workers give what a serial run gives."""

from __future__ import annotations

import multiprocessing

import numpy as np
import pytest
from test_pose_fit import fitter_for, small_rig, target_of

from facekit.design.pose_fit import build_direction_problem, direction_problem
from facekit.design.shape_fits import (
    LinearisationJob,
    ShapeFitJob,
    fit_shapes,
    linearise_shapes,
)
from facekit.errors import DesignError

FORKS = "fork" in multiprocessing.get_all_start_methods()


def _shapes(count: int = 5):  # type: ignore[no-untyped-def]
    rig = small_rig()
    rng = np.random.default_rng(8)
    poses = rng.normal(0.0, 0.02, (count, 3, 6))
    targets = np.stack([target_of(rig, p) for p in poses])
    return rig, poses, targets


@pytest.mark.skipif(not FORKS, reason="needs the fork start method")
def test_linearising_in_workers_is_the_serial_result() -> None:
    rig, poses, targets = _shapes()
    fitter = fitter_for(rig, shapes=len(targets))
    start = 0.6 * poses
    job = LinearisationJob(fitter, targets, start)
    serial, forked = linearise_shapes(job, 1), linearise_shapes(job, 2)
    for (h1, g1, c1), (h2, g2, c2) in zip(serial, forked, strict=True):
        np.testing.assert_array_equal(h1, h2)
        np.testing.assert_array_equal(g1, g2)
        assert c1 == c2 > 0
    # The same problem as linearising here: the identity mapping, the poses as commands.
    weights = np.linspace(0.5, 1.0, len(targets))
    here = build_direction_problem(
        fitter, targets, weights, np.eye(18), start.reshape(len(targets), 18)
    )
    built = direction_problem(forked, weights)
    np.testing.assert_array_equal(built.hessians, here.hessians)
    np.testing.assert_array_equal(built.costs, here.costs)
    assert built.cost == here.cost


@pytest.mark.skipif(not FORKS, reason="needs the fork start method")
@pytest.mark.parametrize("moments", [False, True], ids=["rows", "moments"])
def test_fitting_in_workers_is_the_serial_result(moments: bool) -> None:
    rig, _, targets = _shapes()
    fitter = fitter_for(rig, shapes=len(targets), moments=moments)
    bound = np.full(18, 0.5)
    job = ShapeFitJob(fitter, targets, np.eye(18), -bound, bound, np.zeros((5, 18)), 3)
    serial, forked = fit_shapes(job, 1), fit_shapes(job, 2)
    np.testing.assert_array_equal(serial.parameters, forked.parameters)
    np.testing.assert_array_equal(serial.reached, forked.reached)
    if not moments:
        assert serial.moments is None and forked.moments is None
        return
    assert serial.moments is not None and forked.moments is not None
    for b, (one, other) in enumerate(zip(serial.moments, forked.moments, strict=True)):
        for fresh, a, c in zip(fitter.moments(b, targets[b]), one, other, strict=True):
            np.testing.assert_array_equal(a, fresh)
            np.testing.assert_array_equal(c, fresh)


@pytest.mark.skipif(not FORKS, reason="needs the fork start method")
def test_linearising_with_the_fits_moments_is_linearising_afresh() -> None:
    # What the design's command rounds do: fit, then linearise the same skinning at the
    # fitted poses with the moments the fits returned (not computed a second time).
    rig, _, targets = _shapes()
    fitter = fitter_for(rig, shapes=len(targets))
    bound = np.full(18, 0.5)
    job = ShapeFitJob(fitter, targets, np.eye(18), -bound, bound, np.zeros((5, 18)), 3)
    fits = fit_shapes(job, 2)
    assert fits.moments is not None
    poses = np.stack([np.eye(18) @ p for p in fits.parameters]).reshape(5, 3, 6)
    afresh = linearise_shapes(LinearisationJob(fitter, targets, poses), 2)
    after = LinearisationJob.from_fits(fitter, targets, np.eye(18), fits)
    np.testing.assert_array_equal(after.poses, poses)
    assert after.moments is fits.moments and after.reached is fits.reached
    with pytest.raises(DesignError, match=r"fits of \(5, 18\) parameters do not match 4 targets"):
        LinearisationJob.from_fits(fitter, targets[:4], np.eye(18), fits)
    with pytest.raises(DesignError, match="a mapping of 12 parameters"):
        LinearisationJob.from_fits(fitter, targets, np.eye(18)[:, :12], fits)
    for workers in (1, 2):
        for reached in (None, fits.reached):
            reused = linearise_shapes(
                LinearisationJob(fitter, targets, poses, fits.moments, reached), workers
            )
            for one, other in zip(afresh, reused, strict=True):
                for a, b in zip(one, other, strict=True):
                    np.testing.assert_array_equal(a, b)
    with pytest.raises(DesignError, match="4 blendshape moments for 5 targets"):
        linearise_shapes(LinearisationJob(fitter, targets, poses, fits.moments[:4]), 1)
    with pytest.raises(DesignError, match=r"reached must be \(5, 56, 3\) like the targets"):
        linearise_shapes(
            LinearisationJob(fitter, targets, poses, fits.moments, fits.reached[:, :9]), 1
        )


def test_a_fits_own_linearisation_needs_no_worker(monkeypatch: pytest.MonkeyPatch) -> None:
    # With the fits' moments and reached displacements nothing per vertex is left: the
    # linearisation runs here (no fork), whatever the workers.
    rig, _, targets = _shapes()
    fitter = fitter_for(rig, shapes=len(targets))
    bound = np.full(18, 0.5)
    job = ShapeFitJob(fitter, targets, np.eye(18), -bound, bound, np.zeros((5, 18)), 3)
    fits = fit_shapes(job, 1)
    poses = np.stack([np.eye(18) @ p for p in fits.parameters]).reshape(5, 3, 6)
    expected = linearise_shapes(LinearisationJob(fitter, targets, poses), 1)

    def no_fork(method: str) -> None:
        raise AssertionError(f"asked for a {method!r} pool")

    monkeypatch.setattr(multiprocessing, "get_context", no_fork)
    got = linearise_shapes(LinearisationJob.from_fits(fitter, targets, np.eye(18), fits), 2)
    for one, other in zip(expected, got, strict=True):
        for a, b in zip(one, other, strict=True):
            np.testing.assert_array_equal(a, b)


def test_mismatched_linearisations_are_refused() -> None:
    rig, poses, targets = _shapes()
    fitter = fitter_for(rig, shapes=len(targets))
    with pytest.raises(DesignError, match=r"poses must be \(5, 3, 6\) .* got \(5, 18\)"):
        linearise_shapes(LinearisationJob(fitter, targets, poses.reshape(5, 18)), 1)
    linearisations = linearise_shapes(LinearisationJob(fitter, targets, poses), 1)
    with pytest.raises(DesignError, match="5 linearisations for 4 shape weights"):
        direction_problem(linearisations, np.ones(4))


@pytest.mark.skipif(not FORKS, reason="needs the fork start method")
def test_moment_fits_in_workers_equal_the_row_fits() -> None:
    rig, _, targets = _shapes()
    bound = np.full(18, 0.5)
    fits = {}
    for moments in (False, True):
        fitter = fitter_for(rig, shapes=len(targets), moments=moments)
        job = ShapeFitJob(fitter, targets, np.eye(18), -bound, bound, np.zeros((5, 18)), 3)
        fits[moments] = fit_shapes(job, 2)
    np.testing.assert_allclose(fits[True].parameters, fits[False].parameters, atol=1e-10)
    np.testing.assert_allclose(fits[True].reached, fits[False].reached, atol=1e-12)
    # and the fits moved toward the targets (the row form's own tests check how far)
    error = np.abs(fits[True].reached - targets).max()
    assert error < 0.5 * np.abs(targets).max()
