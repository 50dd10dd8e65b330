// MAT files (--mat): a history and CSV texts written as MAT 5 and read back against the CSV and
// the data in memory, the variable names, nothing left behind by a refused or failed write, the
// study's and the frf command's CSVs, and the railsim executable writing both files.
#include "io/mat_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "io/time_history_csv.h"
#include "model/model_loader.h"
#include "run/control_request.h"
#include "study/study_runner.h"
#include "study/study_tables.h"
#include "support/cli_runner.h"
#include "support/file_size_limit.h"
#include "support/sample_history.h"
#include "support/short_study.h"
#include "support/test_directory.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

using test::RunResult;

// The I/O tests' history with notes and channels named like a run's: body_0.z, body_1.z, ...
TimeHistory makeHistory(size_t samples, size_t channels) {
  TimeHistory history = test::makeSampleHistory(samples, channels);
  for (size_t c = 1; c < history.names.size(); ++c)
    history.names[c] = "body_" + std::to_string(c - 1) + ".z";
  history.notes = {"engine=statespace", "speed_km_h=100"};
  return history;
}

// Every column the same: names, variables, kind and values, exactly.
void expectSameTable(const MatTable& read, const MatTable& expected) {
  EXPECT_EQ(read.notes, expected.notes);
  ASSERT_EQ(read.columns.size(), expected.columns.size());
  for (size_t c = 0; c < expected.columns.size(); ++c) {
    const MatColumn &a = read.columns[c], &b = expected.columns[c];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.variable, b.variable) << b.name;
    ASSERT_EQ(a.numeric, b.numeric) << b.name;
    EXPECT_EQ(a.values, b.values) << b.name;
    EXPECT_EQ(a.text, b.text) << b.name;
  }
}

// A history's CSV (10 significant digits) against its MAT file (full precision) and the history.
void expectMatchesHistory(const MatTable& mat, const TimeHistory& csv, const TimeHistory& exact) {
  EXPECT_EQ(mat.notes, exact.notes);
  EXPECT_EQ(csv.notes, exact.notes);
  ASSERT_EQ(mat.columns.size(), exact.names.size());
  ASSERT_EQ(csv.names, exact.names);
  for (size_t c = 0; c < exact.names.size(); ++c) {
    const MatColumn& column = mat.columns[c];
    EXPECT_EQ(column.name, exact.names[c]);
    ASSERT_TRUE(column.numeric) << column.name;
    EXPECT_EQ(column.values, exact.columns[c]) << column.name;
    ASSERT_EQ(csv.columns[c].size(), column.values.size());
    for (size_t k = 0; k < column.values.size(); ++k)
      ASSERT_NEAR(csv.columns[c][k], column.values[k], 5.0000001e-10 * std::abs(column.values[k]))
          << column.name << " at " << k;
  }
}

class MatFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTestDirectory("mat"); }
  void TearDown() override {
    std::error_code error;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, error);
    fs::remove_all(dir_);
  }

  std::string pathOf(const std::string& name) const { return (dir_ / name).string(); }

  std::vector<std::string> listFiles() const {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(dir_))
      files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    return files;
  }

  RunResult run(const std::string& arguments) {
    return test::runRailsim(arguments, (dir_ / "capture").string());
  }

  fs::path dir_;
};

TEST_F(MatFileTest, HistoryRoundTripAgainstTheCsvAndTheData) {
  const TimeHistory history = makeHistory(2000, 12);
  writeTimeHistoryCsv(pathOf("run.csv"), history);
  writeMatFile(pathOf("run.mat"), history);
  const MatTable mat = readMatFile(pathOf("run.mat"));
  expectMatchesHistory(mat, readTimeHistoryCsv(pathOf("run.csv")), history);
  EXPECT_EQ(mat.columns[0].variable, "time_s");
  EXPECT_EQ(mat.columns[1].variable, "body_0_z");
  EXPECT_EQ(listFiles(), (std::vector<std::string>{"run.csv", "run.mat"}));
}

TEST_F(MatFileTest, HistoryColumnsAsTheCsvWriterTakesThem) {
  const TimeHistory history = makeHistory(50, 4);
  writeMatFile(pathOf("run.mat"), history, {3, 1, 3});
  const MatTable mat = readMatFile(pathOf("run.mat"));
  ASSERT_EQ(mat.columns.size(), 4u);
  EXPECT_EQ(mat.columns[0].values, history.columns[0]);
  EXPECT_EQ(mat.columns[1].values, history.columns[3]);
  EXPECT_EQ(mat.columns[2].values, history.columns[1]);
  EXPECT_EQ(mat.columns[3].variable, "body_2_z_2");  // a repeat gets its own variable
  EXPECT_THROW(writeMatFile(pathOf("bad.mat"), history, {7}), std::out_of_range);
  EXPECT_EQ(listFiles(), std::vector<std::string>{"run.mat"});
}

TEST_F(MatFileTest, EmptyHistoryAndNoNotes) {
  TimeHistory history = makeHistory(0, 2);
  history.notes.clear();
  writeMatFile(pathOf("empty.mat"), history);
  const MatTable mat = readMatFile(pathOf("empty.mat"));
  EXPECT_TRUE(mat.notes.empty());
  ASSERT_EQ(mat.columns.size(), 3u);
  for (const MatColumn& c : mat.columns) EXPECT_TRUE(c.numeric && c.values.empty()) << c.name;
}

TEST_F(MatFileTest, CsvTextWithNotesQuotedTextAndNumbers) {
  const std::string csv =
      "# engine=statespace\n"
      "#bare note\n"
      "mode,name,frequency_Hz,phase_deg,value\r\n"
      "1,\"bogie pitch (bogie_1) (9.2 Hz)\",9.275412345678901,,0x1p4\n"
      "2,\"say \"\"hi\"\", twice\",1e-3,12.5, 7\n"
      "3,plain,-0,-4.5,nan\n";
  writeMatFileFromCsv(pathOf("modes.mat"), csv);
  const MatTable mat = readMatFile(pathOf("modes.mat"));
  expectSameTable(mat, parseCsvTable(csv, "text"));
  EXPECT_EQ(mat.notes, (std::vector<std::string>{"engine=statespace", "bare note"}));
  ASSERT_EQ(mat.columns.size(), 5u);
  EXPECT_EQ(mat.columns[0].values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(mat.columns[1].text, (std::vector<std::string>{"bogie pitch (bogie_1) (9.2 Hz)",
                                                           "say \"hi\", twice", "plain"}));
  EXPECT_EQ(mat.columns[2].values, (std::vector<double>{9.275412345678901, 1e-3, -0.0}));
  EXPECT_TRUE(std::signbit(mat.columns[2].values[2]));
  // An empty cell or a "nan" makes its column text: no NaN is ever written.
  EXPECT_EQ(mat.columns[3].text, (std::vector<std::string>{"", "12.5", "-4.5"}));
  EXPECT_EQ(mat.columns[4].text, (std::vector<std::string>{"0x1p4", " 7", "nan"}));
  EXPECT_EQ(parseCsvTable("a,b\n0x1p4, 7\n", "text").columns[1].values, std::vector<double>{7});
}

TEST_F(MatFileTest, TextIsStoredAsUtf16OneUnitPerCharacter) {
  // As MATLAB stores char arrays: "θ_A" is 3 code units (matio's 8-bit text would be 4 columns,
  // one per UTF-8 byte, which MATLAB and scipy read with the wrong size).
  writeMatFileFromCsv(pathOf("u.mat"), "# run=Größe 𝛉\nlabel,x\nθ_A,1\n");
  const std::string bytes = test::readText(pathOf("u.mat"));
  EXPECT_NE(bytes.find(std::string("\xb8\x03_\0A\0", 6)), std::string::npos);  // θ_A in UTF-16LE
  EXPECT_NE(bytes.find(std::string("\x35\xd8\xc9\xde", 4)),
            std::string::npos);                          // U+1D6C9, a surrogate pair
  EXPECT_EQ(bytes.find("\xce\xb8"), std::string::npos);  // no UTF-8 θ
  const MatTable mat = readMatFile(pathOf("u.mat"));
  EXPECT_EQ(mat.notes, std::vector<std::string>{"run=Größe 𝛉"});
  EXPECT_EQ(mat.columns[0].text, std::vector<std::string>{"θ_A"});
}

TEST_F(MatFileTest, NamesAreSanitisedAndClashesSuffixed) {
  const std::string long_name(70, 'q');
  const std::vector<std::string> names = {"a.b",   "a_b", "1x",       "columns", "notes",
                                          "",      "A b", "_under",   long_name, long_name,
                                          "a_b_2", "é",   "variables"};
  const std::vector<std::string> expected = {
      "a_b",     "a_b_2", "x1x",        "columns_2",          "notes_2",
      "x",       "A_b",   "x_under",    std::string(63, 'q'), std::string(61, 'q') + "_2",
      "a_b_2_2", "x__",   "variables_2"};
  EXPECT_EQ(makeMatVariableNames(names), expected);
  std::string csv;
  for (size_t c = 0; c < names.size(); ++c) csv += (c ? ",\"" : "\"") + names[c] + "\"";
  csv += "\n";
  for (size_t c = 0; c < names.size(); ++c) csv += (c ? "," : "") + std::to_string(c);
  csv += "\n";
  writeMatFileFromCsv(pathOf("names.mat"), csv);
  const MatTable mat = readMatFile(pathOf("names.mat"));
  ASSERT_EQ(mat.columns.size(), names.size());
  for (size_t c = 0; c < names.size(); ++c) {
    EXPECT_EQ(mat.columns[c].name, names[c]);
    EXPECT_EQ(mat.columns[c].variable, expected[c]);
    EXPECT_EQ(mat.columns[c].values, std::vector<double>{static_cast<double>(c)});
  }
}

TEST_F(MatFileTest, ANonFiniteValueIsRefusedCreatingNothing) {
  TimeHistory history = makeHistory(10, 2);
  history.columns[2][4] = -std::numeric_limits<double>::infinity();
  std::string csv_message;
  try {
    writeTimeHistoryCsv(pathOf("run.csv"), history);
  } catch (const std::runtime_error& e) {
    csv_message = e.what();
  }
  try {
    writeMatFile(pathOf("run.mat"), history);
    FAIL() << "expected a runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              pathOf("run.mat") + ": cannot write: channel body_1.z is -inf at time_s = 0.004");
    EXPECT_EQ(csv_message, pathOf("run.csv") + ": cannot write: channel body_1.z is -inf at " +
                               "time_s = 0.004");
  }
  EXPECT_TRUE(listFiles().empty());
}

TEST_F(MatFileTest, MalformedCsvTextIsRefusedCreatingNothing) {
  const std::string path = pathOf("bad.mat");
  const auto error = [&](const std::string& csv) -> std::string {
    try {
      writeMatFileFromCsv(path, csv);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error("# a\na,b\n1,2\n1,2,3\n"),
            path + ": CSV line 4: expected 2 fields as in the header, got 3");
  EXPECT_EQ(error("a,b\n1\n"), path + ": CSV line 2: expected 2 fields as in the header, got 1");
  EXPECT_EQ(error("a,b\n1,2\n\n"),
            path + ": CSV line 3: expected 2 fields as in the header, got 1");
  EXPECT_EQ(error("a,b\n1,\"open\n"),
            path + ": CSV line 2: a quoted field without its closing quote");
  EXPECT_EQ(error("a,b\n1,\"x\"y\n"),
            path + ": CSV line 2: expected ',' after a closing quote, got y");
  EXPECT_EQ(error("a,b\n1,x\"y\n"), path + ": CSV line 2: a quote inside an unquoted field: x\"y");
  EXPECT_EQ(error(""), path + ": CSV line 1: expected a header line, got the end of the text");
  EXPECT_EQ(error("# only notes\n"),
            path + ": CSV line 2: expected a header line, got the end of the text");
  EXPECT_TRUE(listFiles().empty());
}

TEST_F(MatFileTest, RefusedOutputsLeaveEverythingAsItWas) {
  const TimeHistory history = makeHistory(10, 2);
  const auto refusal = [&](const std::string& path) -> std::string {
    std::string history_message, csv_message;
    try {
      writeMatFile(path, history);
    } catch (const OutputRefused& e) {
      history_message = e.what();
    }
    try {
      writeMatFileFromCsv(path, "a\n1\n");
    } catch (const OutputRefused& e) {
      csv_message = e.what();
    }
    EXPECT_EQ(history_message, csv_message);
    return history_message;
  };
  fs::create_directory(pathOf("dir.mat"));
  EXPECT_EQ(refusal(pathOf("dir.mat")),
            pathOf("dir.mat") + ": is a directory; choose another file");
  std::ofstream(pathOf("ro.mat")) << "keep";
  fs::permissions(pathOf("ro.mat"), fs::perms::owner_read);
  EXPECT_EQ(refusal(pathOf("ro.mat")), pathOf("ro.mat") + ": is read-only; choose another file");
  EXPECT_EQ(refusal(pathOf("missing/run.mat")), pathOf("missing/run.mat") + ": its directory " +
                                                    pathOf("missing") +
                                                    " does not exist; choose another file");
  EXPECT_EQ(listFiles(), (std::vector<std::string>{"dir.mat", "ro.mat"}));
  EXPECT_EQ(test::readText(pathOf("ro.mat")), "keep");
  EXPECT_TRUE(fs::is_empty(pathOf("dir.mat")));
}

TEST_F(MatFileTest, AFailedWriteLeavesNothing) {
  // A file size limit makes matio's writes fail part-way (EFBIG), which matio does not report.
  const std::string message = test::writeWithFileSizeLimit(1 << 20, [&]() {
    writeMatFile(pathOf("run.mat"), makeHistory(20000, 10));  // about 1.8 MB
  });
  EXPECT_EQ(message, pathOf("run.mat") + ": cannot write: File too large");
  EXPECT_TRUE(listFiles().empty());
}

TEST_F(MatFileTest, ReaderMessages) {
  const auto error = [&](const std::string& path) -> std::string {
    try {
      readMatFile(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error(pathOf("none.mat")),
            pathOf("none.mat") + ": cannot read: No such file or directory");
  EXPECT_EQ(error(dir_.string()), dir_.string() + ": is a directory, expected a MAT file");
  std::ofstream(pathOf("text.mat")) << "time_s\n0\n";
  EXPECT_EQ(error(pathOf("text.mat")), pathOf("text.mat") + ": not a MAT file (MATLAB 5 or later)");
  // A MAT file without railsim's reserved variables.
  writeMatFileFromCsv(pathOf("ok.mat"), "a\n1\n");
  std::string bytes = test::readText(pathOf("ok.mat"));
  const size_t at = bytes.find("columns");
  ASSERT_NE(at, std::string::npos);
  bytes[at] = 'k';
  std::ofstream(pathOf("other.mat"), std::ios::binary) << bytes;
  EXPECT_EQ(error(pathOf("other.mat")),
            pathOf("other.mat") +
                ": not a railsim MAT file: no variable columns (expected columns, variables and "
                "notes)");
}

TEST_F(MatFileTest, StudyCsvFilesReadBack) {
  StudyDescription study = test::makeShortStudy("ore-b176-low", {80, 120});
  ControlRequest request;
  request.controller = std::string(RAILSIM_PLUGIN_DIR) + "/librailsim_skyhook.so";
  study.runs.push_back({"SkyHook", request, 0, 0});
  const std::vector<std::optional<ControlOptions>> controls = {std::nullopt,
                                                               makeControlOptions(request)};
  StudyRunOptions options;
  options.jobs = 1;
  const StudyResults results = runStudy(study, loadVehicle(study.vehicle_path), controls, options);
  const auto files = formatStudyCsvFiles(results);
  ASSERT_GE(files.size(), 4u);
  for (const auto& [name, csv] : files) {
    const std::string path = pathOf(name + ".mat");
    writeMatFileFromCsv(path, csv);
    expectSameTable(readMatFile(path), parseCsvTable(csv, name));
  }
  // forces.csv: labels and the mean row's empty channel are text, the speeds and forces numbers;
  // the ratio, "-" on a damper's row, is text.
  const MatTable forces = readMatFile(pathOf("forces.csv.mat"));
  ASSERT_EQ(forces.columns.size(), 6u);
  EXPECT_EQ(forces.columns[5].name, "ratio");
  EXPECT_FALSE(forces.columns[5].numeric);
  EXPECT_TRUE(forces.columns[0].numeric);
  EXPECT_EQ(forces.columns[0].values.front(), 80.0);
  EXPECT_FALSE(forces.columns[1].numeric);
  EXPECT_EQ(forces.columns[1].text.front(), "Passive");
  EXPECT_FALSE(forces.columns[3].numeric);
  EXPECT_TRUE(forces.columns[4].numeric);
}

TEST_F(MatFileTest, FrfCommandWritesTheSameTableTwice) {
  const std::string csv = pathOf("frf.csv"), mat = pathOf("frf.mat");
  const RunResult r = run("frf " + test::sourcePath("models/config1.urdf") +
                          " --speed 100 --points 40 --csv " + csv + " --mat " + mat);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + csv + "\nwrote " + mat + "\n"), std::string::npos) << r.out;
  const MatTable table = readMatFile(mat);
  expectSameTable(table, parseCsvTable(test::readText(csv), csv));
  EXPECT_EQ(table.columns[0].name, "frequency_Hz");
  EXPECT_EQ(table.columns[0].values.size(), 40u);
  EXPECT_EQ(table.columns[3].variable, "amplitude_bogie_1_z");
}

TEST_F(MatFileTest, ModesAndProfileWithoutCsv) {
  const std::string mat = pathOf("modes.mat");
  RunResult r = run("modes " + test::sourcePath("models/config2.urdf") + " --mat " + mat);
  ASSERT_EQ(r.status, 0) << r.err;
  const MatTable modes = readMatFile(mat);
  ASSERT_GE(modes.columns.size(), 2u);
  EXPECT_EQ(modes.columns[1].name, "name");
  ASSERT_FALSE(modes.columns[1].numeric);
  EXPECT_EQ(modes.columns[1].text.size(), 10u);
  EXPECT_EQ(listFiles(), std::vector<std::string>{"modes.mat"});

  r = run("profile --track fra-class-6 --length 100 --mat " + pathOf("track.mat"));
  ASSERT_EQ(r.status, 0) << r.err;
  const MatTable track = readMatFile(pathOf("track.mat"));
  ASSERT_EQ(track.columns.size(), 2u);
  EXPECT_EQ(track.columns[1].variable, "z_m");
  EXPECT_EQ(track.columns[0].values.size(), 2001u);
  EXPECT_EQ(run("profile --track fra-class-6").status, 2);
}

TEST_F(MatFileTest, SimulateWritesCsvAndMatOfTheSameRun) {
  const std::string csv = pathOf("run.csv"), mat = pathOf("run.mat");
  const RunResult r = run("simulate " + test::sourcePath("models/config1.urdf") +
                          " --duration 1 --csv " + csv + " --mat " + mat);
  ASSERT_EQ(r.status, 0) << r.err;
  const TimeHistory from_csv = readTimeHistoryCsv(csv);
  const MatTable from_mat = readMatFile(mat);
  ASSERT_EQ(from_csv.getNumSamples(), 1001u);
  ASSERT_EQ(from_mat.columns.size(), from_csv.names.size());
  for (size_t c = 0; c < from_csv.names.size(); ++c) {
    const MatColumn& column = from_mat.columns[c];
    EXPECT_EQ(column.name, from_csv.names[c]);
    ASSERT_TRUE(column.numeric);
    ASSERT_EQ(column.values.size(), from_csv.getNumSamples());
    for (size_t k = 0; k < column.values.size(); ++k)
      ASSERT_NEAR(from_csv.columns[c][k], column.values[k],
                  5.0000001e-10 * std::abs(column.values[k]))
          << column.name << " at " << k;
  }
  EXPECT_EQ(from_mat.columns[0].variable, "time_s");
  EXPECT_EQ(from_mat.columns[1].variable, "wheelset_11_z");
  // Full precision: the run itself, not the CSV's 10 digits read back.
  bool finer = false;
  for (size_t c = 0; c < from_csv.names.size() && !finer; ++c)
    for (size_t k = 0; k < from_csv.getNumSamples() && !finer; ++k)
      finer = from_mat.columns[c].values[k] != from_csv.columns[c][k];
  EXPECT_TRUE(finer);
}

TEST_F(MatFileTest, SimulateSeveralSpeedsNamesEveryFileAsTheCsv) {
  const RunResult r = run("simulate " + test::sourcePath("models/config1.urdf") +
                          " --duration 0.2 --speed 80,130.5 --track ore-b176-low --controller "
                          "skyhook --mat " +
                          pathOf("run.mat") + " --csv " + pathOf("run.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(listFiles(), (std::vector<std::string>{"run_130.5kmh.csv", "run_130.5kmh.mat",
                                                   "run_80kmh.csv", "run_80kmh.mat"}));
  const MatTable mat = readMatFile(pathOf("run_80kmh.mat"));
  EXPECT_EQ(mat.notes, readTimeHistoryCsv(pathOf("run_80kmh.csv")).notes);
  EXPECT_FALSE(mat.notes.empty());
}

TEST_F(MatFileTest, CsvAndMatOnOneFileIsAUsageError) {
  const std::string path = pathOf("same.out");
  fs::create_directory(pathOf("sub"));
  for (const std::string& command :
       {"simulate " + test::sourcePath("models/config1.urdf") + " --duration 0.1",
        "frf " + test::sourcePath("models/config1.urdf") + " --speed 100",
        std::string("spectra")}) {
    const RunResult r =
        run(command + " --csv " + path + " --mat " + dir_.string() + "/sub/.././same.out");
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_NE(r.err.find("--csv and --mat name the same file"), std::string::npos) << r.err;
  }
  // An output that would replace an input, a directory: refused before the run.
  fs::copy_file(test::sourcePath("models/config1.urdf"), pathOf("model.urdf"));
  RunResult r = run("frf " + pathOf("model.urdf") + " --speed 100 --mat " + pathOf("model.urdf"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is an input of this run"), std::string::npos) << r.err;
  fs::create_directory(pathOf("dir.mat"));
  r = run("critical " + pathOf("model.urdf") + " --mat " + pathOf("dir.mat"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(listFiles(), (std::vector<std::string>{"dir.mat", "model.urdf", "sub"}));
}

}  // namespace
}  // namespace railsim
