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

The NumPy batch form, @plugin(..., batch=True): the function takes the same
arguments, each a NumPy array with one more leading axis of N cases (N cases
of one layout: the same vertex and face counts), and returns the C ABI's
answers of the N cases: an int array of N codes, or (codes, values) with
values an (N, k) float array (k <= 3: t; t_enter, t_exit; t, face; or
l0, l1, l2 with code 0, and code 1 for a degenerate triangle):
    @plugin(kind="point-in-polygon", policy="any", batch=True)
    def inside(polygons, points):           # (N, n, 2), (N, 2)
        ...                                 # -> (N,) of 0, 1, 2
Faces come as int64 arrays (N, m, 3), a spawn face as an (N,) int array.
point-in-multipolygon has no batch form (its rings differ case by case).
An exception in a batch is bisected: the adapter answers the cases before
the one that raises, so polyaudit names that case.

POLYAUDIT_MODE=loop times a function alone on pre-decoded cases: the
requests on descriptor 3 are read to their end and decoded first, then the
function is called on them for POLYAUDIT_LOOP_SECONDS (with
POLYAUDIT_LOOP_DECODE=1, each call's arguments built from its doubles
again), and the handshake's
message is {"cases": calls, "seconds": elapsed}. `make bench` compares it
with the audit's rate over the protocol.
"""

import json
import os
import struct
import sys
import time

PROTOCOL = 1
ABI_VERSION = 3
REFUSED = -1
REQUEST_FD, REPLY_FD = 3, 4

_entries = []

# Descriptor fields, as struct polyaudit_info has them (plugin.h)
_FIELDS = ("name", "kind", "scalar", "policy", "fill_rule", "domain", "t_min", "t_max")


def plugin(kind, name=None, scalar="double", policy=None, fill_rule=None, t_min=None, t_min_inclusive=False,
           t_max=None, domain=None, spawn_face=False, batch=False):
    """Registers a function with its contract (the fields of struct polyaudit_info).

    t_min and t_max are numbers (float("inf") allowed); they are sent as hexfloats.
    batch=True: the NumPy batch form (see the module's text)."""
    if batch and kind == "point-in-multipolygon":
        raise ValueError("point-in-multipolygon has no batch form: its rings differ case by case")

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
        _entries.append((d["name"], d, _Batch(fn) if batch else fn))
        return fn

    return register


def _pairs(d, n):
    return [(d[2 * i], d[2 * i + 1]) for i in range(n)]


def _triples(d, n):
    return [(d[3 * i], d[3 * i + 1], d[3 * i + 2]) for i in range(n)]


def _faces(d):
    ints = [int(v) for v in d]
    return [tuple(ints[3 * i:3 * i + 3]) for i in range(len(ints) // 3)], ints[len(ints) // 3 * 3:]


# Each image kind (POLYAUDIT_KIND): its function's arguments from a request's n
# and doubles (the wire layout, docs/protocol.md)
def _point(n, d, spawn):
    return _pairs(d, n), (d[2 * n], d[2 * n + 1])


def _multipolygon(n, d, spawn):
    xy, starts = _pairs(d, n), [int(v) for v in d[2 * n + 2:]] or [0]
    return [xy[starts[k]:starts[k + 1]] for k in range(len(starts) - 1)], (d[2 * n], d[2 * n + 1])


def _ray(n, d, spawn):
    return _triples(d, n), tuple(d[3 * n:3 * n + 3]), tuple(d[3 * n + 3:3 * n + 6])


def _barycentric(n, d, spawn):
    return _pairs(d, 3), (d[6], d[7])


def _polyhedron(n, d, spawn):
    faces, _ = _faces(d[3 * n + 3:])
    return _triples(d, n), faces, tuple(d[3 * n:3 * n + 3])


def _ray_box(n, d, spawn):
    return tuple(d[0:3]), tuple(d[3:6]), tuple(d[6:9]), tuple(d[9:12]), d[12], d[13]


def _ray_mesh(n, d, spawn):
    faces, rest = _faces(d[3 * n + 6:])
    args = [_triples(d, n), faces, tuple(d[3 * n:3 * n + 3]), tuple(d[3 * n + 3:3 * n + 6])]
    if spawn:
        args.append(rest[0] if rest else -1)
    return tuple(args)


_ARGS = {"point-in-polygon": _point, "point-in-multipolygon": _multipolygon, "ray-triangle": _ray,
         "barycentric": _barycentric, "point-in-polyhedron": _polyhedron, "ray-box": _ray_box,
         "ray-mesh": _ray_mesh}


def _reply(image, result):
    """(code, values) from what a scalar function returned (barycentric: lambdas, or None)."""
    if image == "barycentric":
        if result is None:
            return 1, ()
        return (REFUSED, ()) if result == REFUSED else (0, tuple(float(v) for v in result))
    if isinstance(result, tuple):
        return int(result[0]), tuple(float(v) for v in result[1:])
    return int(result), ()


class _Batch:
    """A batch-form function, told apart from a scalar one."""

    def __init__(self, fn):
        self.fn = fn


# Each image kind's arguments as column ranges of a request's doubles:
# (first, end, shape of one case's argument, integer?), for n vertices and count doubles
def _columns(image, n, count):
    if image == "point-in-polygon":
        return [(0, 2 * n, (n, 2), False), (2 * n, 2 * n + 2, (2,), False)]
    if image == "ray-triangle":
        return [(0, 3 * n, (n, 3), False), (3 * n, 3 * n + 3, (3,), False), (3 * n + 3, 3 * n + 6, (3,), False)]
    if image == "barycentric":
        return [(0, 6, (3, 2), False), (6, 8, (2,), False)]
    if image == "point-in-polyhedron":
        return [(0, 3 * n, (n, 3), False), (3 * n + 3, count, (-1, 3), True), (3 * n, 3 * n + 3, (3,), False)]
    if image == "ray-box":
        return [(3 * k, 3 * k + 3, (3,), False) for k in range(4)] + [(12, 13, (), False), (13, 14, (), False)]
    spawn = (count - 3 * n - 6) % 3  # ray-mesh: 1 when the case has a spawn face
    return [(0, 3 * n, (n, 3), False), (3 * n + 6, count - spawn, (-1, 3), True), (3 * n, 3 * n + 3, (3,), False),
            (3 * n + 3, 3 * n + 6, (3,), False)]


def _batch_answers(fn, image, spawn, n, count, rows):
    """The (code, values) of each case of an (N, count) array, by one call of fn."""
    import numpy as np
    args = []
    for first, end, shape, integer in _columns(image, n, count):
        a = rows[:, first:end].reshape((len(rows),) + shape)
        args.append(a.astype(np.int64) if integer else a)
    if spawn:
        rem = (count - 3 * n - 6) % 3
        args.append(rows[:, count - 1].astype(np.int64) if rem == 1 else np.full(len(rows), -1, np.int64))
    result = fn(*args)
    codes, values = (result if isinstance(result, tuple) else (result, None))
    codes = np.asarray(codes, dtype=np.int64).reshape(len(rows))
    values = np.zeros((len(rows), 0)) if values is None else np.asarray(values, dtype=np.float64)
    values = values.reshape(len(rows), -1)
    return [(int(c), tuple(float(v) for v in row)) for c, row in zip(codes, values)]


def _answer_bisected(fn, image, spawn, n, count, rows, answer):
    """answer(code, values) for each row in order; an exception is narrowed to its case, then raised."""
    try:
        results = _batch_answers(fn, image, spawn, n, count, rows)
    except Exception:
        if len(rows) == 1:
            raise
        half = len(rows) // 2
        _answer_bisected(fn, image, spawn, n, count, rows[:half], answer)
        _answer_bisected(fn, image, spawn, n, count, rows[half:], answer)
        return
    for code, values in results:
        answer(code, values)


_REPLY = struct.Struct("<iI3d")  # code, the request's sequence number, three values
_HEADER = struct.Struct("<III")  # vertices, doubles, sequence number


def _handshake(out, status, message):
    data = message.encode()
    out.write(struct.pack("<ii", status, len(data)) + data)
    out.flush()


def _requests(fd):
    """Each chunk of requests as they come: lists of (n, count, seq, body) (body: memoryview of count
    doubles); a chunk is every complete request read so far, so a batch function gets whole batches."""
    pending = bytearray()
    while True:
        data = os.read(fd, 1 << 20)
        if not data:
            return  # polyaudit closed the pipe
        pending += data
        chunk, at = [], 0
        while len(pending) - at >= _HEADER.size:
            n, count, seq = _HEADER.unpack_from(pending, at)
            end = at + _HEADER.size + 8 * count
            if end > len(pending):
                break
            chunk.append((n, count, seq, bytes(pending[at + _HEADER.size:end])))
            at = end
        del pending[:at]
        if chunk:
            yield chunk


def _runs(chunk):
    """The chunk cut into runs of one layout (the same n and count), in order."""
    first = 0
    for k in range(1, len(chunk) + 1):
        if k == len(chunk) or chunk[k][:2] != chunk[first][:2]:
            yield chunk[first:k]
            first = k


class _Entry:
    """The served function, its image kind's call, and how it answers a chunk."""

    def __init__(self, fn, image, spawn):
        self.fn, self.image, self.spawn = fn, image, spawn

    def answer(self, chunk, reply):
        """reply(seq, code, values) for each request of the chunk, in order; then reply.flush(), an
        exception's too (the cases before the one that raised are answered, so polyaudit names it)."""
        try:
            if not isinstance(self.fn, _Batch):
                for n, count, seq, body in chunk:
                    args = _ARGS[self.image](n, struct.unpack("<%dd" % count, body), self.spawn)
                    reply(seq, *_reply(self.image, self.fn(*args)))
                return
            import numpy as np
            for run in _runs(chunk):
                n, count = run[0][0], run[0][1]
                rows = np.frombuffer(b"".join(r[3] for r in run), dtype="<f8").reshape(len(run), count)
                seqs = iter([r[2] for r in run])
                _answer_bisected(self.fn.fn, self.image, self.spawn, n, count, rows,
                                 lambda code, values: reply(next(seqs), code, values))
        finally:
            reply.flush()


class _Replies:
    """Replies to descriptor 4, kept and written together: at the end of a chunk, or once the first kept
    one is 10 ms old (a slow function's answers come well within polyaudit's timeout). A crash loses
    the kept ones; polyaudit then asks the case it blames again, alone (docs/protocol.md)."""

    def __init__(self, out):
        self.out, self.kept, self.since = out, bytearray(), 0.0

    def __call__(self, seq, code, values):
        values = tuple(values) + (0.0,) * (3 - len(values))
        if not self.kept:
            self.since = time.monotonic()
        self.kept += _REPLY.pack(code, seq, *values[:3])
        if time.monotonic() - self.since > 0.01:
            self.flush()

    def flush(self):
        data = memoryview(bytes(self.kept))
        self.kept = bytearray()
        while len(data):
            data = data[self.out.write(data):]


def _serve(out, entry):
    reply = _Replies(out)
    for chunk in _requests(REQUEST_FD):
        entry.answer(chunk, reply)
    sys.exit(0)


def _loop(out, entry):
    """POLYAUDIT_MODE=loop: the function alone, on requests decoded before the clock starts."""
    chunk = [r for c in _requests(REQUEST_FD) for r in c]
    seconds = float(os.environ.get("POLYAUDIT_LOOP_SECONDS", "2"))
    if isinstance(entry.fn, _Batch):
        import numpy as np
        runs = [(r[0][0], r[0][1], np.frombuffer(b"".join(x[3] for x in r), dtype="<f8").reshape(len(r), r[0][1]))
                for r in _runs(chunk)]

        def once():
            for n, count, rows in runs:
                _batch_answers(entry.fn.fn, entry.image, entry.spawn, n, count, rows)
    else:
        doubles = [(n, struct.unpack("<%dd" % count, body)) for n, count, _, body in chunk]
        decoded = [_ARGS[entry.image](n, d, entry.spawn) for n, d in doubles]
        fn, build, spawn = entry.fn, _ARGS[entry.image], entry.spawn

        def once():
            if os.environ.get("POLYAUDIT_LOOP_DECODE") == "1":  # each call's arguments built from its doubles
                for n, d in doubles:
                    fn(*build(n, d, spawn))
                return
            for args in decoded:
                fn(*args)
    calls, start = 0, time.perf_counter()
    while calls == 0 or time.perf_counter() - start < seconds:
        once()
        calls += len(chunk)
    _handshake(out, 0, json.dumps({"cases": calls, "seconds": time.perf_counter() - start}))
    sys.exit(0)


def run():
    """Speaks the protocol on descriptors 3 and 4 as POLYAUDIT_MODE says; never returns."""
    mode = os.environ.get("POLYAUDIT_MODE")
    if os.environ.get("POLYAUDIT_PROTOCOL") != str(PROTOCOL) or mode not in ("describe", "serve", "loop"):
        sys.stderr.write("this program is a polyaudit plugin: run it as polyaudit audit --plugin-exec \"%s\"\n"
                         % " ".join(sys.argv))
        sys.exit(2)
    out = os.fdopen(REPLY_FD, "wb", buffering=0)
    if mode == "describe":
        _handshake(out, 0, json.dumps([{"entry": name, "descriptor": d} for name, d, _ in _entries]))
        sys.exit(0)
    wanted, image = os.environ.get("POLYAUDIT_ENTRY", ""), os.environ.get("POLYAUDIT_KIND", "")
    chosen = [fn for name, d, fn in _entries if name == wanted]
    if not chosen or image not in _ARGS or (isinstance(chosen[0], _Batch) and image == "point-in-multipolygon"):
        _handshake(out, 1, "no entry '%s' of kind '%s' in this program" % (wanted, image))
        sys.exit(2)
    entry = _Entry(chosen[0], image, os.environ.get("POLYAUDIT_SIGNATURE") == "spawn")
    if mode == "loop":
        _loop(out, entry)
    _handshake(out, 0, "")
    _serve(out, entry)
