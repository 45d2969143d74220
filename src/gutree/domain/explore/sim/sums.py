"""numpy's float64 sum in compiled code: the same float as ``a.sum()`` (jit-folded: the
tick loop's kernels call it; ``tests/domain/explore/test_baselines_kernel.py`` checks it
against numpy)."""

from __future__ import annotations

import numpy as np

from gutree._jit import compiled


@compiled
def _block_sum(a, lo, n):  # type: ignore[no-untyped-def]
    """numpy's sum of a run of at most 128 values: in order below 8, else eight partial
    sums (every eighth value each), combined pairwise, then the rest in order."""
    if n < 8:
        res = -0.0
        for i in range(lo, lo + n):
            res += a[i]
        return res
    r0, r1, r2, r3 = a[lo], a[lo + 1], a[lo + 2], a[lo + 3]
    r4, r5, r6, r7 = a[lo + 4], a[lo + 5], a[lo + 6], a[lo + 7]
    i = 8
    while i < n - n % 8:
        j = lo + i
        r0, r1, r2, r3 = r0 + a[j], r1 + a[j + 1], r2 + a[j + 2], r3 + a[j + 3]
        r4, r5, r6, r7 = r4 + a[j + 4], r5 + a[j + 5], r6 + a[j + 6], r7 + a[j + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@compiled
def numpy_sum(a, lo, n):  # type: ignore[no-untyped-def]
    """``a[lo:lo + n].sum()`` as numpy sums a contiguous float64 run: its pairwise
    summation (:func:`_block_sum` up to 128 values; above, the sum of the two halves, the
    first a multiple of 8 long), so the total is the same float
    (``tests/domain/explore/test_baselines_kernel.py`` checks it against numpy). The
    halving is walked with a stack, not by recursion: numba's cache of a recursive
    function called from another crashed when loaded (numba 0.68)."""
    if n <= 128:
        return _block_sum(a, lo, n)
    starts, sizes = np.empty(64, dtype=np.int64), np.empty(64, dtype=np.int64)
    stage, sums = np.zeros(64, dtype=np.int64), np.empty(64)
    top, held = 0, 0
    starts[0], sizes[0] = lo, n
    while top >= 0:
        start, size = starts[top], sizes[top]
        if size <= 128:
            sums[held] = _block_sum(a, start, size)
            held += 1
            top -= 1
            continue
        half = size // 2
        half -= half % 8
        if stage[top] == 0:  # the first half next
            stage[top] = 1
            top += 1
            starts[top], sizes[top], stage[top] = start, half, 0
        elif stage[top] == 1:  # then the second
            stage[top] = 2
            top += 1
            starts[top], sizes[top], stage[top] = start + half, size - half, 0
        else:  # both done: their sum, in that order
            sums[held - 2] = sums[held - 2] + sums[held - 1]
            held -= 1
            top -= 1
    return sums[0]


__all__ = ["numpy_sum"]
