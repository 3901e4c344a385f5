"""shapely's contains, covers and touches (GEOS), audited by polyaudit as
point-in-polygon and point-in-multipolygon, each with the convention it has:
    polyaudit audit --plugin-exec "python3 examples/python/shapely_predicates.py"
contains is the open convention (the boundary is outside), covers the closed
one (the boundary is inside), and contains-or-touches reports the boundary."""
import os
import sys

from shapely.geometry import Point, Polygon

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bindings", "python"))
from polyaudit_adapter import plugin, run  # noqa: E402

# GEOS needs valid polygons: what shapely documents its predicates for
POLYGONS = "simple,nondegenerate,finite"
RINGS = "valid,finite"


def even_odd(rings):
    """The rings as one shapely geometry under the even-odd rule (valid rings nest: holes and islands)."""
    shape = Polygon(rings[0])
    for ring in rings[1:]:
        shape = shape.symmetric_difference(Polygon(ring))
    return shape


@plugin(kind="point-in-polygon", name="shapely-contains", policy="open", domain=POLYGONS)
def contains(polygon, point):
    return 1 if Polygon(polygon).contains(Point(point)) else 0


@plugin(kind="point-in-polygon", name="shapely-covers", policy="closed", domain=POLYGONS)
def covers(polygon, point):
    return 1 if Polygon(polygon).covers(Point(point)) else 0


@plugin(kind="point-in-polygon", name="shapely-touches", policy="reports-boundary", domain=POLYGONS)
def touches(polygon, point):
    shape, p = Polygon(polygon), Point(point)
    return 2 if shape.touches(p) else 1 if shape.contains(p) else 0


@plugin(kind="point-in-multipolygon", name="shapely-multi-covers", policy="closed", fill_rule="evenodd",
        domain=RINGS)
def multi_covers(rings, point):
    return 1 if even_odd(rings).covers(Point(point)) else 0


run()
