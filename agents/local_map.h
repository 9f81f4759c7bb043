#pragma once
// One robot's memory of what its own ring has hit, and a search for a way through it: the
// "memory of sensed points in its odometry frame" of the map law (map_law.h). A grid of
// square cells in the payload's starting frame, centred where the payload's centre started;
// a cell a hit falls in is occupied for good (the courses are static). The team's footprint
// (the payload's box, grown by a margin, at its starting angle, which the compass's hold
// keeps) is folded into the grid as it fills: each occupied cell marks every cell where the
// footprint's centre would cover it, so that the footprint's motion is a point's motion
// through the marked cells (its configuration space).
//
// plan() is A* over the eight neighbours of a cell from the footprint's centre to a
// half-plane ahead along the goal line, a step's cost its length times 1 + kLineCost |y|
// (y the cell's distance from the line: the path comes back to the line when it can). A
// path never enters a marked cell from a free one; one that starts in a marked cell (the
// team already within the margin of what it saw) may leave it.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace carry::agents {

class LocalMap {
 public:
  /// `cell` [m] > 0; `half_size` [m]: the grid spans +-half_size around the start;
  /// `footprint` the box's half extents grown by the margin [m], in the payload's frame;
  /// `angle` the payload's starting angle [rad] (the grid's axes).
  LocalMap(double cell, double half_size, const Eigen::Vector2d& footprint, double angle);

  /// A hit at `p` (world displacement from the payload centre's start [m]). Outside the grid: ignored.
  void mark(const Eigen::Vector2d& p);
  /// Whether the footprint centred at `p` covers an occupied cell (outside the grid: no).
  bool blocked(const Eigen::Vector2d& p) const;
  bool occupied(const Eigen::Vector2d& p) const;
  /// Whether the footprint's centre can move straight from a to b through unmarked cells.
  bool clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  int occupied_cells() const { return occupied_count_; }
  /// The robot's ray from `from` has passed to `to` (world displacements): the cells on the way are seen.
  void see(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
  bool seen(const Eigen::Vector2d& p) const;

  /// The goal line: through `on_line` with unit direction `d`. The path from `from` to the
  /// first cell at least `ahead` metres beyond `from` along d, as cell centres from `from`'s
  /// cell on (world displacements); empty when there is none within `max_expansions`.
  /// `side_cost` > 0 makes a step left of the line dearer by that fraction of its length,
  /// < 0 one right of it: ways round alike in length go round the side every robot prefers.
  std::vector<Eigen::Vector2d> plan(const Eigen::Vector2d& from, const Eigen::Vector2d& on_line,
                                    const Eigen::Vector2d& d, double ahead, double side_cost = 0.0,
                                    int max_expansions = 60000) const;

  static constexpr double kLineCost = 0.1;  ///< [1/m] a step's extra cost per metre off the line

 private:
  int index(const Eigen::Vector2d& p) const;  // -1 outside
  Eigen::Vector2d centre(int index) const;

  double cell_;
  int n_;  // cells on a side
  double half_;
  Eigen::Vector2d reach_;  // the footprint's half extents in cells (rounded up)
  double c_, s_;           // the grid's axes: cos and sin of the payload's starting angle
  std::vector<std::uint8_t> occupied_;  // made at the first hit
  std::vector<std::uint16_t> covered_;  // occupied cells the footprint centred here covers
  std::vector<std::uint8_t> seen_;      // a ray has passed
  int occupied_count_ = 0;
};

}  // namespace carry::agents
