"""W. Randolph Franklin's PNPOLY, as Python code, audited by polyaudit:
    polyaudit audit --plugin-exec "python3 examples/python/pnpoly.py" """
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bindings", "python"))
from polyaudit_adapter import plugin, run  # noqa: E402


@plugin(kind="point-in-polygon", name="py-pnpoly", policy="any")
def pnpoly(polygon, point):
    x, y = point
    inside = False
    j = len(polygon) - 1
    for i in range(len(polygon)):
        (xi, yi), (xj, yj) = polygon[i], polygon[j]
        if (yi > y) != (yj > y) and x < (xj - xi) * (y - yi) / (yj - yi) + xi:
            inside = not inside
        j = i
    return 1 if inside else 0


@plugin(kind="ray-triangle", name="py-moller-trumbore", policy="closed")
def moller_trumbore(v, o, d):
    sub = lambda a, b: (a[0] - b[0], a[1] - b[1], a[2] - b[2])
    cross = lambda a, b: (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    dot = lambda a, b: a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    e1, e2 = sub(v[1], v[0]), sub(v[2], v[0])
    p = cross(d, e2)
    det = dot(e1, p)
    if abs(det) < 1e-12:
        return 0
    s = sub(o, v[0])
    u = dot(s, p) / det
    if u < 0 or u > 1:
        return 0
    q = cross(s, e1)
    w = dot(d, q) / det
    if w < 0 or u + w > 1:
        return 0
    t = dot(e2, q) / det
    return (1, t) if t >= 0 else 0


print("this line goes to the capture file, never to the protocol")
run()
