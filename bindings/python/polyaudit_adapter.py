"""polyaudit's process protocol, version 1, in Python (docs/protocol.md).

Audit a Python function against polyaudit's exact oracles:

    from polyaudit_adapter import plugin, run

    @plugin(kind="point-in-polygon", policy="half-open")
    def my_inside(polygon, point):          # [(x, y), ...], (x, y)
        ...                                 # 0 outside, 1 inside, 2 boundary
    run()

    polyaudit audit --plugin-exec "python3 mine.py"

The standard library only. polyaudit starts the script with the protocol on
file descriptors 3 (requests) and 4 (replies) and POLYAUDIT_MODE set:
`describe` (send the descriptors) or `serve` (answer cases for the entry
POLYAUDIT_ENTRY). Standard output and error are captured to a file, so
print() never touches the protocol. An exception in a function is a crash
finding for that case (the adapter exits, polyaudit restarts it).

What each kind's function receives and returns (the C ABI's, as Python values):
  point-in-polygon, point-in-triangle, point-in-convex-polygon:
      f(polygon, point) -> 0 | 1 | 2           (outside, inside, boundary)
  point-in-multipolygon:  f(rings, point) -> 0 | 1 | 2   (rings: lists of (x, y))
  ray-triangle, ray-polygon:
      f(vertices, origin, direction) -> 0 | (1, t) | (2, t)   (miss, hit, edge hit)
  barycentric, affine-barycentric:
      f(triangle, point) -> (l0, l1, l2) | None   (None: a degenerate triangle)
  point-in-polyhedron:    f(vertices, faces, point) -> 0 | 1 | 2
  ray-box:  f(lo, hi, origin, direction, t_min, t_max) -> 0 | (1, t_enter, t_exit) | (2, ...)
  ray-mesh: f(vertices, faces, origin, direction) -> 0 | (1, t, face) | (2, t, face)
            (spawn_face=True: f(vertices, faces, origin, direction, spawn_face))
Every kind may return REFUSED (-1) for "I refuse this input".
"""

import json
import os
import struct
import sys

PROTOCOL = 1
ABI_VERSION = 3
REFUSED = -1
REQUEST_FD, REPLY_FD = 3, 4

_entries = []

# Descriptor fields, as struct polyaudit_info has them (plugin.h)
_FIELDS = ("name", "kind", "scalar", "policy", "fill_rule", "domain", "t_min", "t_max")


def plugin(kind, name=None, scalar="double", policy=None, fill_rule=None, t_min=None, t_min_inclusive=False,
           t_max=None, domain=None, spawn_face=False):
    """Registers a function with its contract (the fields of struct polyaudit_info).

    t_min and t_max are numbers (float("inf") allowed); they are sent as hexfloats."""

    def register(fn):
        d = {"abi_version": ABI_VERSION, "name": name or fn.__name__.replace("_", "-"), "kind": kind,
             "scalar": scalar}
        for key, value in (("policy", policy), ("fill_rule", fill_rule), ("domain", domain)):
            if value is not None:
                d[key] = value
        for key, value in (("t_min", t_min), ("t_max", t_max)):
            if value is not None:
                d[key] = "inf" if value == float("inf") else float(value).hex()
        if t_min_inclusive:
            d["t_min_inclusive"] = True
        if spawn_face:
            d["spawn_face"] = True
        _entries.append((d["name"], d, fn))
        return fn

    return register


def _pairs(d, n):
    return [(d[2 * i], d[2 * i + 1]) for i in range(n)]


def _triples(d, n):
    return [(d[3 * i], d[3 * i + 1], d[3 * i + 2]) for i in range(n)]


def _faces(d):
    ints = [int(v) for v in d]
    return [tuple(ints[3 * i:3 * i + 3]) for i in range(len(ints) // 3)], ints[len(ints) // 3 * 3:]


# Each image kind (POLYAUDIT_KIND): the call of its function on a request's n
# and doubles (wire layout, docs/protocol.md), and the reply's (code, values)
def _point(fn, n, d, spawn):
    return fn(_pairs(d, n), (d[2 * n], d[2 * n + 1])), ()


def _multipolygon(fn, n, d, spawn):
    xy, starts = _pairs(d, n), [int(v) for v in d[2 * n + 2:]] or [0]
    return fn([xy[starts[k]:starts[k + 1]] for k in range(len(starts) - 1)], (d[2 * n], d[2 * n + 1])), ()


def _ray(fn, n, d, spawn):
    return fn(_triples(d, n), tuple(d[3 * n:3 * n + 3]), tuple(d[3 * n + 3:3 * n + 6])), ()


def _barycentric(fn, n, d, spawn):
    lam = fn(_pairs(d, 3), (d[6], d[7]))
    if lam is None:
        return 1, ()
    if lam == REFUSED:
        return REFUSED, ()
    return 0, tuple(lam)


def _polyhedron(fn, n, d, spawn):
    faces, _ = _faces(d[3 * n + 3:])
    return fn(_triples(d, n), faces, tuple(d[3 * n:3 * n + 3])), ()


def _ray_box(fn, n, d, spawn):
    return fn(tuple(d[0:3]), tuple(d[3:6]), tuple(d[6:9]), tuple(d[9:12]), d[12], d[13]), ()


def _ray_mesh(fn, n, d, spawn):
    faces, rest = _faces(d[3 * n + 6:])
    args = [_triples(d, n), faces, tuple(d[3 * n:3 * n + 3]), tuple(d[3 * n + 3:3 * n + 6])]
    if spawn:
        args.append(rest[0] if rest else -1)
    return fn(*args), ()


_CALLS = {"point-in-polygon": _point, "point-in-multipolygon": _multipolygon, "ray-triangle": _ray,
          "barycentric": _barycentric, "point-in-polyhedron": _polyhedron, "ray-box": _ray_box,
          "ray-mesh": _ray_mesh}

_REPLY = struct.Struct("<iI3d")  # code, the request's sequence number, three values
_HEADER = struct.Struct("<III")  # vertices, doubles, sequence number


def _reply(answer):
    """(code, values) from what a function returned."""
    result, values = answer
    if isinstance(result, tuple):
        code, values = int(result[0]), tuple(float(v) for v in result[1:])
    else:
        code = int(result)
    values = tuple(values) + (0.0,) * (3 - len(values))
    return code, values[:3]


def _handshake(out, status, message):
    data = message.encode()
    out.write(struct.pack("<ii", status, len(data)) + data)
    out.flush()


def _read(stream, n):
    data = stream.read(n)
    return data if data is not None and len(data) == n else None


def run():
    """Speaks the protocol on descriptors 3 and 4 as POLYAUDIT_MODE says; never returns."""
    mode = os.environ.get("POLYAUDIT_MODE")
    if os.environ.get("POLYAUDIT_PROTOCOL") != str(PROTOCOL) or mode not in ("describe", "serve"):
        sys.stderr.write("this program is a polyaudit plugin: run it as polyaudit audit --plugin-exec \"%s\"\n"
                         % " ".join(sys.argv))
        sys.exit(2)
    out = os.fdopen(REPLY_FD, "wb", buffering=0)
    if mode == "describe":
        _handshake(out, 0, json.dumps([{"entry": name, "descriptor": d} for name, d, _ in _entries]))
        sys.exit(0)
    wanted, image = os.environ.get("POLYAUDIT_ENTRY", ""), os.environ.get("POLYAUDIT_KIND", "")
    chosen = [(d, fn) for name, d, fn in _entries if name == wanted]
    if not chosen or image not in _CALLS:
        _handshake(out, 1, "no entry '%s' of kind '%s' in this program" % (wanted, image))
        sys.exit(2)
    descriptor, fn = chosen[0]
    call, spawn = _CALLS[image], os.environ.get("POLYAUDIT_SIGNATURE") == "spawn"
    _handshake(out, 0, "")
    requests = os.fdopen(REQUEST_FD, "rb", buffering=1 << 16)
    while True:
        header = _read(requests, _HEADER.size)
        if header is None:
            sys.exit(0)  # polyaudit closed the pipe
        n, count, seq = _HEADER.unpack(header)
        body = _read(requests, 8 * count)
        if body is None:
            sys.exit(0)
        d = struct.unpack("<%dd" % count, body)
        code, values = _reply(call(fn, n, d, spawn))
        out.write(_REPLY.pack(code, seq, *values))  # one by one: a crash is always the case being answered
