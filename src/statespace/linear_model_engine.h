// The state-space engine of the lateral plane and 3d behind the Engine interface: the one linear
// model (linear_model.h) and its exact passive discretisation (linear_simulator.h). The vertical
// plane keeps StateSpaceEngine (the thesis's model, with its controlled simulator).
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
  // Passive only: a semi-active layout is std::invalid_argument (calcLinearOutputMap).
  // The discretisation is kept across runs at the same speed and step (several tracks, one
  // speed); not thread-safe, as StateSpaceEngine (one engine per worker).
  TimeHistory simulate(const TrackExcitation& track, const SimulationOptions& options,
                       const ControlOptions*) const override {
    checkSimulationOptions(options, getLayout().getChannels().size());
    if (!simulator_ || simulator_->getSpeed() != track.speed_m_s ||
        simulator_->getStep() != options.output_interval_s)
      simulator_ =
          std::make_unique<LinearSimulator>(model_, track.speed_m_s, options.output_interval_s);
    return simulator_->simulate(track, options);
  }
  Eigen::MatrixXd calcStateMatrix(double speed_m_s) const override {
    if (!getLayout().isSemiActive()) return model_.calcA(speed_m_s);
    const VehicleLayout& l = getLayout();
    return LinearModel(VehicleLayout(l.getVehicle(), false, l.getPlane(), l.getWeightTerms()))
        .calcA(speed_m_s);
  }

 private:
  LinearModel model_;
  mutable std::unique_ptr<LinearSimulator> simulator_;
};

}  // namespace railsim
