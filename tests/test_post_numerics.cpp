// Numerical core of the post-processing tool: back-propagation Jacobian vs
// finite differences, LM on a problem the network represents exactly, GA on
// Rastrigin 5-D.
#include "ga.h"
#include "mlp.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/LevenbergMarquardt>

#include <cmath>
#include <random>

using namespace runwaydem::post;

TEST(MLP, BackpropJacobianMatchesFiniteDifferences)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int trial = 0; trial < 20; trial++) {
    MLP net(3, 5);
    for (int k = 0; k < net.size(); k++) net.p[k] = U(rng);
    const double x[3] = {U(rng), U(rng), U(rng)};
    std::vector<double> g(net.size());
    const double y = net.gradient(net.p, x, g.data());
    EXPECT_NEAR(y, net.predict(x), 1e-14);
    for (int k = 0; k < net.size(); k++) {
      const double h = 1e-6;
      Eigen::VectorXd qp = net.p, qm = net.p;
      qp[k] += h;
      qm[k] -= h;
      const double fd = (net.predict(qp, x) - net.predict(qm, x)) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-6 * std::max(1.0, std::fabs(fd))) << "parameter " << k;
    }
  }
}

TEST(MLP, LevenbergMarquardtFitsARepresentableFunction)
{
  // targets produced by a 3-5-1 network itself: LM from a perturbed start must reach ~0 error
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0), W(-1.0, 1.0);
  MLP truth(3, 5);
  for (int k = 0; k < truth.size(); k++) truth.p[k] = W(rng);
  const int n = 60;
  Eigen::MatrixXd X(n, 3);
  Eigen::VectorXd y(n);
  for (int r = 0; r < n; r++) {
    for (int c = 0; c < 3; c++) X(r, c) = U(rng);
    Eigen::VectorXd row = X.row(r).transpose();
    y[r] = truth.predict(row.data());
  }
  MLP net = truth;
  for (int k = 0; k < net.size(); k++) net.p[k] += 0.1 * W(rng);
  const double mse0 = mse(net, net.p, X, y);
  const auto res = train_lm(net, X, y, 1000, 1e-20);
  EXPECT_LT(res.mse, 1e-16) << res.status_text();
  EXPECT_LT(res.mse, 1e-10 * mse0);
  // Eigen's status is checked: a converged run ends on a tolerance criterion, not an error
  EXPECT_NE(res.status, Eigen::LevenbergMarquardtSpace::ImproperInputParameters);
  EXPECT_NE(res.status, Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation);
  // too few samples for the parameters: reported, not attempted
  MLP small(3, 5);
  const auto bad = train_lm(small, X.topRows(10), y.head(10), 100, 0.0);
  EXPECT_EQ(bad.status, Eigen::LevenbergMarquardtSpace::ImproperInputParameters);
}

TEST(GA, FindsRastriginMinimumReproducibly)
{
  auto rastrigin = [](const std::vector<double> &x) {
    double s = 10.0 * x.size();
    for (double v : x) s += v * v - 10.0 * std::cos(2 * M_PI * v);
    return s;
  };
  std::vector<double> lo(5, -5.12), hi(5, 5.12);
  GAOptions opt;
  opt.population = 200;
  opt.generations = 500;
  opt.seed = 42;
  const auto a = ga_minimize(rastrigin, lo, hi, opt);
  EXPECT_LT(a.fbest, 0.05);
  for (double v : a.best) EXPECT_NEAR(v, 0.0, 0.02);
  // monotone best-so-far history (elitism), one entry per generation
  for (size_t k = 1; k < a.history.size(); k++) EXPECT_LE(a.history[k], a.history[k - 1]);
  // same seed, same answer; another seed, another path
  const auto b = ga_minimize(rastrigin, lo, hi, opt);
  EXPECT_EQ(a.best, b.best);
  opt.seed = 43;
  const auto c = ga_minimize(rastrigin, lo, hi, opt);
  EXPECT_NE(a.best, c.best);
  EXPECT_THROW(ga_minimize(rastrigin, {1.0}, {0.0}, opt), std::invalid_argument);
}
