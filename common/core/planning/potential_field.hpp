#pragma once
// The potential field planner of ch. 7.5.2 (after Weigel et al.): a conic well at the target
// and repulsive barriers around obstacles and along the field borders.

#include <vector>

#include "core/planning/cell_grid.hpp"
#include "core/planning/field_map.hpp"

namespace omni::core {

/// Parameters of the potential field; the defaults are Table 7.1.
struct PotentialParams {
  double target_gain = 1e6;               ///< ρ_T of (7.28)
  double obstacle_gain = 4e5;             ///< ρ_O of (7.30)
  double border_gain = 2e5;               ///< ρ_B of (7.34)
  double robot_radius = 0.30;             ///< r_R [m]
  double nominal_obstacle_radius = 0.30;  ///< r_O of Table 7.1, the radius M_O is given for [m]
  double safety_margin = 0.05;            ///< ε [m]
  double obstacle_influence = 0.80;       ///< M_O, measured from the centre of an r_O obstacle [m]
  double border_influence = 0.50;         ///< M_B, measured from the border line [m]
};

/// Throws std::invalid_argument unless every gain is finite and > 0, r_R > 0, r_O ≥ 0, ε ≥ 0,
/// M_O > r_O + r_R + ε and M_B > r_R + ε (each barrier needs M > μ for (7.31) and (7.35)).
void validate(const PotentialParams& params);

// (7.32) minimum distance μ_O between robot and obstacle centres
double obstacleMinDistance(double obstacle_radius, double robot_radius, double safety_margin);

// (7.36) minimum distance μ_B between the robot centre and a border line
double borderMinDistance(double robot_radius, double safety_margin);

/// Influence distance M_O,i of an obstacle of radius r_i, measured from its centre.
/// Table 7.1 gives M_O = 0.80 m for r_O = 0.30 m; for other radii the reading taken here keeps
/// the influence band at the same distance from the obstacle's surface:
/// M_O,i = M_O + (r_i − r_O). With the table values both barriers then act 0.35 m (r_R + ε)
/// to 0.50 m from the surface they guard (M_B = 0.50 m from the border line), which is the
/// symmetry Table 7.1 shows.
double obstacleInfluenceDistance(const PotentialParams& params, double obstacle_radius);

// (7.31) and (7.35) normalization κ = M²μ²/(M² − μ²) that makes a barrier continuous at μ
double repulsionNormalization(double max_distance, double min_distance);

// (7.28) conic attraction p_T = ρ_T ‖d_T‖, with d_T = x − g
double targetPotential(const Vec2& d_target, double target_gain);

// (7.29) −∇p_T = −ρ_T d_T / ‖d_T‖; zero at the target itself, where the cone has its tip
Vec2 targetNegativeGradient(const Vec2& d_target, double target_gain);

/// A repulsive barrier (7.30)/(7.34): ρ inside μ, ρκ(1/‖d‖² − 1/M²) between μ and M, 0 beyond M,
/// with κ from (7.31)/(7.35); d points from the obstacle (or the border line) to the robot.
class RepulsiveBarrier {
 public:
  /// Throws std::invalid_argument unless gain > 0, min_distance > 0 and max_distance >
  /// min_distance, all finite.
  RepulsiveBarrier(double gain, double min_distance, double max_distance);

  // (7.30)/(7.34) barrier potential from the squared distance ‖d‖²
  double value(double distance_sq) const;

  // (7.33)/(7.37) −∇p = 2ρκ d/‖d‖⁴ inside the band (μ, M), zero elsewhere. The printed
  // equations carry an extra factor μ²; the derivative of (7.30) has none (d/dx of 1/‖d‖² is
  // −2d/‖d‖⁴), so the derivative is taken, which keeps the gradient consistent with the value.
  Vec2 negativeGradient(const Vec2& d) const;

  double gain() const { return gain_; }
  double minDistance() const { return min_; }
  double maxDistance() const { return max_; }
  double kappa() const { return kappa_; }

 private:
  double gain_;
  double min_;
  double max_;
  double min_sq_;
  double max_sq_;
  double kappa_;
};

/// The potential P of (7.38) over one FieldMap: the target well plus one barrier per obstacle
/// and one per border line (x = ±length/2, y = ±width/2).
/// Reading of the border barrier beyond the line: the thesis' ‖d_B‖ = |x − b_x| would let the
/// barrier fall off again outside the field; here the distance is measured inwards and every
/// point on or beyond a line sits on the barrier's plateau ρ_B, so the field never invites a
/// path around the outside.
class PotentialField {
 public:
  /// Throws std::invalid_argument when params fail validate().
  explicit PotentialField(FieldMap map, const PotentialParams& params = {});

  // (7.38) P(x) = p_T(x) + Σ_i p_O,i(x) + Σ_j p_B,j(x)
  double value(const Vec2& p) const;
  // (7.39) −∇P(x) as the sum of the terms' negative gradients
  Vec2 negativeGradient(const Vec2& p) const;

  /// The border part Σ_j p_B,j of (7.38) at p.
  double borderValue(const Vec2& p) const;
  /// The obstacle part Σ_i p_O,i of (7.38) at p.
  double obstacleValue(const Vec2& p) const;

  /// P at every cell centre of `grid`, row-major, into `out` (resized; its capacity is reused).
  /// Agrees with value() at the centres (same terms summed in the same order); each obstacle
  /// visits only the cells inside its influence distance M_O,i.
  void sample(const CellGrid& grid, std::vector<double>& out) const;

  const FieldMap& map() const { return map_; }
  const PotentialParams& params() const { return params_; }
  /// The barrier of obstacle i (same order as map().obstacles()).
  const RepulsiveBarrier& obstacleBarrier(std::size_t i) const { return obstacle_barriers_[i]; }
  const RepulsiveBarrier& borderBarrier() const { return border_barrier_; }

 private:
  // One border line's (7.34) term from the inward distance s to that line.
  double borderLine(double inward_distance) const;

  FieldMap map_;
  PotentialParams params_;
  RepulsiveBarrier border_barrier_;
  std::vector<RepulsiveBarrier> obstacle_barriers_;
};

}  // namespace omni::core
