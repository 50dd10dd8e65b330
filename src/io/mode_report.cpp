#include "io/mode_report.h"

#include "model/number_text.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace railsim {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
// Amplitudes below this carry no meaningful phase (the thesis neglects them too).
constexpr double kNegligibleAmplitude = 1e-6;

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";  // undefined (a zero eigenvalue's damping ratio)
  const double scale = std::pow(10.0, decimals);
  if (std::round(value * scale) == 0.0) value = 0.0;  // no "-0"
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << value;
  return text.str();
}

}  // namespace

void writeModeTable(std::ostream& out, const std::vector<Mode>& modes,
                    const std::vector<Coordinate>& free_coordinates) {
  out << "Natural frequencies (eigenvalues lambda of A; omega_0 = Im lambda, f = omega_0 / 2 pi)\n";
  out << std::left << std::setw(4) << "#" << std::setw(38) << "mode" << std::right << std::setw(12)
      << "f [Hz]" << std::setw(16) << "omega_0 [rad/s]" << std::setw(12) << "xi=-Re/Im"
      << std::setw(14) << "xi=-Re/|lam|"
      << "\n";
  for (size_t i = 0; i < modes.size(); ++i) {
    const Mode& m = modes[i];
    out << std::left << std::setw(4) << i + 1 << std::setw(38) << m.name << std::right;
    if (m.oscillatory)
      out << std::setw(12) << fixed(m.damped_angular_frequency_rad_s / kTwoPi, 4) << std::setw(16)
          << fixed(m.damped_angular_frequency_rad_s, 4) << std::setw(12)
          << fixed(m.damping_ratio_thesis, 4);
    else
      out << std::setw(12) << "-" << std::setw(16) << "-" << std::setw(12) << "-";
    out << std::setw(14) << fixed(m.damping_ratio, 4);
    if (!m.oscillatory) out << "   real: " << fixed(m.eigenvalue.real(), 3) << " 1/s";
    out << "\n";
  }

  out << "\nMode shapes (amplitude: displacement part of the eigenvector scaled to unit norm;\n"
         "phase: degrees relative to the dominant coordinate, marked *; - where the amplitude is "
         "below 1e-6)\n";
  out << std::left << std::setw(38) << "mode" << std::right;
  for (const Coordinate& c : free_coordinates) out << std::setw(15) << c.name;
  out << "\n";
  for (const Mode& m : modes) {
    out << std::left << std::setw(38) << m.name << std::right;
    for (size_t k = 0; k < m.amplitude.size(); ++k)
      out << std::setw(15)
          << (static_cast<int>(k) == m.dominant ? "*" : "") + fixed(m.amplitude[k], 4);
    out << "\n" << std::left << std::setw(38);
    if (m.oscillatory)
      out << "  f=" + fixed(m.damped_angular_frequency_rad_s / kTwoPi, 4) +
                 " Hz xi=" + fixed(m.damping_ratio_thesis, 4);
    else
      out << "  real eigenvalue";
    out << std::right;
    for (size_t k = 0; k < m.phase_deg.size(); ++k)
      out << std::setw(15)
          << (m.amplitude[k] < kNegligibleAmplitude ? "-" : fixed(m.phase_deg[k], 0) + " deg");
    out << "\n";
  }
}

std::string formatModeCsv(const std::vector<Mode>& modes,
                          const std::vector<Coordinate>& free_coordinates) {
  std::ostringstream csv;
  csv << std::setprecision(10);
  csv << "mode,name,eigenvalue_re_per_s,eigenvalue_im_per_s,frequency_Hz,omega0_rad_s,"
         "xi_re_over_im,xi_re_over_abs,dominant";
  for (const Coordinate& c : free_coordinates) csv << ",amplitude_" << c.name;
  for (const Coordinate& c : free_coordinates) csv << ",phase_deg_" << c.name;
  csv << "\n";
  for (size_t i = 0; i < modes.size(); ++i) {
    const Mode& m = modes[i];
    csv << i + 1 << ",\"" << m.name << "\"," << m.eigenvalue.real() << "," << m.eigenvalue.imag()
        << "," << m.damped_angular_frequency_rad_s / kTwoPi << ","
        << m.damped_angular_frequency_rad_s << "," << m.damping_ratio_thesis << ","
        << (std::isfinite(m.damping_ratio) ? formatNumber(m.damping_ratio) : "") << ","
        << free_coordinates[m.dominant].name;
    for (double a : m.amplitude) csv << "," << a;
    for (size_t k = 0; k < m.phase_deg.size(); ++k) {
      csv << ",";
      if (m.amplitude[k] >= kNegligibleAmplitude) csv << m.phase_deg[k];
    }
    csv << "\n";
  }
  return csv.str();
}

}  // namespace railsim
