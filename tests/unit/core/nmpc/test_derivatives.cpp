// The NLP's exact derivatives against central finite differences of its own values, over
// many random states and inputs, for both formulations, both orientation laws and dribbling.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/nmpc/nmpc_problem.hpp"
#include "core/paths/eight_path.hpp"
#include "core/paths/sinusoid_path.hpp"

namespace omni::core {
namespace {

struct Case {
  const char* name;
  NmpcParams params;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"op-constant", NmpcParams::thesisOrthogonalProjection()});
  NmpcParams op_dyn = NmpcParams::thesisOrthogonalProjection();
  op_dyn.orientation = OrientationMode::kCurvature;
  c.push_back({"op-curvature", op_dyn});
  c.push_back({"vv-constant", NmpcParams::thesisVirtualVehicle()});
  NmpcParams vv_dyn = NmpcParams::thesisVirtualVehicle();
  vv_dyn.orientation = OrientationMode::kCurvature;
  vv_dyn.horizon_steps = 5;
  vv_dyn.control_steps = 3;
  c.push_back({"vv-curvature-held", vv_dyn});
  c.push_back({"dribbling", NmpcParams::thesisDribbling(0.25)});
  return c;
}

// A random start near the path (within 0.2 m, heading within 1 rad of the tangent) and random
// inputs inside the bounds.
void randomPoint(std::mt19937& rng, const Path& path, NmpcProblem& problem, Eigen::VectorXd& x,
                 double& s0) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  // Away from an open path's ends, and where the path's radius is at least 0.5 m, so that the
  // start is never near a centre of curvature (where the projection is singular).
  PathPoint p;
  do {
    s0 = (0.5 + 0.3 * uni(rng)) * path.length();
    p = path.at(s0);
  } while (std::abs(p.curvature) > 2.0);
  const Vec2 n(-std::sin(p.heading), std::cos(p.heading));
  const Vec2 pos = p.position + 0.2 * uni(rng) * n;
  problem.setInitialState({pos.x(), pos.y(), p.heading + uni(rng)}, s0);
  Eigen::VectorXd lo;
  Eigen::VectorXd hi;
  problem.variableBounds(lo, hi);
  x.resize(problem.variables());
  for (int i = 0; i < x.size(); ++i) {
    // Inputs of a moderate size: within 60 % of the lateral bound, up to ±1.2 otherwise.
    x[i] = 0.6 * uni(rng) * std::min(hi[i], 2.0);
  }
}

TEST(NmpcDerivatives, GradientJacobianAndHessianMatchCentralDifferences) {
  std::mt19937 rng(7);
  const std::shared_ptr<const Path> paths[] = {
      std::make_shared<EightPath>(EightPath::pathFollowing()),
      std::make_shared<SinusoidPath>()};
  int checked = 0;
  for (const Case& c : cases()) {
    for (const auto& path : paths) {
      NmpcProblem problem(c.params, path);
      for (int trial = 0; trial < 12; ++trial) {
        Eigen::VectorXd x;
        double s0 = 0.0;
        randomPoint(rng, *path, problem, x, s0);
        const int n = problem.variables();
        const int m = problem.constraints();
        Eigen::VectorXd grad;
        Eigen::MatrixXd jac;
        double f0 = 0.0;
        ASSERT_TRUE(problem.objective(x, f0)) << c.name;
        if (!problem.gradient(x, grad) || !problem.jacobian(x, jac)) continue;
        Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
        for (int r = 0; r < m; ++r) lambda[r] = std::uniform_real_distribution<double>(-1, 1)(rng);
        const double sigma = 0.7;
        Eigen::MatrixXd hess;
        ASSERT_TRUE(problem.hessian(x, sigma, lambda, hess)) << c.name;

        // The curvature's own derivatives are central differences (local_path.hpp); on the
        // eight's 0.1 m tips, where c' reaches 80 1/m^2, their truncation error is ~1e-4 of a
        // derivative, so the curvature-led orientation gets a looser bound. A wrong term is off
        // by its own size.
        const bool curvature = c.params.orientation == OrientationMode::kCurvature;
        const double tol1 = curvature ? 5e-4 : 1e-5;
        const double tol2 = curvature ? 1e-2 : 2e-4;
        const double h = 1e-6;
        Eigen::MatrixXd fd_hess(n, n);
        for (int i = 0; i < n; ++i) {
          Eigen::VectorXd xp = x;
          Eigen::VectorXd xm = x;
          xp[i] += h;
          xm[i] -= h;
          double fp = 0.0;
          double fm = 0.0;
          Eigen::VectorXd gp;
          Eigen::VectorXd gm;
          ASSERT_TRUE(problem.objective(xp, fp) && problem.constraintValues(xp, gp));
          ASSERT_TRUE(problem.objective(xm, fm) && problem.constraintValues(xm, gm));
          EXPECT_NEAR(grad[i], (fp - fm) / (2 * h), tol1 * (1.0 + std::abs(grad[i])))
              << c.name << " d f / d x" << i;
          const Eigen::VectorXd fd_col = (gp - gm) / (2 * h);
          for (int r = 0; r < m; ++r) {
            EXPECT_NEAR(jac(r, i), fd_col[r], tol1 * (1.0 + std::abs(jac(r, i))))
                << c.name << " d g" << r << " / d x" << i;
          }
          // The Hessian of the Lagrangian from differences of the exact first derivatives.
          const double hd = 1e-5;
          Eigen::VectorXd xp2 = x;
          Eigen::VectorXd xm2 = x;
          xp2[i] += hd;
          xm2[i] -= hd;
          Eigen::VectorXd grp;
          Eigen::VectorXd grm;
          Eigen::MatrixXd jp;
          Eigen::MatrixXd jmn;
          ASSERT_TRUE(problem.gradient(xp2, grp) && problem.jacobian(xp2, jp));
          ASSERT_TRUE(problem.gradient(xm2, grm) && problem.jacobian(xm2, jmn));
          fd_hess.col(i) = (sigma * (grp - grm) + (jp - jmn).transpose() * lambda) / (2 * hd);
        }
        for (int i = 0; i < n; ++i) {
          for (int k = 0; k < n; ++k) {
            EXPECT_NEAR(hess(i, k), fd_hess(i, k), tol2 * (1.0 + std::abs(hess(i, k))))
                << c.name << " H(" << i << "," << k << ")";
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace omni::core
