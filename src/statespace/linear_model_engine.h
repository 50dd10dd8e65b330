// The state-space engine of the lateral plane and 3d behind the Engine interface: the one linear
// model (linear_model.h) and its exact passive discretisation (linear_simulator.h). The vertical
// plane keeps StateSpaceEngine (the thesis's model, with its controlled simulator).
#pragma once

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
  // Passive only: a semi-active layout is std::invalid_argument (calcLinearOutputMap).
  TimeHistory simulate(const TrackExcitation& track, const SimulationOptions& options,
                       const ControlOptions*) const override {
    return simulateLinearModel(model_, track, options);
  }
  Eigen::MatrixXd calcStateMatrix(double speed_m_s) const override {
    if (!getLayout().isSemiActive()) return model_.calcA(speed_m_s);
    const VehicleLayout& l = getLayout();
    return LinearModel(VehicleLayout(l.getVehicle(), false, l.getPlane(), l.getWeightTerms()))
        .calcA(speed_m_s);
  }

 private:
  LinearModel model_;
};

}  // namespace railsim
