"""BLAS threads: the process's controller, and one thread for work whose rounding must not depend on the caller.

OpenBLAS splits a product or a factorisation among its threads in blocks whose sums round in
another order: the same QR of a 60 x 120 constraint matrix differs by 2e-16 between one thread
and two (measured). A cached result (a wing's constraint basis) then depends on where it was
first computed, and a difference of two assemblies built under different thread counts
(sensitivities: the design's and a changed model's) carries that rounding over the step.
"""

from __future__ import annotations

import functools


@functools.lru_cache(maxsize=1)
def blas_controller():
    """The process's threadpool controller, found once (finding the libraries costs ~1 ms)."""
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


def one_blas_thread():
    """A context in which BLAS runs on one thread, whatever the caller's setting (17 us to enter)."""
    return blas_controller().limit(limits=1, user_api="blas")


def single_threaded(function):
    """Run ``function`` with one BLAS thread (:func:`one_blas_thread`)."""

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        with one_blas_thread():
            return function(*args, **kwargs)

    return wrapper
