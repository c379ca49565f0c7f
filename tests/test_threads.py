"""One BLAS thread inside the library's executor tasks (rinslib.threads)."""
import pickle
import threading

import numpy as np
import scipy.linalg  # noqa: F401  (its BLAS is one of the libraries limited)

from rinslib.threads import one_blas_thread, single_blas_thread

threadpoolctl = __import__("pytest").importorskip("threadpoolctl")


def _counts():
    return [i["num_threads"] for i in threadpoolctl.threadpool_info() if i["user_api"] == "blas"]


def test_blocks_run_on_one_blas_thread_and_restore_the_count():
    before = _counts()
    with threadpoolctl.threadpool_limits(limits=2, user_api="blas"):
        with single_blas_thread():
            assert _counts() and set(_counts()) == {1}
        assert set(_counts()) == {2}
    assert _counts() == before


def test_tasks_in_threads_inside_a_block_run_on_one_thread():
    """The pattern of the studies: the caller's block is open while the pool's threads run
    their own (nested) blocks; every one of them sees one thread, and the count comes back
    when the caller's block ends."""
    with threadpoolctl.threadpool_limits(limits=2, user_api="blas"):
        seen = []
        with single_blas_thread():
            def task():
                with single_blas_thread():
                    seen.append(set(_counts()))
            workers = [threading.Thread(target=task) for _ in range(3)]
            for w in workers:
                w.start()
            for w in workers:
                w.join()
            seen.append(set(_counts()))
        assert seen == [{1}] * 4 and set(_counts()) == {2}


def test_a_product_in_a_pool_thread_has_the_bits_of_one_blas_thread():
    """What makes executors agree: a large product computed in a pool thread while the
    caller's block is open equals the product computed on one BLAS thread."""
    a = np.random.default_rng(0).standard_normal((8641, 14))
    b = np.random.default_rng(1).standard_normal((14, 168))
    with threadpoolctl.threadpool_limits(limits=1, user_api="blas"):
        ref = a @ b
    with threadpoolctl.threadpool_limits(limits=2, user_api="blas"):
        out = {}
        with single_blas_thread():
            t = threading.Thread(target=lambda: out.setdefault("c", a @ b))
            t.start()
            t.join()
    assert np.array_equal(out["c"], ref)


@one_blas_thread
def _product(a, b):
    return a @ b, set(_counts())


def test_a_task_is_picklable_and_runs_on_one_thread():
    f = pickle.loads(pickle.dumps(_product))
    assert f is _product and f.__name__ == "_product"
    a = np.random.default_rng(0).standard_normal((300, 40))
    c, counts = f(a, a.T)
    assert counts == {1} and np.allclose(c, a @ a.T)
