"""A uniform grid (cell lists) for the simulator's range queries (compiled).

Every range query of the Explore domain ("which agents lie within ``r`` of this one")
goes through :func:`build` and :func:`gather`: :func:`build` sorts the included agents
of an index range into square cells of side ``cell`` (at least the largest radius to be
queried), and :func:`gather` returns the candidates of one query, the included agents of
the cells that a disc of radius ``r`` can touch, **in increasing index order**. The
caller then applies its own exact test (``dist2 <= range2``, the same expression as
before) to every candidate. So a query visits the same agents that pass the test, in
the same order, as the loop over every agent did; only agents that cannot pass it are
skipped. Order-dependent results (first in range, ties to the lower index, float sums,
sequential pushes) therefore come out bit for bit as with the all-pairs loops.

Why no agent that passes the test is ever skipped: the grid's origin is the lower-left
corner of the included agents' bounding box and an agent's cell is
``floor((x - x0) / cell)`` (clamped into the grid), per axis. A query takes the cells
from ``floor((qx - m - x0) / cell)`` to ``floor((qx + m - x0) / cell)`` with ``m`` the
radius widened by ``1e-9`` relative (plus ``1e-9`` of the coordinates' magnitude), more
than the rounding error of the squared-distance test. Every step of those expressions
(subtraction, division by a positive number, floor, clamping) is monotone in floating
point, so an agent whose coordinate lies in ``[qx - m, qx + m]`` falls in a visited cell,
exactly, agents on cell borders, on the map's border or on the same point included.

Sizes: the grid covers the bounding box of the included agents, so maps of any size and
agents anywhere are fine; when that box would need more than ``4 n + 16`` cells (a huge
map, a tiny radius; ``spread n + 16`` for a caller that says so) the cells are doubled
until it does not, which only adds candidates.
Few agents (at most :data:`ONE_CELL`) get one cell: a query then returns every included
agent in index order, exactly the all-pairs loop, without the cost of the cells.
Excluded agents (``include[k]`` False: dead, or outside the query's set) are never
candidates.

A grid is the tuple ``(starts, items, geom, heads, ends)``: ``items`` the included
agents grouped by cell, in index order within a cell; cell ``c`` holds
``items[starts[c]:starts[c + 1]]``; ``geom = (x0, y0, cell, nx, ny)``; ``heads`` and
``ends`` scratch of the merge. All but ``geom`` are views of one allocation (a
world of 25 a side builds several grids a step: six allocations had cost ~550 ns a
grid). The views' proximity graphs are built from it as CSR
arrays (:func:`.perception.neighbour_lists`), never as ``n x n`` matrices.
"""

from __future__ import annotations

import numpy as np

from gutree._jit import compiled

#: At most this many included agents get a single cell (a query returns them all).
ONE_CELL = 48
#: Relative widening of a query's radius (more than the test's rounding error).
MARGIN = 1e-9
#: Rows longer than this are sorted by numpy (:func:`sort_row`), shorter ones by insertion.
SHORT_ROW = 32


@compiled
def build(pos, include, lo, hi, cell, spread=4.0):  # type: ignore[no-untyped-def]
    """The grid of the agents ``lo <= k < hi`` with ``include[k]``, cells of side
    ``cell`` (module docstring), at most ``spread`` cells an agent (plus 16) before the
    cells are doubled: a caller whose agents stand in a few dense clusters on a large map
    (the bodies' contact lists) passes more, so a cluster is not swept in cells much
    wider than its queries."""
    count = 0
    x0, y0, x1, y1 = np.inf, np.inf, -np.inf, -np.inf
    for k in range(lo, hi):
        if include[k]:
            count += 1
            x0, x1 = min(x0, pos[k, 0]), max(x1, pos[k, 0])
            y0, y1 = min(y0, pos[k, 1]), max(y1, pos[k, 1])
    if count == 0:
        x0, y0, x1, y1 = 0.0, 0.0, 0.0, 0.0
    w, h = x1 - x0, y1 - y0
    c = max(cell, 1e-300)
    if count <= ONE_CELL:
        c = max(c, 2.0 * (w + h) + 1.0)
    cap = spread * count + 16.0
    while (w / c + 1.0) * (h / c + 1.0) > cap:
        c *= 2.0
    nx, ny = int(w / c) + 1, int(h / c) + 1
    nc = nx * ny
    geom = np.array([x0, y0, c, float(nx), float(ny)])
    if nc == 1:  # every included agent, in index order: no cells to sort them into
        buf = np.empty(count + 4, dtype=np.int64)  # items | starts | heads | ends
        items = buf[:count]
        m = 0
        for k in range(lo, hi):
            if include[k]:
                items[m] = k
                m += 1
        buf[count], buf[count + 1] = 0, count
        return buf[count : count + 2], items, geom, buf[count + 2 : count + 3], buf[count + 3 :]
    buf = np.zeros(3 * nc + 1 + (hi - lo) + count, dtype=np.int64)  # one allocation
    starts, heads, ends = buf[: nc + 1], buf[nc + 1 : 2 * nc + 1], buf[2 * nc + 1 : 3 * nc + 1]
    where, items = buf[3 * nc + 1 : 3 * nc + 1 + hi - lo], buf[3 * nc + 1 + hi - lo :]
    for k in range(lo, hi):
        if include[k]:
            q = _cell(pos[k, 0], pos[k, 1], x0, y0, c, nx, ny)
            where[k - lo] = q
            starts[q + 1] += 1
    for q in range(nc):
        starts[q + 1] += starts[q]
    fill = heads  # (scratch until the merges use it)
    fill[:] = starts[:-1]
    for k in range(lo, hi):  # in index order: each cell's items ascending
        if include[k]:
            items[fill[where[k - lo]]] = k
            fill[where[k - lo]] += 1
    return starts, items, geom, heads, ends


@compiled(inline="always")
def _cell(x, y, x0, y0, c, nx, ny):  # type: ignore[no-untyped-def]
    cx = min(int((x - x0) / c), nx - 1)
    cy = min(int((y - y0) / c), ny - 1)
    return cy * nx + cx


@compiled
def scratch(grid):  # type: ignore[no-untyped-def]
    """A buffer for :func:`gather`'s output (one slot per included agent)."""
    return np.empty(grid[1].shape[0], dtype=np.int64)


@compiled(inline="always")
def _span(q, m, o, c, n):  # type: ignore[no-untyped-def]
    """First and last cell (clamped) along one axis of the interval ``[q - m, q + m]``."""
    a = (q - m - o) / c
    b = (q + m - o) / c
    if b < 0.0 or a >= n:
        return 0, -1
    first = 0 if a <= 0.0 else int(a)
    last = n - 1 if b >= n - 1 else int(b)
    return first, last


@compiled(inline="always")
def span(geom, qx, qy, r):  # type: ignore[no-untyped-def]
    """The cells a query of radius ``r`` at ``(qx, qy)`` visits, ``(xa, xb, ya, yb)``
    inclusive (``xb < xa`` or ``yb < ya``: none), from the grid's ``geom`` (``grid[2]``);
    cell ``(cx, cy)`` holds ``items[starts[cy * nx + cx]:starts[cy * nx + cx + 1]]``.
    Loops that run many queries take ``starts``, ``items`` and ``geom`` out of the grid
    once: a look into the grid's tuple costs reference counts, about 40 ns, more than a
    query of a sparse grid (and so does every inlined call of a helper given an array:
    the hottest loops unpack ``geom`` once, :func:`geometry`, and call :func:`span_of`).
    The cells ``xa..xb`` of a row ``cy`` are consecutive, so their agents are the one
    run ``items[starts[cy * nx + xa]:starts[cy * nx + xb + 1]]`` (ascending within each
    cell, not across cells): a loop whose result does not depend on the order of the
    candidates (flags, counts) reads a row at once."""
    x0, y0, c, nx, ny = geometry(geom)
    return span_of(x0, y0, c, nx, ny, qx, qy, r)


@compiled(inline="always")
def geometry(geom):  # type: ignore[no-untyped-def]
    """``(x0, y0, cell, nx, ny)`` of a grid's ``geom``, the counts as ints."""
    return geom[0], geom[1], geom[2], int(geom[3]), int(geom[4])


@compiled(inline="always")
def span_of(x0, y0, c, nx, ny, qx, qy, r):  # type: ignore[no-untyped-def]
    """:func:`span` from the grid's geometry as scalars (:func:`geometry`)."""
    m = r * (1.0 + MARGIN) + MARGIN * (abs(qx) + abs(qy) + abs(x0) + abs(y0))
    xa, xb = _span(qx, m, x0, c, nx)
    ya, yb = _span(qy, m, y0, c, ny)
    return xa, xb, ya, yb


@compiled(inline="always")
def cell_at(geom, x, y):  # type: ignore[no-untyped-def]
    """The cell :func:`build` put an agent at ``(x, y)`` in (an agent the grid holds),
    from the grid's ``geom`` (see :func:`span`)."""
    return _cell(x, y, geom[0], geom[1], geom[2], int(geom[3]), int(geom[4]))


@compiled(inline="always")
def one_cell(grid):  # type: ignore[no-untyped-def]
    """Whether ``grid`` is a single cell: every query returns all its agents, ``grid[1]``
    (callers with many queries take that list once: each query's look into the tuple
    costs reference counts, ~40 ns, more than a small world's loop)."""
    return grid[2][3] * grid[2][4] == 1.0


@compiled(inline="always")
def gather(grid, qx, qy, r, out):  # type: ignore[no-untyped-def]
    """The candidates within ``r`` of ``(qx, qy)``, in increasing index order (a
    superset of the included agents that pass a ``<= r`` distance test): a view of
    ``out``, where they are written, or, for a grid of one cell, the grid's own list of
    every included agent (no copy: a small world's query then costs what the loop over
    every agent does; copying it cost ~75 ns a query, 25 a side)."""
    if one_cell(grid):
        return grid[1]
    starts, items, geom, heads, ends = grid
    nx = int(geom[3])
    xa, xb, ya, yb = span(geom, qx, qy, r)
    runs = 0
    for cy in range(ya, yb + 1):
        for cx in range(xa, xb + 1):
            s, e = starts[cy * nx + cx], starts[cy * nx + cx + 1]
            if s < e:
                heads[runs], ends[runs] = s, e
                runs += 1
    return out[: _merge(items, heads, ends, runs, out)]


@compiled(inline="always")
def sort_row(a, lo, hi):  # type: ignore[no-untyped-def]
    """Sort ``a[lo:hi]`` (agent indices, distinct) ascending in place: a list gathered
    from a row of cells at once (:func:`span`) in the order of the query's index loop. By
    insertion (a row holds a few agents; no view is made), by numpy when it is longer than
    :data:`SHORT_ROW`."""
    if hi - lo > SHORT_ROW:
        a[lo:hi] = np.sort(a[lo:hi])
        return
    for w in range(lo + 1, hi):
        j, v = a[w], w
        while v > lo and a[v - 1] > j:
            a[v] = a[v - 1]
            v -= 1
        a[v] = j


@compiled(inline="always")
def _merge(items, heads, ends, runs, out):  # type: ignore[no-untyped-def]
    """Merge the ascending runs ``items[heads[t]:ends[t]]`` into ``out``."""
    m = 0
    if runs == 1:
        for q in range(heads[0], ends[0]):
            out[m] = items[q]
            m += 1
        return m
    while runs > 0:
        best, value = 0, items[heads[0]]
        for t in range(1, runs):
            v = items[heads[t]]
            if v < value:
                best, value = t, v
        out[m] = value
        m += 1
        heads[best] += 1
        if heads[best] == ends[best]:
            runs -= 1
            heads[best], ends[best] = heads[runs], ends[runs]
    return m


__all__ = [
    "MARGIN",
    "ONE_CELL",
    "SHORT_ROW",
    "build",
    "cell_at",
    "gather",
    "geometry",
    "one_cell",
    "scratch",
    "sort_row",
    "span",
    "span_of",
]
