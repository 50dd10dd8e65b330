#include "simbody/simbody_linearization.h"

#include <stdexcept>
#include <vector>

namespace railsim {
namespace {

// One entry of the Simbody state.
struct Slot {
  enum class Kind { kQ, kU, kZ } kind;
  int index;  // global q or u index, or the force subsystem's z index
};

// A layout state as a combination of Simbody slots: perturbing it by h moves each slot by
// weight h; its rate is sum_i weight_i slot_i' / sum_i weight_i^2 (the weights are +-1).
struct Combination {
  std::vector<Slot> slots;
  std::vector<double> weights;
};

double& updValue(SimTK::State& state, const SimbodyVehicle& vehicle, const Slot& slot) {
  switch (slot.kind) {
    case Slot::Kind::kQ:
      return state.updQ()[slot.index];
    case Slot::Kind::kU:
      return state.updU()[slot.index];
    case Slot::Kind::kZ:
      break;
  }
  return vehicle.getForces().updZ(state)[slot.index];
}

double getDerivative(const SimTK::State& state, const SimbodyVehicle& vehicle, const Slot& slot) {
  switch (slot.kind) {
    case Slot::Kind::kQ:
      return state.getQDot()[slot.index];
    case Slot::Kind::kU:
      return state.getUDot()[slot.index];
    case Slot::Kind::kZ:
      break;
  }
  return vehicle.getForces().getZDot(state)[slot.index];
}

// The layout's internal state `k` over the z-variables of its element's air-spring sides.
Combination mapInternalState(const SimbodyVehicle& vehicle, int k) {
  const VehicleLayout& layout = vehicle.getLayout();
  const InternalState& state = layout.getInternalStates()[k];
  const bool antisymmetric = layout.getComponents()[state.component].antisymmetric;
  const std::vector<const SuspensionForceImpl*>& parts = vehicle.getVerticalParts(state.element);
  Combination c;
  for (size_t side = 0; side < parts.size(); ++side) {
    const auto* air = dynamic_cast<const NishimuraAirSpringImpl*>(parts[side]);
    if (air == nullptr) throw std::logic_error("an internal state without its air spring");
    c.slots.push_back({Slot::Kind::kZ, air->getZIndex()});
    c.weights.push_back(antisymmetric && side == 1 ? -1.0 : 1.0);
  }
  if (parts.size() == 1 && antisymmetric)
    throw std::logic_error("a roll state on an air spring with one side");
  return c;
}

// The slots of v = {x_F'; x_F; y}, in the layout's order.
std::vector<Combination> mapLayout(const SimbodyVehicle& vehicle, const SimTK::State& state) {
  const VehicleLayout& layout = vehicle.getLayout();
  std::vector<Combination> velocities, positions;
  for (const Coordinate& c : layout.getFreeCoordinates()) {
    const CoordinateSlots s = vehicle.getSlots(state, c);
    positions.push_back({{{s.in_z ? Slot::Kind::kZ : Slot::Kind::kQ, s.position}}, {1.0}});
    velocities.push_back({{{s.in_z ? Slot::Kind::kZ : Slot::Kind::kU, s.rate}}, {1.0}});
  }
  std::vector<Combination> slots = velocities;
  slots.insert(slots.end(), positions.begin(), positions.end());
  for (size_t k = 0; k < layout.getInternalStates().size(); ++k)
    slots.push_back(mapInternalState(vehicle, static_cast<int>(k)));
  return slots;
}

}  // namespace

Eigen::MatrixXd calcSimbodyStateMatrix(const SimbodyVehicle& vehicle, double step) {
  SimTK::State state = vehicle.getDefaultState();
  vehicle.getSystem().realize(state, SimTK::Stage::Instance);
  const std::vector<Combination> slots = mapLayout(vehicle, state);
  const int n = static_cast<int>(slots.size());
  Eigen::MatrixXd a(n, n);
  Eigen::VectorXd plus(n), minus(n);
  for (int col = 0; col < n; ++col) {
    for (double sign : {1.0, -1.0}) {
      SimTK::State perturbed = state;
      const Combination& moved = slots[col];
      for (size_t i = 0; i < moved.slots.size(); ++i)
        updValue(perturbed, vehicle, moved.slots[i]) += sign * step * moved.weights[i];
      vehicle.getSystem().realize(perturbed, SimTK::Stage::Acceleration);
      Eigen::VectorXd& f = sign > 0 ? plus : minus;
      for (int row = 0; row < n; ++row) {
        const Combination& read = slots[row];
        double rate = 0.0;
        for (size_t i = 0; i < read.slots.size(); ++i)
          rate += read.weights[i] * getDerivative(perturbed, vehicle, read.slots[i]);
        f(row) = rate / static_cast<double>(read.slots.size());
      }
    }
    a.col(col) = (plus - minus) / (2.0 * step);
  }
  return a;
}

}  // namespace railsim
