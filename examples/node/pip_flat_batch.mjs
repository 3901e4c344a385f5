// npm's point-in-polygon in its flat form (point-in-polygon/flat.js), called
// on the adapter's Float64Array batch: every case of a batch in one call, each
// polygon read in place from the batch's array.
//   polyaudit audit --plugin-exec "node examples/node/pip_flat_batch.mjs"
import pointInPolygonFlat from 'point-in-polygon/flat.js';
import { plugin, run } from '../../bindings/node/polyaudit_adapter.mjs';

plugin({ kind: 'point-in-polygon', name: 'npm-point-in-polygon-flat', policy: 'any', batch: true },
       (polygons, points, N) => {
         const width = polygons.length / N;  // 2 n doubles per polygon
         const codes = new Int32Array(N);
         for (let k = 0; k < N; ++k)
           codes[k] = pointInPolygonFlat([points[2 * k], points[2 * k + 1]], polygons, k * width, (k + 1) * width) ? 1 : 0;
         return codes;
       });
run();
