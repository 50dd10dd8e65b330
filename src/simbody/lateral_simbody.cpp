#include "simbody/lateral_simbody.h"

#include <map>
#include <stdexcept>
#include <string>

#include "run/simulation_options.h"
#include "simbody/simbody_linearization.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"

namespace railsim {

LateralSimbodyEngine::LateralSimbodyEngine(const LateralLayout& layout) : layout_(layout) {}

LateralSimbodyEngine::~LateralSimbodyEngine() = default;

Eigen::MatrixXd LateralSimbodyEngine::calcStateMatrix(double speed_m_s) const {
  requireLateralSpeed(speed_m_s);
  TrackExcitation straight;
  straight.speed_m_s = speed_m_s;
  return calcSimbodyStateMatrix(SimbodyVehicle(layout_.getLayout(), straight));
}

TimeHistory LateralSimbodyEngine::simulate(double speed_m_s, const LateralExcitation& track,
                                           const SimulationOptions& options) const {
  requireLateralSpeed(speed_m_s);
  checkSimulationOptions(options, layout_.getChannelNames().size());
  const TrackExcitation excitation{nullptr, &track.alignment, &track.cross_level, speed_m_s};
  TimeHistory run = simulateSimbody(SimbodyVehicle(layout_.getLayout(), excitation), options);
  requireFiniteHistory(run);
  // The lateral layout's order of the same channels.
  std::map<std::string, size_t> column;
  for (size_t c = 0; c < run.names.size(); ++c) column[run.names[c]] = c;
  TimeHistory history;
  history.names = layout_.getChannelNames();
  for (const std::string& name : history.names) {
    const auto found = column.find(name);
    if (found == column.end()) throw std::logic_error("the Simbody run has no channel " + name);
    history.columns.push_back(std::move(run.columns[found->second]));
  }
  return history;
}

}  // namespace railsim
