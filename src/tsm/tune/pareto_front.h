#pragma once
// Figures of a Pareto front (minimised objectives, one vector per point):
// the reference point and hypervolume, the knee, dominance of an outside point.
#include <cstddef>
#include <vector>

namespace tsm {

using Objectives = std::vector<double>;

/// Per objective, the worst value of `front` and `extra` (e.g. the spec's own
/// gains) plus 10 % of that range (1 % of |worst| when the range is zero,
/// and 1 when both are): every point strictly dominates it.
Objectives ReferencePoint(const std::vector<Objectives>& front,
                          const std::vector<Objectives>& extra);

/// The volume dominated by `front` up to `reference` (pagmo2's hypervolume).
double Hypervolume(const std::vector<Objectives>& front, const Objectives& reference);

/// The knee: in objectives scaled to [0, 1] over the front, the point
/// farthest on the ideal side of the hyperplane through the extremes (each
/// objective's best point); when the extremes do not span a hyperplane,
/// the point of least sum of scaled objectives. 0 for fewer than 3 points.
size_t KneeIndex(const std::vector<Objectives>& front);

/// True when some point of `front` dominates `p` (no worse in every
/// objective, better in one).
bool Dominated(const std::vector<Objectives>& front, const Objectives& p);

}  // namespace tsm
