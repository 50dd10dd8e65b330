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
    names_ = makeChannelNames(description, layout);
  }

  // The channels at a state realized to Stage::Acceleration.
  std::vector<double> sample(const SimTK::State& state) const {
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
    return sample;
  }

  const std::vector<std::string>& getNames() const { return names_; }

 private:
  double calcCoordinate(const SimTK::State& state, const Coordinate& c, bool acceleration) const {
    if (c.kind == Coordinate::Kind::kBending) {
      const ModalBeamImpl& beam = vehicle_.getBeamOfBody(c.body);
      return acceleration ? beam.getModalAcceleration(state, c.mode)
                          : beam.getModalPosition(state, c.mode);
    }
    const SimTK::MobilizedBody& m = c.kind == Coordinate::Kind::kBounce
                                        ? vehicle_.getBounceMobilizer(c.body)
                                        : vehicle_.getPitchMobilizer(c.body);
    return acceleration ? m.getOneUDot(state, 0) : m.getOneQ(state, 0);
  }

  const SimbodyVehicle& vehicle_;
  const StateSpaceModel& layout_;
  std::vector<SupportPoint> support_points_;
  std::vector<std::string> names_;
};

// Turns channel values at the integrator's step ends into samples at the output times, by cubic
// Lagrange interpolation through the four step ends around each sample: no extra realizations.
class Resampler {
 public:
  Resampler(std::vector<std::string> names, double interval_s, long samples)
      : interval_s_(interval_s), samples_(samples) {
    history_.names = std::move(names);
  }

  // A step end, in time order. Samples up to the second-newest point are emitted once the
  // newest is known, so that each is bracketed by points on both sides where there are any.
  void addStepEnd(std::vector<double> values) {
    if (!points_.empty() && values[0] <= points_.back()[0]) return;  // no progress, no new point
    points_.push_back(std::move(values));
    if (points_.size() > 4) points_.erase(points_.begin());
    if (points_.size() >= 3) emitUpTo(points_[points_.size() - 2][0]);
  }

  TimeHistory finish() {
    emitUpTo(points_.back()[0]);
    return std::move(history_);
  }

 private:
  void emitUpTo(double t_end) {
    for (; next_ <= samples_ && next_ * interval_s_ <= t_end + 1e-9 * interval_s_; ++next_)
      history_.appendSample(interpolate(next_ * interval_s_));
  }

  std::vector<double> interpolate(double t) const {
    const size_t n = points_.size();
    std::vector<double> weights(n, 1.0);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j)
        if (j != i) weights[i] *= (t - points_[j][0]) / (points_[i][0] - points_[j][0]);
    std::vector<double> value(points_[0].size(), 0.0);
    for (size_t i = 0; i < n; ++i)
      for (size_t c = 0; c < value.size(); ++c) value[c] += weights[i] * points_[i][c];
    value[0] = t;
    return value;
  }

  double interval_s_;
  long samples_;
  long next_ = 0;
  std::vector<std::vector<double>> points_;  // the last (up to) four step ends
  TimeHistory history_;
};

}  // namespace

TimeHistory simulateSimbody(const SimbodyVehicle& vehicle, const VehicleDescription& description,
                            const StateSpaceModel& layout, const SimulationOptions& options,
                            const std::function<void(const SimTK::State&)>& on_step) {
  const SimTK::MultibodySystem& system = vehicle.getSystem();
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(options.accuracy);
  // The integrator chooses its steps for accuracy alone; samples come from the step ends.
  integrator.setReturnEveryInternalStep(true);
  SimTK::State initial = vehicle.getDefaultState();
  system.realize(initial, SimTK::Stage::Instance);
  initial.updUWeights() /= options.amplitude_scale_m;  // q errors are weighted through these
  initial.updZWeights() /= options.amplitude_scale_m;
  // The energy bookkeeping follows the motion; it must not steer the step size.
  const SimTK::ZIndex energy_z = vehicle.getEnergyMonitor().getFirstZIndex();
  const int energy_start = initial.getZStart(vehicle.getForces().getMySubsystemIndex());
  initial.updZWeights()[energy_start + energy_z] = 0.0;
  initial.updZWeights()[energy_start + energy_z + 1] = 0.0;
  integrator.initialize(initial);

  const Recorder recorder(vehicle, description, layout);
  const long samples = std::lround(options.duration_s / options.output_interval_s);
  const double end_time = samples * options.output_interval_s;
  Resampler resampler(recorder.getNames(), options.output_interval_s, samples);
  const SimTK::State& now = integrator.getState();
  while (true) {
    system.realize(now, SimTK::Stage::Acceleration);  // usually already done by the integrator
    resampler.addStepEnd(recorder.sample(now));
    if (on_step) on_step(now);
    if (now.getTime() >= end_time) break;
    integrator.stepTo(end_time);
  }
  return resampler.finish();
}

}  // namespace railsim
