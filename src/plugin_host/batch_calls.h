#pragma once
// Private to src/plugin_host: the child's calls of a plugin's batch form
// (plugin.h: SYMBOL_batch beside SYMBOL), for the point image
// (point-in-polygon, convex, triangle) and the ray image (ray-triangle,
// ray-polygon): the requests of one layout gathered into structure of
// arrays, answered by one call.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "wire.h"

namespace polyaudit::plugin_wire {

/// A request as the child read it.
struct Request {
  std::uint32_t n = 0, seq = 0;
  std::vector<double> d;
};

/// A batch form and how to call it.
struct BatchForm {
  void* fn = nullptr;
  bool ray = false;     ///< the ray image, else the point image
  bool single = false;  ///< the float signature
};

/// The replies of requests [first, last), all of one layout (the same n and
/// number of doubles), from one call of the batch form; appended to *out.
void answer_batch(const BatchForm& b, const std::vector<Request>& requests, std::size_t first, std::size_t last,
                  std::vector<Reply>* out);

}  // namespace polyaudit::plugin_wire
