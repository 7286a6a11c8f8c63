#include "tsm/design/invariant_paving.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "tsm/common/error.h"

namespace tsm {

Paving::Paving(const Box2& domain, int cells_e, int cells_edot)
    : domain_(domain), n_e_(cells_e), n_v_(cells_edot) {
  if (cells_e < 2 || cells_edot < 2)
    throw InvalidArgument("cells", "a paving needs at least 2 x 2 cells");
  if (!(width(domain.e) > 0.0) || !(width(domain.edot) > 0.0))
    throw InvalidArgument("domain", "a paving's domain must have positive width");
  marked_.assign(static_cast<std::size_t>(n_e_) * n_v_, 0);
}

double Paving::Edge(int axis, int k) const {
  const Enclosure& d = axis == 0 ? domain_.e : domain_.edot;
  const int n = axis == 0 ? n_e_ : n_v_;
  if (k <= 0) return d.lower();
  if (k >= n) return d.upper();
  return d.lower() + (d.upper() - d.lower()) * (static_cast<double>(k) / n);
}

Box2 Paving::Cell(int i, int j) const {
  return {Enclosure(Edge(0, i), Edge(0, i + 1)), Enclosure(Edge(1, j), Edge(1, j + 1))};
}

bool Paving::Range(int axis, double lo, double hi, int& first, int& last) const {
  const Enclosure& d = axis == 0 ? domain_.e : domain_.edot;
  const int n = axis == 0 ? n_e_ : n_v_;
  if (!(lo >= d.lower() && hi <= d.upper())) return false;  // also false for NaN
  const double scale = n / (d.upper() - d.lower());
  first = std::clamp(static_cast<int>(std::floor((lo - d.lower()) * scale)), 0, n - 1);
  last = std::clamp(static_cast<int>(std::floor((hi - d.lower()) * scale)), 0, n - 1);
  // The floors may be off by one at an edge: move outward until the cells
  // computed the way Cell() computes them cover [lo, hi].
  while (first > 0 && Edge(axis, first) > lo) --first;
  while (last < n - 1 && Edge(axis, last + 1) < hi) ++last;
  return true;
}

bool Paving::Contains(double e, double edot) const {
  int i0, i1, j0, j1;
  if (!Range(0, e, e, i0, i1) || !Range(1, edot, edot, j0, j1)) return false;
  for (int i = std::max(0, i0 - 1); i <= std::min(n_e_ - 1, i1 + 1); ++i) {
    for (int j = std::max(0, j0 - 1); j <= std::min(n_v_ - 1, j1 + 1); ++j) {
      if (!Marked(i, j)) continue;
      const Box2 c = Cell(i, j);
      if (in(e, c.e) && in(edot, c.edot)) return true;
    }
  }
  return false;
}

bool Paving::MarkBox(const Box2& b, std::vector<std::pair<int, int>>* todo) {
  int i0, i1, j0, j1;
  if (!Touched(b, i0, i1, j0, j1)) return false;
  for (int i = i0; i <= i1; ++i) {
    for (int j = j0; j <= j1; ++j) {
      std::uint8_t& m = marked_[Index(i, j)];
      if (m) continue;
      m = 1;
      ++count_;
      if (todo) todo->emplace_back(i, j);
    }
  }
  return true;
}

bool Paving::Mark(const Box2& b) { return MarkBox(b, nullptr); }

void Paving::Add(const Paving& other) {
  for (std::size_t k = 0; k < marked_.size(); ++k) {
    if (!other.marked_[k] || marked_[k]) continue;
    marked_[k] = 1;
    ++count_;
  }
}

bool Paving::Within(const Paving& other) const {
  for (std::size_t k = 0; k < marked_.size(); ++k) {
    if (marked_[k] && !other.marked_[k]) return false;
  }
  return true;
}

void Paving::Close(const Box2& seed, const std::function<Box2(const Box2&)>& image) {
  std::vector<std::pair<int, int>> todo;
  escaped_ = !MarkBox(seed, &todo);
  while (!todo.empty() && !escaped_) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    escaped_ = !MarkBox(image(Cell(i, j)), &todo);
  }
}

void Paving::CloseUnion(const Box2& seed, const Images& images) {
  std::vector<std::pair<int, int>> todo;
  std::vector<Box2> out;
  escaped_ = !MarkBox(seed, &todo);
  while (!todo.empty() && !escaped_) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    out.clear();
    images(Cell(i, j), out);
    for (const Box2& b : out) escaped_ = escaped_ || !MarkBox(b, &todo);
  }
}

Box2 Paving::Hull() const {
  bool any = false;
  Box2 h{Enclosure(0.0), Enclosure(0.0)};
  for (int i = 0; i < n_e_; ++i) {
    for (int j = 0; j < n_v_; ++j) {
      if (!Marked(i, j)) continue;
      const Box2 c = Cell(i, j);
      h = any ? Box2{hull(h.e, c.e), hull(h.edot, c.edot)} : c;
      any = true;
    }
  }
  return h;
}

void Paving::ForEachMarked(const std::function<void(const Box2&)>& f) const {
  for (int i = 0; i < n_e_; ++i) {
    for (int j = 0; j < n_v_; ++j) {
      if (Marked(i, j)) f(Cell(i, j));
    }
  }
}

}  // namespace tsm
