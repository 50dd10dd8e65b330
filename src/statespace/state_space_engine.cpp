#include "statespace/state_space_engine.h"

#include "run/sampled_control.h"
#include "statespace/controlled_simulator.h"

namespace railsim {

StateSpaceEngine::StateSpaceEngine(const VehicleLayout& layout) : model_(layout) {}

Eigen::MatrixXd StateSpaceEngine::calcStateMatrix(double) const {
  // A semi-active layout's model has its controlled dampers as inputs; modes need them in A.
  if (!getLayout().isSemiActive()) return model_.getA();
  return StateSpaceModel(getLayout().getVehicle()).getA();
}

TimeHistory StateSpaceEngine::simulate(const TrackExcitation& track,
                                       const SimulationOptions& options,
                                       const ControlOptions* control) const {
  const NoExcitation level;
  const WheelsetExcitation& excitation = track.vertical ? *track.vertical : level;
  checkSimulationOptions(options, getLayout().getChannels().size());
  TimeHistory history;
  if (getLayout().isSemiActive()) {
    if (control == nullptr) throw std::invalid_argument("a semi-active run needs a controller");
    SampledControl sampled(getLayout(), *control, options.output_interval_s);
    const ControlledPlant plant =
        makeControlledPlant(model_, options.output_interval_s / options.substeps);
    ControlledStateSpaceSimulator(plant, sampled, options.output_interval_s, options.substeps)
        .simulate(track, options, sampled, history);
    requireFiniteHistory(history);
    return history;
  }
  if (!simulator_ || std::abs(simulator_->getStep() - options.output_interval_s) >
                         1e-12 * options.output_interval_s)
    simulator_ = std::make_unique<StateSpaceSimulator>(model_, options.output_interval_s);
  simulator_->simulate(excitation, options, history);
  requireFiniteHistory(history);
  return history;
}

}  // namespace railsim
