#pragma once
/// @file
/// Distance from any point of the field to the nearest painted line, with its
/// gradient: what self-localization matches seen line points against.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/field_markings.h"

namespace petrel::atlas {

/// The field's markings (wisdom::MarkingsOf) as an exact distance function.
/// Localization asks it hundreds of times a tick, so the constructor files, for
/// every cell of a coarse grid over the field, the few lines that can be the
/// nearest to a point in the cell; a query measures only those.
class FieldLineModel {
 public:
  explicit FieldLineModel(const wisdom::FieldGeometry& field);
  /// Distance [m] from @p p (field frame) to the nearest line centre; if
  /// @p gradient is not null it receives the unit direction from that nearest
  /// point to @p p (the distance's gradient). Nullable: gradient.
  double Distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient = nullptr) const;
  const wisdom::FieldMarkings& markings() const { return markings_; }

 private:
  // Distance from @p p to line @p i (segments first, then arcs) and the nearest point.
  double ToLine(std::size_t i, const Eigen::Vector2d& p, Eigen::Vector2d* nearest) const;
  // The cell of @p p, or -1 outside the grid (every line is then a candidate).
  int CellOf(const Eigen::Vector2d& p) const;

  wisdom::FieldMarkings markings_;
  std::size_t num_lines_ = 0;
  double cell_ = 0.5;  // [m]
  double x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::uint16_t>> candidates_;  // per cell: lines that can be nearest
  std::vector<std::uint16_t> all_;
};

}  // namespace petrel::atlas
