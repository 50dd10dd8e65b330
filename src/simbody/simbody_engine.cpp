#include "simbody/simbody_engine.h"

#include <cmath>
#include <stdexcept>

#include "simbody/simbody_linearization.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "statespace/state_space_model.h"

namespace railsim {

TimeHistory SimbodyEngine::simulate(const WheelsetExcitation& excitation,
                                    const SimulationOptions& options,
                                    const ControlOptions* control) const {
  checkSimulationOptions(options, layout_.getChannels().size());
  TimeHistory history;
  if (!layout_.isSemiActive()) {
    history = simulateSimbody(SimbodyVehicle(layout_, excitation), options);
  } else {
    if (control == nullptr) throw std::invalid_argument("a semi-active run needs a controller");
    SampledControl sampled(layout_, *control, options.output_interval_s);
    history = simulateSimbody(SimbodyVehicle(layout_, excitation, &sampled), options);
  }
  requireFiniteHistory(history);
  return history;
}

Eigen::MatrixXd SimbodyEngine::calcStateMatrix() const {
  const VehicleLayout passive(layout_.getVehicle());
  const NoExcitation still;
  return calcSimbodyStateMatrix(SimbodyVehicle(passive, still), StateSpaceModel(passive));
}

}  // namespace railsim
