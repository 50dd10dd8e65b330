// One way to choose and run an engine: both engines behind one small interface, built from a
// layout, taking the same inputs and returning the layout's channels.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "run/simulation_options.h"
#include "run/time_history.h"
#include "run/vehicle_layout.h"
#include "track/wheelset_excitation.h"

namespace railsim {

enum class EngineKind { kStateSpace, kSimbody };

// "statespace" or "simbody"; throws std::invalid_argument naming both otherwise.
EngineKind parseEngineKind(const std::string& name);
const char* getEngineName(EngineKind kind);

class Engine {
 public:
  virtual ~Engine() = default;
  virtual EngineKind getKind() const = 0;
  virtual const VehicleLayout& getLayout() const = 0;
  // From equilibrium over options.duration_s on `track` (its speed matters with the lateral
  // plane, where it must be positive). `control` is required for a semi-active layout (each call
  // starts a fresh controller from it) and ignored otherwise. Throws std::invalid_argument for
  // options the engine cannot honour, ControllerSetupError, ControllerRunError and
  // SimulationError.
  virtual TimeHistory simulate(const TrackExcitation& track, const SimulationOptions& options,
                               const ControlOptions* control = nullptr) const = 0;
  // The vertical profile alone (the vertical plane's runs).
  TimeHistory simulate(const WheelsetExcitation& vertical, const SimulationOptions& options,
                       const ControlOptions* control = nullptr) const {
    return simulate(TrackExcitation{&vertical}, options, control);
  }
  // The passive state matrix A over v = {x_F'; x_F; y} (the linear model's order) at forward
  // speed speed_m_s (positive with the lateral plane: std::invalid_argument otherwise).
  virtual Eigen::MatrixXd calcStateMatrix(double speed_m_s) const = 0;
  Eigen::MatrixXd calcStateMatrix() const { return calcStateMatrix(0.0); }
};

std::unique_ptr<Engine> makeEngine(EngineKind kind, const VehicleLayout& layout);

}  // namespace railsim
