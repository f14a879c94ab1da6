"""Compiled inner loops: the sequential tree walks that decode a shape-space point, and the
in-place rigid move of the frames they decode.

Everything that does not depend on t is prepared by the morph objects in numpy; these
kernels only run the walks, which are inherently sequential (each placement needs its
parent's). They are compiled by numba once per machine (`cache=True`), not per request.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_EPS = 1e-300


@njit(cache=True)
def skeleton_frames(times, root0, root1, len0, len1, axis, angle, dir_a, dir_tangent, dir_theta, bones, bone_parent,
                    root, mats, center0, shift):
    """Joint positions (T, n, 3) for each time: turn each bone by its part's rotation, SLERPed
    (angle t * angle[i] about the unit axis[i]), applied to the SLERP of what is left of the bone
    (tangent form: dir_a, dir_tangent, dir_theta), lerp lengths and root, add bones in depth-first
    order, then apply the per-time rigid motion (`shapespace.skeleton`, `shapespace.rigid_parts`).

    bones (b,) child joints in depth-first order, bone_parent (b,) their parents;
    mats (T, 3, 3) and shift (T, 3): x -> mats[t] (x - center0) + shift[t].
    """
    n_t = times.shape[0]
    n_b = bones.shape[0]
    n = n_b + 1
    out = np.empty((n_t, n, 3))
    local = np.empty((n, 3))
    v = np.empty(3)
    for k in range(n_t):
        t = times[k]
        for c in range(3):
            local[root, c] = (1.0 - t) * root0[c] + t * root1[c]
        for i in range(n_b):
            length = (1.0 - t) * len0[i] + t * len1[i]
            ang = t * dir_theta[i]
            ca = np.cos(ang)
            sa = np.sin(ang)
            for c in range(3):
                v[c] = ca * dir_a[i, c] + sa * dir_tangent[i, c]
            # Rodrigues: v cos p + (u x v) sin p + u (u . v)(1 - cos p), u the part's axis, p = t * angle
            p = t * angle[i]
            cp = np.cos(p)
            sp = np.sin(p)
            ux, uy, uz = axis[i, 0], axis[i, 1], axis[i, 2]
            dot = (ux * v[0] + uy * v[1] + uz * v[2]) * (1.0 - cp)
            rx = v[0] * cp + (uy * v[2] - uz * v[1]) * sp + ux * dot
            ry = v[1] * cp + (uz * v[0] - ux * v[2]) * sp + uy * dot
            rz = v[2] * cp + (ux * v[1] - uy * v[0]) * sp + uz * dot
            j = bones[i]
            q = bone_parent[i]
            local[j, 0] = local[q, 0] + length * rx
            local[j, 1] = local[q, 1] + length * ry
            local[j, 2] = local[q, 2] + length * rz
        m = mats[k]
        for j in range(n):
            x = local[j, 0] - center0[0]
            y = local[j, 1] - center0[1]
            z = local[j, 2] - center0[2]
            for c in range(3):
                out[k, j, c] = m[c, 0] * x + m[c, 1] * y + m[c, 2] * z + shift[k, c]
    return out


@njit(cache=True, inline="always")
def _apex(px, py, pz, qx, qy, qz, luw, lux, lwx, nx, ny, nz):
    """Third vertex x of a triangle (u, w, x) with u at p, w at q, target lengths |uw| = luw,
    |ux| = lux, |wx| = lwx and target unit normal n (right-hand rule over u, w, x)."""
    ex = qx - px
    ey = qy - py
    ez = qz - pz
    d = np.sqrt(ex * ex + ey * ey + ez * ez)
    if d < _EPS:
        ex, ey, ez = 1.0, 0.0, 0.0
    else:
        ex /= d
        ey /= d
        ez /= d
    s = (lux * lux - lwx * lwx + luw * luw) / (2.0 * luw) if luw > _EPS else 0.0
    h2 = lux * lux - s * s
    h = np.sqrt(h2) if h2 > 0.0 else 0.0
    dot = nx * ex + ny * ey + nz * ez
    mx = nx - dot * ex
    my = ny - dot * ey
    mz = nz - dot * ez
    mn = np.sqrt(mx * mx + my * my + mz * mz)
    if mn < 1e-12:
        ax, ay, az = abs(ex), abs(ey), abs(ez)
        if ax <= ay and ax <= az:
            mx, my, mz = 0.0, -ez, ey
        elif ay <= az:
            mx, my, mz = ez, 0.0, -ex
        else:
            mx, my, mz = -ey, ex, 0.0
        mn = np.sqrt(mx * mx + my * my + mz * mz)
    mx /= mn
    my /= mn
    mz /= mn
    # in-plane perpendicular: m x e, so that e x (x - p) points along n
    vx = my * ez - mz * ey
    vy = mz * ex - mx * ez
    vz = mx * ey - my * ex
    return px + s * ex + h * vx, py + s * ey + h * vy, pz + s * ez + h * vz


@njit(cache=True)
def walk_averaging(n, root_u, root_w, root_pos, root_dir, root_len, comp_start,
                   arc_u, arc_w, arc_x, arc_face, arc_euw, arc_eux, arc_ewx, lengths, normals, k_max):
    """The averaging algorithm (paper Section 6) with a budget of k_max candidates.

    For each component c: its first vertex root_u[c] at root_pos[c], the second root_w[c] at
    root_pos[c] + root_len[c] root_dir[c]; then the arcs comp_start[c]:comp_start[c+1] in
    depth-first order, the first being the root face's own third vertex. Each arc places
    vertex arc_x from arc_u and arc_w: the most recent candidate of whichever of the two was
    updated more recently, paired with up to k_max most recent candidates of the other.
    Returns (sums (n, 3), counts (n,)): the mean of every candidate computed is sums/counts.
    """
    ring = np.zeros((n, k_max, 3))
    total = np.zeros(n, dtype=np.int64)
    stamp = np.zeros(n, dtype=np.int64)
    sums = np.zeros((n, 3))
    clock = 0
    n_comp = root_u.shape[0]
    for c in range(n_comp):
        u = root_u[c]
        w = root_w[c]
        for v, scale in ((u, 0.0), (w, root_len[c])):
            slot = total[v] % k_max
            for k in range(3):
                val = root_pos[c, k] + scale * root_dir[c, k]
                ring[v, slot, k] = val
                sums[v, k] += val
            total[v] += 1
            clock += 1
            stamp[v] = clock
        for a in range(comp_start[c], comp_start[c + 1]):
            u = arc_u[a]
            w = arc_w[a]
            x = arc_x[a]
            f = arc_face[a]
            luw = lengths[arc_euw[a]]
            lux = lengths[arc_eux[a]]
            lwx = lengths[arc_ewx[a]]
            nx, ny, nz = normals[f, 0], normals[f, 1], normals[f, 2]
            u_newer = stamp[u] >= stamp[w]
            newer = u if u_newer else w
            older = w if u_newer else u
            ns = (total[newer] - 1) % k_max
            m = min(total[older], k_max)
            for r in range(m):
                os_ = (total[older] - 1 - r) % k_max
                if u_newer:
                    px, py, pz = ring[u, ns, 0], ring[u, ns, 1], ring[u, ns, 2]
                    qx, qy, qz = ring[w, os_, 0], ring[w, os_, 1], ring[w, os_, 2]
                else:
                    px, py, pz = ring[u, os_, 0], ring[u, os_, 1], ring[u, os_, 2]
                    qx, qy, qz = ring[w, ns, 0], ring[w, ns, 1], ring[w, ns, 2]
                xx, xy, xz = _apex(px, py, pz, qx, qy, qz, luw, lux, lwx, nx, ny, nz)
                slot = total[x] % k_max
                ring[x, slot, 0] = xx
                ring[x, slot, 1] = xy
                ring[x, slot, 2] = xz
                sums[x, 0] += xx
                sums[x, 1] += xy
                sums[x, 2] += xz
                total[x] += 1
            clock += 1
            stamp[x] = clock
    return sums, total


@njit(cache=True)
def walk_exponential(n, root_u, root_w, root_pos, root_dir, root_len, comp_start,
                     arc_u, arc_w, arc_x, arc_face, arc_euw, arc_eux, arc_ewx, lengths, normals, offsets):
    """The exponential algorithm (paper Section 5): every arc pairs all candidates of its two
    shared vertices. offsets (n + 1,) are the prefix sums of each vertex's final candidate
    count (computed beforehand from the topology alone, to enforce the budget).
    Returns (sums (n, 3), counts (n,)).
    """
    pool = np.empty((offsets[n], 3))
    fill = np.zeros(n, dtype=np.int64)
    n_comp = root_u.shape[0]
    for c in range(n_comp):
        u = root_u[c]
        w = root_w[c]
        for v, scale in ((u, 0.0), (w, root_len[c])):
            slot = offsets[v] + fill[v]
            for k in range(3):
                pool[slot, k] = root_pos[c, k] + scale * root_dir[c, k]
            fill[v] += 1
        for a in range(comp_start[c], comp_start[c + 1]):
            u = arc_u[a]
            w = arc_w[a]
            x = arc_x[a]
            f = arc_face[a]
            luw = lengths[arc_euw[a]]
            lux = lengths[arc_eux[a]]
            lwx = lengths[arc_ewx[a]]
            nx, ny, nz = normals[f, 0], normals[f, 1], normals[f, 2]
            nu = fill[u]
            nw = fill[w]
            for i in range(nu):
                pu = offsets[u] + i
                for j in range(nw):
                    pw = offsets[w] + j
                    xx, xy, xz = _apex(pool[pu, 0], pool[pu, 1], pool[pu, 2], pool[pw, 0], pool[pw, 1], pool[pw, 2],
                                       luw, lux, lwx, nx, ny, nz)
                    slot = offsets[x] + fill[x]
                    pool[slot, 0] = xx
                    pool[slot, 1] = xy
                    pool[slot, 2] = xz
                    fill[x] += 1
    sums = np.zeros((n, 3))
    for v in range(n):
        for i in range(fill[v]):
            for k in range(3):
                sums[v, k] += pool[offsets[v] + i, k]
    return sums, fill


@njit(cache=True)
def fit_rest_edges(current, rest, normals):
    """Local step of the refinement: for each face, the edge vectors (m, 3, 3) of its rest
    triangle (m, 3, 2) rotated in-plane to best fit the current triangle (m, 3, 3) (2-D
    Procrustes in the current face's plane; the target normal (m, 3) stands in for the
    plane of a degenerate current face). Row k is corner k -> corner k + 1."""
    m = current.shape[0]
    out = np.empty((m, 3, 3))
    for f in range(m):
        ax = current[f, 1, 0] - current[f, 0, 0]
        ay = current[f, 1, 1] - current[f, 0, 1]
        az = current[f, 1, 2] - current[f, 0, 2]
        bx = current[f, 2, 0] - current[f, 0, 0]
        by = current[f, 2, 1] - current[f, 0, 1]
        bz = current[f, 2, 2] - current[f, 0, 2]
        nx = ay * bz - az * by
        ny = az * bx - ax * bz
        nz = ax * by - ay * bx
        nn = np.sqrt(nx * nx + ny * ny + nz * nz)
        if nn > 1e-300:
            nx /= nn
            ny /= nn
            nz /= nn
        else:
            nx, ny, nz = normals[f, 0], normals[f, 1], normals[f, 2]
        d = ax * nx + ay * ny + az * nz
        ex, ey, ez = ax - d * nx, ay - d * ny, az - d * nz
        en = np.sqrt(ex * ex + ey * ey + ez * ez)
        if en < 1e-300:
            ex, ey, ez = 1.0, 0.0, 0.0
            en = 1.0
        ex /= en
        ey /= en
        ez /= en
        fx = ny * ez - nz * ey
        fy = nz * ex - nx * ez
        fz = nx * ey - ny * ex
        cx = (current[f, 0, 0] + current[f, 1, 0] + current[f, 2, 0]) / 3.0
        cy = (current[f, 0, 1] + current[f, 1, 1] + current[f, 2, 1]) / 3.0
        cz = (current[f, 0, 2] + current[f, 1, 2] + current[f, 2, 2]) / 3.0
        rx = (rest[f, 0, 0] + rest[f, 1, 0] + rest[f, 2, 0]) / 3.0
        ry = (rest[f, 0, 1] + rest[f, 1, 1] + rest[f, 2, 1]) / 3.0
        sc = 0.0
        sd = 0.0
        for k in range(3):
            px = current[f, k, 0] - cx
            py = current[f, k, 1] - cy
            pz = current[f, k, 2] - cz
            qx = px * ex + py * ey + pz * ez
            qy = px * fx + py * fy + pz * fz
            ux = rest[f, k, 0] - rx
            uy = rest[f, k, 1] - ry
            sc += ux * qy - uy * qx
            sd += ux * qx + uy * qy
        theta = np.arctan2(sc, sd)
        c = np.cos(theta)
        s = np.sin(theta)
        for k in range(3):
            k1 = (k + 1) % 3
            dx = rest[f, k1, 0] - rest[f, k, 0]
            dy = rest[f, k1, 1] - rest[f, k, 1]
            gx = c * dx - s * dy
            gy = s * dx + c * dy
            out[f, k, 0] = gx * ex + gy * fx
            out[f, k, 1] = gx * ey + gy * fy
            out[f, k, 2] = gx * ez + gy * fz
    return out


@njit(cache=True)
def _rare_apex(px, py, pz, qx, qy, qz, luw, lux, lwx, nx, ny, nz):
    """`_apex` as a call of its own, for the walk's rare branch: inlined, its code slowed the
    walk's loop by a quarter."""
    return _apex(px, py, pz, qx, qy, qz, luw, lux, lwx, nx, ny, nz)


@njit(cache=True, nogil=True)
def walk_tree(root_pos, root_dir, root_normal, root_len, comp_start, parent_arc, arc_cu, arc_cw, arc_cx,
              parent_cu, parent_cw, arc_euw, arc_eux, arc_ewx, lengths, angles, arc_local, rhs, sums):
    """Place every tree face on its own, each child turned from its parent about their shared
    edge by its interpolated dihedral angle (the face's normal turns with the face), into rows
    in walk order (a parent's row parent_arc[a], -1 at a root), so that memory is read and
    written in sequence.

    Each child copies the shared edge u, w from its parent's placement (slots parent_cu/cw
    there, arc_cu/cw here) and adds its third corner x (slot arc_cx) from the lengths (E,) of
    its edges arc_euw/eux/ewx. Its normal is the parent's normal (made perpendicular to the
    placed shared edge e = w - u) turned about e by angles[a], the signed angle from the
    parent's normal to the child's. The first arc of each component is its root face, placed
    from root_pos, root_dir and root_normal (C, 3; the direction and the normal unit and
    perpendicular) and root_len (C,). With e and n unit and perpendicular the apex is placed
    straight from them (`_apex` normalises both again, a third slower); a child whose shared
    edge has collapsed has no e and goes through `_apex`.

    For the least-squares fit, arc_local (A, 3) gives each face's vertices in the solver's
    numbering and each placed face's edge vectors are added to rhs (nu, 3) and its corners to
    sums (nu, 3) as it is placed (`LeastSquaresSolver.prepare` does the same for placements in face
    order); an arc_local with no rows adds nothing.
    Returns (corners (A, 3, 3), normals (A, 3)) in walk order."""
    n_arcs = parent_arc.shape[0]
    fit = arc_local.shape[0] > 0
    corners = np.empty((n_arcs, 3, 3))
    normals = np.empty((n_arcs, 3))
    for c in range(root_pos.shape[0]):
        for a in range(comp_start[c], comp_start[c + 1]):
            p = parent_arc[a]
            cu, cw, cx = arc_cu[a], arc_cw[a], arc_cx[a]
            collapsed = False
            if p < 0:
                for k in range(3):
                    corners[a, cu, k] = root_pos[c, k]
                    corners[a, cw, k] = root_pos[c, k] + root_len[c] * root_dir[c, k]
                ex, ey, ez = root_dir[c, 0], root_dir[c, 1], root_dir[c, 2]
                nx, ny, nz = root_normal[c, 0], root_normal[c, 1], root_normal[c, 2]
            else:
                pu, pw = parent_cu[a], parent_cw[a]
                for k in range(3):
                    corners[a, cu, k] = corners[p, pu, k]
                    corners[a, cw, k] = corners[p, pw, k]
                ex = corners[a, cw, 0] - corners[a, cu, 0]
                ey = corners[a, cw, 1] - corners[a, cu, 1]
                ez = corners[a, cw, 2] - corners[a, cu, 2]
                d = np.sqrt(ex * ex + ey * ey + ez * ez)
                nx, ny, nz = normals[p, 0], normals[p, 1], normals[p, 2]
                # a collapsed shared edge has no axis: the child keeps the parent's normal
                collapsed = d <= _EPS
                if not collapsed:
                    ex /= d
                    ey /= d
                    ez /= d
                    dot = nx * ex + ny * ey + nz * ez
                    mx, my, mz = nx - dot * ex, ny - dot * ey, nz - dot * ez
                    mn = np.sqrt(mx * mx + my * my + mz * mz)
                    if mn > 1e-12:
                        nx, ny, nz = mx / mn, my / mn, mz / mn
                    ca = np.cos(angles[a])
                    sa = np.sin(angles[a])
                    # turn the parent's normal about e: cos(phi) n + sin(phi) e x n
                    nx, ny, nz = (ca * nx + sa * (ey * nz - ez * ny), ca * ny + sa * (ez * nx - ex * nz),
                                  ca * nz + sa * (ex * ny - ey * nx))
            normals[a, 0] = nx
            normals[a, 1] = ny
            normals[a, 2] = nz
            luw, lux, lwx = lengths[arc_euw[a]], lengths[arc_eux[a]], lengths[arc_ewx[a]]
            if collapsed:
                xx, xy, xz = _rare_apex(corners[a, cu, 0], corners[a, cu, 1], corners[a, cu, 2],
                                        corners[a, cw, 0], corners[a, cw, 1], corners[a, cw, 2], luw, lux, lwx,
                                        nx, ny, nz)
            else:
                # s along e from u, h along the in-plane perpendicular n x e (so that e x (x - u)
                # points along n)
                s = (lux * lux - lwx * lwx + luw * luw) / (2.0 * luw) if luw > _EPS else 0.0
                h2 = lux * lux - s * s
                h = np.sqrt(h2) if h2 > 0.0 else 0.0
                xx = corners[a, cu, 0] + s * ex + h * (ny * ez - nz * ey)
                xy = corners[a, cu, 1] + s * ey + h * (nz * ex - nx * ez)
                xz = corners[a, cu, 2] + s * ez + h * (nx * ey - ny * ex)
            corners[a, cx, 0] = xx
            corners[a, cx, 1] = xy
            corners[a, cx, 2] = xz
            if fit:
                for corner in range(3):
                    following = corner + 1 if corner < 2 else 0
                    tail = arc_local[a, corner]
                    head = arc_local[a, following]
                    for k in range(3):
                        g = corners[a, following, k] - corners[a, corner, k]
                        rhs[head, k] += g
                        rhs[tail, k] -= g
                        sums[tail, k] += corners[a, corner, k]
    return corners, normals


@njit(cache=True, nogil=True)
def face_shading(faces, vertices):
    """(unit normals (m, 3), doubled areas (m,), the sum of squared edge lengths) of faces
    (m, 3) int64 over vertices (n, 3): the right-hand cross product (v1 - v0) x (v2 - v0), its
    length, and each face's three squared edges v0 -> v1 -> v2 -> v0 added in turn (shared
    edges once per face); a zero-area face's normal
    stays zero. One pass, where numpy's gathers, cross product and norm take six."""
    m = faces.shape[0]
    normals = np.empty((m, 3))
    area2 = np.empty(m)
    total = 0.0
    for f in range(m):
        i, j, k = faces[f, 0], faces[f, 1], faces[f, 2]
        ax = vertices[j, 0] - vertices[i, 0]
        ay = vertices[j, 1] - vertices[i, 1]
        az = vertices[j, 2] - vertices[i, 2]
        bx = vertices[k, 0] - vertices[i, 0]
        by = vertices[k, 1] - vertices[i, 1]
        bz = vertices[k, 2] - vertices[i, 2]
        dx = vertices[k, 0] - vertices[j, 0]
        dy = vertices[k, 1] - vertices[j, 1]
        dz = vertices[k, 2] - vertices[j, 2]
        total += ax * ax
        total += ay * ay
        total += az * az
        total += dx * dx
        total += dy * dy
        total += dz * dz
        total += bx * bx  # (v0 - v2)^2, the same number
        total += by * by
        total += bz * bz
        cx = ay * bz - az * by
        cy = az * bx - ax * bz
        cz = ax * by - ay * bx
        n = np.sqrt(cx * cx + cy * cy + cz * cz)
        area2[f] = n
        s = n if n > _EPS else 1.0
        normals[f, 0] = cx / s
        normals[f, 1] = cy / s
        normals[f, 2] = cz / s
    return normals, area2, total


@njit(cache=True, nogil=True)
def edge_hinge_angles(arcs, arc_edges, edges, normals, pose, out):
    """Per dual arc (arcs (a, 2) faces, across edge arc_edges (a,)), into out[edge] (out (E,)):
    the signed angle in (-pi, pi] of the rotation about the edge from edges[e, 0] to
    edges[e, 1] (pose (n, 3)) that takes the lower-numbered face's unit normal to the other's
    (normals (m, 3)). Pose-dependent but tree-free, so it runs beside the spanning forest;
    `tree_hinge_angles` gives each tree arc its angle from these."""
    for a in range(arcs.shape[0]):
        f, g = arcs[a, 0], arcs[a, 1]
        lo, hi = (f, g) if f < g else (g, f)
        e = arc_edges[a]
        u, w = edges[e, 0], edges[e, 1]
        ex = pose[w, 0] - pose[u, 0]
        ey = pose[w, 1] - pose[u, 1]
        ez = pose[w, 2] - pose[u, 2]
        d = np.sqrt(ex * ex + ey * ey + ez * ez)
        if d > _EPS:
            ex /= d
            ey /= d
            ez /= d
        else:  # a collapsed shared edge: no axis, the angle's sine is 0
            ex = ey = ez = 0.0
        px, py, pz = normals[lo, 0], normals[lo, 1], normals[lo, 2]
        cx, cy, cz = normals[hi, 0], normals[hi, 1], normals[hi, 2]
        sine = (py * cz - pz * cy) * ex + (pz * cx - px * cz) * ey + (px * cy - py * cx) * ez
        out[e] = np.arctan2(sine, px * cx + py * cy + pz * cz)


@njit(cache=True, nogil=True)
def renumbered_rows(numbers, faces, rows):
    """numbers[faces[rows]] (k, 3) for faces (m, 3) int64 and rows (k,): one pass, where numpy
    gathers the rows and then the numbers."""
    out = np.empty((rows.shape[0], 3), dtype=np.int64)
    for r in range(rows.shape[0]):
        f = rows[r]
        for c in range(3):
            out[r, c] = numbers[faces[f, c]]
    return out


@njit(cache=True, nogil=True)
def hinge_motion(edge_angles0, edge_angles1, edges, arc_face, arc_parent, arc_u, arc_euw, angle0, change,
                 start, stop):
    """Per tree arc a in start..stop - 1, into angle0[a] and change[a]: the signed angle in pose0
    of the rotation about the shared edge u -> w that takes the parent face's unit normal to the
    child's, in (-pi, pi], and its change to pose1 the shorter way round, in [-pi, pi); 0 and 0
    at the root arcs (arc_parent < 0), which the outputs must hold already.

    Each angle is its edge's in `edge_angles0` / `edge_angles1` (`edge_hinge_angles`), negated
    once for a parent numbered above its child and once for u not the edge's first vertex:
    exact, as negation is (the cross product and the axis change sign, and atan2 is odd in its
    first argument). The change is numpy's mod(a1 - a0 + pi, 2 pi) - pi, to the bit (fmod is
    exact; a remainder below 0 takes 2 pi, one of 0 is +0)."""
    turn = 2.0 * np.pi
    for a in range(start, stop):
        p = arc_parent[a]
        if p < 0:
            continue
        e = arc_euw[a]
        a0, a1 = edge_angles0[e], edge_angles1[e]
        if p > arc_face[a]:
            a0, a1 = -a0, -a1
        if arc_u[a] != edges[e, 0]:
            a0, a1 = -a0, -a1
        angle0[a] = a0
        rest = np.fmod(a1 - a0 + np.pi, turn)
        if rest != 0.0:
            if rest < 0.0:
                rest += turn
        else:
            rest = 0.0
        change[a] = rest - np.pi


@njit(cache=True, nogil=True)
def arc_angle_changes(arcs, normals0, normals1, out, start, stop):
    """Per arc a in start..stop - 1 (arcs (a, 2) faces), into out[a]: |the unsigned angle between
    its two faces' unit normals in normals0 (m, 3) - the same in normals1|, both poses in one
    pass over the arcs; two threads may fill two ranges at once."""
    for a in range(start, stop):
        f, g = arcs[a, 0], arcs[a, 1]
        out[a] = abs(_unsigned_angle(normals0, f, g) - _unsigned_angle(normals1, f, g))


@njit(cache=True, nogil=True, inline="always")
def _unsigned_angle(normals, f, g):
    ax, ay, az = normals[f, 0], normals[f, 1], normals[f, 2]
    bx, by, bz = normals[g, 0], normals[g, 1], normals[g, 2]
    cx = ay * bz - az * by
    cy = az * bx - ax * bz
    cz = ax * by - ay * bx
    return np.arctan2(np.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz)


@njit(cache=True, nogil=True)
def cross_covariance(pose0, pose1, weights, center0, center1):
    """The weighted cross-covariance (3, 3) sum_i w_i (pose0_i - center0) (pose1_i - center1)^T of
    two (n, 3) poses, in one pass (without the (n, 3) differences): Kabsch's matrix, whose SVD
    gives the best rotation of pose1 onto pose0 (`RigidAlignment.fit`)."""
    out = np.zeros((3, 3))
    for i in range(pose0.shape[0]):
        w = weights[i]
        a0, a1, a2 = pose0[i, 0] - center0[0], pose0[i, 1] - center0[1], pose0[i, 2] - center0[2]
        b0, b1, b2 = w * (pose1[i, 0] - center1[0]), w * (pose1[i, 1] - center1[1]), w * (pose1[i, 2] - center1[2])
        out[0, 0] += a0 * b0
        out[0, 1] += a0 * b1
        out[0, 2] += a0 * b2
        out[1, 0] += a1 * b0
        out[1, 1] += a1 * b1
        out[1, 2] += a1 * b2
        out[2, 0] += a2 * b0
        out[2, 1] += a2 * b1
        out[2, 2] += a2 * b2
    return out


@njit(cache=True, nogil=True)
def rigid_move(frames, mats, center, shift):
    """frames (T, n, 3) moved by x -> mats[k] (x - center) + shift[k] (mats (T, 3, 3), center (3,),
    shift (T, 3)): numpy's stacked 3 x 3 products are ten times slower at 166,000 points."""
    n_t, n = frames.shape[0], frames.shape[1]
    out = np.empty((n_t, n, 3))
    for k in range(n_t):
        m = mats[k]
        for i in range(n):
            x = frames[k, i, 0] - center[0]
            y = frames[k, i, 1] - center[1]
            z = frames[k, i, 2] - center[2]
            for r in range(3):
                out[k, i, r] = m[r, 0] * x + m[r, 1] * y + m[r, 2] * z + shift[k, r]
    return out


@njit(cache=True, nogil=True)
def walk_schedule(faces, face_edges, order, parent, position, out, start, stop):
    """Per tree arc a in start..stop - 1 of depth-first `order` (root faces have parent -1), into
    the columns of out (13, A) int64: the parent face (-1 at a root); the corner slots (cu, cw,
    cx) in the child face of the shared vertices u, w and of the placed vertex x (a root face
    places corner 2 from the edge of corners 0, 1); the slots (pu, pw) of u and w in the parent
    face (a root: in itself); the vertices u, w, x; the edges u-w, u-x, w-x (the child's edges
    opposite x, w and u); and the parent's arc, its face's `position` (m,) in the order (-1 at a
    root). The shared edge is the child's first edge that the parent also has; u follows x in the
    child's corner order. Rows: (parent, cu, cw, cx, pu, pw, u, w, x, e_uw, e_ux, e_wx,
    parent arc). Arcs are independent, so two threads may fill two ranges at once."""
    for a in range(start, stop):
        f = order[a]
        p = parent[f]
        cx = 2
        if p >= 0:
            cx = 0
            found = False
            for c in range(3):
                for d in range(3):
                    if face_edges[f, c] == face_edges[p, d]:
                        cx = c
                        found = True
                        break
                if found:
                    break
        cu = (cx + 1) % 3
        cw = (cx + 2) % 3
        q = p if p >= 0 else f
        pu = 0
        pw = 0
        for d in range(3):
            if faces[q, d] == faces[f, cu]:
                pu = d
                break
        for d in range(3):
            if faces[q, d] == faces[f, cw]:
                pw = d
                break
        out[0, a] = p if p >= 0 else -1
        out[1, a] = cu
        out[2, a] = cw
        out[3, a] = cx
        out[4, a] = pu
        out[5, a] = pw
        out[6, a] = faces[f, cu]
        out[7, a] = faces[f, cw]
        out[8, a] = faces[f, cx]
        out[9, a] = face_edges[f, cx]
        out[10, a] = face_edges[f, cw]
        out[11, a] = face_edges[f, cu]
        out[12, a] = position[p] if p >= 0 else -1


@njit(cache=True, nogil=True)
def _stable_argsort(values):
    """np.argsort(values, kind="stable") of int64 values (n,) by a bottom-up merge sort, for the
    kernels' rare long runs (a fan's centre, many equal hashes): numba's own sorts took seconds
    to compile, for code that almost never runs."""
    n = values.shape[0]
    order = np.arange(n)
    spare = np.empty(n, dtype=np.int64)
    width = 1
    while width < n:
        for lo in range(0, n, 2 * width):
            mid = min(lo + width, n)
            hi = min(lo + 2 * width, n)
            i, j, k = lo, mid, lo
            while i < mid and j < hi:
                if values[order[j]] < values[order[i]]:  # equal values keep their order
                    spare[k] = order[j]
                    j += 1
                else:
                    spare[k] = order[i]
                    i += 1
                k += 1
            while i < mid:
                spare[k] = order[i]
                i += 1
                k += 1
            while j < hi:
                spare[k] = order[j]
                j += 1
                k += 1
        order, spare = spare, order
        width *= 2
    return order


@njit(cache=True, nogil=True)
def _sort_run(values, s, e):
    """Sort values[s:e] (int64) in place: by insertion when the run is short (a vertex's few
    neighbours, a bucket of about six edges), by `_stable_argsort` when long (a fan's centre),
    so that no input costs more than n log n."""
    if e - s > 32:
        run = values[s:e].copy()
        order = _stable_argsort(run)
        for i in range(order.shape[0]):  # a loop: a slice assignment compiles seconds of error formatting
            values[s + i] = run[order[i]]
        return
    for i in range(s + 1, e):
        x = values[i]
        j = i - 1
        while j >= s and values[j] > x:
            values[j + 1] = values[j]
            j -= 1
        values[j + 1] = x


@njit(cache=True, nogil=True)
def _stable_order(values):
    """np.argsort(values, kind="stable") of finite values >= 0 (n,): their bits order as the
    numbers do when none is negative (`stable_order`)."""
    return stable_order(values.view(np.uint64))


@njit(cache=True, nogil=True)
def stable_order(keys):
    """np.argsort(keys, kind="stable") of uint64 keys (n,) by an LSD radix sort, 11 bits a pass,
    of the keys less their minimum (the same order); a pass whose digit is the same for every
    key is skipped: the leading bits the keys share (the exponent's, for weights within one
    binade or two: 5 passes, not 6, for the forest's weights in [1, 1 + pi])."""
    n = keys.shape[0]
    order = np.arange(n)
    low = keys[0] if n else np.uint64(0)
    for i in range(n):
        if keys[i] < low:
            low = keys[i]
    sorted_keys = keys - low
    spare_order = np.empty(n, dtype=np.int64)
    spare_keys = np.empty(n, dtype=np.uint64)
    count = np.empty(2049, dtype=np.int64)
    for shift in range(0, 64, 11):
        for b in range(2049):
            count[b] = 0
        for i in range(n):
            count[((sorted_keys[i] >> shift) & 2047) + 1] += 1
        if n == 0 or count[((sorted_keys[0] >> shift) & 2047) + 1] == n:
            continue
        for b in range(2048):
            count[b + 1] += count[b]
        for i in range(n):
            digit = (sorted_keys[i] >> shift) & 2047
            spare_order[count[digit]] = order[i]
            spare_keys[count[digit]] = sorted_keys[i]
            count[digit] += 1
        order, spare_order = spare_order, order
        sorted_keys, spare_keys = spare_keys, sorted_keys
    return order


@njit(cache=True, nogil=True)
def _find(root, x):
    while root[x] != x:
        root[x] = root[root[x]]
        x = root[x]
    return x


@njit(cache=True, nogil=True)
def arc_entries(rows, cols, n):
    """The arcs rows -> cols (a,) of an undirected graph on n nodes in scipy's CSR order, the
    pose-independent half of its minimum spanning forest (`entry_forest` the other): (by_row (a,),
    entry_start (k + 1,), entry_row (k,), entry_col (k,)). by_row lists the arcs by row, then by
    column, ties in input order; equal (row, col) pairs make one entry, entry e holding the arcs
    by_row[entry_start[e]:entry_start[e + 1]].

    Together the two find the forest scipy's minimum_spanning_tree finds, rule for rule: the
    arcs in CSR order (equal pairs merged, their weights summed in input order), then Kruskal
    over them in stable order of weight, an arc joining the forest when its ends are in
    different trees."""
    a = rows.shape[0]
    start = np.zeros(n + 1, dtype=np.int64)
    for k in range(a):
        start[rows[k] + 1] += 1
    for v in range(n):
        start[v + 1] += start[v]
    slot = start[:-1].copy()
    by_row = np.empty(a, dtype=np.int64)
    for k in range(a):
        by_row[slot[rows[k]]] = k
        slot[rows[k]] += 1
    for v in range(n):  # stable insertion sort by column within each row (at most 3 arcs per face)
        for i in range(start[v] + 1, start[v + 1]):
            k = by_row[i]
            j = i - 1
            while j >= start[v] and cols[by_row[j]] > cols[k]:
                by_row[j + 1] = by_row[j]
                j -= 1
            by_row[j + 1] = k
    entry_start = np.empty(a + 1, dtype=np.int64)
    entry_row = np.empty(a, dtype=np.int64)
    entry_col = np.empty(a, dtype=np.int64)
    m = 0
    for v in range(n):
        for i in range(start[v], start[v + 1]):
            k = by_row[i]
            if m == 0 or entry_row[m - 1] != v or entry_col[m - 1] != cols[k]:
                entry_start[m] = i
                entry_row[m] = v
                entry_col[m] = cols[k]
                m += 1
    entry_start[m] = a
    return by_row, entry_start[:m + 1].copy(), entry_row[:m].copy(), entry_col[:m].copy()


@njit(cache=True, nogil=True)
def entry_forest(by_row, entry_start, entry_row, entry_col, weights, n):
    """The pose-dependent half of the minimum spanning forest (`arc_entries`): over its entries,
    each weighing the sum of its arcs' positive weights (a,) in by_row order, Kruskal in stable
    order of weight. Returns the forest's symmetric CSR adjacency (indptr (n + 1,), indices
    sorted in each row), which `tree_preorder` walks."""
    m = entry_row.shape[0]
    entry_weight = np.empty(m, dtype=np.float64)
    for e in range(m):
        total = weights[by_row[entry_start[e]]]
        for i in range(entry_start[e] + 1, entry_start[e + 1]):
            total += weights[by_row[i]]
        entry_weight[e] = total
    root = np.arange(n)
    degree = np.zeros(n + 1, dtype=np.int64)
    kept = np.zeros(m, dtype=np.bool_)
    for k in _stable_order(entry_weight):
        r, c = _find(root, entry_row[k]), _find(root, entry_col[k])
        if r != c:
            root[r] = c
            kept[k] = True
            degree[entry_row[k] + 1] += 1
            degree[entry_col[k] + 1] += 1
    for v in range(n):
        degree[v + 1] += degree[v]
    indptr = degree
    indices = np.empty(indptr[n], dtype=np.int64)
    fill = indptr[:-1].copy()
    for k in range(m):
        if kept[k]:
            r, c = entry_row[k], entry_col[k]
            indices[fill[r]] = c
            fill[r] += 1
            indices[fill[c]] = r
            fill[c] += 1
    for v in range(n):
        _sort_run(indices, indptr[v], indptr[v + 1])
    return indptr, indices


@njit(cache=True, nogil=True)
def bounding_box(points, lo, hi):
    """Widen the box lo, hi (3,) to hold every row of points (n, 3), in one pass (numpy's
    ptp over axis 0 makes a strided pass per axis and bound)."""
    for i in range(points.shape[0]):
        for k in range(3):
            v = points[i, k]
            if v < lo[k]:
                lo[k] = v
            if v > hi[k]:
                hi[k] = v


@njit(cache=True, nogil=True)
def tree_preorder(indptr, indices, starts):
    """Depth-first preorder of a forest given as a symmetric CSR adjacency (indptr (N + 1,),
    indices sorted per row), walked from each of `starts` (ascending) not yet reached, in turn.

    scipy's `depth_first_order` rule, so the order is the same: from the deepest node on the
    path, step to its first neighbour in CSR order not yet visited; back up when there is none.
    Returns (order (k,) of the reached nodes, parent (N,): the node each was reached from, -1
    for the starts and for nodes never reached)."""
    n = indptr.shape[0] - 1
    visited = np.zeros(n, dtype=np.bool_)
    order = np.empty(n, dtype=np.int64)
    parent = np.full(n, -1, dtype=np.int64)
    stack = np.empty(n, dtype=np.int64)
    cursor = np.empty(n, dtype=np.int64)  # per path depth: the next CSR entry to look at
    count = 0
    for start in starts:
        if visited[start]:
            continue
        visited[start] = True
        order[count] = start
        count += 1
        depth = 0
        stack[0] = start
        cursor[0] = indptr[start]
        while depth >= 0:
            node = stack[depth]
            i = cursor[depth]
            end = indptr[node + 1]
            while i < end and visited[indices[i]]:
                i += 1
            if i == end:
                depth -= 1
                continue
            child = indices[i]
            cursor[depth] = i + 1
            visited[child] = True
            parent[child] = node
            order[count] = child
            count += 1
            depth += 1
            stack[depth] = child
            cursor[depth] = indptr[child]
    return order[:count].copy(), parent


@njit(cache=True, nogil=True)
def pinned_laplacian(local, nu):
    """The least-squares fit's normal matrix D^T D with one vertex of each connected piece
    pinned, as the lower triangle of a CSC matrix, for faces local (k, 3) over nu vertices.

    D has a row per directed face edge (corner c -> c + 1, each face's three), so D^T D holds,
    off its diagonal, minus the number of face edges joining two vertices, and on it each
    vertex's count of face edges. Pieces are the connected components of those edges, each
    pinned at its lowest vertex; the rest are `free` (ascending), the matrix's rows and columns.
    Returns (piece (nu,) labels numbered by lowest vertex, n_pieces, free (f,), indptr (f + 1,),
    indices, data): each column's diagonal first, then its rows below in ascending order, equal
    entries merged, all exact small integers."""
    k = local.shape[0]
    root = np.arange(nu)
    degree = np.zeros(nu, dtype=np.float64)
    low = np.empty(3 * k, dtype=np.int64)
    high = np.empty(3 * k, dtype=np.int64)
    for j in range(k):
        for c in range(3):
            a, b = local[j, c], local[j, c + 1 if c < 2 else 0]
            low[3 * j + c], high[3 * j + c] = min(a, b), max(a, b)
            degree[a] += 1.0
            degree[b] += 1.0
            ra, rb = _find(root, a), _find(root, b)
            if ra != rb:
                if ra < rb:
                    root[rb] = ra
                else:
                    root[ra] = rb
    piece = np.empty(nu, dtype=np.int64)
    label = np.full(nu, -1, dtype=np.int64)
    n_pieces = 0
    reduced = np.full(nu, -1, dtype=np.int64)  # the free vertices' numbering; -1 when pinned
    n_free = 0
    for v in range(nu):
        r = _find(root, v)
        if label[r] < 0:  # v is the lowest vertex of its piece: pinned
            label[r] = n_pieces
            n_pieces += 1
        else:
            reduced[v] = n_free
            n_free += 1
        piece[v] = label[r]
    free = np.empty(n_free, dtype=np.int64)
    for v in range(nu):
        if reduced[v] >= 0:
            free[reduced[v]] = v
    start = np.zeros(n_free + 1, dtype=np.int64)
    for e in range(3 * k):
        if reduced[low[e]] >= 0 and reduced[high[e]] >= 0:
            start[reduced[low[e]] + 1] += 1
    for c in range(n_free):
        start[c + 1] += start[c]
    rows = np.empty(start[n_free], dtype=np.int64)
    fill = start[:-1].copy()
    for e in range(3 * k):
        col, row = reduced[low[e]], reduced[high[e]]
        if col >= 0 and row >= 0:
            rows[fill[col]] = row
            fill[col] += 1
    indptr = np.zeros(n_free + 1, dtype=np.int64)
    indices = np.empty(n_free + start[n_free], dtype=np.int64)
    data = np.empty(n_free + start[n_free], dtype=np.float64)
    nnz = 0
    for c in range(n_free):
        s, e = start[c], start[c + 1]
        _sort_run(rows, s, e)
        indices[nnz] = c
        data[nnz] = degree[free[c]]
        nnz += 1
        for i in range(s, e):
            if i > s and rows[i] == rows[i - 1]:
                data[nnz - 1] -= 1.0
            else:
                indices[nnz] = rows[i]
                data[nnz] = -1.0
                nnz += 1
        indptr[c + 1] = nnz
    return piece, n_pieces, free, indptr, indices[:nnz].copy(), data[:nnz].copy()


@njit(cache=True, nogil=True)
def place_pieces(solved, free, piece, piece_size, anchor):
    """Positions (nu, 3) of the least-squares fit: `solved` (k, 3) at the free vertices `free`
    (k,), 0 at each piece's pinned vertex, then every connected piece (`piece` (nu,) its label,
    `piece_size` (P,) float counts) translated so that its mean equals the mean of `anchor`
    (nu, 3). Sums run in vertex order, as numpy's bincount does, so the result is bit for bit
    the same as the numpy expression in `shapespace.lsq`'s tests."""
    nu = piece.shape[0]
    x = np.zeros((nu, 3))
    for i in range(free.shape[0]):
        for d in range(3):
            x[free[i], d] = solved[i, d]
    shift = np.zeros((piece_size.shape[0], 3))
    for v in range(nu):
        for d in range(3):
            shift[piece[v], d] += anchor[v, d] - x[v, d]
    for p in range(piece_size.shape[0]):
        for d in range(3):
            shift[p, d] /= piece_size[p]
    for v in range(nu):
        for d in range(3):
            x[v, d] += shift[piece[v], d]
    return x


@njit(cache=True, nogil=True)
def edge_lengths(edges, vertices):
    """Lengths (E,) of (E, 2) edges in (n, 3) vertices: sqrt((dx^2 + dy^2) + dz^2), the sum in
    the order numpy's norm over the last axis takes, so the figures are the same to the bit."""
    out = np.empty(edges.shape[0])
    for e in range(edges.shape[0]):
        a = edges[e, 0]
        b = edges[e, 1]
        dx = vertices[b, 0] - vertices[a, 0]
        dy = vertices[b, 1] - vertices[a, 1]
        dz = vertices[b, 2] - vertices[a, 2]
        out[e] = np.sqrt(dx * dx + dy * dy + dz * dz)
    return out


@njit(cache=True, inline="always")
def _mix(h, value):
    """One splitmix64 step of a row hash (`grid_cells`) taking in the int64 `value`."""
    h ^= np.uint64(value) + np.uint64(0x9E3779B97F4A7C15) + (h << np.uint64(6)) + (h >> np.uint64(2))
    h ^= h >> np.uint64(30)
    h *= np.uint64(0xBF58476D1CE4E5B9)
    h ^= h >> np.uint64(27)
    h *= np.uint64(0x94D049BB133111EB)
    h ^= h >> np.uint64(31)
    return h


@njit(cache=True, nogil=True)
def grid_cells(pose0, pose1, tolerance, probe_limit):
    """The grid cells of two (n, 3) poses and, for each vertex, the smallest index of a vertex in
    the same cell in both: the weld's grouping (`topology.weld`), in one pass over the vertices.

    A pose is snapped to a grid of cell `tolerance` anchored at its minimum: key[v, 3k + d] =
    round((pose_k[v, d] - pose_k[:, d].min()) / tolerance) (numpy's round, half to even), into
    key (n, 6) int64, with a 64-bit mix of each row into hashes (n,). Each vertex in turn looks
    its row up in an open-addressing table (linear probing, at most half full) of the rows seen
    so far: the first vertex of a row is the smallest of them.

    Returns (key, hashes, first (n,), done). Rows that collide in the hash's low bits (an input
    made to) lengthen the probes: past `probe_limit` probes in all the table gives up (done
    False, first unfinished, key and hashes whole) and the caller groups by sorting
    (`first_of_equal_rows`), so no input costs more than n log n."""
    n = pose0.shape[0]
    key = np.empty((n, 6), dtype=np.int64)
    hashes = np.empty(n, dtype=np.uint64)
    first = np.empty(n, dtype=np.int64)
    low = np.empty(6)
    for k in range(6):
        low[k] = np.inf
    for v in range(n):
        for d in range(3):
            if pose0[v, d] < low[d]:
                low[d] = pose0[v, d]
            if pose1[v, d] < low[3 + d]:
                low[3 + d] = pose1[v, d]
    size = 16
    while size < 2 * n:
        size *= 2
    mask = np.uint64(size - 1)
    table = np.full(size, -1, dtype=np.int64)
    probes = 0
    done = True
    for v in range(n):
        h = np.uint64(0x9E3779B97F4A7C15)
        for d in range(3):
            key[v, d] = np.int64(np.rint((pose0[v, d] - low[d]) / tolerance))
            h = _mix(h, key[v, d])
        for d in range(3):
            key[v, 3 + d] = np.int64(np.rint((pose1[v, d] - low[3 + d]) / tolerance))
            h = _mix(h, key[v, 3 + d])
        hashes[v] = h
        i = h & mask
        while done:  # once given up, the rest of the rows and hashes only
            u = table[i]
            if u < 0:
                table[i] = v
                first[v] = v
                break
            if hashes[u] == h and _rows_equal(key, u, v):
                first[v] = u
                break
            i = (i + np.uint64(1)) & mask
            probes += 1
            done = probes <= probe_limit
    return key, hashes, first, done


@njit(cache=True, inline="always")
def _rows_equal(key, a, b):
    for c in range(key.shape[1]):
        if key[a, c] != key[b, c]:
            return False
    return True


@njit(cache=True, nogil=True)
def first_of_equal_rows(key, hashes, order):
    """For each row of the (n, k) int64 `key`, the smallest index of a row equal to it.

    `order` (n,) sorts the rows' `hashes` (n,) stably, so equal rows are in one run of equal
    hashes with ascending indices. A short run is grouped by comparing its rows directly; a
    long one (rows that collide in the hash, or many copies of one vertex) by stable sorts on
    the key's columns, so no input costs more than n log n."""
    n = order.shape[0]
    rep = np.empty(n, dtype=np.int64)
    start = 0
    while start < n:
        end = start + 1
        while end < n and hashes[order[end]] == hashes[order[start]]:
            end += 1
        if end - start <= 16:
            for i in range(start, end):
                vi = order[i]
                rep[vi] = vi
                for j in range(start, i):
                    vj = order[j]
                    if rep[vj] == vj and _rows_equal(key, vi, vj):
                        rep[vi] = vj
                        break
        else:
            run = order[start:end].copy()
            values = np.empty(run.shape[0], dtype=np.int64)
            for c in range(key.shape[1] - 1, -1, -1):
                for i in range(run.shape[0]):
                    values[i] = key[run[i], c]
                run = run[_stable_argsort(values)]
            i = 0
            while i < run.shape[0]:
                j = i + 1
                while j < run.shape[0] and _rows_equal(key, run[i], run[j]):
                    j += 1
                for g in range(i, j):
                    rep[run[g]] = run[i]
                i = j
        start = end
    return rep


@njit(cache=True, inline="always")
def _corner_edge(faces, f, c):
    """The sorted ids (lo, hi) of face f's edge opposite corner c (corners c + 1 and c + 2)."""
    a = faces[f, 1 if c == 0 else (2 if c == 1 else 0)]
    b = faces[f, 2 if c == 0 else (0 if c == 1 else 1)]
    return min(a, b), max(a, b)


@njit(cache=True, nogil=True)
def unique_edges(faces, n_ids):
    """(edges (E, 2), face_edges (m, 3)) of faces (m, 3) int64 with ids in [0, n_ids): the
    sorted vertex pair (lo, hi) of the edge opposite each corner, numbered in lexicographic order.

    The 3m pairs go into buckets by lo with a counting sort, each as one int64 hi << 32 | its
    corner's slot (so n_ids <= 2**31 and 3m <= 2**32), and each bucket is sorted: by insertion
    when short (about 6 pairs on a manifold mesh), by merge sort when long (a fan around one
    vertex), so no input costs more than m log m.
    """
    m = faces.shape[0]
    if n_ids > 1 << 31 or 3 * m > 1 << 32:
        raise ValueError("unique_edges takes at most 2**31 vertex ids and 2**32 / 3 faces")
    start = np.zeros(n_ids + 2, dtype=np.int64)  # counts, then start[lo + 1] is bucket lo's next free slot
    for f in range(m):
        for c in range(3):
            lo, _ = _corner_edge(faces, f, c)
            start[lo + 2] += 1
    for v in range(n_ids):
        start[v + 2] += start[v + 1]
    bucketed = np.empty(3 * m, dtype=np.int64)
    for f in range(m):
        for c in range(3):
            lo, hi = _corner_edge(faces, f, c)
            bucketed[start[lo + 1]] = hi << 32 | (3 * f + c)
            start[lo + 1] += 1
    n_edges = 0
    for v in range(n_ids):
        s, e = start[v], start[v + 1]
        _sort_run(bucketed, s, e)
        for i in range(s, e):
            if i == s or bucketed[i] >> 32 != bucketed[i - 1] >> 32:
                n_edges += 1
    edges = np.empty((n_edges, 2), dtype=np.int64)
    face_edges = np.empty(3 * m, dtype=np.int64)
    k = -1
    for v in range(n_ids):
        for i in range(start[v], start[v + 1]):
            if i == start[v] or bucketed[i] >> 32 != bucketed[i - 1] >> 32:
                k += 1
                edges[k, 0] = v
                edges[k, 1] = bucketed[i] >> 32
            face_edges[bucketed[i] & 0xFFFFFFFF] = k
    return edges, face_edges.reshape(m, 3)


@njit(cache=True, nogil=True)
def dual_graph(face_edges, valid, n_edges):
    """(arcs (a, 2), arc_edges (a,), non-manifold edge count) of the valid faces (m,) bool, with
    face_edges (m, 3) int64 ids in [0, n_edges) (larger ids extend the count): one arc per edge
    that valid faces hold exactly twice, from its first holder to its second in face order
    (none when one face holds it twice), arcs in edge order; held more than twice is non-manifold."""
    m = face_edges.shape[0]
    n = n_edges
    for f in range(m):
        if valid[f]:
            for c in range(3):
                if face_edges[f, c] < 0:
                    raise ValueError("face_edges holds a negative edge id")
                n = max(n, face_edges[f, c] + 1)
    count = np.zeros(n, dtype=np.int64)
    first = np.empty(n, dtype=np.int64)
    second = np.empty(n, dtype=np.int64)
    for f in range(m):
        if valid[f]:
            for c in range(3):
                e = face_edges[f, c]
                if count[e] == 0:
                    first[e] = f
                elif count[e] == 1:
                    second[e] = f
                count[e] += 1
    n_arcs = 0
    nonmanifold = 0
    for e in range(n):
        if count[e] == 2 and first[e] != second[e]:
            n_arcs += 1
        elif count[e] > 2:
            nonmanifold += 1
    arcs = np.empty((n_arcs, 2), dtype=np.int64)
    arc_edges = np.empty(n_arcs, dtype=np.int64)
    a = 0
    for e in range(n):
        if count[e] == 2 and first[e] != second[e]:
            arcs[a, 0] = first[e]
            arcs[a, 1] = second[e]
            arc_edges[a] = e
            a += 1
    return arcs, arc_edges, nonmanifold


@njit(cache=True, nogil=True)
def duplicate_faces(faces, n_ids):
    """(key (m, 3) each face's ids sorted, duplicate (m,) bool: True where an earlier face has the
    same key) of faces (m, 3) int64 with ids in [0, n_ids). Faces go into buckets by their
    smallest id with a counting sort (ascending within each); a short bucket compares each face
    with the earlier ones, a long one (a fan) is sorted stably by the other two ids, so any input
    costs at most m log m."""
    m = faces.shape[0]
    key = np.empty((m, 3), dtype=np.int64)
    for f in range(m):
        a, b, c = faces[f, 0], faces[f, 1], faces[f, 2]
        if a > b:
            a, b = b, a
        if b > c:
            b, c = c, b
        if a > b:
            a, b = b, a
        key[f, 0], key[f, 1], key[f, 2] = a, b, c
    start = np.zeros(n_ids + 2, dtype=np.int64)  # counts, then start[v + 1] is bucket v's next free slot
    for f in range(m):
        start[key[f, 0] + 2] += 1
    for v in range(n_ids):
        start[v + 2] += start[v + 1]
    order = np.empty(m, dtype=np.int64)
    for f in range(m):
        order[start[key[f, 0] + 1]] = f
        start[key[f, 0] + 1] += 1
    duplicate = np.zeros(m, dtype=np.bool_)
    for v in range(n_ids):
        s, e = start[v], start[v + 1]
        if e - s <= 16:
            for i in range(s + 1, e):
                f = order[i]
                for j in range(s, i):
                    g = order[j]
                    if key[g, 1] == key[f, 1] and key[g, 2] == key[f, 2]:
                        duplicate[f] = True
                        break
        else:
            run = order[s:e].copy()
            for c in (2, 1):
                values = np.empty(run.shape[0], dtype=np.int64)
                for i in range(run.shape[0]):
                    values[i] = key[run[i], c]
                run = run[_stable_argsort(values)]
            for i in range(1, run.shape[0]):
                f, g = run[i], run[i - 1]
                duplicate[f] = key[f, 1] == key[g, 1] and key[f, 2] == key[g, 2]
    return key, duplicate


@njit(cache=True, nogil=True)
def rigid_groups(order, starts, d0, d1, weight, tolerance, collinear, well_fixed, max_parts):
    """The rigid parts of a skeleton's bones (`shapespace.rigid_parts`, whose docstring gives the rule).

    order (k,) lists the bones to group, those of one anchor together, longest first; the bones of
    anchor g are order[starts[g]:starts[g + 1]]. d0, d1 (b, 3) are unit bone directions in the two
    poses, weight (b,) the bones' mean lengths. Returns part (b,), the first (longest) bone of each
    bone's part (a bone not in order is its own), and, per first bone, fixed (b,) (the part has
    bones off one line) and covariances (b, 3, 3), sum w d1 d0^T over the part's bones where fixed:
    the matrix whose Kabsch rotation is the part's (`rigid_parts`, batched there: no linear algebra
    is compiled here). A bone is tried against at most max_parts parts of its anchor; the angle to a
    part's first bone, which any rotation carrying both within tolerance keeps to 2 tolerance, is
    checked first; then the rotation that carries the part's first bone exactly and turns the bone
    farthest off its line (of the part's widest and the new one) into place (TRIAD) must carry the
    first, the widest and the new bone within tolerance; while they are all on one line, the angle
    to the first is the whole check."""
    b = d0.shape[0]
    part = np.arange(b)
    fixed = np.zeros(b, dtype=np.bool_)
    covariances = np.zeros((b, 3, 3))
    firsts = np.empty(order.size, dtype=np.int64)
    wide = np.empty(order.size, dtype=np.int64)
    sine = np.empty(order.size)
    frozen = np.zeros(order.size, dtype=np.bool_)
    held = np.zeros((order.size, 3, 3))
    slot = np.empty(b, dtype=np.int64)  # each grouped bone's part, as its index in firsts
    r = np.empty((3, 3))
    for g in range(starts.size - 1):
        n_parts = 0
        for a in range(starts[g], starts[g + 1]):
            i = order[a]
            joined = False
            for p in range(min(n_parts, max_parts)):
                if _joins(p, firsts[p], i, d0, d1, wide, sine, frozen, held, r, tolerance, collinear, well_fixed):
                    part[i] = firsts[p]
                    slot[i] = p
                    joined = True
                    break
            if not joined:
                firsts[n_parts] = i
                wide[n_parts] = -1
                sine[n_parts] = 0.0
                frozen[n_parts] = False
                slot[i] = n_parts
                n_parts += 1
        for a in range(starts[g], starts[g + 1]):  # a part off one line: the weighted sums of its bones
            i = order[a]
            if sine[slot[i]] > collinear:
                f = part[i]
                fixed[f] = True
                w = weight[i]
                for row in range(3):
                    for col in range(3):
                        covariances[f, row, col] += w * d1[i, row] * d0[i, col]
    return part, fixed, covariances


@njit(cache=True, nogil=True)
def _joins(p, f, i, d0, d1, wide, sine, frozen, held, r, tolerance, collinear, well_fixed):
    """Whether bone i joins part p (first bone f) under `rigid_groups`' rule; if so, the part's
    widest bone and its rotation (once well fixed) are updated."""
    change = abs(_dot(d0, f, d0, i) - _dot(d1, f, d1, i))
    if change > 2.0 * tolerance:
        return False
    if frozen[p]:
        return _carry_error(held[p], d0, d1, i) <= tolerance
    s = _sine(d0, f, i)
    widest = sine[p] if sine[p] > s else s
    if widest <= collinear:
        if change > tolerance:
            return False
    else:
        c = i if s >= sine[p] else wide[p]
        _triad(d0, d1, f, c, r)
        if _carry_error(r, d0, d1, f) > tolerance or _carry_error(r, d0, d1, i) > tolerance:
            return False
        if wide[p] >= 0 and _carry_error(r, d0, d1, wide[p]) > tolerance:
            return False
        if widest >= well_fixed:
            frozen[p] = True
            for row in range(3):
                for col in range(3):
                    held[p, row, col] = r[row, col]
    if s > sine[p]:
        wide[p] = i
        sine[p] = s
    return True


@njit(cache=True, nogil=True)
def _dot(u, i, v, j):
    return u[i, 0] * v[j, 0] + u[i, 1] * v[j, 1] + u[i, 2] * v[j, 2]


@njit(cache=True, nogil=True)
def _sine(d, i, j):
    cx = d[i, 1] * d[j, 2] - d[i, 2] * d[j, 1]
    cy = d[i, 2] * d[j, 0] - d[i, 0] * d[j, 2]
    cz = d[i, 0] * d[j, 1] - d[i, 1] * d[j, 0]
    return np.sqrt(cx * cx + cy * cy + cz * cz)


@njit(cache=True, nogil=True)
def _carry_error(r, d0, d1, i):
    """|r d0[i] - d1[i]|."""
    e = 0.0
    for row in range(3):
        x = r[row, 0] * d0[i, 0] + r[row, 1] * d0[i, 1] + r[row, 2] * d0[i, 2] - d1[i, row]
        e += x * x
    return np.sqrt(e)


@njit(cache=True, nogil=True)
def _triad(d0, d1, a, c, out):
    """Into out (3, 3): the rotation carrying d0[a] onto d1[a] exactly and the plane of d0[a], d0[c]
    onto that of d1[a], d1[c] (the TRIAD method: out = T1 T0^T, T = [u, w x u, w] with u the first
    direction and w the unit normal of the pair). The pair must not be on one line."""
    t0 = _frame(d0, a, c)
    t1 = _frame(d1, a, c)
    for row in range(3):
        for col in range(3):
            out[row, col] = t1[row, 0] * t0[col, 0] + t1[row, 1] * t0[col, 1] + t1[row, 2] * t0[col, 2]


@njit(cache=True, nogil=True)
def _frame(d, a, c):
    """The orthonormal frame (3, 3), columns u = d[a], w x u, w = unit(d[a] x d[c])."""
    t = np.empty((3, 3))
    ux, uy, uz = d[a, 0], d[a, 1], d[a, 2]
    wx = uy * d[c, 2] - uz * d[c, 1]
    wy = uz * d[c, 0] - ux * d[c, 2]
    wz = ux * d[c, 1] - uy * d[c, 0]
    norm = np.sqrt(wx * wx + wy * wy + wz * wz)
    wx, wy, wz = wx / norm, wy / norm, wz / norm
    t[0, 0], t[1, 0], t[2, 0] = ux, uy, uz
    t[0, 1], t[1, 1], t[2, 1] = wy * uz - wz * uy, wz * ux - wx * uz, wx * uy - wy * ux
    t[0, 2], t[1, 2], t[2, 2] = wx, wy, wz
    return t


@njit(cache=True, nogil=True)
def move_rows(rows, matrix, shift):
    """rows (k, 3) moved rigidly in place: each row turned by `matrix` (3, 3), then `shift` (3,)
    added. In place, so a frame's rigid move costs no array of its size (a fresh one costs its
    page faults, which the other thread's walk waits behind on a large mesh)."""
    for i in range(rows.shape[0]):
        a, b, c = rows[i, 0], rows[i, 1], rows[i, 2]
        for k in range(3):
            rows[i, k] = matrix[k, 0] * a + matrix[k, 1] * b + matrix[k, 2] * c + shift[k]
