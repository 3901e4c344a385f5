// Hostile Node.js process plugins (tests/cli/exec_plugin_test.sh), through the
// adapter: usage node hostile_child.mjs MODE, MODE prints, throws or spins.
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
plugin({ kind: 'point-in-polygon', name: `node-hostile-${mode}`, policy: 'any' }, answers[mode]);
run();
