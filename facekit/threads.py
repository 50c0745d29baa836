"""BLAS thread limits for code that is faster with one thread per process.

Thin products (batches of small matrices, or blendshape fits run in forked workers) are slower
with a BLAS thread pool than without one: the pool's threads fight each other and the other
processes for the same cores. ``with one_blas_thread(): ...`` runs its block with one thread.
"""

from __future__ import annotations

from typing import Any

_CONTROLLERS: list[Any] = []


def one_blas_thread() -> Any:
    """Context manager: BLAS limited to one thread inside it (restored after)."""
    if not _CONTROLLERS:
        from threadpoolctl import ThreadpoolController

        _CONTROLLERS.append(ThreadpoolController())
    return _CONTROLLERS[0].limit(limits=1, user_api="blas")
