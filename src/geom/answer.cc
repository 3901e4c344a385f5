#include "geom/answer.h"

namespace polyaudit {

std::string_view name(Side s) {
  switch (s) {
    case Side::outside: return "outside";
    case Side::boundary: return "boundary";
    case Side::inside: return "inside";
  }
  return "?";
}
std::string_view name(Hit h) {
  switch (h) {
    case Hit::miss: return "miss";
    case Hit::boundary: return "boundary";
    case Hit::hit: return "hit";
  }
  return "?";
}

}  // namespace polyaudit
