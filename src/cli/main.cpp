// railsim: railway-vehicle vertical dynamics. One verb per command; see README.md.
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "model/model_error.h"
#include "run/controller.h"
#include "run/simulation_options.h"

namespace {

constexpr const char* kUsage =
    "usage: railsim COMMAND ...\n"
    "  railsim modes MODEL [--plane vertical|lateral|3d] [--speed KMH] [--weight-terms W]\n"
    "      [--engine statespace|simbody] [--modes N] [--csv FILE] [--mat FILE]\n"
    "      natural frequencies, damping ratios and mode shapes of the state-space model or of\n"
    "      the numerically linearized Simbody model; --modes N overrides the number of carbody\n"
    "      bending modes (1-10); --csv FILE also writes the table as CSV, --mat FILE as a\n"
    "      MAT file\n"
    "  railsim simulate MODEL [--engine E] [--track T] [--speed KMH,...] [--duration S] [--csv F]\n"
    "      [--mat F] [--controller passive|NAME|PATH.so] [--kpc K] [--sample-time S]\n"
    "      [--param NAME=VALUE]\n"
    "  railsim study STUDY_FILE [--engine statespace|simbody] [--jobs N] [--out DIR]\n"
    "      [--formats csv|mat|csv,mat]\n"
    "      the thesis's chapter-5 study from a study file: tables on stdout, CSVs in DIR\n"
    "  railsim report STUDY_FILE [study's options]\n"
    "      the study, and its figures (PNG, SVG) and index.html in DIR\n"
    "  railsim sweep SWEEP_FILE [--engine E] [--jobs N] [--out DIR]\n"
    "      the study for every passive design of a sweep file: sweep.csv and the benefit's plot\n"
    "  railsim calibrate track FIT.toml | kpc STUDY.toml --run LABEL --ratio R [--engine E]\n"
    "      [--jobs N]\n"
    "      fit the track's level to the thesis's passive rows, or K_PC to a force ratio\n"
    "  railsim validate MODEL [--plane vertical|lateral|3d] [--modes N]\n"
    "      [--controller NAME|PATH.so ...]\n"
    "  railsim stability MODEL [--plane lateral|3d] [--engine E] [--speeds V1:V2:N] [--csv F]\n"
    "      [--mat F] [--weight-terms none|roll|all]\n"
    "      lateral (or coupled 3d) eigenvalues against speed (km/h) and the linear critical\n"
    "      speed\n"
    "  railsim frf MODEL (--speed KMH | --wavelength M) [--plane vertical|3d]\n"
    "      [--input vertical|alignment|cross-level] [--fmin F] [--fmax F] [--csv FILE]\n"
    "      [--mat FILE]\n"
    "  railsim critical MODEL [--band SHORTEST,LONGEST] [--csv FILE] [--mat FILE]\n"
    "  railsim airspring MODEL [--fmax F] [--damping-factors a,b,...] [--csv FILE] [--mat FILE]\n"
    "  railsim spectra [--band SHORTEST,LONGEST] [--seed N] [--plane vertical|lateral] [--csv F]\n"
    "      [--mat F]\n"
    "  railsim profile --track T [--seed N] [--band S,L] [--length M] [--spacing M]\n"
    "      [--csv FILE] [--mat FILE] (at least one)\n"
    "  railsim psd RUN.csv [--channels a,b] [--settle S] [--segment N] [--overlap F] [--csv F]\n"
    "      [--mat F]\n"
    "  railsim compare PASSIVE.csv CONTROLLED.csv [--channels a,b] [--settle S]\n"
    "  (see README.md for every option)\n";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    std::cout << kUsage;
    return words.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(words.begin() + 1, words.end());
  // Every file the command line names is an input, except what --csv, --mat and --out name: no
  // output may replace one. Temporaries are removed if the run is interrupted.
  std::vector<std::string> inputs;
  for (size_t i = 0; i < rest.size(); ++i) {
    if ((rest[i] == "--csv" || rest[i] == "--mat" || rest[i] == "--out") && i + 1 < rest.size()) {
      ++i;
      continue;
    }
    std::error_code error;
    if (std::filesystem::exists(rest[i], error)) inputs.push_back(rest[i]);
  }
  railsim::protectInputs(inputs);
  railsim::installTemporaryFileCleanup();
  try {
    // A file output that cannot be written is refused before the run, not after it.
    for (size_t i = 0; i + 1 < rest.size(); ++i)
      if (rest[i] == "--csv" || rest[i] == "--mat") railsim::checkOutputPath(rest[i + 1]);
    if (words[0] == "modes") return railsim::runModesCommand(rest, std::cout);
    if (words[0] == "simulate") return railsim::runSimulateCommand(rest, std::cout);
    if (words[0] == "study") return railsim::runStudyCommand(rest, std::cout);
    if (words[0] == "report") return railsim::runReportCommand(rest, std::cout);
    if (words[0] == "sweep") return railsim::runSweepCommand(rest, std::cout);
    if (words[0] == "calibrate") return railsim::runCalibrateCommand(rest, std::cout);
    if (words[0] == "validate") return railsim::runValidateCommand(rest, std::cout);
    if (words[0] == "stability") return railsim::runStabilityCommand(rest, std::cout);
    if (words[0] == "frf") return railsim::runFrfCommand(rest, std::cout);
    if (words[0] == "psd") return railsim::runPsdCommand(rest, std::cout);
    if (words[0] == "compare") return railsim::runCompareCommand(rest, std::cout);
    if (words[0] == "critical") return railsim::runCriticalCommand(rest, std::cout);
    if (words[0] == "spectra") return railsim::runSpectraCommand(rest, std::cout);
    if (words[0] == "profile") return railsim::runProfileCommand(rest, std::cout);
    if (words[0] == "airspring") return railsim::runAirSpringCommand(rest, std::cout);
    throw railsim::UsageError("unknown command \"" + words[0] + "\"");
  } catch (const railsim::UsageError& e) {
    std::cerr << "railsim: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const railsim::OutputRefused& e) {
    std::cerr << "railsim: " << railsim::joinLines(e.what()) << "\n";
    return 2;
  } catch (const railsim::ModelError& e) {
    std::cerr << railsim::joinLines(e.what()) << "\n";
    return 2;
  } catch (const railsim::ControllerSetupError& e) {
    std::cerr << "railsim: " << railsim::joinLines(e.what()) << "\n";
    return 2;
  } catch (const railsim::ControllerRunError& e) {
    std::cerr << "railsim: " << railsim::joinLines(e.what()) << "\n";
    return 3;
  } catch (const railsim::SimulationError& e) {
    std::cerr << "railsim: " << railsim::joinLines(e.what()) << "\n";
    return 3;
  } catch (const std::invalid_argument& e) {  // bad input found past the option parsing
    std::cerr << "railsim: " << railsim::joinLines(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "railsim: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "railsim: " << railsim::joinLines(e.what()) << "\n";
    return 1;
  } catch (...) {
    std::cerr << "railsim: an unknown error\n";
    return 1;
  }
}
