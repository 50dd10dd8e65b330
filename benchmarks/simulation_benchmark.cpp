// Wall time per simulated second of the passive simulations, both engines, both shipped vehicles,
// a harmonic input and a broadband sum of sines up to 60 Hz, at 100 km/h; and of the controlled
// ones (SkyHook sampled every 1 ms, ORE B176 low at 230 km/h). The counter "realtime_factor" is
// simulated seconds per wall-clock second. Also: the cost of one Simbody realization and one
// state-space step, to say where the time goes; and the planes of the Manchester vehicle
// (vertical, lateral, 3d) on both engines, and the 3-D coach passive and controlled.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "model/model_loader.h"
#include "run/engine.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "statespace/state_space_model.h"
#include "statespace/state_space_simulator.h"
#include "track/track_profile.h"
#include "track/track_spectrum.h"

namespace railsim {
namespace {

constexpr double kSpeed_m_s = 100.0 / 3.6;
constexpr double kDuration_s = 2.0;

std::string modelPath(int config) {
  return std::string(RAILSIM_SOURCE_DIR) + "/models/config" + std::to_string(config) + ".urdf";
}

// Input 0: harmonic, wavelength 10.86 m (2.56 Hz at 100 km/h). Input 1: 24 sines from 55 m to
// 0.46 m (0.5-60 Hz at 100 km/h), tabulated.
std::unique_ptr<ProfileExcitation> makeInput(int input, const VehicleDescription& vehicle) {
  std::shared_ptr<const TrackProfile> profile;
  if (input == 0)
    profile = std::make_shared<HarmonicProfile>(10.86, 1e-3);
  else  // tabulated every 2 cm, as random and measured profiles will be
    profile = std::make_shared<TabulatedProfile>(
        SumOfSinesProfile::makeBroadband(kSpeed_m_s / 0.5, kSpeed_m_s / 60.0, 24, 2e-3), -50.0,
        kSpeed_m_s * kDuration_s + 50.0, 0.02);
  return std::make_unique<ProfileExcitation>(profile, kSpeed_m_s, calcWheelsetOffsets(vehicle));
}

void setLabel(benchmark::State& state, const std::string& suffix = "") {
  state.SetLabel("config" + std::to_string(state.range(0)) +
                 (state.range(1) == 0 ? " harmonic" : " sines-0.5-60Hz") + suffix);
}

// Duration and output interval; the other options at their defaults.
SimulationOptions makeOptions(double duration_s, double output_interval_s) {
  SimulationOptions options;
  options.duration_s = duration_s, options.output_interval_s = output_interval_s;
  return options;
}

// Argument 2: 0 returns a fresh TimeHistory per run, as one CLI run does; 1 reuses one across runs,
// the engine's own cost without the first touch of new output pages (about 0.25 MB per simulated
// second).
void BM_StateSpace(benchmark::State& state) {
  const VehicleDescription vehicle = loadVehicle(modelPath(state.range(0)));
  const StateSpaceModel model(vehicle);
  const auto input = makeInput(state.range(1), vehicle);
  const SimulationOptions options = makeOptions(kDuration_s, 1e-3);
  const StateSpaceSimulator simulator(model, options.output_interval_s);
  TimeHistory reused;
  for (auto _ : state) {
    if (state.range(2) == 0)
      benchmark::DoNotOptimize(simulator.simulate(*input, options));
    else
      simulator.simulate(*input, options, reused);
    benchmark::DoNotOptimize(reused.columns.data());
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(kDuration_s * state.iterations(), benchmark::Counter::kIsRate);
  setLabel(state, state.range(2) == 1 ? ", reused output" : "");
}

void BM_Simbody(benchmark::State& state) {
  const VehicleDescription vehicle = loadVehicle(modelPath(state.range(0)));
  const StateSpaceModel layout(vehicle);
  const auto input = makeInput(state.range(1), vehicle);
  const SimbodyVehicle simbody(vehicle, *input);
  const SimulationOptions options = makeOptions(kDuration_s, 1e-3);
  for (auto _ : state) benchmark::DoNotOptimize(simulateSimbody(simbody, options));
  state.counters["realtime_factor"] =
      benchmark::Counter(kDuration_s * state.iterations(), benchmark::Counter::kIsRate);
  setLabel(state);
}

// Argument 0: the engine (0 state-space, 1 Simbody); 1: the vehicle; 2: 1 for SkyHook with the
// thesis's gains at 1 ms sampling, 0 for the passive vehicle on the same track (what the control
// adds). ORE B176 low (seed 1) at 230 km/h, 2 s, a fresh history per run.
void BM_Controlled(benchmark::State& state) {
  const EngineKind kind = state.range(0) == 0 ? EngineKind::kStateSpace : EngineKind::kSimbody;
  const VehicleDescription vehicle = loadVehicle(modelPath(state.range(1)));
  const bool controlled = state.range(2) == 1;
  const std::unique_ptr<Engine> engine = makeEngine(kind, VehicleLayout(vehicle, controlled));
  const ProfileExcitation track(
      makeRandomTrack(findTrackSpectrum("ore-b176-low"), ProfileSynthesis{}), 230.0 / 3.6,
      calcWheelsetOffsets(vehicle));
  ControlOptions control;
  control.plugin = ControllerPlugin::load("skyhook", RAILSIM_PLUGIN_DIR);
  control.parameters = control.plugin->resolveParameters({});
  const SimulationOptions options = makeOptions(kDuration_s, 1e-3);
  for (auto _ : state)
    benchmark::DoNotOptimize(engine->simulate(track, options, controlled ? &control : nullptr));
  state.counters["realtime_factor"] =
      benchmark::Counter(kDuration_s * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["us_per_sample"] = benchmark::Counter(
      kDuration_s / control.sample_time_s * state.iterations(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  state.SetLabel(std::string(getEngineName(kind)) + " config" + std::to_string(state.range(1)) +
                 (controlled ? " skyhook 1 ms" : " passive") + ", ORE B176 low, 230 km/h");
}

// ERRI B176 low (seed 1) under `vehicle` at `speed`: its vertical profile, alignment and
// cross-level (each plane takes its own), the lateral track with its 50 m lead.
struct Erri176Track {
  Erri176Track(const VehicleDescription& vehicle, double speed)
      : vertical(makeRandomTrack(findTrackSpectrum("ore-b176-low"), ProfileSynthesis{}), speed,
                 calcWheelsetOffsets(vehicle)),
        lateral(
            synthesizeLateralTrack(findLateralTrackSpectrum("ore-b176-low"), ProfileSynthesis{})),
        alignment(std::make_shared<TabulatedProfile>(lateral.alignment), speed,
                  calcWheelsetOffsets(vehicle), 50.0),
        cross_level(std::make_shared<TabulatedProfile>(lateral.cross_level), speed,
                    calcWheelsetOffsets(vehicle), 50.0),
        track{&vertical, &alignment, &cross_level, speed} {}
  ProfileExcitation vertical;
  LateralTrack lateral;
  ProfileExcitation alignment, cross_level;
  TrackExcitation track;
};

Plane getPlaneArgument(int64_t argument) {
  return argument == 0 ? Plane::kVertical : argument == 1 ? Plane::kLateral : Plane::k3d;
}

// The planes (issue 20), passive, on the Manchester vehicle: argument 0 the engine (0
// state-space, 1 Simbody), 1 the plane (0 vertical, 1 lateral, 2 3d). ERRI B176 low at 230 km/h,
// 2 s, a fresh history per run.
void BM_Planes(benchmark::State& state) {
  const EngineKind kind = state.range(0) == 0 ? EngineKind::kStateSpace : EngineKind::kSimbody;
  const Plane plane = getPlaneArgument(state.range(1));
  const VehicleDescription vehicle =
      loadVehicle(std::string(RAILSIM_SOURCE_DIR) + "/models/manchester_benchmark_1.urdf");
  const std::unique_ptr<Engine> engine = makeEngine(kind, VehicleLayout(vehicle, false, plane));
  const Erri176Track erri(vehicle, 230.0 / 3.6);
  const SimulationOptions options = makeOptions(kDuration_s, 1e-3);
  for (auto _ : state) benchmark::DoNotOptimize(engine->simulate(erri.track, options));
  state.counters["realtime_factor"] =
      benchmark::Counter(kDuration_s * state.iterations(), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(getEngineName(kind)) + " Manchester " + getPlaneName(plane) +
                 ", ERRI B176 low, 230 km/h");
}

// The 3-D coach (models/config1_3d.urdf, the speed goals): argument 0 the engine, 1 the
// plane (0 vertical, 2 3d), 2 passive (0) or SkyHook on its 8 dampers sampled every 1 ms (1).
// ERRI B176 low at 230 km/h, 2 s.
void BM_Coach3d(benchmark::State& state) {
  const EngineKind kind = state.range(0) == 0 ? EngineKind::kStateSpace : EngineKind::kSimbody;
  const Plane plane = getPlaneArgument(state.range(1));
  const bool controlled = state.range(2) == 1;
  const VehicleDescription vehicle =
      loadVehicle(std::string(RAILSIM_SOURCE_DIR) + "/models/config1_3d.urdf");
  const std::unique_ptr<Engine> engine =
      makeEngine(kind, VehicleLayout(vehicle, controlled, plane));
  const Erri176Track erri(vehicle, 230.0 / 3.6);
  ControlOptions control;
  control.plugin = ControllerPlugin::load("skyhook", RAILSIM_PLUGIN_DIR);
  control.parameters = control.plugin->resolveParameters({});
  const SimulationOptions options = makeOptions(kDuration_s, 1e-3);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        engine->simulate(erri.track, options, controlled ? &control : nullptr));
  state.counters["realtime_factor"] =
      benchmark::Counter(kDuration_s * state.iterations(), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(getEngineName(kind)) + " config1_3d " + getPlaneName(plane) +
                 (controlled ? " skyhook 1 ms" : " passive") + ", ERRI B176 low, 230 km/h");
}

void BM_SimbodyRealizeAcceleration(benchmark::State& state) {
  const VehicleDescription vehicle = loadVehicle(modelPath(state.range(0)));
  const auto input = makeInput(1, vehicle);
  const SimbodyVehicle simbody(vehicle, *input);
  SimTK::State s = simbody.getDefaultState();
  double t = 0.0;
  for (auto _ : state) {
    s.setTime(t += 1e-4);  // a new time invalidates every stage from Time on
    simbody.getSystem().realize(s, SimTK::Stage::Acceleration);
  }
  state.SetLabel("config" + std::to_string(state.range(0)));
}

void BM_StateSpaceStep(benchmark::State& state) {
  const VehicleDescription vehicle = loadVehicle(modelPath(state.range(0)));
  const StateSpaceModel model(vehicle);
  const StateSpaceSimulator simulator(model, 1e-3);
  Eigen::VectorXd v = Eigen::VectorXd::Ones(model.getNumStates());
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(4 * model.getBC().cols());
  for (auto _ : state) {
    v = simulator.step(v, w) * 0.5;
    benchmark::DoNotOptimize(v.data());
  }
  state.SetLabel("config" + std::to_string(state.range(0)));
}

// One wheelset-motion evaluation of each input, at the times a 1 kHz simulation asks for.
void BM_InputEvaluation(benchmark::State& state) {
  const VehicleDescription vehicle = loadVehicle(modelPath(1));
  const auto input = makeInput(state.range(0), vehicle);
  long k = 0;
  for (auto _ : state) {
    const WheelsetMotion m = input->calcMotion(k & 3, std::fmod(1e-3 * (k >> 2), kDuration_s));
    benchmark::DoNotOptimize(m);
    ++k;
  }
  state.SetLabel(state.range(0) == 0 ? "harmonic" : "sines-0.5-60Hz tabulated");
}

BENCHMARK(BM_StateSpace)->ArgsProduct({{1, 2}, {0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Simbody)->ArgsProduct({{1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Controlled)->ArgsProduct({{0, 1}, {1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Planes)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Coach3d)->ArgsProduct({{0, 1}, {0, 2}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimbodyRealizeAcceleration)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StateSpaceStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InputEvaluation)->Arg(0)->Arg(1);

}  // namespace
}  // namespace railsim

BENCHMARK_MAIN();
