// The lateral plane on Simbody (issue 13) behind the lateral interface: the one SimbodyVehicle
// (simbody_vehicle.h) built from the lateral plane of the one layout, linearised numerically into
// the linear model's order, so that the two engines' eigenvalues compare one for one.
#pragma once

#include <Eigen/Dense>
#include <memory>

#include "run/lateral_engine.h"

namespace railsim {

class LateralSimbodyEngine : public LateralEngine {
 public:
  explicit LateralSimbodyEngine(const LateralLayout& layout);
  ~LateralSimbodyEngine() override;
  EngineKind getKind() const override { return EngineKind::kSimbody; }
  const LateralLayout& getLayout() const override { return layout_; }
  // Central differences of step 1e-6 (m, rad, m/s, rad/s) about the reference configuration.
  Eigen::MatrixXd calcStateMatrix(double speed_m_s) const override;
  // simulateSimbody (simbody_simulator.h), the channels in the lateral layout's order.
  TimeHistory simulate(double speed_m_s, const LateralExcitation& track,
                       const SimulationOptions& options) const override;

 private:
  LateralLayout layout_;
};

}  // namespace railsim
