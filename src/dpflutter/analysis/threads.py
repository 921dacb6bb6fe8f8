"""BLAS thread policy: one thread for small problems, whose eigenvalue solves are too small to share.

The process's BLAS controller and the one-thread context live in :mod:`dpflutter.solve.threads`.
"""

from __future__ import annotations

import functools

from dpflutter.solve.threads import one_blas_thread

#: Below this state dimension one BLAS thread is faster than several (docs/performance.md).
SINGLE_THREAD_SIZE = 400


def small_problem_threads(function):
    """Run ``function(problem, ...)`` with one BLAS thread when the problem is small."""

    @functools.wraps(function)
    def wrapper(problem, *args, **kwargs):
        if problem.matrix.size >= SINGLE_THREAD_SIZE:
            return function(problem, *args, **kwargs)
        with one_blas_thread():
            return function(problem, *args, **kwargs)

    return wrapper
