#include "statespace/linear_model_engine.h"

#include <stdexcept>

#include "run/sampled_control.h"
#include "statespace/controlled_simulator.h"

namespace railsim {

TimeHistory LinearModelEngine::simulate(const TrackExcitation& track,
                                        const SimulationOptions& options,
                                        const ControlOptions* control) const {
  checkSimulationOptions(options, getLayout().getChannels().size());
  if (getLayout().isSemiActive()) {
    if (control == nullptr) throw std::invalid_argument("a semi-active run needs a controller");
    SampledControl sampled(getLayout(), *control, options.output_interval_s);
    const ControlledPlant plant =
        makeControlledPlant(model_, track.speed_m_s, options.output_interval_s / options.substeps);
    TimeHistory history;
    ControlledStateSpaceSimulator(plant, sampled, options.output_interval_s, options.substeps)
        .simulate(track, options, sampled, history);
    requireFiniteHistory(history);
    return history;
  }
  if (!simulator_ || simulator_->getSpeed() != track.speed_m_s ||
      simulator_->getStep() != options.output_interval_s)
    simulator_ =
        std::make_unique<LinearSimulator>(model_, track.speed_m_s, options.output_interval_s);
  return simulator_->simulate(track, options);
}

Eigen::MatrixXd LinearModelEngine::calcStateMatrix(double speed_m_s) const {
  if (!getLayout().isSemiActive()) return model_.calcA(speed_m_s);
  const VehicleLayout& l = getLayout();
  return LinearModel(VehicleLayout(l.getVehicle(), false, l.getPlane(), l.getWeightTerms()))
      .calcA(speed_m_s);
}

}  // namespace railsim
