// The state-space engine behind the Engine interface: StateSpaceSimulator for passive runs,
// ControlledStateSpaceSimulator for semi-active ones.
#pragma once

#include <memory>

#include "run/engine.h"
#include "statespace/state_space_model.h"
#include "statespace/state_space_simulator.h"

namespace railsim {

class StateSpaceEngine : public Engine {
 public:
  explicit StateSpaceEngine(const VehicleLayout& layout);
  EngineKind getKind() const override { return EngineKind::kStateSpace; }
  const VehicleLayout& getLayout() const override { return model_.getLayout(); }
  const StateSpaceModel& getModel() const { return model_; }
  using Engine::calcStateMatrix;
  using Engine::simulate;
  // The vertical plane: the track's vertical profile (none: a level track).
  TimeHistory simulate(const TrackExcitation& track, const SimulationOptions& options,
                       const ControlOptions* control) const override;
  Eigen::MatrixXd calcStateMatrix(double speed_m_s) const override;

 private:
  StateSpaceModel model_;
  // The passive discretisation, kept across runs at the same step (several speeds, one track).
  mutable std::unique_ptr<StateSpaceSimulator> simulator_;
};

}  // namespace railsim
