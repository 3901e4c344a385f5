#pragma once
// Whether closed rings are simple, and whether simple rings touch only as
// OGC allows, in O(n log n): Shamos and Hoey's sweep (1976), on exact
// predicates and with every degenerate case decided, not assumed away.
//
// The sweep visits the vertices in (x, y) order: a vertical line swept to
// the right, tilted infinitesimally so that it meets the points of one x
// from below to above. The edges it crosses are kept ordered along it; two
// edges that meet where they must not are neighbours in that order at some
// event at or before the leftmost such point, so testing every pair that
// becomes neighbours finds one if there is one. Allowed contacts (adjacent
// edges at their shared vertex; edges of two rings touching at a vertex)
// never swap two edges in the order, so they leave the argument intact.
//
// G, the geometry, supplies exact predicates on its point type P:
//   int orient(const P& a, const P& b, const P& c)  sign of det[b - a, c - a]
//   bool less(const P& a, const P& b)              (x, y) lexicographic order
//   bool equal(const P& a, const P& b)
#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <set>
#include <unordered_set>
#include <vector>

namespace polyaudit {

namespace ring_sweep_detail {

template <class P, class G>
class RingSweep {
 public:
  /// `rings`: closed rings (edge i joins vertex i and i + 1, cyclically).
  /// With `touch_once`, edges of different rings may touch at a vertex of
  /// one of them, and each pair of rings may meet at most at one point.
  RingSweep(const std::vector<const std::vector<P>*>& rings, const G& g, bool touch_once)
      : g_(g), touch_once_(touch_once), status_(Order{this}) {
    for (std::uint32_t r = 0; r < rings.size(); ++r) {
      const std::vector<P>& v = *rings[r];
      for (std::uint32_t i = 0; i < v.size(); ++i) {
        const P& a = v[i];
        const P& b = v[(i + 1) % v.size()];
        const bool forward = g_.less(a, b);
        segments_.push_back({forward ? &a : &b, forward ? &b : &a, r, i, std::uint32_t(v.size())});
      }
    }
  }

  /// True when no two edges meet where they must not.
  bool run() {
    std::vector<Event> events;
    events.reserve(2 * segments_.size());
    for (std::uint32_t s = 0; s < segments_.size(); ++s) {
      events.push_back({s, false});
      events.push_back({s, true});
    }
    std::sort(events.begin(), events.end(), [&](const Event& a, const Event& b) {
      const P& p = point(a);
      const P& q = point(b);
      if (g_.less(p, q)) return true;
      if (g_.less(q, p)) return false;
      return a.end > b.end;  // at one point, edges leave before edges arrive
    });
    position_.resize(segments_.size());
    for (std::size_t first = 0; first < events.size() && !forbidden_;) {
      std::size_t last = first + 1;
      while (last < events.size() && g_.equal(point(events[last]), point(events[first]))) ++last;
      visit(events, first, last);
      first = last;
    }
    return !forbidden_;
  }

 private:
  struct Segment {
    const P* left;   ///< the (x, y)-smaller end
    const P* right;  ///< the (x, y)-larger end
    std::uint32_t ring, index, ring_size;
  };
  struct Event {
    std::uint32_t segment;
    bool end;  ///< the segment's right end (else its left end)
  };
  static constexpr std::uint32_t kProbe = std::numeric_limits<std::uint32_t>::max();

  /// The sweep order: `a` below `b` where the sweep line meets them. The set
  /// compares only its key (the edge being inserted, or a probe point) with
  /// edges already in it.
  struct Order {
    RingSweep* sweep;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      if (a == sweep->key_) return sweep->key_against(b) < 0;
      return sweep->key_against(a) > 0;
    }
  };
  using Status = std::set<std::uint32_t, Order>;

  const P& point(const Event& e) const { return e.end ? *segments_[e.segment].right : *segments_[e.segment].left; }

  /// Where the key lies against edge t in the sweep order: -1 below, +1
  /// above, 0 (a probe point only) on t. A key edge that overlaps t, or
  /// starts where it must not, is a forbidden contact.
  int key_against(std::uint32_t t) {
    const Segment& e = segments_[t];
    if (key_ == kProbe) return g_.orient(*e.left, *e.right, *probe_);
    const Segment& s = segments_[key_];
    const P& p = *s.left;
    const int side = g_.orient(*e.left, *e.right, p);
    if (side != 0) return side;
    // p on t (t spans the sweep line at p): both start at p, or p is inside t
    const bool shared_start = g_.equal(p, *e.left);
    if (!shared_start && s.ring == e.ring) forbidden_ = true;  // a vertex inside an edge of its own ring
    const int turn = shared_start ? g_.orient(p, *e.right, *s.right) : g_.orient(*e.left, *e.right, *s.right);
    if (turn != 0) return turn;
    forbidden_ = true;  // collinear from p on: the two overlap
    return 1;
  }

  bool adjacent(const Segment& s, const Segment& t) const {
    if (s.ring != t.ring) return false;
    return (s.index + 1) % s.ring_size == t.index || (t.index + 1) % t.ring_size == s.index;
  }

  /// Edges s and t meet where they must not.
  bool conflict(std::uint32_t a, std::uint32_t b) const {
    const Segment& s = segments_[a];
    const Segment& t = segments_[b];
    if (g_.less(*s.right, *t.left) || g_.less(*t.right, *s.left)) return false;  // apart in x
    const int o1 = g_.orient(*s.left, *s.right, *t.left), o2 = g_.orient(*s.left, *s.right, *t.right);
    const int o3 = g_.orient(*t.left, *t.right, *s.left), o4 = g_.orient(*t.left, *t.right, *s.right);
    if (o1 * o2 > 0 || o3 * o4 > 0) return false;  // one lies on one side of the other's line
    if (o1 == 0 && o2 == 0) {                      // collinear, and they share a point only if spans overlap
      const P& start = g_.less(*s.left, *t.left) ? *t.left : *s.left;
      const P& stop = g_.less(*s.right, *t.right) ? *s.right : *t.right;
      if (g_.less(stop, start)) return false;
      if (s.ring == t.ring) return !adjacent(s, t);
      return g_.less(start, stop);  // a common piece of positive length
    }
    // They meet: crossing where both are straight, or at an end of one
    if (s.ring == t.ring) return !adjacent(s, t);
    return o1 * o2 < 0 && o3 * o4 < 0;  // (two rings exist only with touch_once)
  }

  void check(typename Status::iterator a, typename Status::iterator b) {
    if (!forbidden_ && conflict(*a, *b)) forbidden_ = true;
  }

  /// The rings that meet at p: each pair may do so at one point only.
  void note_contacts(const P& p, const std::vector<Event>& events, std::size_t first, std::size_t last) {
    rings_here_.clear();
    key_ = kProbe;
    probe_ = &p;
    const auto [from, to] = status_.equal_range(kProbe);  // the edges through p
    for (auto it = from; it != to; ++it) rings_here_.push_back(segments_[*it].ring);
    for (std::size_t k = first; k < last; ++k)
      if (!events[k].end) rings_here_.push_back(segments_[events[k].segment].ring);
    std::sort(rings_here_.begin(), rings_here_.end());
    rings_here_.erase(std::unique(rings_here_.begin(), rings_here_.end()), rings_here_.end());
    for (std::size_t i = 0; i < rings_here_.size(); ++i)
      for (std::size_t j = i + 1; j < rings_here_.size(); ++j)
        if (!touching_.insert(std::uint64_t(rings_here_[i]) << 32 | rings_here_[j]).second) forbidden_ = true;
  }

  /// The events at one point: contacts, then the edges that end, then those that start.
  void visit(const std::vector<Event>& events, std::size_t first, std::size_t last) {
    if (touch_once_) note_contacts(point(events[first]), events, first, last);
    for (std::size_t k = first; k < last && !forbidden_ && events[k].end; ++k) {
      const auto it = position_[events[k].segment];
      assert(it != status_.end() && *it == events[k].segment);  // an edge ends only after it started
      const auto below = it == status_.begin() ? status_.end() : std::prev(it), above = std::next(it);
      status_.erase(it);
      if (below != status_.end() && above != status_.end()) check(below, above);
    }
    for (std::size_t k = first; k < last && !forbidden_; ++k) {
      if (events[k].end) continue;
      key_ = events[k].segment;
      const auto [it, inserted] = status_.insert(key_);
      if (!inserted) forbidden_ = true;
      if (forbidden_) return;
      position_[key_] = it;
      if (it != status_.begin()) check(std::prev(it), it);
      if (std::next(it) != status_.end()) check(it, std::next(it));
    }
  }

  const G& g_;
  const bool touch_once_;
  std::vector<Segment> segments_;
  Status status_;
  std::vector<typename Status::iterator> position_;
  std::uint32_t key_ = kProbe;
  const P* probe_ = nullptr;
  bool forbidden_ = false;
  std::vector<std::uint32_t> rings_here_;
  std::unordered_set<std::uint64_t> touching_;
};

}  // namespace ring_sweep_detail

/// A closed ring is simple: its vertices pairwise distinct, no two
/// consecutive edges folding back along one line, and no two other edges
/// meeting (closed segments). Fewer than three vertices: simple only with
/// fewer than two. O(n log n) predicates.
template <class P, class G>
bool simple_ring(const std::vector<P>& v, const G& g) {
  const std::size_t n = v.size();
  if (n < 3) return n < 2;
  std::vector<const P*> sorted;
  sorted.reserve(n);
  for (const P& p : v) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(), [&](const P* a, const P* b) { return g.less(*a, *b); });
  for (std::size_t i = 1; i < n; ++i)
    if (g.equal(*sorted[i - 1], *sorted[i])) return false;
  for (std::size_t i = 0; i < n; ++i) {  // the edges into and out of vertex i fold back
    const P& a = v[(i + n - 1) % n];
    const P& b = v[i];
    const P& c = v[(i + 1) % n];
    if (g.orient(a, b, c) == 0 && g.less(a, b) == g.less(c, b)) return false;
  }
  return ring_sweep_detail::RingSweep<P, G>({&v}, g, false).run();
}

/// Simple rings meet only as OGC allows: no two cross or share a piece of
/// an edge, and each pair touches at most at one point. O(n log n)
/// predicates plus the number of contacts.
template <class P, class G>
bool rings_touch_at_most_once(const std::vector<const std::vector<P>*>& rings, const G& g) {
  return ring_sweep_detail::RingSweep<P, G>(rings, g, true).run();
}

}  // namespace polyaudit
