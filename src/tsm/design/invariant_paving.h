#pragma once
// A robust positively invariant set of a map of the plane, as a union of the
// cells of a uniform grid on a domain box (docs/sampled_certificate.md, "The
// set"): starting from the cells at a seed point, every cell the interval
// image of a marked cell touches is marked, until nothing new is touched.
// The marked union S then satisfies f(S) ⊆ S (each cell's image is covered by
// marked cells); it is the least such union of cells that holds the seed.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "tsm/design/interval.h"

namespace tsm {

class Paving {
 public:
  Paving(const Box2& domain, int cells_e, int cells_edot);

  const Box2& domain() const { return domain_; }
  int cells_e() const { return n_e_; }
  int cells_edot() const { return n_v_; }
  /// Cell (i, j): the i-th interval of q̃ and the j-th of q̃̇.
  Box2 Cell(int i, int j) const;
  bool Marked(int i, int j) const { return marked_[Index(i, j)] != 0; }
  /// Whether (e, ė) lies in a marked cell (closed cells).
  bool Contains(double e, double edot) const;
  /// Marked cells.
  int count() const { return count_; }
  /// Whether some image left the domain (then S is not invariant).
  bool escaped() const { return escaped_; }
  /// The interval hull of the marked cells.
  Box2 Hull() const;
  /// Calls f(cell) for every marked cell.
  void ForEachMarked(const std::function<void(const Box2&)>& f) const;

  /// The cells [e_first, e_last] × [edot_first, edot_last] that `b` touches
  /// (those Mark(b) marks); false when `b` is not inside the domain.
  bool Touched(const Box2& b, int& e_first, int& e_last, int& edot_first, int& edot_last) const {
    return Range(0, b.e.lower(), b.e.upper(), e_first, e_last) &&
           Range(1, b.edot.lower(), b.edot.upper(), edot_first, edot_last);
  }
  /// Marks every cell `b` touches; false (nothing marked) when `b` is not
  /// inside the domain.
  bool Mark(const Box2& b);
  /// Marks every cell marked in `other`, a paving of the same grid.
  void Add(const Paving& other);
  /// Whether every marked cell is marked in `other`, a paving of the same grid.
  bool Within(const Paving& other) const;

  /// Marks the cells at `seed`, then closes the set under `image`; stops as
  /// soon as an image leaves the domain (escaped()).
  void Close(double seed_e, double seed_edot, const std::function<Box2(const Box2&)>& image) {
    Close({Enclosure(seed_e), Enclosure(seed_edot)}, image);
  }
  /// Marks the cells `seed` touches, then closes the set under `image`.
  void Close(const Box2& seed, const std::function<Box2(const Box2&)>& image);
  /// The same for a map whose image of a cell is a union of boxes (a map
  /// that jumps, taken on each side of the jump): `images` appends them.
  using Images = std::function<void(const Box2&, std::vector<Box2>&)>;
  void CloseUnion(const Box2& seed, const Images& images);

 private:
  int Index(int i, int j) const { return i * n_v_ + j; }
  // Mark(b), with the newly marked cells appended to `todo` when given.
  bool MarkBox(const Box2& b, std::vector<std::pair<int, int>>* todo);
  // The cell range [first, last] of grid axis `axis` (0: q̃) that covers
  // [lo, hi]; false when [lo, hi] is not inside the domain.
  bool Range(int axis, double lo, double hi, int& first, int& last) const;
  double Edge(int axis, int k) const;

  Box2 domain_;
  int n_e_, n_v_;
  std::vector<std::uint8_t> marked_;
  int count_ = 0;
  bool escaped_ = false;
};

}  // namespace tsm
