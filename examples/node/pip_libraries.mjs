// Two npm point-in-polygon libraries audited by polyaudit (bindings/node):
//   cd examples/node && npm ci && cd ../..
//   polyaudit audit --plugin-exec "node examples/node/pip_libraries.mjs"
// point-in-polygon (PNPOLY's crossing test: the boundary is undefined, so
// policy any), and turf's booleanPointInPolygon with both of its conventions:
// the boundary inside (default, closed) and ignoreBoundary (open).
import pointInPolygon from 'point-in-polygon';
import { booleanPointInPolygon } from '@turf/boolean-point-in-polygon';
import { plugin, run } from '../../bindings/node/polyaudit_adapter.mjs';

plugin({ kind: 'point-in-polygon', name: 'npm-point-in-polygon', policy: 'any' },
       (polygon, point) => (pointInPolygon(point, polygon) ? 1 : 0));

// GeoJSON rings are closed: the first position again at the end
const geojson = (polygon) => ({ type: 'Polygon', coordinates: [[...polygon, polygon[0]]] });

plugin({ kind: 'point-in-polygon', name: 'turf-boolean-point-in-polygon', policy: 'closed' },
       (polygon, point) => (booleanPointInPolygon(point, geojson(polygon)) ? 1 : 0));

plugin({ kind: 'point-in-polygon', name: 'turf-ignore-boundary', policy: 'open' },
       (polygon, point) => (booleanPointInPolygon(point, geojson(polygon), { ignoreBoundary: true }) ? 1 : 0));

console.log('this line goes to the capture file, never to the protocol');
run();
