#include "mlp.h"

#include <unsupported/Eigen/LevenbergMarquardt>

#include <cmath>

namespace runwaydem::post {

double MLP::predict(const Eigen::VectorXd &q, const double *x) const
{
  const double *w1 = q.data(), *b1 = w1 + n_hidden * n_in, *w2 = b1 + n_hidden, *b2 = w2 + n_hidden;
  double y = *b2;
  for (int j = 0; j < n_hidden; j++) {
    double z = b1[j];
    for (int i = 0; i < n_in; i++) z += w1[j * n_in + i] * x[i];
    y += w2[j] * std::tanh(z);
  }
  return y;
}

// back-propagation through the single hidden layer:
//   dy/dW2_j = a_j, dy/db2 = 1, dy/db1_j = W2_j (1 - a_j^2), dy/dW1_ji = dy/db1_j x_i
double MLP::gradient(const Eigen::VectorXd &q, const double *x, double *grad) const
{
  const double *w1 = q.data(), *b1 = w1 + n_hidden * n_in, *w2 = b1 + n_hidden, *b2 = w2 + n_hidden;
  double *g_w1 = grad, *g_b1 = g_w1 + n_hidden * n_in, *g_w2 = g_b1 + n_hidden, *g_b2 = g_w2 + n_hidden;
  double y = *b2;
  for (int j = 0; j < n_hidden; j++) {
    double z = b1[j];
    for (int i = 0; i < n_in; i++) z += w1[j * n_in + i] * x[i];
    const double a = std::tanh(z);
    y += w2[j] * a;
    g_w2[j] = a;
    g_b1[j] = w2[j] * (1.0 - a * a);
    for (int i = 0; i < n_in; i++) g_w1[j * n_in + i] = g_b1[j] * x[i];
  }
  *g_b2 = 1.0;
  return y;
}

double mse(const MLP &net, const Eigen::VectorXd &q, const Eigen::MatrixXd &X, const Eigen::VectorXd &y)
{
  double s = 0.0;
  Eigen::VectorXd row(X.cols());
  for (int k = 0; k < X.rows(); k++) {
    row = X.row(k).transpose();
    const double r = net.predict(q, row.data()) - y[k];
    s += r * r;
  }
  return s / X.rows();
}

namespace {
// residuals r_k = net(x_k) - y_k and their Jacobian (one row per sample)
struct Residuals : Eigen::DenseFunctor<double> {
  const MLP &net;
  const Eigen::MatrixXd &X;
  const Eigen::VectorXd &y;
  Eigen::MatrixXd Xt;    // samples as contiguous columns
  Residuals(const MLP &n, const Eigen::MatrixXd &x, const Eigen::VectorXd &yy) :
      DenseFunctor<double>(n.size(), static_cast<int>(x.rows())), net(n), X(x), y(yy), Xt(x.transpose())
  {
  }
  int operator()(const Eigen::VectorXd &q, Eigen::VectorXd &fvec) const
  {
    for (int k = 0; k < X.rows(); k++) fvec[k] = net.predict(q, Xt.col(k).data()) - y[k];
    return 0;
  }
  int df(const Eigen::VectorXd &q, Eigen::MatrixXd &fjac) const
  {
    std::vector<double> g(net.size());
    for (int k = 0; k < X.rows(); k++) {
      net.gradient(q, Xt.col(k).data(), g.data());
      for (int c = 0; c < net.size(); c++) fjac(k, c) = g[c];
    }
    return 0;
  }
};
}    // namespace

std::string LMResult::status_text() const
{
  if (goal_met) return "goal reached";
  switch (status) {
    case Eigen::LevenbergMarquardtSpace::Running: return "running (epoch limit reached)";
    case Eigen::LevenbergMarquardtSpace::ImproperInputParameters: return "improper input parameters";
    case Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall: return "relative reduction too small";
    case Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall: return "relative error too small";
    case Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall: return "relative error and reduction too small";
    case Eigen::LevenbergMarquardtSpace::CosinusTooSmall: return "cosinus too small";
    case Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation: return "too many function evaluations";
    case Eigen::LevenbergMarquardtSpace::FtolTooSmall: return "ftol too small";
    case Eigen::LevenbergMarquardtSpace::XtolTooSmall: return "xtol too small";
    case Eigen::LevenbergMarquardtSpace::GtolTooSmall: return "gtol too small";
    case Eigen::LevenbergMarquardtSpace::UserAsked: return "user asked";
    default: return "unknown status " + std::to_string(status);
  }
}

LMResult train_lm(MLP &net, const Eigen::MatrixXd &X, const Eigen::VectorXd &y, int max_epochs, double goal)
{
  LMResult res;
  if (X.rows() < net.size()) {
    // Eigen's LM needs at least as many residuals as parameters
    res.status = Eigen::LevenbergMarquardtSpace::ImproperInputParameters;
    res.mse = mse(net, net.p, X, y);
    return res;
  }
  Residuals f(net, X, y);
  Eigen::LevenbergMarquardt<Residuals> lm(f);
  lm.setMaxfev(100000);
  Eigen::VectorXd q = net.p;
  auto status = lm.minimizeInit(q);
  res.mse = mse(net, q, X, y);
  while (status == Eigen::LevenbergMarquardtSpace::NotStarted || status == Eigen::LevenbergMarquardtSpace::Running) {
    if (res.mse <= goal) {
      res.goal_met = true;
      break;
    }
    if (res.epochs >= max_epochs) break;
    status = lm.minimizeOneStep(q);
    res.epochs++;
    res.mse = mse(net, q, X, y);
  }
  if (res.mse <= goal) res.goal_met = true;
  res.status = static_cast<int>(status);
  net.p = q;
  return res;
}

}    // namespace runwaydem::post
