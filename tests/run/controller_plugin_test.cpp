// The controller plugin loader against misuse: each broken plugin (tests/plugins/broken/) or bad
// request gives one line naming the plugin and what went wrong, as a setup error (bad input) or a
// run error (a failed run), never a crash.
#include "run/controller.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "support/controller_sample.h"

namespace railsim {
namespace {

std::string brokenPlugin(const std::string& name) {
  return std::string(RAILSIM_BROKEN_PLUGIN_DIR) + "/libbroken_" + name + ".so";
}

// Runs `action` and returns the message of the `Error` it throws (failing the test otherwise).
template <class Error>
std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << "nothing thrown";
  return "";
}

void expectContains(const std::string& message, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "missing \"" << part << "\" in " << message;
  }
}

std::string loadError(const std::string& name_or_path, const std::string& directory = "") {
  return messageOf<ControllerSetupError>([&] { ControllerPlugin::load(name_or_path, directory); });
}

TEST(ControllerPlugin, MissingLibraryByNameListsTheInstalledOnes) {
  const std::string path = std::string(RAILSIM_PLUGIN_DIR) + "/librailsim_skyhok.so";
  expectContains(loadError("skyhok", RAILSIM_PLUGIN_DIR),
                 {"controller \"skyhok\" (" + path + "): no such file", "installed: ", "skyhook"});
}

TEST(ControllerPlugin, MissingLibraryByPath) {
  expectContains(loadError("/nonexistent/libmine.so"),
                 {"controller \"libmine.so\" (/nonexistent/libmine.so): no such file"});
}

TEST(ControllerPlugin, EmptyDirectoryMeansTheDefaultOne) {
  expectContains(loadError("skyhook"), {findDefaultPluginDirectory() + "/librailsim_skyhook.so"});
}

TEST(ControllerPlugin, FileThatIsNotALibrary) {
  const std::string path = ::testing::TempDir() + "/railsim_not_a_library.so";
  std::ofstream(path) << "not an ELF file\n";
  expectContains(loadError(path), {"controller \"railsim_not_a_library.so\" (" + path +
                                       "): not a loadable library: ",
                                   path});  // dlerror's text names the file too
  std::filesystem::remove(path);
}

TEST(ControllerPlugin, LibraryWithoutTheSymbols) {
  const std::string path = brokenPlugin("no_symbols");
  expectContains(loadError(path), {"(" + path + "): not a railsim controller",
                                   "does not export railsim_controller_interface_version"});
}

// The plugin's railsim_controller() aborts: the version must be checked before it is called.
TEST(ControllerPlugin, WrongInterfaceVersionIsCheckedFirst) {
  const std::string path = brokenPlugin("wrong_version");
  expectContains(loadError(path), {"controller \"libbroken_wrong_version.so\" (" + path + ")",
                                   "built for controller interface version " +
                                       std::to_string(RAILSIM_CONTROLLER_INTERFACE_VERSION + 41) +
                                       ", this railsim needs version " +
                                       std::to_string(RAILSIM_CONTROLLER_INTERFACE_VERSION)});
}

// A plugin built against version 1 (before the lateral motions, modes and points) is refused by
// name with the version it was built for and the one this railsim needs.
TEST(ControllerPlugin, PluginOfVersionOneIsRefusedByName) {
  ASSERT_EQ(RAILSIM_CONTROLLER_INTERFACE_VERSION, 2);
  const std::string path = brokenPlugin("version_1");
  expectContains(loadError(path),
                 {"controller \"libbroken_version_1.so\" (" + path + ")",
                  "built for controller interface version 1, this railsim needs version 2 "
                  "(rebuild it against this railsim's railsim_controller.h)"});
}

TEST(ControllerPlugin, DescriptorOfAnotherVersion) {
  expectContains(loadError(brokenPlugin("descriptor_version")),
                 {"its descriptor says interface version " +
                  std::to_string(RAILSIM_CONTROLLER_INTERFACE_VERSION + 1)});
}

TEST(ControllerPlugin, NullDescriptor) {
  expectContains(loadError(brokenPlugin("null_descriptor")),
                 {"railsim_controller() returned NULL"});
}

TEST(ControllerPlugin, NullFunctionPointer) {
  expectContains(loadError(brokenPlugin("null_compute")),
                 {"descriptor's compute function is NULL"});
}

TEST(ControllerPlugin, UnknownParameterListsTheKnownOnes) {
  const auto plugin = ControllerPlugin::load("skyhook", RAILSIM_PLUGIN_DIR);
  expectContains(messageOf<ControllerSetupError>([&] {
                   plugin->resolveParameters({{"gain", 1.0}});
                 }),
                 {"controller \"skyhook\" (" + plugin->getPath() + "): unknown parameter \"gain\"",
                  "(known: gain_z, gain_pitch, reference, gain_roll, gain_lateral, gain_yaw)"});
}

TEST(ControllerPlugin, ResolveParametersAppliesTheGivenOnes) {
  const auto plugin = ControllerPlugin::load("skyhook", RAILSIM_PLUGIN_DIR);
  const std::vector<ControllerParameter> parameters =
      plugin->resolveParameters({{"gain_pitch", 1.5}});
  ASSERT_EQ(parameters.size(), 6u);
  EXPECT_EQ(parameters[0].name, "gain_z");
  EXPECT_EQ(parameters[0].value, 300000.0);
  EXPECT_EQ(parameters[1].value, 1.5);
  EXPECT_EQ(parameters[2].value, 0.0);
  EXPECT_EQ(parameters[3].name, "gain_roll");
  EXPECT_EQ(parameters[3].value, 50000.0);
  EXPECT_EQ(parameters[4].name, "gain_lateral");
  EXPECT_EQ(parameters[5].name, "gain_yaw");
  EXPECT_NE(parameters[0].description.find("[N s/m]"), std::string::npos);
}

class MisbehavingController : public ::testing::Test {
 protected:
  void SetUp() override { plugin_ = ControllerPlugin::load(brokenPlugin("misbehaving"), ""); }

  std::unique_ptr<Controller> create(double mode) const {
    return plugin_->create(plugin_->resolveParameters({{"mode", mode}}), 2, 2);
  }
  std::string setupError(double mode) const {
    return messageOf<ControllerSetupError>([&] { create(mode); });
  }
  // The run error of one sample at t = 1.234 s.
  std::string runError(double mode) {
    sample_.time_s = 1.234;
    const std::unique_ptr<Controller> controller = create(mode);
    return messageOf<ControllerRunError>([&] {
      std::vector<double> forces;
      controller->calcRequiredForces(sample_.get(), forces);
    });
  }
  std::string prefix() const {
    return "controller \"misbehaving\" (" + brokenPlugin("misbehaving") + ")";
  }

  std::shared_ptr<const ControllerPlugin> plugin_;
  test::ControllerSampleBuilder sample_;
};

TEST_F(MisbehavingController, CreateRefusingGivesThePluginsMessage) {
  EXPECT_EQ(setupError(-1),
            prefix() + " refused its parameters: mode must not be negative, got -1");
}

TEST_F(MisbehavingController, CreateThrowing) {
  EXPECT_EQ(setupError(6), prefix() + ": create() threw: no licence for this controller");
}

TEST_F(MisbehavingController, Throwing) {
  EXPECT_EQ(runError(1), prefix() + " failed at t = 1.234 s: threw: sensor bus timeout");
}

TEST_F(MisbehavingController, ThrowingSomethingElse) {
  EXPECT_EQ(runError(2), prefix() + " failed at t = 1.234 s: threw an unknown exception");
}

TEST_F(MisbehavingController, ReturningNanNamesTheDamper) {
  EXPECT_EQ(runError(3), prefix() + " failed at t = 1.234 s: returned a non-finite force (nan) " +
                             "for damper \"primary_12\"");
}

TEST_F(MisbehavingController, ReturningInfinity) {
  expectContains(runError(5), {"non-finite force (inf) for damper \"primary_11\""});
}

TEST_F(MisbehavingController, ReturningAnErrorCode) {
  EXPECT_EQ(runError(4), prefix() + " failed at t = 1.234 s: returned error 7: actuator saturated");
}

// The instance keeps the library loaded after the plugin object is gone.
TEST_F(MisbehavingController, InstanceOutlivesThePlugin) {
  const std::unique_ptr<Controller> controller = create(0);
  plugin_.reset();
  std::vector<double> forces;
  controller->calcRequiredForces(sample_.get(), forces);
  EXPECT_EQ(forces, std::vector<double>({1.0, 1.0}));
}

TEST(ControllerPlugin, DefaultDirectoryIsBesideTheExecutable) {
  const std::filesystem::path executable = std::filesystem::canonical("/proc/self/exe");
  EXPECT_EQ(findDefaultPluginDirectory(), (executable.parent_path() / "plugins").string());
}

// examples/user_controller, built against the public header alone, loads by path.
TEST(UserControllerExample, LoadsByPathAndComputes) {
  const auto plugin = ControllerPlugin::load(RAILSIM_USER_CONTROLLER, "");
  EXPECT_EQ(plugin->getName(), "bounce_hook");
  EXPECT_EQ(plugin->getPath(), RAILSIM_USER_CONTROLLER);
  const std::unique_ptr<Controller> controller =
      plugin->create(plugin->resolveParameters({}), 2, 2);
  test::ControllerSampleBuilder sample;
  sample.rear().upper_rate_m_s = 0.1;
  sample.rear().elongation_rate_m_s = 0.2;  // active
  sample.front().upper_rate_m_s = 0.1;
  sample.front().elongation_rate_m_s = -0.2;  // inactive
  std::vector<double> forces;
  controller->calcRequiredForces(sample.get(), forces);
  EXPECT_EQ(forces, std::vector<double>({-100000.0 * 0.1, 0.0}));
}

}  // namespace
}  // namespace railsim
