// One-hidden-layer perceptron n_in - n_hidden - 1 (tanh hidden layer, linear
// output), its analytic Jacobian by back-propagation, and Levenberg-Marquardt
// training through Eigen's LevenbergMarquardt.
#ifndef RUNWAYDEM_TOOLS_MLP_H
#define RUNWAYDEM_TOOLS_MLP_H

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace runwaydem::post {

struct MLP {
  int n_in = 3, n_hidden = 5;
  // parameters: W1 (n_hidden x n_in, row-major), b1 (n_hidden), W2 (n_hidden), b2
  Eigen::VectorXd p;

  MLP() = default;
  MLP(int nin, int nh) : n_in(nin), n_hidden(nh), p(Eigen::VectorXd::Zero(size(nin, nh))) {}
  static int size(int nin, int nh) { return nh * nin + nh + nh + 1; }
  int size() const { return size(n_in, n_hidden); }

  double predict(const double *x) const { return predict(p, x); }
  double predict(const Eigen::VectorXd &q, const double *x) const;
  // d output / d parameters at x, written to grad (size())
  double gradient(const Eigen::VectorXd &q, const double *x, double *grad) const;
};

struct LMResult {
  int status = 0;       // Eigen::LevenbergMarquardtSpace::Status
  int epochs = 0;       // LM iterations done
  double mse = 0.0;     // final mean squared error (on the data given)
  bool goal_met = false;
  std::string status_text() const;
};

// Train y ~ net(X) (rows of X are samples) from the network's current
// parameters; stops at max_epochs or when the MSE reaches goal.
LMResult train_lm(MLP &net, const Eigen::MatrixXd &X, const Eigen::VectorXd &y, int max_epochs,
                  double goal);

double mse(const MLP &net, const Eigen::VectorXd &q, const Eigen::MatrixXd &X, const Eigen::VectorXd &y);

}    // namespace runwaydem::post

#endif
