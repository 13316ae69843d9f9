"""A mesh collider's signed distance band (capillary-sdf's `collider` grid) measured against
the mesh it was built from (cases/man-sdf).

  m = measure("man.vdb", "man.off", scale=1.8)     {metric: value}; lengths over dx

The grid is read with pyopenvdb; the mesh (OFF) with numpy and placed as the driver
places it, world = scale·x + offset. Voxel centres are at integer multiples of dx (the
driver's linear transform) and φ is sampled trilinearly from the eight voxels around a
point. Distances are in voxels (over dx) unless the name says otherwise.

  vertex_*            |φ| at the mesh's own vertices, which lie on the surface (exact: 0).
                      Any 1-Lipschitz φ with φ(v) = 0 has a trilinear value at v of at
                      most Σ_c w_c |c − v| ≤ (Σ_c w_c |c − v|²)^½ = dx (Σ_a t_a(1 − t_a))^½
                      ≤ (√3/2) dx (t_a the point's fractions in its cell, w_c the corners'
                      weights); vertex_bound_excess is the largest |φ(v)| less that
                      bound, over dx: ≤ 0 for any distance field (up to float rounding).
  offset_*            at x = v ± d n̂ (n̂ the area-weighted vertex normal, out of the mesh
                      by the sign of its divergence-theorem volume, d = offset_voxels·dx):
                      |φ(x) ∓ d| over dx (median, 95th percentile) where φ's sign is the
                      normal's side, and the fractions where it is not
                      (offset_opposite_side_outside/_inside) — not errors where the mesh
                      overlaps itself (a vertex buried in another part is inside) or two
                      parts are closer than d; exact_* judges the signs.
  exact_*             φ at voxel centres (no interpolation) drawn as the gradient's are,
                      against the signed distance computed here: the distance to the
                      closest of all triangles (bounding spheres prune them, then the exact
                      point–triangle distance), negative where the generalised winding
                      number is above ½ (a part overlapping another is inside: the solid
                      is the union) — the largest |φ − φ_exact| over dx and the fraction of
                      opposite signs.
  gradient_*          |∇φ| by central differences at voxels near points drawn uniformly by
                      area on the mesh, offset along their face normal uniformly within
                      the band less one voxel (the voxel and its six neighbours active):
                      the median and the fraction within 5% of 1 (exact: 1 off the medial
                      axis).
  volume_*            the volume inside φ's zero level set (OpenVDB's mesher, divergence
                      theorem over its polygons) and the mesh's divergence-theorem volume
                      ∫ W dV (W the winding number); a mesh that overlaps itself counts
                      the overlap twice in the second, once in the first.
"""
import math
import pathlib

import numpy as np

CORNERS = np.array([[i >> 2 & 1, i >> 1 & 1, i & 1] for i in range(8)])
FACES6 = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]])


def read_off(path):
    """(points (n, 3), triangles (m, 3)) of an OFF file; polygons split as fans."""
    tokens = [t for line in pathlib.Path(path).read_text().splitlines() for t in line.split("#", 1)[0].split()]
    if not tokens or tokens[0] != "OFF":
        raise ValueError(f"{path}: not a plain OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    pts = np.array(tokens[pos:pos + 3 * nv], dtype=float).reshape(nv, 3)
    pos += 3 * nv
    tris = []
    for _ in range(nf):
        k = int(tokens[pos])
        idx = [int(t) for t in tokens[pos + 1:pos + 1 + k]]
        pos += 1 + k
        tris += [(idx[0], idx[j], idx[j + 1]) for j in range(1, k - 1)]
    return pts, np.array(tris, dtype=np.int64).reshape(-1, 3)


def signed_volume(points, tris, chunk=1 << 20):
    """Σ a·(b × c)/6 over the triangles: the enclosed volume of a closed, outward-oriented
    surface (the integral of its winding number)."""
    total = 0.0
    for s in range(0, len(tris), chunk):       # a million triangles at a time: bounded memory
        a, b, c = (np.asarray(points[tris[s:s + chunk, k]], dtype=float) for k in range(3))
        total += float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum())
    return total / 6.0


def oriented(points, tris):
    """tris wound so that the divergence-theorem volume is positive (normals out)."""
    return tris if signed_volume(points, tris) >= 0 else tris[:, ::-1]


def vertex_normals(points, tris):
    """Unit area-weighted vertex normals: the sum of the incident faces' (b − a) × (c − a)."""
    a, b, c = (points[tris[:, k]] for k in range(3))
    fn = np.cross(b - a, c - a)
    n = np.zeros_like(points)
    for k in range(3):
        np.add.at(n, tris[:, k], fn)
    length = np.linalg.norm(n, axis=1)
    return n / np.where(length > 0, length, 1.0)[:, None], length > 0


class Sampled:
    """A FloatGrid on a linear transform with voxel centres at integer multiples of dx."""

    def __init__(self, grid):
        self.grid = grid
        self.acc = grid.getConstAccessor()
        self.dx = float(grid.transform.voxelSize()[0])
        origin, unit = grid.transform.indexToWorld((0, 0, 0)), grid.transform.indexToWorld((1, 1, 1))
        if max(abs(v) for v in origin) > 1e-9 * self.dx or max(abs(v - self.dx) for v in unit) > 1e-6 * self.dx:
            raise ValueError(f"grid {grid.name}: not a uniform transform with voxel centres at i·dx")

    def values(self, ijk):
        """φ and the active state at integer coordinates (n, 3), one lookup per distinct voxel."""
        ijk = np.asarray(ijk, dtype=np.int64).reshape(-1, 3)
        uniq, inv = np.unique(ijk, axis=0, return_inverse=True)
        vals, act = np.empty(len(uniq)), np.empty(len(uniq), dtype=bool)
        probe = self.acc.probeValue
        for k, c in enumerate(uniq.tolist()):
            vals[k], act[k] = probe(tuple(c))
        inv = inv.reshape(-1)
        return vals[inv], act[inv]

    def trilinear(self, x):
        """(φ at the world points x (n, 3), all eight voxels active, the fractions t (n, 3))."""
        g = np.asarray(x, dtype=float) / self.dx
        i0 = np.floor(g).astype(np.int64)
        t = g - i0
        v, a = self.values(i0[:, None, :] + CORNERS[None])
        v, a = v.reshape(-1, 8), a.reshape(-1, 8)
        w = np.prod(np.where(CORNERS[None] == 1, t[:, None, :], 1.0 - t[:, None, :]), axis=2)
        return (w * v).sum(axis=1), a.all(axis=1), t


def _stats(x, prefix):
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return {f"{prefix}_median": None, f"{prefix}_p95": None, f"{prefix}_max": None}
    return {f"{prefix}_median": float(np.median(x)), f"{prefix}_p95": float(np.percentile(x, 95)),
            f"{prefix}_max": float(x.max())}


def vertex_metrics(s, points):
    phi, active, t = s.trilinear(points)
    err = np.abs(phi) / s.dx
    bound = np.sqrt(np.sum(t * (1 - t), axis=1))          # in dx; 0 at a voxel centre
    out = {"vertices": int(len(points)), "vertex_inactive_fraction": float(1 - active.mean())}
    out.update(_stats(err, "vertex_abs"))
    out["vertex_bound_excess"] = float(np.max(err - bound))
    return out


def offset_metrics(s, points, normals, voxels):
    d = voxels * s.dx
    out = {}
    signs = (+1.0, -1.0)
    phis = [s.trilinear(points + sign * d * normals)[0] for sign in signs]
    wrong = [np.sign(p) != sign for p, sign in zip(phis, signs)]
    err = np.concatenate([np.abs(p - sign * d)[~w] for p, sign, w in zip(phis, signs, wrong)]) / s.dx
    out["offset_voxels"] = float(voxels)
    out["offset_opposite_side_outside"] = float(wrong[0].mean())
    out["offset_opposite_side_inside"] = float(wrong[1].mean())
    st = _stats(err, "offset_error")
    out["offset_error_median"], out["offset_error_p95"] = st["offset_error_median"], st["offset_error_p95"]
    return out


def gradient_metrics(s, points, tris, band, samples, seed):
    rng = np.random.default_rng(seed)
    a, b, c = (points[tris[:, k]] for k in range(3))
    fn = np.cross(b - a, c - a)
    area = np.linalg.norm(fn, axis=1)
    pick = rng.choice(len(tris), size=samples, p=area / area.sum())
    r1, r2 = rng.random(samples), rng.random(samples)
    flip = r1 + r2 > 1
    r1, r2 = np.where(flip, 1 - r1, r1), np.where(flip, 1 - r2, r2)
    x = a[pick] + r1[:, None] * (b - a)[pick] + r2[:, None] * (c - a)[pick]
    reach = (band - 1) * s.dx
    x += (rng.uniform(-reach, reach, samples) / area[pick])[:, None] * fn[pick]
    ijk = np.rint(x / s.dx).astype(np.int64)
    v, act = s.values(ijk[:, None, :] + np.vstack([[0, 0, 0], FACES6])[None])
    v, act = v.reshape(-1, 7), act.reshape(-1, 7)
    keep = act.all(axis=1) & (np.abs(v[:, 0]) < reach)
    grad = np.stack([(v[:, 1] - v[:, 2]), (v[:, 3] - v[:, 4]), (v[:, 5] - v[:, 6])], axis=1) / (2 * s.dx)
    g = np.linalg.norm(grad[keep], axis=1)
    return {"gradient_samples": int(keep.sum()),
            "gradient_median": float(np.median(g)) if g.size else None,
            "gradient_within_5pct": float(np.mean(np.abs(g - 1) <= 0.05)) if g.size else None}, ijk[keep]


def winding_number(x, points, tris, chunk=8):
    """The generalised winding number (Jacobson et al. 2013) at the points x (n, 3): the
    solid angles of all triangles (Van Oosterom–Strackee) over 4π, brute force. 1 inside
    a closed surface, 0 outside, 2 where two parts overlap, ½ on the surface."""
    corners = [[np.ascontiguousarray(points[tris[:, j], k], dtype=float) for k in range(3)] for j in range(3)]
    out = np.empty(len(x))
    for s in range(0, len(x), chunk):        # a few points at a time: the arrays stay in cache
        xs = np.asarray(x[s:s + chunk], dtype=float)
        a, b, c = ([P[k][None, :] - xs[:, k, None] for k in range(3)] for P in corners)
        la, lb, lc = (np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) for v in (a, b, c))
        num = (a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2])
               + a[2] * (b[0] * c[1] - b[1] * c[0]))
        dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]   # noqa: E731
        den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb
        out[s:s + chunk] = np.arctan2(num, den).sum(axis=1) / (2 * np.pi)
    return out


def _segment_distance(x, a, b):
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", x - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
    return np.linalg.norm(x - (a + t[:, None] * ab), axis=1)


def triangle_distance(x, a, b, c):
    """|x − closest point| of the triangles (a, b, c), row by row: the distance to the
    plane where x projects inside the triangle, else to the nearest of its three edges."""
    n = np.cross(b - a, c - a)
    nn = np.maximum(np.einsum("ij,ij->i", n, n), 1e-300)
    h = np.einsum("ij,ij->i", x - a, n) / nn
    p = x - h[:, None] * n                                  # the projection onto the plane
    inside = np.ones(len(x), dtype=bool)
    for u, v in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ij,ij->i", np.cross(v - u, p - u), n) >= 0
    d = np.minimum.reduce([_segment_distance(x, a, b), _segment_distance(x, b, c), _segment_distance(x, c, a)])
    return np.where(inside, np.abs(h) * np.sqrt(nn), d)


def mesh_distance(x, points, tris):
    """The exact unsigned distance from each point x to the mesh, over every triangle
    that a bounding sphere does not rule out (centroid o, radius r: the distance is at
    least |x − o| − r, and at most the distance to the nearest vertex)."""
    A, B, C = (points[tris[:, k]] for k in range(3))
    o = (A + B + C) / 3
    r = np.sqrt(np.max([np.einsum("ij,ij->i", P - o, P - o) for P in (A, B, C)], axis=0))
    out = np.empty(len(x))
    for i, xi in enumerate(np.asarray(x, dtype=float)):
        upper = np.sqrt(np.min(np.einsum("ij,ij->i", points - xi, points - xi)))
        cand = np.nonzero(np.linalg.norm(o - xi, axis=1) - r <= upper)[0]
        out[i] = triangle_distance(np.broadcast_to(xi, (len(cand), 3)), A[cand], B[cand], C[cand]).min()
    return out


def reference_metrics(s, ijk, points, tris):
    """φ at voxel centres ijk (their values, no interpolation) against the exact signed
    distance computed here: brute-force distance to the mesh, negative where the winding
    number is above ½ (a part overlapping another is inside: the union is the solid)."""
    x = np.asarray(ijk, dtype=float) * s.dx
    phi, _ = s.values(ijk)
    w = winding_number(x, points, tris)
    exact = np.where(w > 0.5, -1.0, 1.0) * mesh_distance(x, points, tris)
    wrong = np.sign(phi) != np.sign(exact)
    return {"exact_samples": int(len(x)), "exact_wrong_sign": float(wrong.mean()),
            "exact_error_max": float(np.max(np.abs(phi - exact)) / s.dx)}


def level_set_volume(grid):
    """The volume inside the zero level set: OpenVDB's mesher (adaptivity 0), the
    divergence theorem over its triangles and quads (wound as it returns them, their sum
    is minus the volume of the negative side: tests/verify checks it on a sphere)."""
    pts, tris, quads = grid.convertToPolygons(0.0, 0.0)
    t, q = np.asarray(tris).reshape(-1, 3), np.asarray(quads).reshape(-1, 4)
    return -(signed_volume(pts, t) + signed_volume(pts, q[:, [0, 1, 2]]) + signed_volume(pts, q[:, [0, 2, 3]]))


def measure(vdb_path, mesh_path, scale=1.0, offset=(0, 0, 0), grid="collider", offset_voxels=1.0,
            samples=20000, exact=2000, seed=1, volume=True):
    """The metrics above of the FloatGrid `grid` in vdb_path against the OFF mesh_path
    placed at scale·x + offset: `samples` gradient voxels (the first `exact` of them
    against the brute-force distance), a fixed seed so a run repeats."""
    import pyopenvdb as vdb
    g = vdb.read(str(vdb_path), grid)
    s = Sampled(g)
    band = float(g.background) / s.dx
    pts, tris = read_off(mesh_path)
    pts = scale * pts + np.asarray(offset, dtype=float)
    tris = oriented(pts, tris)
    normals, ok = vertex_normals(pts, tris)
    out = {"dx": s.dx, "band_voxels": band, "active_voxels": int(g.activeVoxelCount()),
           "triangles": int(len(tris))}
    out.update(vertex_metrics(s, pts))
    out.update(offset_metrics(s, pts[ok], normals[ok], offset_voxels))
    grad, voxels = gradient_metrics(s, pts, tris, band, samples, seed)
    out.update(grad)
    if exact:
        out.update(reference_metrics(s, voxels[:exact], pts, tris))
    if volume:
        vm, vl = signed_volume(pts, tris), level_set_volume(g)
        out.update(volume_mesh=vm, volume_level_set=vl, volume_relative=vl / vm - 1)
    out["finite"] = all(v is None or not isinstance(v, float) or math.isfinite(v) for v in out.values())
    return out
