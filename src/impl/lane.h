#pragma once
// The implementations under test are templates compiled once per lane; see
// geom/fp_lane.h for the namespace that keeps the lanes apart.
#include "geom/fp_lane.h"
