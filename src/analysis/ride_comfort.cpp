#include "analysis/ride_comfort.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/real_fft.h"
#include "analysis/spectrum.h"

namespace railsim {
namespace {

struct WeightingParameters {
  double f1, f2, f3, f4, q4, f5, q5, f6, q6, gain;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

const WeightingParameters& getParameters(ComfortWeighting weighting) {
  static const WeightingParameters kWb{0.4, 100, 16, 16, 0.55, 2.5, 0.9, 4, 0.95, 1.024};
  static const WeightingParameters kWk{0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0};
  static const WeightingParameters kWd{0.4, 100, 2, 2, 0.63, kInf, 1, kInf, 1, 1.0};
  switch (weighting) {
    case ComfortWeighting::kWb:
      return kWb;
    case ComfortWeighting::kWk:
      return kWk;
    case ComfortWeighting::kWd:
      return kWd;
  }
  throw std::logic_error("unknown weighting");
}

// 1 + s / (q w) + s^2 / w^2, which is 1 for an infinite w (a stage left out).
std::complex<double> calcQuadratic(std::complex<double> s, double w, double q) {
  if (std::isinf(w)) return 1.0;
  return 1.0 + s / (q * w) + s * s / (w * w);
}

// The smallest 2^a 3^b 5^c at least n: sizes FFTW transforms fast.
size_t findFftSize(size_t n) {
  for (size_t m = n;; ++m) {
    size_t r = m;
    for (size_t p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

}  // namespace

std::string getWeightingName(ComfortWeighting weighting) {
  switch (weighting) {
    case ComfortWeighting::kWb:
      return "Wb";
    case ComfortWeighting::kWk:
      return "Wk";
    case ComfortWeighting::kWd:
      return "Wd";
  }
  return "?";
}

std::complex<double> calcWeighting(ComfortWeighting weighting, double f_Hz) {
  if (!(f_Hz > 0.0)) return 0.0;
  const WeightingParameters& p = getParameters(weighting);
  const double q = 1.0 / std::sqrt(2.0);
  const auto w = [](double f) { return 2 * M_PI * f; };
  const std::complex<double> s(0.0, w(f_Hz));
  const double w1 = w(p.f1), w2 = w(p.f2), w3 = w(p.f3), w4 = w(p.f4);
  const std::complex<double> high = s * s / (s * s + w1 * s / q + w1 * w1);
  const std::complex<double> low = w2 * w2 / (s * s + w2 * s / q + w2 * w2);
  const std::complex<double> transition = (1.0 + s / w3) / calcQuadratic(s, w4, p.q4);
  const double ratio = std::isinf(p.f5) ? 1.0 : (p.f5 / p.f6) * (p.f5 / p.f6);
  const std::complex<double> step =
      calcQuadratic(s, w(p.f5), p.q5) / calcQuadratic(s, w(p.f6), p.q6) * ratio;
  return p.gain * high * low * transition * step;
}

std::vector<double> applyWeighting(const std::vector<double>& signal, double sample_rate_Hz,
                                   ComfortWeighting weighting) {
  if (!(sample_rate_Hz > 0.0) || signal.size() < 2)
    throw std::invalid_argument("applyWeighting: needs 2 samples or more at a positive rate");
  const size_t n = signal.size(), m = findFftSize(2 * n);
  double mean = 0.0;
  for (double x : signal) mean += x;
  mean /= n;
  RealFft fft(m);
  double* real = fft.getReal();
  for (size_t k = 0; k < m; ++k) real[k] = k < n ? signal[k] - mean : 0.0;
  fft.forward();
  fftw_complex* spectrum = fft.getSpectrum();
  for (size_t k = 0; k <= m / 2; ++k) {
    const std::complex<double> h = calcWeighting(weighting, k * sample_rate_Hz / m);
    const std::complex<double> x(spectrum[k][0], spectrum[k][1]);
    const std::complex<double> y = x * h / static_cast<double>(m);  // FFTW does not normalize
    spectrum[k][0] = y.real(), spectrum[k][1] = y.imag();
  }
  fft.inverse();
  return std::vector<double>(real, real + n);
}

RunningRms calcRunningRms(const std::vector<double>& time_s, const std::vector<double>& weighted,
                          double window_s) {
  RunningRms running;
  if (time_s.size() < 2 || weighted.size() != time_s.size()) return running;
  const double dt = time_s[1] - time_s[0];
  const size_t window = static_cast<size_t>(std::llround(window_s / dt));
  if (window == 0 || window > weighted.size()) return running;
  std::vector<double> sum(weighted.size() + 1, 0.0);  // sum of squares of the first k samples
  for (size_t k = 0; k < weighted.size(); ++k) sum[k + 1] = sum[k] + weighted[k] * weighted[k];
  for (size_t k = window - 1; k < weighted.size(); ++k) {
    running.time_s.push_back(time_s[k]);
    running.rms.push_back(std::sqrt(std::max(0.0, sum[k + 1] - sum[k + 1 - window]) / window));
  }
  return running;
}

std::string getComfortClass(double index) {
  if (index < 1.0) return "very comfortable";
  if (index < 2.0) return "comfortable";
  if (index < 4.0) return "medium";
  if (index < 5.0) return "uncomfortable";
  return "very uncomfortable";
}

size_t countWholeBlocks(const std::vector<double>& time_s, double from_s, double block_s) {
  if (time_s.size() < 2) return 0;
  const size_t block = static_cast<size_t>(std::llround(block_s / (time_s[1] - time_s[0])));
  const size_t first = findFirstSampleAt(time_s, from_s);
  if (block == 0 || first >= time_s.size()) return 0;
  return (time_s.size() - first) / block;
}

MeanComfort calcMeanComfortVertical(const std::vector<double>& time_s,
                                    const std::vector<double>& weighted, double from_s,
                                    double block_s) {
  if (time_s.size() < 2 || weighted.size() != time_s.size())
    throw std::invalid_argument("calcMeanComfortVertical: needs a sampled signal");
  const size_t block = static_cast<size_t>(std::llround(block_s / (time_s[1] - time_s[0])));
  const size_t first = findFirstSampleAt(time_s, from_s);
  if (countWholeBlocks(time_s, from_s, block_s) == 0)
    throw std::invalid_argument("calcMeanComfortVertical: not one whole " +
                                std::to_string(block_s) + " s block after " +
                                std::to_string(from_s) + " s");
  std::vector<double> rms;
  for (size_t start = first; start + block <= weighted.size(); start += block) {
    double sum = 0.0;
    for (size_t k = start; k < start + block; ++k) sum += weighted[k] * weighted[k];
    rms.push_back(std::sqrt(sum / block));
  }
  std::sort(rms.begin(), rms.end());
  const double position = 0.95 * (rms.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, rms.size() - 1);
  MeanComfort comfort;
  comfort.a95_m_s2 = rms[below] + (position - below) * (rms[above] - rms[below]);
  comfort.index = 6.0 * comfort.a95_m_s2;
  comfort.blocks = static_cast<int>(rms.size());
  comfort.comfort_class = getComfortClass(comfort.index);
  return comfort;
}

MeanComfort calcMeanComfort(const std::vector<double>& time_s,
                            const std::vector<double>& lateral_wd,
                            const std::vector<double>& vertical_wb, double from_s, double block_s) {
  MeanComfort comfort = calcMeanComfortVertical(time_s, vertical_wb, from_s, block_s);
  comfort.a95_lateral_m_s2 = calcMeanComfortVertical(time_s, lateral_wd, from_s, block_s).a95_m_s2;
  comfort.index = 6.0 * std::hypot(comfort.a95_lateral_m_s2, comfort.a95_m_s2);
  comfort.comfort_class = getComfortClass(comfort.index);
  return comfort;
}

}  // namespace railsim
