#include "simbody/simbody_engine.h"

#include <cmath>
#include <stdexcept>

#include "simbody/simbody_linearization.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"

namespace railsim {

TimeHistory SimbodyEngine::simulate(const TrackExcitation& track, const SimulationOptions& options,
                                    const ControlOptions* control) const {
  checkSimulationOptions(options, layout_.getChannels().size());
  TimeHistory history;
  if (!layout_.isSemiActive()) {
    history = simulateSimbody(SimbodyVehicle(layout_, track), options);
  } else {
    if (control == nullptr) throw std::invalid_argument("a semi-active run needs a controller");
    SampledControl sampled(layout_, *control, options.output_interval_s);
    history = simulateSimbody(SimbodyVehicle(layout_, track, &sampled), options);
  }
  requireFiniteHistory(history);
  return history;
}

Eigen::MatrixXd SimbodyEngine::calcStateMatrix(double speed_m_s) const {
  // A semi-active layout's dampers are inputs; the modes need the passive vehicle.
  const VehicleLayout passive(layout_.getVehicle(), false, layout_.getPlane(),
                              layout_.getWeightTerms());
  TrackExcitation still;
  still.speed_m_s = speed_m_s;
  return calcSimbodyStateMatrix(SimbodyVehicle(passive, still));
}

}  // namespace railsim
