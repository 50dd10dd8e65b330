// Post-processing shared by every study (thesis chapter 5): RMS after a settling time, one-sided
// power spectral density by Welch's method (FFTW), and the variation % between two runs.
#pragma once

#include <cstddef>
#include <vector>

namespace railsim {

struct WelchOptions {
  enum class Window { kHann, kRectangular };
  size_t segment_length = 1024;  // samples per segment (the FFT length)
  double overlap = 0.5;          // fraction of a segment shared with the next, in [0, 1)
  Window window = Window::kHann;
};

// One-sided PSD: frequency_Hz[k] = k fs / N for k = 0..N/2, psd in (signal unit)^2/Hz, so that
// sum(psd) * fs / N is the mean square of the (segment-mean-removed) signal.
struct Spectrum {
  std::vector<double> frequency_Hz;
  std::vector<double> psd;
};

// Welch's method: segments of options.segment_length with the given overlap, each with its mean
// removed and the window applied, |FFT|^2 averaged and scaled by 1 / (fs sum w^2) (doubled
// except at 0 and fs/2). Throws std::invalid_argument for a segment longer than the signal, fewer
// than 2 samples per segment, or an overlap outside [0, 1).
Spectrum calcWelchPsd(const std::vector<double>& signal, double sample_rate_Hz,
                      const WelchOptions& options = {});

// Index of the largest PSD value above 0 Hz (the mean is not a peak); 0 for a spectrum of one bin.
size_t findPsdPeak(const Spectrum& spectrum);

// Root mean square of signal[first..].
double calcRms(const std::vector<double>& signal, size_t first = 0);

// The thesis's variation in percent: 100 (rms_passive - rms_controlled) / rms_passive; 0 when
// rms_passive is 0 (nothing to vary).
double calcVariationPercent(double rms_passive, double rms_controlled);

// Index of the first sample at or after the settling time (1 ns tolerance); time_s ascending.
size_t findFirstSampleAt(const std::vector<double>& time_s, double settle_s);

}  // namespace railsim
