"""The BLAS thread count of the library's parallel studies: one, whatever the executor.

OpenBLAS splits a large matrix product between its threads, and the split decides which
elements the edge kernels compute: the last bits of a product depend on the BLAS thread
count. A task of the library's executors (a batch of envelope configurations, of emulated
experiments) would then give other bits in the caller's thread pool (one BLAS thread per
core) than in a Dask worker (whose nanny sets ``OPENBLAS_NUM_THREADS=1``) or in a process
pool started with other settings. The parallel studies therefore run their linear algebra
on one BLAS thread (:func:`single_blas_thread`): the public call sets the count in the
calling thread for its whole duration, which covers the thread pool's workers (OpenBLAS
0.3.31 applies a count set from the calling thread to every thread, but not reliably one
set from a worker thread), and each task sets it again, which covers worker processes. The
parallelism is the executor's, one task per core, which also avoids oversubscribing the
cores. The results are then the same bits under any executor, worker count and
``OPENBLAS_NUM_THREADS``.
"""
from __future__ import annotations

import contextlib
import functools
import threading

__all__ = ["single_blas_thread", "one_blas_thread"]

_LOCK = threading.Lock()
_DEPTH = 0
_LIMITER = None


@contextlib.contextmanager
def single_blas_thread():
    """Run the block with one BLAS thread (process-wide: the first of overlapping blocks sets
    it, the last one to leave restores the previous count).
    """
    global _DEPTH, _LIMITER
    with _LOCK:
        if _DEPTH == 0:
            import scipy.linalg  # noqa: F401  (scipy's own BLAS loaded, so it is limited too)
            from threadpoolctl import threadpool_limits
            _LIMITER = threadpool_limits(limits=1, user_api="blas")
        _DEPTH += 1
    try:
        yield
    finally:
        with _LOCK:
            _DEPTH -= 1
            if _DEPTH == 0:
                _LIMITER.restore_original_limits()
                _LIMITER = None


def one_blas_thread(func):
    """Decorator: ``func`` (module level, pickled by name) runs inside :func:`single_blas_thread`.
    """
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with single_blas_thread():
            return func(*args, **kwargs)
    return wrapper
