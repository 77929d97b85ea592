#include "core/planning/potential_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace omni::core {
namespace {

void requirePositive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string("PotentialParams: ") + name + " must be finite and > 0");
  }
}

void requireNonNegative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0) {
    throw std::invalid_argument(std::string("PotentialParams: ") + name + " must be finite and >= 0");
  }
}

const PotentialParams& validated(const PotentialParams& p) {
  validate(p);
  return p;
}

}  // namespace

void validate(const PotentialParams& p) {
  requirePositive(p.target_gain, "target_gain (rho_T)");
  requirePositive(p.obstacle_gain, "obstacle_gain (rho_O)");
  requirePositive(p.border_gain, "border_gain (rho_B)");
  requirePositive(p.robot_radius, "robot_radius (r_R) [m]");
  requireNonNegative(p.nominal_obstacle_radius, "nominal_obstacle_radius (r_O) [m]");
  requireNonNegative(p.safety_margin, "safety_margin (epsilon) [m]");
  requirePositive(p.obstacle_influence, "obstacle_influence (M_O) [m]");
  requirePositive(p.border_influence, "border_influence (M_B) [m]");
  if (!(p.obstacle_influence >
        obstacleMinDistance(p.nominal_obstacle_radius, p.robot_radius, p.safety_margin))) {
    throw std::invalid_argument(
        "PotentialParams: obstacle_influence (M_O) must exceed r_O + r_R + epsilon");
  }
  if (!(p.border_influence > borderMinDistance(p.robot_radius, p.safety_margin))) {
    throw std::invalid_argument("PotentialParams: border_influence (M_B) must exceed r_R + epsilon");
  }
}

double obstacleMinDistance(double obstacle_radius, double robot_radius, double safety_margin) {
  return obstacle_radius + robot_radius + safety_margin;
}

double borderMinDistance(double robot_radius, double safety_margin) {
  return robot_radius + safety_margin;
}

double obstacleInfluenceDistance(const PotentialParams& params, double obstacle_radius) {
  return params.obstacle_influence + (obstacle_radius - params.nominal_obstacle_radius);
}

double repulsionNormalization(double max_distance, double min_distance) {
  const double m2 = max_distance * max_distance;
  const double mu2 = min_distance * min_distance;
  return m2 * mu2 / (m2 - mu2);
}

double targetPotential(const Vec2& d_target, double target_gain) {
  return target_gain * d_target.norm();
}

Vec2 targetNegativeGradient(const Vec2& d_target, double target_gain) {
  const double n = d_target.norm();
  if (n == 0.0) return Vec2::Zero();
  return (-target_gain / n) * d_target;
}

RepulsiveBarrier::RepulsiveBarrier(double gain, double min_distance, double max_distance) {
  if (!std::isfinite(gain) || gain <= 0.0) {
    throw std::invalid_argument("RepulsiveBarrier: gain must be finite and > 0");
  }
  if (!std::isfinite(min_distance) || min_distance <= 0.0) {
    throw std::invalid_argument("RepulsiveBarrier: min_distance (mu) must be finite and > 0 m");
  }
  if (!std::isfinite(max_distance) || max_distance <= min_distance) {
    throw std::invalid_argument(
        "RepulsiveBarrier: max_distance (M) must be finite and > min_distance (mu)");
  }
  gain_ = gain;
  min_ = min_distance;
  max_ = max_distance;
  min_sq_ = min_distance * min_distance;
  max_sq_ = max_distance * max_distance;
  kappa_ = repulsionNormalization(max_distance, min_distance);
}

double RepulsiveBarrier::value(double distance_sq) const {
  if (distance_sq >= max_sq_) return 0.0;
  if (distance_sq <= min_sq_) return gain_;
  return gain_ * kappa_ * (1.0 / distance_sq - 1.0 / max_sq_);
}

Vec2 RepulsiveBarrier::negativeGradient(const Vec2& d) const {
  const double d2 = d.squaredNorm();
  if (d2 <= min_sq_ || d2 >= max_sq_) return Vec2::Zero();
  return (2.0 * gain_ * kappa_ / (d2 * d2)) * d;
}

PotentialField::PotentialField(FieldMap map, const PotentialParams& params)
    : map_(std::move(map)),
      params_(validated(params)),
      border_barrier_(params.border_gain, borderMinDistance(params.robot_radius, params.safety_margin),
                      params.border_influence) {
  obstacle_barriers_.reserve(map_.obstacles().size());
  for (const CircleObstacle& o : map_.obstacles()) {
    obstacle_barriers_.emplace_back(
        params.obstacle_gain,
        obstacleMinDistance(o.radius, params.robot_radius, params.safety_margin),
        obstacleInfluenceDistance(params, o.radius));
  }
}

double PotentialField::borderLine(double inward_distance) const {
  // On or beyond the line the robot is past μ_B as well: the plateau of (7.34).
  if (inward_distance <= 0.0) return border_barrier_.gain();
  return border_barrier_.value(inward_distance * inward_distance);
}

double PotentialField::borderValue(const Vec2& p) const {
  double v = borderLine(p.x() + map_.halfLength());
  v += borderLine(map_.halfLength() - p.x());
  v += borderLine(p.y() + map_.halfWidth());
  v += borderLine(map_.halfWidth() - p.y());
  return v;
}

double PotentialField::obstacleValue(const Vec2& p) const {
  double v = 0.0;
  for (std::size_t i = 0; i < obstacle_barriers_.size(); ++i) {
    v += obstacle_barriers_[i].value((p - map_.obstacles()[i].centre).squaredNorm());
  }
  return v;
}

double PotentialField::value(const Vec2& p) const {
  // The order of the sum is the one sample() uses, so both agree exactly.
  double v = targetPotential(p - map_.target(), params_.target_gain) + borderValue(p);
  for (std::size_t i = 0; i < obstacle_barriers_.size(); ++i) {
    v += obstacle_barriers_[i].value((p - map_.obstacles()[i].centre).squaredNorm());
  }
  return v;
}

Vec2 PotentialField::negativeGradient(const Vec2& p) const {
  Vec2 g = targetNegativeGradient(p - map_.target(), params_.target_gain);
  // d_B,j points from the line to the robot: the inward normal times the inward distance.
  const double hl = map_.halfLength();
  const double hw = map_.halfWidth();
  const double s_left = p.x() + hl;
  const double s_right = hl - p.x();
  const double s_bottom = p.y() + hw;
  const double s_top = hw - p.y();
  if (s_left > 0.0) g += border_barrier_.negativeGradient(Vec2(s_left, 0.0));
  if (s_right > 0.0) g += border_barrier_.negativeGradient(Vec2(-s_right, 0.0));
  if (s_bottom > 0.0) g += border_barrier_.negativeGradient(Vec2(0.0, s_bottom));
  if (s_top > 0.0) g += border_barrier_.negativeGradient(Vec2(0.0, -s_top));
  for (std::size_t i = 0; i < obstacle_barriers_.size(); ++i) {
    g += obstacle_barriers_[i].negativeGradient(p - map_.obstacles()[i].centre);
  }
  return g;
}

void PotentialField::sample(const CellGrid& grid, std::vector<double>& out) const {
  out.resize(grid.size());
  const double hl = map_.halfLength();
  const double hw = map_.halfWidth();
  for (int row = 0; row < grid.rows(); ++row) {
    const double y = grid.rowY(row);
    const double b_bottom = borderLine(y + hw);
    const double b_top = borderLine(hw - y);
    double* line = out.data() + static_cast<std::size_t>(row) * grid.cols();
    for (int col = 0; col < grid.cols(); ++col) {
      const Vec2 c = grid.centre(col, row);
      double border = borderLine(c.x() + hl);
      border += borderLine(hl - c.x());
      border += b_bottom;
      border += b_top;
      line[col] = targetPotential(c - map_.target(), params_.target_gain) + border;
    }
  }
  // Beyond M an obstacle adds exactly 0.0, so visiting only its bounding box changes nothing.
  for (std::size_t i = 0; i < obstacle_barriers_.size(); ++i) {
    const RepulsiveBarrier& b = obstacle_barriers_[i];
    const Vec2& o = map_.obstacles()[i].centre;
    int c0, c1, r0, r1;
    grid.colsWithin(o.x() - b.maxDistance(), o.x() + b.maxDistance(), c0, c1);
    grid.rowsWithin(o.y() - b.maxDistance(), o.y() + b.maxDistance(), r0, r1);
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        out[static_cast<std::size_t>(grid.index(col, row))] +=
            b.value((grid.centre(col, row) - o).squaredNorm());
      }
    }
  }
}

}  // namespace omni::core
