#include "statespace/state_space_simulator.h"

#include "statespace/discretisation.h"
#include "statespace/output_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railsim {

StateSpaceSimulator::StateSpaceSimulator(const StateSpaceModel& model, double step_s)
    : model_(model), step_s_(step_s) {
  if (!(step_s > 0.0)) throw std::invalid_argument("the state-space step must be > 0");
  if (!model.getControlledElements().empty())
    throw std::invalid_argument("a model with controlled elements needs a controller");
  const int n = model.getNumStates(), m = static_cast<int>(model.getBC().cols());
  const Discretisation d = discretise(model.getA(), model.getBC(), step_s);
  step_map_.resize(n, n + 4 * m);
  step_map_ << d.phi, calcHermiteInputMap(d, m);
  output_map_ = calcOutputMap(model, step_s);
}

void StateSpaceSimulator::calcInput(const WheelsetExcitation& excitation, double t,
                                    Eigen::Ref<Eigen::VectorXd> u,
                                    Eigen::Ref<Eigen::VectorXd> h_udot) const {
  calcWheelsetInput(excitation, model_.getLayout().getNumConstrained(), t, step_s_, u, h_udot);
}

TimeHistory StateSpaceSimulator::simulate(const WheelsetExcitation& excitation,
                                          const SimulationOptions& options) const {
  TimeHistory history;
  simulate(excitation, options, history);
  return history;
}

void StateSpaceSimulator::simulate(const WheelsetExcitation& excitation,
                                   const SimulationOptions& options, TimeHistory& history) const {
  if (std::abs(options.output_interval_s - step_s_) > 1e-12 * step_s_)
    throw std::invalid_argument("the state-space engine samples at its step");
  history.names = model_.getLayout().getChannelNames();
  const int m = static_cast<int>(model_.getBC().cols()), n = model_.getNumStates();
  const long steps = std::lround(options.duration_s / step_s_);

  // p = [v; u_k; h u_k'; u_{k+1}; h u_{k+1}']: the step reads all of it, the outputs its head.
  // Each sample goes straight into the history's columns (resized, so their storage is reused).
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n + 4 * m), v_next(n);
  const long channels = output_map_.rows();
  history.columns.resize(channels + 1);
  for (std::vector<double>& column : history.columns) column.resize(steps + 1);
  Eigen::VectorXd sample(channels);
  const auto record = [&](long k) {
    sample.noalias() = output_map_ * p.head(n + 2 * m);
    history.columns[0][k] = k * step_s_;
    for (long c = 0; c < channels; ++c) history.columns[c + 1][k] = sample(c);
  };
  calcInput(excitation, 0.0, p.segment(n, m), p.segment(n + m, m));
  record(0);
  RunClock clock(options);
  for (long k = 1; k <= steps; ++k) {
    calcInput(excitation, k * step_s_, p.segment(n + 2 * m, m), p.segment(n + 3 * m, m));
    v_next.noalias() = step_map_ * p;
    p.head(n) = v_next;
    p.segment(n, 2 * m) = p.tail(2 * m);
    record(k);
    clock.reached(k * step_s_);
  }
}

}  // namespace railsim
