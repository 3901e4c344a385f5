// Hostile Node.js process plugins (tests/cli/exec_plugin_test.sh), through the
// adapter: usage node hostile_child.mjs MODE, MODE prints, throws, spins, or
// (the batch form) batch-throws or batch-exits.
import { plugin, run } from '../../bindings/node/polyaudit_adapter.mjs';

const mode = process.argv[2];
const pnpoly = (polygon, [x, y]) => {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i], [xj, yj] = polygon[j];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside ? 1 : 0;
};
const answers = {
  prints: (polygon, q) => { console.log('noise '.repeat(50)); console.error('more noise'); return pnpoly(polygon, q); },
  throws: (polygon, q) => { if (polygon.length >= 6) throw new Error('a polygon too long'); return pnpoly(polygon, q); },
  spins: (polygon, q) => { while (polygon.length >= 6); return pnpoly(polygon, q); },
};
// The batch form: throws (or exits at once) on a whole batch when one of its queries has x < 0
const batchFault = { 'batch-throws': () => { throw new Error('a query with x < 0'); }, 'batch-exits': () => process.exit(3) };
const batch = (fault) => (polygons, points, N) => {
  const n = polygons.length / (2 * N);
  for (let k = 0; k < N; ++k) if (points[2 * k] < 0) fault();
  return Array.from({ length: N }, (_, k) => pnpoly(Array.from({ length: n }, (_, i) =>
    [polygons[2 * (k * n + i)], polygons[2 * (k * n + i) + 1]]), [points[2 * k], points[2 * k + 1]]));
};
if (mode in batchFault)
  plugin({ kind: 'point-in-polygon', name: `node-hostile-${mode}`, policy: 'any', batch: true }, batch(batchFault[mode]));
else
  plugin({ kind: 'point-in-polygon', name: `node-hostile-${mode}`, policy: 'any' }, answers[mode]);
run();
