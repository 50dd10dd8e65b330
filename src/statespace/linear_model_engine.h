// The state-space engine of the lateral plane and 3d behind the Engine interface: the one linear
// model (linear_model.h), its exact passive discretisation (linear_simulator.h) and, with
// semi-active dampers, the controlled simulator the vertical plane uses (controlled_simulator.h).
// The vertical plane keeps StateSpaceEngine (the thesis's model).
#pragma once

#include <memory>

#include "run/engine.h"
#include "statespace/linear_model.h"
#include "statespace/linear_simulator.h"

namespace railsim {

class LinearModelEngine : public Engine {
 public:
  explicit LinearModelEngine(const VehicleLayout& layout) : model_(layout) {}
  EngineKind getKind() const override { return EngineKind::kStateSpace; }
  const VehicleLayout& getLayout() const override { return model_.getLayout(); }
  const LinearModel& getModel() const { return model_; }
  using Engine::calcStateMatrix;
  using Engine::simulate;
  // Passive runs on the exact discretisation (linear_simulator.h), kept across runs at the same
  // speed and step (several tracks, one speed); semi-active ones on ControlledStateSpaceSimulator
  // (controlled_simulator.h) with `control`. Not thread-safe, as StateSpaceEngine (one engine per
  // worker).
  TimeHistory simulate(const TrackExcitation& track, const SimulationOptions& options,
                       const ControlOptions* control) const override;
  Eigen::MatrixXd calcStateMatrix(double speed_m_s) const override;

 private:
  LinearModel model_;
  mutable std::unique_ptr<LinearSimulator> simulator_;
};

}  // namespace railsim
