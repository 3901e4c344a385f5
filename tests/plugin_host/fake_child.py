#!/usr/bin/env python3
"""A fake plugin child for the plugin host's unit test: speaks the wire of
src/plugin_host/wire.h (requests on descriptor 3, replies on 4) as told by
its mode, the argument after "serve-plugin": well, or broken in one way."""
import os
import struct
import sys
import time

REQ, REP = 3, 4
mode = sys.argv[2]


def handshake(status, msg=b""):
    os.write(REP, struct.pack("@ii", status, len(msg)) + msg)


def read_exactly(n):
    data = b""
    while len(data) < n:
        chunk = os.read(REQ, n - len(data))
        if not chunk:
            sys.exit(0)  # the host closed the pipe: done
        data += chunk
    return data


def request():
    vertices, count, seq = struct.unpack("@III", read_exactly(12))
    return vertices, struct.unpack(f"@{count}d", read_exactly(8 * count)), seq


def reply(ret, seq, values, byte_by_byte=False):
    data = struct.pack("@iI3d", ret, seq, *values)
    if not byte_by_byte:
        os.write(REP, data)
        return
    for i in range(len(data)):  # a reply in fragments: the host must put it together
        os.write(REP, data[i:i + 1])


if mode == "handshake-error":
    handshake(1, b"no such symbol: pa_entry")
    sys.exit(0)
if mode == "handshake-too-long":
    os.write(REP, struct.pack("@ii", 0, 1 << 30))
    sys.exit(0)
if mode == "handshake-hangs":
    time.sleep(30)
handshake(0, b"ready")
answered = 0
while True:
    vertices, values, seq = request()
    if mode == "hangs-on-second" and answered == 1:
        time.sleep(30)
    if mode == "dies-on-second" and answered == 1:
        sys.exit(3)
    if mode == "half-reply-on-second" and answered == 1:
        os.write(REP, struct.pack("@i", 7))
        sys.exit(0)
    if mode == "closes-but-lives" and answered == 1:
        os.close(REP)
        time.sleep(30)
    if mode == "extra-reply-on-first" and answered == 0:  # a reply too many: it would answer the next request
        reply(vertices, seq, (0, 0, 0))
    # Echo: the vertex count, and the request's first three doubles
    reply(vertices, seq, (list(values) + [0, 0, 0])[:3], byte_by_byte=(mode == "fragments"))
    answered += 1
