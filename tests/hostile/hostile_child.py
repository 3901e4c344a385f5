"""Hostile process plugins (tests/cli/exec_plugin_test.sh): each mode breaks
the protocol (docs/protocol.md) one way. Usage: hostile_child.py MODE."""
import os
import struct
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bindings", "python"))
import polyaudit_adapter as pa  # noqa: E402

mode = sys.argv[1]
out = os.fdopen(4, "wb", buffering=0)
if mode == "hang-handshake":
    time.sleep(3600)
if mode == "oversized-handshake":
    out.write(struct.pack("<ii", 0, 1 << 30))
    sys.exit(0)
if mode == "not-json":
    out.write(struct.pack("<ii", 0, 5) + b"{{{{{")
    sys.exit(0)
if mode == "bad-field":
    pa._handshake(out, 0, '[{"entry": "x", "descriptor": {"abi_version": 3, "kind": "point-in-polygon", "name": 5}}]')
    sys.exit(0)
if mode == "closes-fds":
    os.close(3)
    os.close(4)
    time.sleep(3600)

answers = {
    # prints on stdout and stderr between replies, then answers
    "prints": lambda polygon, q: (print("noise " * 50), sys.stderr.write("more noise\n"), pnpoly(polygon, q))[2],
    "exits": lambda polygon, q: sys.exit(3) if len(polygon) >= 6 else pnpoly(polygon, q),
    "hangs": lambda polygon, q: time.sleep(3600) if len(polygon) >= 6 else pnpoly(polygon, q),
}


def pnpoly(polygon, point):
    """Not PNPOLY: the bounding-box test, enough to answer the probe's trivial cases."""
    xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
    return 1 if min(xs) < point[0] < max(xs) and min(ys) < point[1] < max(ys) else 0


if mode in answers:
    pa.plugin(kind="point-in-polygon", name="hostile-" + mode, policy="any")(answers[mode])
    pa.run()


def batch(fault):
    """A batch form that faults (raises, or exits at once) on a whole batch when one of its queries has x < 0."""

    def answer(polygons, points):
        import numpy as np
        if (points[:, 0] < 0).any():
            fault()
        return np.array([pnpoly(p, q) for p, q in zip(polygons, points)])

    return answer


def raise_value_error():
    raise ValueError("a query with x < 0")


batch_faults = {"batch-raises": raise_value_error, "batch-exits": lambda: os._exit(3)}
if mode in batch_faults:
    pa.plugin(kind="point-in-polygon", name="hostile-" + mode, policy="any", batch=True)(batch(batch_faults[mode]))
    pa.run()

# The wire itself: after a proper handshake, replies that lie
if os.environ.get("POLYAUDIT_MODE") == "describe":
    pa._handshake(out, 0, '[{"entry": "hostile-%s", "descriptor": {"abi_version": 3, "kind": "point-in-polygon", '
                          '"name": "hostile-%s", "policy": "any"}}]' % (mode, mode))
    sys.exit(0)
pa._handshake(out, 0, "")
requests = os.fdopen(3, "rb")
while True:
    header = requests.read(12)
    if len(header) < 12:
        sys.exit(0)
    n, count, seq = struct.unpack("<III", header)
    requests.read(8 * count)
    if mode == "truncated-reply":
        out.write(struct.pack("<iI", 1, seq))  # half a reply, then gone
        sys.exit(0)
    if mode == "extra-reply":  # two replies per request: the second would answer the next case
        out.write(struct.pack("<iI3d", 1, seq, 0, 0, 0) * 2)
    elif mode == "wrong-seq":
        out.write(struct.pack("<iI3d", 1, seq + 7, 0, 0, 0))
    elif mode == "nan-code":  # a NaN's bits where the int is due: an answer outside the kind's
        out.write(struct.pack("<d", float("nan"))[4:] + struct.pack("<I3d", seq, 0, 0, 0))
