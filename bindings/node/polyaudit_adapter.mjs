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
//
// The Float64Array batch form, plugin({ ..., batch: true }, fn): fn takes the
// same arguments, each a flat typed array of N cases one after the other
// (Float64Array; faces and a spawn face Int32Array), then N. The N cases
// share one layout (the same vertex and face counts). It returns the C ABI's
// answers: N codes (any array-like), or [codes, values] with values N * k
// numbers (k <= 3 per case: t; tEnter, tExit; t, face; or l0, l1, l2 with
// code 0, and code 1 for a degenerate triangle). point-in-multipolygon has no
// batch form. A batch that throws is bisected: the cases before the one that
// throws are answered, so polyaudit names that case.
//
// POLYAUDIT_MODE=loop times fn alone on pre-decoded cases: the requests on
// descriptor 3 are read to their end and decoded first, then fn is called on
// them for POLYAUDIT_LOOP_SECONDS (with POLYAUDIT_LOOP_DECODE=1, each call's
// arguments built from its doubles again), and the handshake's message is
// {"cases": calls, "seconds": elapsed}. `make bench` compares it with the
// audit's rate over the protocol.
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
  if (contract.batch && contract.kind === 'point-in-multipolygon')
    throw new Error('point-in-multipolygon has no batch form: its rings differ case by case');
  entries.push({ name: d.name, descriptor: d, fn, batch: Boolean(contract.batch) });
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

// Fresh arrays on every call (a function may keep or change its arguments), built by plain loops
function pairs(d, n, at = 0) {
  const out = new Array(n);
  for (let i = 0; i < n; ++i) out[i] = [d[at + 2 * i], d[at + 2 * i + 1]];
  return out;
}
function triples(d, n, at = 0) {
  const out = new Array(n);
  for (let i = 0; i < n; ++i) out[i] = [d[at + 3 * i], d[at + 3 * i + 1], d[at + 3 * i + 2]];
  return out;
}
const faces = (d, at) => triples(d, Math.floor((d.length - at) / 3), at);

// Each image kind (POLYAUDIT_KIND): its function's arguments from a request's n and doubles (the wire layout)
const ARGS = {
  'point-in-polygon': (n, d) => [pairs(d, n), [d[2 * n], d[2 * n + 1]]],
  'point-in-multipolygon': (n, d) => {
    const xy = pairs(d, n);
    const starts = Array.from(d.subarray(2 * n + 2));
    if (starts.length === 0) starts.push(0);
    const rings = [];
    for (let k = 0; k + 1 < starts.length; ++k) rings.push(xy.slice(starts[k], starts[k + 1]));
    return [rings, [d[2 * n], d[2 * n + 1]]];
  },
  'ray-triangle': (n, d) => [triples(d, n), [d[3 * n], d[3 * n + 1], d[3 * n + 2]],
                             [d[3 * n + 3], d[3 * n + 4], d[3 * n + 5]]],
  'barycentric': (n, d) => [pairs(d, 3), [d[6], d[7]]],
  'point-in-polyhedron': (n, d) => [triples(d, n), faces(d, 3 * n + 3), [d[3 * n], d[3 * n + 1], d[3 * n + 2]]],
  'ray-box': (n, d) => [[d[0], d[1], d[2]], [d[3], d[4], d[5]], [d[6], d[7], d[8]], [d[9], d[10], d[11]], d[12], d[13]],
  'ray-mesh': (n, d, spawn) => {
    const rest = d.length - (3 * n + 6);
    const args = [triples(d, n), triples(d, Math.floor(rest / 3), 3 * n + 6), [d[3 * n], d[3 * n + 1], d[3 * n + 2]],
                  [d[3 * n + 3], d[3 * n + 4], d[3 * n + 5]]];
    if (spawn) args.push(rest % 3 === 1 ? d[d.length - 1] : -1);
    return args;
  },
};

/** [code, ...values] from what a scalar function returned (barycentric: lambdas, or null). */
function resultOf(image, result) {
  if (image === 'barycentric') {
    if (result === null || result === undefined) return [1];
    return result === REFUSED ? [REFUSED] : [0, ...result];
  }
  return Array.isArray(result) ? result : [result];
}

// Each image kind's arguments as column ranges of a request's doubles: [first, end, integer?]
function columns(image, n, count) {
  const c = (first, end, integer = false) => [first, end, integer];
  switch (image) {
    case 'point-in-polygon': return [c(0, 2 * n), c(2 * n, 2 * n + 2)];
    case 'ray-triangle': return [c(0, 3 * n), c(3 * n, 3 * n + 3), c(3 * n + 3, 3 * n + 6)];
    case 'barycentric': return [c(0, 6), c(6, 8)];
    case 'point-in-polyhedron': return [c(0, 3 * n), c(3 * n + 3, count, true), c(3 * n, 3 * n + 3)];
    case 'ray-box': return [c(0, 3), c(3, 6), c(6, 9), c(9, 12), c(12, 13), c(13, 14)];
    default: {  // ray-mesh: one more value when the case has a spawn face
      const spawn = (count - 3 * n - 6) % 3;
      return [c(0, 3 * n), c(3 * n + 6, count - spawn, true), c(3 * n, 3 * n + 3), c(3 * n + 3, 3 * n + 6)];
    }
  }
}

/** The [code, ...values] of each of a run's requests (one layout), by one call of fn. */
function batchAnswers(fn, image, spawn, run) {
  const { n, count } = run[0];
  const N = run.length;
  const args = columns(image, n, count).map(([first, end, integer]) => {
    const width = end - first;
    const a = integer ? new Int32Array(N * width) : new Float64Array(N * width);
    for (let k = 0; k < N; ++k) for (let i = 0; i < width; ++i) a[k * width + i] = run[k].d[first + i];
    return a;
  });
  if (spawn) {
    const rem = (count - 3 * n - 6) % 3;
    args.push(Int32Array.from(run, (r) => (rem === 1 ? r.d[count - 1] : -1)));
  }
  const result = fn(...args, N);
  const [codes, values] = Array.isArray(result) && result.length === 2 && typeof result[0] === 'object' && result[0] !== null
    ? result : [result, null];
  const k = values ? Math.floor(values.length / N) : 0;
  return Array.from({ length: N }, (_, i) => [Number(codes[i]), ...(k ? Array.from(values.subarray
    ? values.subarray(i * k, i * k + k) : values.slice(i * k, i * k + k)) : [])]);
}

/** answer(result) for each request of the run, in order; a throw is narrowed to its case, then rethrown. */
function answerBisected(fn, image, spawn, run, answer) {
  let results;
  try {
    results = batchAnswers(fn, image, spawn, run);
  } catch (e) {
    if (run.length === 1) throw e;
    const half = run.length >> 1;
    answerBisected(fn, image, spawn, run.slice(0, half), answer);
    answerBisected(fn, image, spawn, run.slice(half), answer);
    return;
  }
  for (const r of results) answer(r);
}

/** The run's requests cut where their layout (n, count) changes. */
function runsOf(chunk) {
  const runs = [];
  for (const r of chunk) {
    const last = runs[runs.length - 1];
    if (last && last[0].n === r.n && last[0].count === r.count) last.push(r);
    else runs.push([r]);
  }
  return runs;
}

/** Each chunk of complete requests as they come ({ n, count, seq, d }), until polyaudit closes the pipe. */
function* requests(fd) {
  const buffer = Buffer.alloc(1 << 20);
  let pending = Buffer.alloc(0);
  for (;;) {
    const got = fs.readSync(fd, buffer, 0, buffer.length, null);
    if (got === 0) return;
    pending = pending.length ? Buffer.concat([pending, buffer.subarray(0, got)]) : Buffer.from(buffer.subarray(0, got));
    // The complete requests' headers first, then every body copied into one aligned Float64Array
    const heads = [];
    let at = 0, doubles = 0;
    while (pending.length - at >= 12) {
      const n = pending.readUInt32LE(at), count = pending.readUInt32LE(at + 4), seq = pending.readUInt32LE(at + 8);
      if (pending.length - at - 12 < 8 * count) break;
      heads.push({ n, count, seq, from: at + 12 });
      doubles += count;
      at += 12 + 8 * count;
    }
    const all = new Float64Array(doubles);
    const bytes = new Uint8Array(all.buffer);
    const chunk = [];
    let to = 0;
    for (const { n, count, seq, from } of heads) {
      bytes.set(pending.subarray(from, from + 8 * count), 8 * to);
      chunk.push({ n, count, seq, d: all.subarray(to, to + count) });
      to += count;
    }
    pending = pending.subarray(at);
    if (chunk.length) yield chunk;
  }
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
  if (process.env.POLYAUDIT_PROTOCOL !== String(PROTOCOL) || !['describe', 'serve', 'loop'].includes(mode)) {
    process.stderr.write(`this program is a polyaudit plugin: run it as polyaudit audit --plugin-exec "node ${process.argv.slice(1).join(' ')}"\n`);
    process.exit(2);
  }
  if (mode === 'describe') {
    handshake(0, JSON.stringify(entries.map((e) => ({ entry: e.name, descriptor: e.descriptor }))));
    process.exit(0);
  }
  const chosen = entries.find((e) => e.name === process.env.POLYAUDIT_ENTRY);
  const image = process.env.POLYAUDIT_KIND;
  if (!chosen || !ARGS[image]) {
    handshake(1, `no entry '${process.env.POLYAUDIT_ENTRY}' of kind '${image}' in this program`);
    process.exit(2);
  }
  const spawn = process.env.POLYAUDIT_SIGNATURE === 'spawn';
  if (mode === 'loop') loop(chosen, image, spawn);
  handshake(0, '');
  const replies = new Replies();
  for (const chunk of requests(REQUEST_FD)) {
    try {
      if (!chosen.batch) {
        for (const r of chunk) replies.keep(r.seq, resultOf(image, chosen.fn(...ARGS[image](r.n, r.d, spawn))));
        continue;
      }
      for (const run of runsOf(chunk)) {
        let k = 0;
        answerBisected(chosen.fn, image, spawn, run, (result) => replies.keep(run[k++].seq, result));
      }
    } finally {
      replies.flush();  // the chunk's answers, those before a case that threw included
    }
  }
  process.exit(0);
}

/** Replies to descriptor 4, kept and written together: at the end of a chunk, or once the first kept one
 *  is 10 ms old (a slow function's answers come well within polyaudit's timeout). A crash loses the kept
 *  ones; polyaudit then asks the case it blames again, alone (docs/protocol.md). */
class Replies {
  constructor() { this.buffer = Buffer.alloc(32 * 1024); this.used = 0; this.since = 0; }
  /** result: [code, ...values] (at most 3 values) */
  keep(seq, result) {
    if (this.used + 32 > this.buffer.length) this.flush();
    if (this.used === 0) this.since = performance.now();
    const at = this.used;
    this.buffer.writeInt32LE(Number(result[0]) | 0, at);
    this.buffer.writeUInt32LE(seq, at + 4);
    for (let k = 1; k <= 3; ++k) this.buffer.writeDoubleLE(k < result.length ? Number(result[k]) : 0, at + 8 * k);
    this.used += 32;
    if (performance.now() - this.since > 10) this.flush();
  }
  flush() {
    if (this.used) writeAll(REPLY_FD, this.buffer.subarray(0, this.used));
    this.used = 0;
  }
}

/** POLYAUDIT_MODE=loop: fn alone, on requests decoded before the clock starts. */
function loop(chosen, image, spawn) {
  const all = [...requests(REQUEST_FD)].flat();
  const seconds = Number(process.env.POLYAUDIT_LOOP_SECONDS ?? '2');
  let once;
  if (chosen.batch) {
    const runs = runsOf(all);
    once = () => { for (const run of runs) batchAnswers(chosen.fn, image, spawn, run); };
  } else if (process.env.POLYAUDIT_LOOP_DECODE === '1') {  // each call's arguments built from its doubles
    once = () => { for (const r of all) chosen.fn(...ARGS[image](r.n, r.d, spawn)); };
  } else {
    const decoded = all.map((r) => ARGS[image](r.n, r.d, spawn));
    const fn = chosen.fn;
    once = () => { for (const args of decoded) fn(...args); };
  }
  let calls = 0;
  const start = process.hrtime.bigint();
  const elapsed = () => Number(process.hrtime.bigint() - start) / 1e9;
  while (calls === 0 || elapsed() < seconds) {
    once();
    calls += all.length;
  }
  handshake(0, JSON.stringify({ cases: calls, seconds: elapsed() }));
  process.exit(0);
}
