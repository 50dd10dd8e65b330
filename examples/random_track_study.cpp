// Example: a small ride study through the library API, the shape of the thesis's chapter 5 runs.
// One random track (FRA class 6, faded in over the first 50 m), the state-space engine at the four
// speeds of the thesis, and the RMS and PSD peak of the carbody's vertical acceleration.
//   build/examples/random_track_study models/config1.urdf
#include <cstdio>
#include <memory>

#include "analysis/spectrum.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "statespace/state_space_model.h"
#include "statespace/state_space_simulator.h"
#include "track/track_profile.h"
#include "track/track_spectrum.h"

int main(int argc, char** argv) {
  using namespace railsim;
  if (argc != 2) {
    std::fprintf(stderr, "usage: random_track_study MODEL\n");
    return 2;
  }
  try {
    const VehicleDescription vehicle = loadVehicle(argv[1]);
    const StateSpaceModel model(vehicle);

    // The track: synthesized once (periodic over 10 km), the same for every speed.
    ProfileSynthesis synthesis;
    synthesis.seed = 7;
    const auto random = makeRandomTrack(findTrackSpectrum("fra-class-6"), synthesis);
    const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
    const double front_start = 30.0;  // the whole vehicle is on the track at t = 0
    const auto track = std::make_shared<FadeInProfile>(random, front_start, 50.0);

    SimulationOptions options;
    options.duration_s = 20.0;
    const StateSpaceSimulator simulator(model, vehicle, options.output_interval_s);
    TimeHistory history;  // reused across speeds
    std::printf("%10s %22s %18s\n", "v [km/h]", "carbody.z.acc rms", "PSD peak [Hz]");
    for (double speed_km_h : {80.0, 130.0, 180.0, 230.0}) {
      const ProfileExcitation excitation(track, speed_km_h / 3.6, offsets, front_start);
      simulator.simulate(excitation, options, history);
      const std::vector<double>& acc = history.columns[history.findChannel("carbody.z.acc")];
      const size_t settled = static_cast<size_t>(5.0 / options.output_interval_s);  // after 5 s
      const std::vector<double> tail(acc.begin() + settled, acc.end());
      WelchOptions welch;
      welch.segment_length = 4096;
      const Spectrum psd = calcWelchPsd(tail, 1.0 / options.output_interval_s, welch);
      std::printf("%10.0f %18.4f m/s2 %18.3f\n", speed_km_h, calcRms(tail),
                  psd.frequency_Hz[findPsdPeak(psd)]);
    }
  } catch (const ModelError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
