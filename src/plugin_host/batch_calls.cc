#include "plugin_host/batch_calls.h"

#include <array>

#include "polyaudit/plugin.h"

namespace polyaudit::plugin_wire {
namespace {

/// The structure of arrays of one batch, in T: the shapes, then one array per
/// query point (the point image: q; the ray image: origins, dirs).
template <class T>
struct Columns {
  std::vector<T> shapes, first, second, t;
  std::vector<int> answers;
};

template <class T>
void gather(const BatchForm& b, const std::vector<Request>& requests, std::size_t first, std::size_t last,
            Columns<T>& c) {
  const std::size_t n = requests[first].n, per = (b.ray ? 3 : 2) * n, q = b.ray ? 3 : 2, count = last - first;
  c.shapes.resize(count * per), c.first.resize(count * q), c.second.resize(b.ray ? count * 3 : 0);
  c.t.assign(count, T(0)), c.answers.assign(count, 0);
  for (std::size_t k = 0; k < count; ++k) {
    const std::vector<double>& d = requests[first + k].d;
    for (std::size_t i = 0; i < per; ++i) c.shapes[k * per + i] = T(d[i]);  // float cases are float-exact
    for (std::size_t i = 0; i < q; ++i) c.first[k * q + i] = T(d[per + i]);
    if (b.ray)
      for (std::size_t i = 0; i < 3; ++i) c.second[k * 3 + i] = T(d[per + 3 + i]);
  }
}

template <class T, class PointFn, class RayFn>
void call(const BatchForm& b, std::size_t n, std::size_t count, Columns<T>& c) {
  if (b.ray)
    reinterpret_cast<RayFn>(b.fn)(c.shapes.data(), n, c.first.data(), c.second.data(), count, c.answers.data(),
                                  c.t.data());
  else
    reinterpret_cast<PointFn>(b.fn)(c.shapes.data(), n, c.first.data(), count, c.answers.data());
}

template <class T>
void reply(const std::vector<Request>& requests, std::size_t first, const Columns<T>& c, std::vector<Reply>* out) {
  for (std::size_t k = 0; k < c.answers.size(); ++k) {
    Reply r{};
    r.ret = c.answers[k];
    r.seq = requests[first + k].seq;
    r.values[0] = double(c.t[k]);
    out->push_back(r);
  }
}

}  // namespace

void answer_batch(const BatchForm& b, const std::vector<Request>& requests, std::size_t first, std::size_t last,
                  std::vector<Reply>* out) {
  const std::size_t n = requests[first].n, count = last - first;
  if (b.single) {
    static thread_local Columns<float> c;
    gather(b, requests, first, last, c);
    call<float, polyaudit_point_batch_f32_fn, polyaudit_ray_batch_f32_fn>(b, n, count, c);
    reply(requests, first, c, out);
  } else {
    static thread_local Columns<double> c;
    gather(b, requests, first, last, c);
    call<double, polyaudit_point_batch_fn, polyaudit_ray_batch_fn>(b, n, count, c);
    reply(requests, first, c, out);
  }
}

}  // namespace polyaudit::plugin_wire
