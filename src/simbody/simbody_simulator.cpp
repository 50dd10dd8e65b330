#include "simbody/simbody_simulator.h"

#include <cmath>

#include "analysis/output_channels.h"

namespace railsim {
namespace {

// Samples one realized state into the channels' order.
class Recorder {
 public:
  Recorder(const SimbodyVehicle& vehicle, const VehicleDescription& description,
           const StateSpaceModel& layout)
      : vehicle_(vehicle), layout_(layout), support_points_(findSupportPoints(description)) {
    history_.names = makeChannelNames(description, layout);
  }

  void record(const SimTK::State& state) {
    std::vector<double> sample = {state.getTime()};
    for (const Coordinate& c : layout_.getConstrainedCoordinates())
      sample.push_back(vehicle_.getBody(c.body).getOneQ(state, 0));
    const std::vector<Coordinate>& free = layout_.getFreeCoordinates();
    for (const Coordinate& c : free) sample.push_back(calcCoordinate(state, c, false));
    for (const Coordinate& c : free) sample.push_back(calcCoordinate(state, c, true));
    for (const SupportPoint& p : support_points_) {
      const SuspensionForceImpl& e = vehicle_.getElement(p.element);
      const AttachmentPoint& point = p.upper ? e.getUpper() : e.getLower();
      sample.push_back(point.calcHeight(state));
      sample.push_back(point.calcVerticalAcceleration(state));
    }
    for (int e = 0; e < vehicle_.getNumElements(); ++e)
      sample.push_back(vehicle_.getElement(e).getOutput(state).upper_force_N);
    history_.appendSample(sample);
  }

  TimeHistory take() { return std::move(history_); }

 private:
  double calcCoordinate(const SimTK::State& state, const Coordinate& c, bool acceleration) const {
    switch (c.kind) {
      case Coordinate::Kind::kBounce: {
        const SimTK::MobilizedBody& m = vehicle_.getBounceMobilizer(c.body);
        return acceleration ? m.getOneUDot(state, 0) : m.getOneQ(state, 0);
      }
      case Coordinate::Kind::kPitch: {
        const SimTK::MobilizedBody& m = vehicle_.getPitchMobilizer(c.body);
        return acceleration ? m.getOneUDot(state, 0) : m.getOneQ(state, 0);
      }
      default: {
        const ModalBeamImpl& beam = vehicle_.getBeamOfBody(c.body);
        return acceleration ? beam.getModalAcceleration(state, c.mode)
                            : beam.getModalPosition(state, c.mode);
      }
    }
  }

  const SimbodyVehicle& vehicle_;
  const StateSpaceModel& layout_;
  std::vector<SupportPoint> support_points_;
  TimeHistory history_;
};

}  // namespace

TimeHistory simulateSimbody(const SimbodyVehicle& vehicle, const VehicleDescription& description,
                            const StateSpaceModel& layout, const SimulationOptions& options) {
  const SimTK::MultibodySystem& system = vehicle.getSystem();
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(options.accuracy);
  // The integrator chooses its steps for accuracy alone; samples in between are interpolated here.
  integrator.setReturnEveryInternalStep(true);
  SimTK::State initial = vehicle.getDefaultState();
  system.realize(initial, SimTK::Stage::Instance);
  initial.updUWeights() /= options.amplitude_scale_m;  // q errors are weighted through these
  initial.updZWeights() /= options.amplitude_scale_m;
  integrator.initialize(initial);

  Recorder recorder(vehicle, description, layout);
  SimTK::State sample = vehicle.getDefaultState();
  const long samples = std::lround(options.duration_s / options.output_interval_s);
  const double end_time = samples * options.output_interval_s;

  const SimTK::State& now = integrator.getState();
  system.realize(now, SimTK::Stage::Acceleration);
  recorder.record(now);
  double t0 = now.getTime();
  SimTK::Vector y0 = now.getY(), ydot0 = now.getYDot();
  long next = 1;
  while (next <= samples) {
    integrator.stepTo(end_time);
    system.realize(now, SimTK::Stage::Acceleration);
    const double t1 = now.getTime();
    const SimTK::Vector& y1 = now.getY();
    const SimTK::Vector& ydot1 = now.getYDot();
    // Cubic Hermite in the state between the step's ends, exact track input at the sample time.
    const double h = t1 - t0;
    for (; next <= samples && next * options.output_interval_s <= t1 + 1e-12 * t1; ++next) {
      const double t = next * options.output_interval_s, s = (t - t0) / h;
      const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
      const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
      sample.setTime(t);
      sample.updY() = h00 * y0 + (h10 * h) * ydot0 + h01 * y1 + (h11 * h) * ydot1;
      system.prescribe(sample);
      system.realize(sample, SimTK::Stage::Acceleration);
      recorder.record(sample);
    }
    t0 = t1, y0 = y1, ydot0 = ydot1;
  }
  return recorder.take();
}

}  // namespace railsim
