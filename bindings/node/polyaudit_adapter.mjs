// polyaudit's process protocol, version 1, in Node.js (docs/protocol.md).
//
//   import { plugin, run } from './polyaudit_adapter.mjs';
//   plugin({ kind: 'point-in-polygon', name: 'my-inside', policy: 'half-open' },
//          (polygon, point) => ...);   // [[x, y], ...], [x, y] -> 0 outside, 1 inside, 2 boundary
//   run();
//
//   polyaudit audit --plugin-exec "node mine.mjs"
//
// Node's standard library only. polyaudit starts the program with the
// protocol on file descriptors 3 (requests) and 4 (replies) and
// POLYAUDIT_MODE set: `describe` (send the descriptors) or `serve` (answer
// cases for the entry POLYAUDIT_ENTRY). Standard output and error are
// captured to a file, so console.log never touches the protocol. A thrown
// exception is a crash finding for that case (polyaudit restarts the program).
//
// Each kind's function takes and returns what the C ABI's does (plugin.h), as
// in the Python adapter: points as [x, y] or [x, y, z] arrays, rays as
// (vertices, origin, direction) -> 0 | [1, t] | [2, t], barycentric as
// (triangle, point) -> [l0, l1, l2] | null, ray-box as (lo, hi, origin,
// direction, tMin, tMax) -> 0 | [code, tEnter, tExit], ray-mesh as (vertices,
// faces, origin, direction[, spawnFace]) -> 0 | [code, t, face]. Every kind
// may return REFUSED (-1).
import fs from 'node:fs';

export const PROTOCOL = 1;
export const ABI_VERSION = 3;
export const REFUSED = -1;
const REQUEST_FD = 3;
const REPLY_FD = 4;

const entries = [];

/** Registers fn with its contract (the fields of struct polyaudit_info; tMin, tMax numbers). */
export function plugin(contract, fn) {
  const d = { abi_version: ABI_VERSION, name: contract.name ?? fn.name, kind: contract.kind,
              scalar: contract.scalar ?? 'double' };
  for (const [key, field] of [['policy', 'policy'], ['fillRule', 'fill_rule'], ['domain', 'domain']])
    if (contract[key] !== undefined) d[field] = contract[key];
  for (const [key, field] of [['tMin', 't_min'], ['tMax', 't_max']])
    if (contract[key] !== undefined) d[field] = contract[key] === Infinity ? 'inf' : hexfloat(contract[key]);
  if (contract.tMinInclusive) d.t_min_inclusive = true;
  if (contract.spawnFace) d.spawn_face = true;
  entries.push({ name: d.name, descriptor: d, fn });
  return fn;
}

/** A double as C's %a writes it (exact). */
function hexfloat(v) {
  if (v === 0) return Object.is(v, -0) ? '-0x0p+0' : '0x0p+0';
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, v);
  const hi = view.getUint32(0), lo = view.getUint32(4);
  const sign = hi >>> 31 ? '-' : '';
  let exp = (hi >>> 20) & 0x7ff;
  let mant = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let lead = 1n;
  if (exp === 0) { lead = 0n; exp = 1; }  // subnormal
  let digits = mant.toString(16).padStart(13, '0').replace(/0+$/, '');
  return `${sign}0x${lead}${digits ? '.' + digits : ''}p${exp - 1023 >= 0 ? '+' : ''}${exp - 1023}`;
}

const pairs = (d, n, at = 0) => Array.from({ length: n }, (_, i) => [d[at + 2 * i], d[at + 2 * i + 1]]);
const triples = (d, n, at = 0) => Array.from({ length: n }, (_, i) => [d[at + 3 * i], d[at + 3 * i + 1], d[at + 3 * i + 2]]);
const faces = (d, at) => triples(d, Math.floor((d.length - at) / 3), at);

// Each image kind (POLYAUDIT_KIND): its function called on a request's n and doubles (the wire layout)
const CALLS = {
  'point-in-polygon': (fn, n, d) => fn(pairs(d, n), [d[2 * n], d[2 * n + 1]]),
  'point-in-multipolygon': (fn, n, d) => {
    const xy = pairs(d, n);
    const starts = Array.from(d.subarray(2 * n + 2));
    if (starts.length === 0) starts.push(0);
    const rings = [];
    for (let k = 0; k + 1 < starts.length; ++k) rings.push(xy.slice(starts[k], starts[k + 1]));
    return fn(rings, [d[2 * n], d[2 * n + 1]]);
  },
  'ray-triangle': (fn, n, d) => fn(triples(d, n), [d[3 * n], d[3 * n + 1], d[3 * n + 2]],
                                   [d[3 * n + 3], d[3 * n + 4], d[3 * n + 5]]),
  'barycentric': (fn, n, d) => {
    const lambda = fn(pairs(d, 3), [d[6], d[7]]);
    if (lambda === null || lambda === undefined) return [1];
    if (lambda === REFUSED) return REFUSED;
    return [0, ...lambda];
  },
  'point-in-polyhedron': (fn, n, d) => fn(triples(d, n), faces(d, 3 * n + 3), [d[3 * n], d[3 * n + 1], d[3 * n + 2]]),
  'ray-box': (fn, n, d) => fn([d[0], d[1], d[2]], [d[3], d[4], d[5]], [d[6], d[7], d[8]], [d[9], d[10], d[11]],
                              d[12], d[13]),
  'ray-mesh': (fn, n, d, spawn) => {
    const rest = d.length - (3 * n + 6);
    const f = triples(d, Math.floor(rest / 3), 3 * n + 6);
    const args = [triples(d, n), f, [d[3 * n], d[3 * n + 1], d[3 * n + 2]], [d[3 * n + 3], d[3 * n + 4], d[3 * n + 5]]];
    if (spawn) args.push(rest % 3 === 1 ? d[d.length - 1] : -1);
    return fn(...args);
  },
};

function readExactly(fd, buffer) {
  let got = 0;
  while (got < buffer.length) {
    const n = fs.readSync(fd, buffer, got, buffer.length - got, null);
    if (n === 0) return false;  // polyaudit closed the pipe
    got += n;
  }
  return true;
}

function writeAll(fd, buffer) {
  for (let at = 0; at < buffer.length;) at += fs.writeSync(fd, buffer, at, buffer.length - at);
}

function handshake(status, message) {
  const text = Buffer.from(message, 'utf8');
  const head = Buffer.alloc(8);
  head.writeInt32LE(status, 0);
  head.writeInt32LE(text.length, 4);
  writeAll(REPLY_FD, Buffer.concat([head, text]));
}

/** Speaks the protocol on descriptors 3 and 4 as POLYAUDIT_MODE says. */
export function run() {
  const mode = process.env.POLYAUDIT_MODE;
  if (process.env.POLYAUDIT_PROTOCOL !== String(PROTOCOL) || !['describe', 'serve'].includes(mode)) {
    process.stderr.write(`this program is a polyaudit plugin: run it as polyaudit audit --plugin-exec "node ${process.argv.slice(1).join(' ')}"\n`);
    process.exit(2);
  }
  if (mode === 'describe') {
    handshake(0, JSON.stringify(entries.map((e) => ({ entry: e.name, descriptor: e.descriptor }))));
    process.exit(0);
  }
  const chosen = entries.find((e) => e.name === process.env.POLYAUDIT_ENTRY);
  const call = CALLS[process.env.POLYAUDIT_KIND];
  if (!chosen || !call) {
    handshake(1, `no entry '${process.env.POLYAUDIT_ENTRY}' of kind '${process.env.POLYAUDIT_KIND}' in this program`);
    process.exit(2);
  }
  const spawn = process.env.POLYAUDIT_SIGNATURE === 'spawn';
  handshake(0, '');
  const header = Buffer.alloc(12);
  const reply = Buffer.alloc(32);
  for (;;) {
    if (!readExactly(REQUEST_FD, header)) process.exit(0);
    const n = header.readUInt32LE(0), count = header.readUInt32LE(4), seq = header.readUInt32LE(8);
    const body = Buffer.alloc(8 * count);
    if (!readExactly(REQUEST_FD, body)) process.exit(0);
    const d = new Float64Array(body.buffer, body.byteOffset, count);
    const result = call(chosen.fn, n, d, spawn);
    const [code, ...values] = Array.isArray(result) ? result : [result];
    reply.writeInt32LE(Number(code) | 0, 0);
    reply.writeUInt32LE(seq, 4);
    for (let k = 0; k < 3; ++k) reply.writeDoubleLE(k < values.length ? Number(values[k]) : 0, 8 + 8 * k);
    writeAll(REPLY_FD, reply);  // one by one: a crash is always the case being answered
  }
}
