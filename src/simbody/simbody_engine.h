// The Simbody engine behind the Engine interface: a SimbodyVehicle per run (it holds the track),
// with the control sampler when the layout is semi-active; any planes.
#pragma once

#include "run/engine.h"

namespace railsim {

class SimbodyEngine : public Engine {
 public:
  explicit SimbodyEngine(const VehicleLayout& layout) : layout_(layout) {}
  EngineKind getKind() const override { return EngineKind::kSimbody; }
  const VehicleLayout& getLayout() const override { return layout_; }
  // The output interval must divide the control's sample time, so that both engines record the
  // held values at the same instants.
  using Engine::calcStateMatrix;
  using Engine::simulate;
  TimeHistory simulate(const TrackExcitation& track, const SimulationOptions& options,
                       const ControlOptions* control) const override;
  // Central differences about equilibrium (simbody_linearization.h).
  Eigen::MatrixXd calcStateMatrix(double speed_m_s) const override;

 private:
  VehicleLayout layout_;
};

}  // namespace railsim
