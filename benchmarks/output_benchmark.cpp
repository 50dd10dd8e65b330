// Writing and reading the CSV of a long run: 600 s at 1 kHz, 60 smooth channels (sines of
// different frequencies and magnitudes), about 0.5 GB of text, to a file in /tmp.
// "bytes_per_second" is bytes of CSV per wall-clock second. OstreamLegacy is the writer as it was
// before writeTimeHistoryCsv (the whole text built in an ostringstream), kept for comparison.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include <unistd.h>

#include "io/atomic_file.h"
#include "io/time_history_csv.h"
#include "run/time_history.h"
#include "support/ostream_csv.h"

namespace railsim {
namespace {

constexpr double kDuration_s = 600.0;
constexpr double kRate_Hz = 1000.0;
constexpr int kChannels = 60;

const TimeHistory& getHistory() {
  static const TimeHistory history = [] {
    TimeHistory h;
    h.notes = {"railsim output benchmark", "channels=" + std::to_string(kChannels)};
    h.names.push_back("time_s");
    for (int c = 0; c < kChannels; ++c) h.names.push_back("channel_" + std::to_string(c) + ".z");
    const size_t samples = static_cast<size_t>(kDuration_s * kRate_Hz) + 1;
    h.columns.assign(h.names.size(), std::vector<double>(samples));
    for (size_t k = 0; k < samples; ++k) {
      const double t = static_cast<double>(k) / kRate_Hz;
      h.columns[0][k] = t;
      // Displacements of mm, accelerations of m/s^2, forces of kN: magnitudes 1e-4 to 1e4.
      for (int c = 0; c < kChannels; ++c)
        h.columns[c + 1][k] = std::pow(10.0, c % 9 - 4) * std::sin(0.7 * (c + 1) * t + c);
    }
    return h;
  }();
  return history;
}

std::string benchmarkPath() {
  return "/tmp/railsim_output_benchmark_" + std::to_string(::getpid()) + ".csv";
}

void finish(benchmark::State& state, const std::string& path) {
  state.SetBytesProcessed(static_cast<int64_t>(std::filesystem::file_size(path)) *
                          state.iterations());
  std::remove(path.c_str());
}

void BM_OutputOstreamLegacy(benchmark::State& state) {
  const TimeHistory& history = getHistory();
  const std::string path = benchmarkPath();
  for (auto _ : state) writeFileAtomically(path, test::formatWithOstream(history));
  finish(state, path);
}

// formatTimeHistoryCsvText's whole text, then writeFileAtomically: what simulate did before (now
// with writeTimeHistoryCsv's number formatting).
void BM_OutputFormatThenWrite(benchmark::State& state) {
  const TimeHistory& history = getHistory();
  const std::string path = benchmarkPath();
  for (auto _ : state) writeFileAtomically(path, formatTimeHistoryCsvText(history));
  finish(state, path);
}

// Streamed through one buffer: what simulate does.
void BM_OutputWrite(benchmark::State& state) {
  const TimeHistory& history = getHistory();
  const std::string path = benchmarkPath();
  for (auto _ : state) writeTimeHistoryCsv(path, history);
  finish(state, path);
}

void BM_OutputRead(benchmark::State& state) {
  const std::string path = benchmarkPath();
  writeTimeHistoryCsv(path, getHistory());
  for (auto _ : state) benchmark::DoNotOptimize(readTimeHistoryCsv(path));
  finish(state, path);
}

BENCHMARK(BM_OutputOstreamLegacy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OutputFormatThenWrite)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OutputWrite)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OutputRead)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace railsim
