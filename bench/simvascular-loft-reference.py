#!/usr/bin/env python3
"""Independent re-implementations of SimVascular's two loft methods of one
contour group, to tell apart "our loft differs from SimVascular's method" from
"the stored SimVascular loft was made by another method" (docs/verification.md).

The "spline" method: through the i-th points of the aligned 60-point sections,
a VTK Kochanek spline (tension, bias and continuity 0) on the contour index,
sampled at 10 x 12N parameters over [0, N] (VTK clamps beyond the last index),
then resampled at 12N points of equal arc length; neighbouring lines joined by
straight edges. It reproduces the stored lofted-aorta.vtp to round-off, so that
file is SimVascular's spline loft.

The "nurbs" method:
Written from a reading of the method (not its code): every contour resampled
by arc length to the largest point count, aligned to its predecessor (reversed
if its normal opposes, then the cyclic shift of least summed squared
distance), resampled to 60 points; a degree-2 tensor-product interpolation
with centripetal parameters from the first point of each contour and
"derivative" knots along the vessel (end derivatives: the end differences of
the data, scaled by the parameter values U[3]/2 and (1 - U[N-2])/2), chord
parameters from contour 0 and averaged knots around it (an open loop with its
first point repeated); evaluated on a 12N x 60 grid.

Usage: simvascular-loft-reference.py CTGR SV_LOFT.vtp [OUR_LUMEN.vtp]
Prints the distances of each re-implemented grid to SimVascular's stored loft
and (if given) to the wall face of our lumen.vtp.  Needs python3-vtk9, numpy.
"""
import re
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read_contours(ctgr):
    text = open(ctgr).read()
    out = []
    for block in re.findall(r"<contour_points>(.*?)</contour_points>", text, re.S):
        pts = re.findall(r'x="([^"]+)" y="([^"]+)" z="([^"]+)"', block)
        out.append(np.array([[float(a) for a in p] for p in pts]))
    return out


def resample(loop, n):
    """n points at equal arc length along the closed loop, from its first point."""
    closed = np.vstack([loop, loop[:1]])
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(closed, axis=0), axis=1))])
    t = np.arange(n) * s[-1] / n
    return np.array([np.interp(t, s, closed[:, k]) for k in range(3)]).T


def normal(loop):
    c = loop.mean(0)
    return sum(np.cross(loop[i] - c, loop[(i + 1) % len(loop)] - c) for i in range(len(loop)))


def aligned_sections(contours, samples=60):
    n_super = max(max(len(c) for c in contours), samples)
    out = [resample(contours[0], n_super)]
    for c in contours[1:]:
        s = resample(c, n_super)
        if normal(s).dot(normal(out[-1])) < 0:
            s = s[::-1]
        shift = min(range(n_super), key=lambda k: ((out[-1] - np.roll(s, -k, axis=0)) ** 2).sum())
        out.append(np.roll(s, -shift, axis=0))
    return np.array([resample(s, samples) for s in out])


def basis(knots, p, t, n):
    """B-spline basis N_{i,p}(t), i < n (Cox-de Boor), t = 1 taking the last pole."""
    if t >= 1.0:
        b = np.zeros(n)
        b[-1] = 1
        return b
    N = np.array([1.0 if knots[i] <= t < knots[i + 1] else 0.0 for i in range(len(knots) - 1)])
    for d in range(1, p + 1):
        for i in range(len(knots) - 1 - d):
            a, b = knots[i + d] - knots[i], knots[i + d + 1] - knots[i + 1]
            N[i] = ((t - knots[i]) / a * N[i] if a > 0 else 0) + \
                   ((knots[i + d + 1] - t) / b * N[i + 1] if b > 0 else 0)
    return N[:n]


def params(points, kind):
    d = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if kind == "centripetal":
        d = np.sqrt(d)
    return np.concatenate([[0], np.cumsum(d)]) / d.sum()


def loft_grid(sections, p=2):
    Q = np.concatenate([sections, sections[:, :1]], axis=1)  # first point repeated
    N, M1 = Q.shape[0], Q.shape[1]
    U, V = params(Q[:, 0], "centripetal"), params(Q[0], "chord")
    ku = np.concatenate([[0] * 3, (U[:-1] + U[1:]) / 2, [1] * 3])       # "derivative"
    kv = np.concatenate([[0] * 3, (V[1:M1 - 2] + V[2:M1 - 1]) / 2, [1] * 3])  # "average"
    nu = N + 2
    A = np.zeros((nu, nu))
    R = np.zeros((nu, M1, 3))
    A[0], R[0] = basis(ku, p, 0.0, nu), Q[0]
    A[1, :2], R[1] = [-1, 1], U[p + 1] / p * (Q[1] - Q[0])
    for r, k in enumerate(range(1, N - 1)):
        A[2 + r], R[2 + r] = basis(ku, p, U[k], nu), Q[k]
    A[N, nu - 2:], R[N] = [-1, 1], (1 - U[nu - p - 4]) / p * (Q[N - 1] - Q[N - 2])
    A[N + 1], R[N + 1] = basis(ku, p, 1.0, nu), Q[N - 1]
    B = np.array([basis(kv, p, v, M1) for v in V])
    P = np.einsum("ab,bjc->ajc", np.linalg.inv(A), R)
    P = np.einsum("ajc,kj->akc", P, np.linalg.inv(B))
    BU = np.array([basis(ku, p, t, nu) for t in np.linspace(0, 1, 12 * N)])
    BV = np.array([basis(kv, p, t, M1) for t in np.linspace(0, 1, 60)])
    return np.einsum("ua,akc,vk->uvc", BU, P, BV).reshape(-1, 3)


def spline_loft_grid(sections, per_span=12, linear_factor=10):
    n = len(sections)
    rows = per_span * n
    dense = linear_factor * rows
    lines = []
    for i in range(sections.shape[1]):
        fits = [vtk.vtkKochanekSpline() for _ in range(3)]
        for f in fits:
            f.SetDefaultTension(0.0)
            f.SetDefaultBias(0.0)
            f.SetDefaultContinuity(0.0)
        for k in range(n):
            for a in range(3):
                fits[a].AddPoint(k, sections[k, i, a])
        t = np.arange(dense) * n / (dense - 1)
        curve = np.array([[f.Evaluate(x) for f in fits] for x in t])
        s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(curve, axis=0), axis=1))])
        at = np.arange(rows) * s[-1] / (rows - 1)
        lines.append(np.array([np.interp(at, s, curve[:, a]) for a in range(3)]).T)
    return np.array(lines).transpose(1, 0, 2).reshape(-1, 3)


def read_surface(vtp, wall_only=False):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(vtp)
    r.Update()
    out = r.GetOutput()
    if wall_only:
        th = vtk.vtkThreshold()
        th.SetInputData(out)
        th.SetInputArrayToProcess(0, 0, 0, 1, "ModelFaceID")
        th.SetLowerThreshold(1)
        th.SetUpperThreshold(1)
        th.Update()
        g = vtk.vtkGeometryFilter()
        g.SetInputData(th.GetOutput())
        g.Update()
        out = g.GetOutput()
    return out


def distances(points, surface):
    loc = vtk.vtkCellLocator()
    loc.SetDataSet(surface)
    loc.BuildLocator()
    cp, cid, sid, d2 = [0.0] * 3, vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
    out = []
    for q in points:
        loc.FindClosestPoint(q, cp, cid, sid, d2)
        out.append(d2.get() ** 0.5)
    return np.array(out)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    contours = read_contours(sys.argv[1])
    sections = aligned_sections(contours)
    radius = np.mean([np.linalg.norm(c - c.mean(0), axis=1).mean() for c in contours])
    targets = [("SimVascular's stored loft", read_surface(sys.argv[2]))] + \
        ([("our lumen wall", read_surface(sys.argv[3], True))] if len(sys.argv) > 3 else [])
    for method, grid in [("spline", spline_loft_grid(sections)), ("nurbs", loft_grid(sections))]:
        for name, surface in targets:
            d = distances(grid, surface)
            print(f"re-implemented {method} loft -> {name}: max {d.max():.2e} cm ({100 * d.max() / radius:.2f} % "
                  f"of the mean radius {radius:.3f} cm), mean {d.mean():.2e} cm")


if __name__ == "__main__":
    main()
