// Ride comfort from acceleration (issue 12, first part): the frequency weightings of ISO 2631-1,
// ISO 2631-4 and EN 12299 as the filter definitions of ISO 8041 give them, applied in the
// frequency domain; the weighted RMS; EN 12299's continuous comfort (the 5 s running RMS of the
// weighted acceleration) and the vertical part of its mean comfort index with its class.
//
// Each weighting is the product of four analogue filters (s = j 2 pi f, w_i = 2 pi f_i):
//   band limiting  H_h = s^2 / (s^2 + w1 s / Q1 + w1^2)       (high pass, f1)
//                  H_l = w2^2 / (s^2 + w2 s / Q2 + w2^2)      (low pass, f2)
//   a-v transition H_t = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)
//   upward step    H_s = (1 + s / (Q5 w5) + s^2 / w5^2) / (1 + s / (Q6 w6) + s^2 / w6^2) (w5/w6)^2
// times a gain K. Parameters (ISO 8041 Table 3.1 as quoted by instrument makers; Wb is ISO
// 2631-4's vertical railway weighting, which EN 12299 uses; Wk ISO 2631-1's vertical one; Wd its
// horizontal one):
//   Wb: f1 0.4, f2 100, f3 16, f4 16, Q4 0.55, f5 2.5, Q5 0.9, f6 4, Q6 0.95, K 1.024
//   Wk: f1 0.4, f2 100, f3 12.5, f4 12.5, Q4 0.63, f5 2.37, Q5 0.91, f6 3.35, Q6 0.91, K 1
//   Wd: f1 0.4, f2 100, f3 2, f4 2, Q4 0.63, no step, K 1
// with Q1 = Q2 = 1/sqrt(2).
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace railsim {

enum class ComfortWeighting { kWb, kWk, kWd };

// EN 12299's window of a running RMS and block of the mean comfort index, s.
constexpr double kComfortBlock_s = 5.0;

// "Wb", "Wk", "Wd".
std::string getWeightingName(ComfortWeighting weighting);

// The weighting's complex gain at f_Hz >= 0 (0 at 0 Hz).
std::complex<double> calcWeighting(ComfortWeighting weighting, double f_Hz);

// The signal weighted in the frequency domain: FFT of the signal with its mean removed, padded
// with zeros to at least twice its length (so that the filters' response does not wrap around),
// times calcWeighting at each bin, inverse FFT, cut back to the signal's length. A sinusoid of a
// whole number of periods comes out scaled by |W(f)| and shifted by arg W(f). Throws
// std::invalid_argument for a non-positive sample rate or fewer than 2 samples.
std::vector<double> applyWeighting(const std::vector<double>& signal, double sample_rate_Hz,
                                   ComfortWeighting weighting);

// EN 12299's continuous comfort: the RMS of the weighted acceleration over the 5 s (window_s)
// before each sample, from the first sample with a whole window behind it. time_s ascending at
// a uniform step.
struct RunningRms {
  std::vector<double> time_s, rms;
};
RunningRms calcRunningRms(const std::vector<double>& time_s, const std::vector<double>& weighted,
                          double window_s = kComfortBlock_s);

// The vertical part of EN 12299's mean comfort index (standard method, N_MV = 6 a_95 with the
// 95th percentile of the 5 s RMS of the Wb-weighted vertical acceleration over consecutive,
// non-overlapping 5 s blocks; the lateral terms are left out until the lateral model exists), and
// its class: < 1 very comfortable, < 2 comfortable, < 4 medium, < 5 uncomfortable, else very
// uncomfortable. The percentile interpolates linearly between the sorted blocks; with one block,
// it is that block. Blocks start at `from_s`; a last, incomplete block is left out. Throws
// std::invalid_argument when not one whole block fits.
struct MeanComfort {
  double a95_m_s2 = 0.0;          // vertical (Wb)
  double a95_lateral_m_s2 = 0.0;  // lateral (Wd); 0 in the vertical part alone
  double index = 0.0;             // N_MV
  int blocks = 0;
  std::string comfort_class;
};
MeanComfort calcMeanComfortVertical(const std::vector<double>& time_s,
                                    const std::vector<double>& weighted, double from_s,
                                    double block_s = kComfortBlock_s);

// EN 12299's mean comfort index with its lateral term: N_MV = 6 sqrt(a_YP95^2 + a_ZP95^2), each
// 95th percentile as above (lateral: the Wd-weighted lateral acceleration, vertical: the
// Wb-weighted vertical one). The longitudinal term a_XP95 (Wd) is left out: railsim's vehicles
// have no longitudinal motion. Throws as calcMeanComfortVertical.
MeanComfort calcMeanComfort(const std::vector<double>& time_s,
                            const std::vector<double>& lateral_wd,
                            const std::vector<double>& vertical_wb, double from_s,
                            double block_s = kComfortBlock_s);

// The whole blocks of block_s that fit from the first sample at or after from_s (time_s at a
// uniform step): what calcMeanComfortVertical needs at least one of.
size_t countWholeBlocks(const std::vector<double>& time_s, double from_s,
                        double block_s = kComfortBlock_s);

// The comfort class of an EN 12299 mean comfort index.
std::string getComfortClass(double index);

}  // namespace railsim
