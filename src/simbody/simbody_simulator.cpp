#include "simbody/simbody_simulator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/element_law.h"
#include "model/model_error.h"
#include "model/number_text.h"
#include "run/element_components.h"

namespace railsim {
namespace {

// A nonlinear element's force channel (model/element_law.h): its law has a kink (a bump stop
// closing), which a cubic through step ends would overshoot, so the samples carry the element's
// elongation and rate (smooth) in two hidden columns and the law is evaluated after interpolation.
struct LawChannel {
  size_t channel, elongation, rate;  // columns
  int element;
};

std::vector<LawChannel> findLawChannels(const VehicleLayout& layout) {
  std::vector<LawChannel> found;
  const std::vector<Channel>& channels = layout.getChannels();
  for (size_t c = 0; c < channels.size(); ++c)
    if (channels[c].kind == ChannelKind::kElementForce &&
        !isLinear(layout.getVehicle().elements[channels[c].index].kind)) {
      const size_t hidden = channels.size() + 2 * found.size();
      found.push_back({c, hidden, hidden + 1, channels[c].index});
    }
  return found;
}

// Samples one realized state into the layout's channels (and the law channels' hidden columns).
class Recorder {
 public:
  explicit Recorder(const SimbodyVehicle& vehicle)
      : vehicle_(vehicle), laws_(findLawChannels(vehicle.getLayout())) {}
  const std::vector<LawChannel>& getLawChannels() const { return laws_; }

  // The channels at a state realized to Stage::Acceleration.
  std::vector<double> sample(const SimTK::State& state) const {
    const VehicleLayout& layout = vehicle_.getLayout();
    const std::vector<Coordinate>& free = layout.getFreeCoordinates();
    const std::vector<Channel>& channels = layout.getChannels();
    std::vector<double> sample(channels.size());
    for (size_t c = 0; c < channels.size(); ++c) {
      const int i = channels[c].index;
      double& value = sample[c];
      switch (channels[c].kind) {
        case ChannelKind::kTime:
          value = state.getTime();
          break;
        case ChannelKind::kWheelsetInput:
          value = vehicle_.getMobilizer(layout.getConstrainedCoordinates()[i]).getOneQ(state, 0);
          break;
        case ChannelKind::kCoordinate:
          value = vehicle_.getCoordinateValue(state, free[i]);
          break;
        case ChannelKind::kCoordinateAcceleration:
          value = vehicle_.getCoordinateAcceleration(state, free[i]);
          break;
        case ChannelKind::kSupportPosition:
        case ChannelKind::kSupportAcceleration: {
          const SupportPoint& p = layout.getSupportPoints()[i];
          const AttachmentPoint& point = vehicle_.getEnd(p.element, p.upper);
          // The displacement from rest, where the point stands at its body's centre's height
          // plus its offset (the bodies' centres are placed at their file positions).
          const BodyPoint& rest = layout.getEnd(p.element, p.upper);
          const double rest_z =
              layout.getVehicle().bodies[rest.body].com_position_m[2] + rest.offset_from_com_m[2];
          value = channels[c].kind == ChannelKind::kSupportPosition
                      ? point.calcPosition(state) - rest_z
                      : point.calcAcceleration(state);
          break;
        }
        case ChannelKind::kElementForce: {  // its vertical force, the sides' sum
          value = 0.0;
          for (const SuspensionForceImpl* part : vehicle_.getVerticalParts(i))
            value += part->getOutput(state).upper_force_N;
          const int damper = layout.getDamperOfElement(i);
          if (damper >= 0) value += vehicle_.getDamper(damper).getOutput(state).upper_force_N;
          break;
        }
        case ChannelKind::kElementDamperForce: {  // -c dL' of its -k dL - c dL' (it kept its c)
          const std::vector<const SuspensionForceImpl*>& parts = vehicle_.getVerticalParts(i);
          double rate = 0.0;
          for (const SuspensionForceImpl* part : parts)
            rate += part->getOutput(state).elongation_rate_m_s;
          value = -layout.getVehicle().elements[i].damping_N_s_per_m * rate /
                  static_cast<double>(parts.size());
          break;
        }
        case ChannelKind::kDamperRequiredForce:
          value = vehicle_.getDamper(i).getRequiredForce(state);
          break;
        case ChannelKind::kDamperRequiredCurrent:
          value = vehicle_.getDamper(i).getRequiredCurrent(state);
          break;
        case ChannelKind::kDamperCurrent:
          value = vehicle_.getDamper(i).getCurrent(state);
          break;
        case ChannelKind::kDamperForce:
          value = vehicle_.getDamper(i).getOutput(state).upper_force_N;
          break;
        case ChannelKind::kDamperElongationRate:
          value = vehicle_.getDamper(i).getOutput(state).elongation_rate_m_s;
          break;
        case ChannelKind::kWheelsetAlignment: {
          const WheelsetExcitation* alignment = vehicle_.getTrack().alignment;
          value = alignment ? alignment->calcMotion(i, state.getTime()).z_m : 0.0;
          break;
        }
      }
    }
    for (const LawChannel& law : laws_) {
      const ElementOutput& out = vehicle_.getElement(law.element).getOutput(state);
      sample.push_back(out.elongation_m);
      sample.push_back(out.elongation_rate_m_s);
    }
    return sample;
  }

 private:
  const SimbodyVehicle& vehicle_;
  std::vector<LawChannel> laws_;
};

// Turns channel values at the integrator's step ends into samples at the output times, by cubic
// Lagrange interpolation through the four step ends around each sample: no extra realizations.
class Resampler {
 public:
  // `laws`: the law channels whose hidden columns follow the channels (see LawChannel).
  Resampler(const VehicleLayout& layout, std::vector<LawChannel> laws, double interval_s,
            long samples)
      : layout_(layout), laws_(std::move(laws)), interval_s_(interval_s), samples_(samples) {
    for (const Channel& channel : layout.getChannels()) history_.names.push_back(channel.name);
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
    for (const LawChannel& law : laws_)
      value[law.channel] = layout_.getVehicle().elements[law.element].law->calcForce(
          value[law.elongation], value[law.rate]);
    value.resize(history_.names.size());
    return value;
  }

  const VehicleLayout& layout_;
  std::vector<LawChannel> laws_;
  double interval_s_;
  long samples_;
  long next_ = 0;
  std::vector<std::vector<double>> points_;  // the last (up to) four step ends
  TimeHistory history_;
};

// The integrator's initial state: equilibrium, with error weights scaled to the track's
// millimetres, the energy bookkeeping out of error control and the currents on their own [0, 1].
SimTK::State makeInitialState(const SimbodyVehicle& vehicle, const SimulationOptions& options) {
  SimTK::State initial = vehicle.getDefaultState();
  vehicle.getSystem().realize(initial, SimTK::Stage::Instance);
  initial.updUWeights() /= options.amplitude_scale_m;  // q errors are weighted through these
  initial.updZWeights() /= options.amplitude_scale_m;
  const int z_start = initial.getZStart(vehicle.getForces().getMySubsystemIndex());
  const SimTK::ZIndex energy_z = vehicle.getEnergyMonitor().getFirstZIndex();
  initial.updZWeights()[z_start + energy_z] = 0.0;
  initial.updZWeights()[z_start + energy_z + 1] = 0.0;
  for (int d = 0; d < vehicle.getNumDampers(); ++d)
    initial.updZWeights()[z_start + vehicle.getDamper(d).getZIndex()] = 1.0;
  return initial;
}

// A run that needs far more steps than any sane model (the shipped vehicles take 0.1-1.1 steps per
// simulated millisecond, passive or controlled, on every shipped track) is stopped instead of
// running for hours: a model too stiff for an explicit integrator at this accuracy.
class StepBudget {
 public:
  StepBudget(const SimbodyVehicle& vehicle, double duration_s)
      : vehicle_(vehicle), budget_(static_cast<long>(kStepsPerSecond * duration_s) + 10000) {}

  void check(const SimTK::Integrator& integrator) const {
    if (integrator.getNumStepsTaken() <= budget_) return;
    const VehicleDescription& d = vehicle_.getLayout().getVehicle();
    size_t stiffest = 0;
    for (size_t e = 1; e < d.elements.size(); ++e)
      if (d.elements[e].stiffness_N_per_m > d.elements[stiffest].stiffness_N_per_m) stiffest = e;
    std::ostringstream message;
    message << "the Simbody integrator took " << integrator.getNumStepsTaken()
            << " steps by t = " << integrator.getTime() << " s (the budget is " << kStepsPerSecond
            << " per simulated second): the model is too stiff for it at this accuracy";
    if (!d.elements.empty())
      message << " (the stiffest element is " << d.elements[stiffest].name
              << ", k = " << d.elements[stiffest].stiffness_N_per_m << " N/m)";
    message << "; check the stiffness values or use --engine statespace";
    throw SimulationError(message.str());
  }

 private:
  static constexpr double kStepsPerSecond = 50000;
  const SimbodyVehicle& vehicle_;
  long budget_;
};

// Passive: the integrator takes the steps its accuracy needs and the step ends are resampled.
TimeHistory simulatePassive(const SimbodyVehicle& vehicle, const SimulationOptions& options,
                            const std::function<void(const SimTK::State&)>& on_step,
                            SimTK::Integrator& integrator) {
  const SimTK::MultibodySystem& system = vehicle.getSystem();
  // The integrator chooses its steps for accuracy alone; samples come from the step ends.
  integrator.setReturnEveryInternalStep(true);
  integrator.initialize(makeInitialState(vehicle, options));
  const Recorder recorder(vehicle);
  const long samples = std::lround(options.duration_s / options.output_interval_s);
  const double end_time = samples * options.output_interval_s;
  Resampler resampler(vehicle.getLayout(), recorder.getLawChannels(), options.output_interval_s,
                      samples);
  const StepBudget budget(vehicle, options.duration_s);
  RunClock clock(options);
  const SimTK::State& now = integrator.getState();
  while (true) {
    budget.check(integrator);
    clock.reached(now.getTime());
    system.realize(now, SimTK::Stage::Acceleration);  // usually already done by the integrator
    resampler.addStepEnd(recorder.sample(now));
    if (on_step) on_step(now);
    if (now.getTime() >= end_time) break;
    integrator.stepTo(end_time);
  }
  return resampler.finish();
}

// Controlled: a time stepper handles the sampler's scheduled events. A step never spans a sample,
// where I' jumps with I_R, and no interpolation may cross one either (a cubic through step ends on
// both sides of a sample overshoots there: I below 0, u_F dL' > 0). When the output interval is
// the sample time, every output time is a step end: its continuous channels are taken as they
// are, its held ones (u_R, I_R) from the step end before it, the values held up to that time.
// A finer output interval is reported from the integrator's own interpolation within one step,
// which costs a realization more per output time; there too a report at a sample time comes
// before the sample is handled. The state-space engine records the same.
TimeHistory simulateControlled(const SimbodyVehicle& vehicle, const SimulationOptions& options,
                               const std::function<void(const SimTK::State&)>& on_step,
                               SimTK::Integrator& integrator) {
  const SimTK::MultibodySystem& system = vehicle.getSystem();
  const double dt = options.output_interval_s, sample_time = vehicle.getControl()->getSampleTime();
  const bool every_sample = std::abs(sample_time - dt) <= 1e-9 * dt;
  // Every sample restarts the integrator (the held I_R changes I'); restarting with a whole
  // sample interval instead of Simbody's guess from the system's time scale saves the small
  // steps it would grow from each time.
  integrator.setInitialStepSize(sample_time);
  integrator.setReturnEveryInternalStep(every_sample);
  SimTK::State initial = makeInitialState(vehicle, options);
  vehicle.sampleControl(initial);  // the sample at t = 0
  SimTK::TimeStepper stepper(system, integrator);
  stepper.setReportAllSignificantStates(every_sample);
  stepper.initialize(initial);
  const Recorder recorder(vehicle);
  TimeHistory history;
  history.names = vehicle.getLayout().getChannelNames();
  std::vector<size_t> held;
  for (size_t c = 0; c < vehicle.getLayout().getChannels().size(); ++c)
    if (vehicle.getLayout().getChannels()[c].isHeld()) held.push_back(c);
  const long samples = std::lround(options.duration_s / dt);
  const double end_time = samples * dt;
  const StepBudget budget(vehicle, options.duration_s);
  const SimTK::State& now = integrator.getState();
  std::vector<double> previous;
  RunClock clock(options);
  for (long k = 0; k <= samples;) {
    budget.check(integrator);
    clock.reached(now.getTime());
    if (k > 0 && now.getTime() >= end_time)  // guards the loop: every record must be reached
      throw SimulationError("the Simbody engine reached the end without the record at t = " +
                            std::to_string(k * dt) + " s");
    if (k > 0) stepper.stepTo(every_sample ? end_time : k * dt);
    system.realize(now, SimTK::Stage::Acceleration);
    std::vector<double> values = recorder.sample(now);
    if (on_step) on_step(now);
    if (!every_sample || std::abs(now.getTime() - k * dt) <= 1e-9 * dt) {
      std::vector<double> record = values;
      record.resize(history.names.size());  // a step end itself: no law channel to evaluate
      if (every_sample && k > 0)
        for (size_t c : held) record[c] = previous[c];
      record[0] = k * dt;
      history.appendSample(record);
      ++k;
    }
    if (previous.empty() || now.getTime() > previous[0]) previous = std::move(values);
  }
  return history;
}

}  // namespace

TimeHistory simulateSimbody(const SimbodyVehicle& vehicle, const SimulationOptions& options,
                            const std::function<void(const SimTK::State&)>& on_step) {
  SimTK::RungeKuttaMersonIntegrator integrator(vehicle.getSystem());
  integrator.setAccuracy(options.accuracy);
  try {
    return vehicle.getControl() == nullptr
               ? simulatePassive(vehicle, options, on_step, integrator)
               : simulateControlled(vehicle, options, on_step, integrator);
  } catch (const ControllerRunError&) {
    throw;
  } catch (const SimulationError&) {
    throw;  // the step budget's and the recorder's own, which name the time and what to change
  } catch (const std::exception& e) {
    // Simbody's messages span several lines: "SimTK Exception thrown at FILE:LINE:", then what
    // failed. Keep what failed, on one line.
    std::string what = e.what();
    if (what.rfind("SimTK Exception thrown at", 0) == 0 && what.find('\n') != std::string::npos)
      what = what.substr(what.find('\n') + 1);
    what = joinLines(what);
    throw SimulationError("the Simbody integrator could not advance past t = " +
                          formatNumber(integrator.getTime()) + " s (" + what +
                          "): the state or its derivatives may have gone non-finite; check the "
                          "track input and the model's parameters, or loosen --accuracy");
  }
}

}  // namespace railsim
