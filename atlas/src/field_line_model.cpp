#include "petrel/atlas/field_line_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace petrel::atlas {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

FieldLineModel::FieldLineModel(const wisdom::FieldGeometry& field)
    : markings_(wisdom::MarkingsOf(field)) {
  num_lines_ = markings_.segments.size() + markings_.arcs.size();
  for (std::size_t i = 0; i < num_lines_; ++i) all_.push_back(static_cast<std::uint16_t>(i));
  // The grid covers the field and its run-off; a line is a candidate of a cell
  // if its distance to the cell's centre, less the cell's half diagonal, is not
  // more than the smallest distance of any line plus that half diagonal.
  const double margin = field.run_off + 1.0;
  x0_ = -field.half_length() - margin;
  y0_ = -field.half_width() - margin;
  nx_ = static_cast<int>(std::ceil(2.0 * (field.half_length() + margin) / cell_));
  ny_ = static_cast<int>(std::ceil(2.0 * (field.half_width() + margin) / cell_));
  const double half_diagonal = 0.5 * std::sqrt(2.0) * cell_;
  candidates_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  std::vector<double> d(num_lines_);
  Eigen::Vector2d unused;
  for (int ix = 0; ix < nx_; ++ix) {
    for (int iy = 0; iy < ny_; ++iy) {
      const Eigen::Vector2d centre(x0_ + (ix + 0.5) * cell_, y0_ + (iy + 0.5) * cell_);
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < num_lines_; ++i) {
        d[i] = ToLine(i, centre, &unused);
        nearest = std::min(nearest, d[i]);
      }
      std::vector<std::uint16_t>& c =
          candidates_[static_cast<std::size_t>(ix) * static_cast<std::size_t>(ny_) +
                      static_cast<std::size_t>(iy)];
      for (std::size_t i = 0; i < num_lines_; ++i) {
        if (d[i] - half_diagonal <= nearest + half_diagonal) {
          c.push_back(static_cast<std::uint16_t>(i));
        }
      }
    }
  }
}

int FieldLineModel::CellOf(const Eigen::Vector2d& p) const {
  const int ix = static_cast<int>(std::floor((p.x() - x0_) / cell_));
  const int iy = static_cast<int>(std::floor((p.y() - y0_) / cell_));
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return -1;
  return ix * ny_ + iy;
}

double FieldLineModel::ToLine(std::size_t i, const Eigen::Vector2d& p,
                              Eigen::Vector2d* nearest) const {
  if (i < markings_.segments.size()) {
    const wisdom::LineSegment& s = markings_.segments[i];
    const Eigen::Vector2d a(s.a.x, s.a.y), b(s.b.x, s.b.y);
    const Eigen::Vector2d e = b - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    *nearest = a + t * e;
    return (p - *nearest).norm();
  }
  const wisdom::LineArc& arc = markings_.arcs[i - markings_.segments.size()];
  const Eigen::Vector2d c(arc.centre.x, arc.centre.y);
  double ang = std::atan2(p.y() - c.y(), p.x() - c.x());
  while (ang < arc.start_angle) ang += 2.0 * kPi;
  if (ang <= arc.end_angle) {
    *nearest = c + arc.radius * Eigen::Vector2d(std::cos(ang), std::sin(ang));
  } else {  // nearest end of the arc
    const Eigen::Vector2d q0 =
        c + arc.radius * Eigen::Vector2d(std::cos(arc.start_angle), std::sin(arc.start_angle));
    const Eigen::Vector2d q1 =
        c + arc.radius * Eigen::Vector2d(std::cos(arc.end_angle), std::sin(arc.end_angle));
    *nearest = (p - q0).norm() < (p - q1).norm() ? q0 : q1;
  }
  return (p - *nearest).norm();
}

double FieldLineModel::Distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d nearest = p;
  const int cell = CellOf(p);
  const std::vector<std::uint16_t>& lines =
      cell < 0 ? all_ : candidates_[static_cast<std::size_t>(cell)];
  Eigen::Vector2d q;
  for (std::uint16_t i : lines) {
    const double d = ToLine(i, p, &q);
    if (d < best) {
      best = d;
      nearest = q;
    }
  }
  if (gradient) {
    const Eigen::Vector2d g = p - nearest;
    *gradient = best > 1e-9 ? Eigen::Vector2d(g / best) : Eigen::Vector2d::Zero();
  }
  return best;
}

}  // namespace petrel::atlas
