// Small lateral vehicles whose stability has a closed form (issue 13), as model-file text: a free
// wheelset, a rigid two-axle bogie (wheelsets welded to the frame) and a wheelset held to a fixed
// frame by lateral and yaw springs. Creep coefficients are given, spin and gravitational
// stiffness are off, as the closed forms assume.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "model/model_loader.h"
#include "model/number_text.h"
#include "support/test_paths.h"

namespace railsim::test {

struct WheelsetData {
  double mass_kg = 1500.0, yaw_inertia_kg_m2 = 800.0;
  double r0_m = 0.45, l0_m = 0.75, conicity = 0.2;
  double f11_N = 7e6, f22_N = 6e6;
};

inline std::string formatWheelsetLink(const std::string& name, const WheelsetData& w) {
  return "<link name=\"" + name + "\"><inertial><mass value=\"" + formatNumber(w.mass_kg) +
         "\"/><inertia ixx=\"" + formatNumber(w.yaw_inertia_kg_m2) +
         "\" ixy=\"0\" ixz=\"0\" iyy=\"100\" iyz=\"0\" izz=\"" + formatNumber(w.yaw_inertia_kg_m2) +
         "\"/></inertial></link>\n";
}

inline std::string formatContact(const std::string& name, const WheelsetData& w) {
  return "<rail:wheelset link=\"" + name + "\" rolling_radius=\"" + formatNumber(w.r0_m) +
         "\" contact_half_distance=\"" + formatNumber(w.l0_m) + "\" conicity=\"" +
         formatNumber(w.conicity) + "\" f11=\"" + formatNumber(w.f11_N) + "\" f22=\"" +
         formatNumber(w.f22_N) + "\" gravitational_stiffness=\"0\"/>\n";
}

inline std::string openRobot(const std::string& name) {
  return "<robot name=\"" + name + "\" xmlns:rail=\"urn:railsim:vehicle:1\">\n";
}

inline VehicleDescription makeFreeWheelset(const WheelsetData& w) {
  return loadVehicleFromString(openRobot("free_wheelset") + formatWheelsetLink("wheelset", w) +
                                   formatContact("wheelset", w) + "</robot>\n",
                               "free_wheelset.urdf");
}

// Two wheelsets welded to a frame at +-half_wheelbase_m.
inline VehicleDescription makeRigidBogie(const WheelsetData& w, double half_wheelbase_m) {
  std::string text =
      openRobot("rigid_bogie") +
      "<link name=\"frame\"><inertial><mass value=\"2000\"/><inertia ixx=\"1000\" "
      "ixy=\"0\" ixz=\"0\" iyy=\"1500\" iyz=\"0\" izz=\"1800\"/></inertial></link>\n";
  for (int i = 0; i < 2; ++i) {
    const std::string name = i == 0 ? "rear" : "front";
    const double x = i == 0 ? -half_wheelbase_m : half_wheelbase_m;
    text += formatWheelsetLink(name, w) + "<joint name=\"" + name +
            "_weld\" type=\"fixed\"><parent link=\"frame\"/><child link=\"" + name +
            "\"/><origin xyz=\"" + formatNumber(x) + " 0 0\"/></joint>\n" + formatContact(name, w);
  }
  return loadVehicleFromString(text + "</robot>\n", "rigid_bogie.urdf");
}

// k_y [N/m] lateral and k_psi [N m/rad] yaw (longitudinal springs k_psi at +-1 m) to ground.
inline VehicleDescription makeSprungWheelset(const WheelsetData& w, double k_y, double k_psi) {
  return loadVehicleFromString(
      openRobot("sprung_wheelset") + "<link name=\"frame\"/>\n" +
          formatWheelsetLink("wheelset", w) +
          "<joint name=\"j\" type=\"floating\"><parent link=\"frame\"/><child "
          "link=\"wheelset\"/></joint>\n<rail:ground link=\"frame\"/>\n" +
          formatContact("wheelset", w) + "<rail:spring_damper name=\"guide\" lateral_stiffness=\"" +
          formatNumber(k_y) + "\" longitudinal_stiffness=\"" + formatNumber(k_psi) +
          "\" half_spacing=\"1\"><rail:upper link=\"frame\"/><rail:lower "
          "link=\"wheelset\"/></rail:spring_damper>\n</robot>\n",
      "sprung_wheelset.urdf");
}

// The Manchester benchmark vehicle's model file text.
inline std::string readManchesterText() {
  return readText(sourcePath("models/manchester_benchmark_1.urdf"));
}

// The Manchester vehicle on Nishimura air springs (configuration 2's, spread 1 m across the
// track) instead of its secondary spring-dampers; "" if the file no longer has them.
inline std::string makeManchesterOnAirSpringsText() {
  std::string text = readManchesterText();
  for (const char* name : {"secondary_1", "secondary_2"}) {
    const std::string from = std::string("<rail:spring_damper name=\"") + name +
                             "\" stiffness=\"860000\" damping=\"40000\"";
    const size_t at = text.find(from);
    if (at == std::string::npos) return "";
    text.replace(at, from.size(),
                 std::string("<rail:nishimura_air_spring name=\"") + name +
                     "\" stiffness=\"67400\" upper_stiffness=\"2740000\" "
                     "lower_stiffness=\"1150800\" damping=\"58800\"");
    const size_t close = text.find("</rail:spring_damper>", at);
    text.replace(close, 21, "</rail:nishimura_air_spring>");
  }
  return text;
}

// The Manchester vehicle with a flexible carbody (two free-free bending modes, 24 m, EJ 2.5e9
// N m^2; our choice, near configuration 1's): bending coordinates beside the lateral ones in 3d.
inline std::string makeFlexibleManchesterText() {
  std::string text = readManchesterText();
  const size_t end = text.rfind("</robot>");
  if (end == std::string::npos) return "";
  return text.insert(end,
                     "<rail:flexible_body link=\"carbody\" length=\"24\" "
                     "bending_stiffness=\"2.5e9\" modes=\"2\"><rail:mode number=\"1\" "
                     "damping_ratio=\"0.02\"/><rail:mode number=\"2\" "
                     "damping_ratio=\"0.03\"/></rail:flexible_body>\n");
}

// A body on two wheelsets (x = -a and +a) through one vertical pair each (the pair's total k,
// half_spacing s, no damping), the pairs' ends h below the body's centre of mass; the centre of
// mass at y = e, height `height` above rail level (the wheelsets' at their rolling radius). The
// weight terms' closed forms (issue 20): bounce w^2 = 2 k / m, roll (2 k s^2 - W h) / I_x,
// pitch (2 k a^2 - W h) / I_y.
struct BodyOnTwoPairs {
  double mass_kg = 20000.0, roll_inertia_kg_m2 = 30000.0, pitch_inertia_kg_m2 = 400000.0;
  double stiffness_N_per_m = 1e6, half_spacing_m = 1.0, half_base_m = 4.0;
  double drop_m = 1.2, height_m = 2.0, centre_y_m = 0.0;
  double roll_stiffness_N_m_per_rad = 0.0;  // an anti-roll bar in each pair element
  bool kalker = false;  // the wheels' coefficients from Kalker's table at their loads
  WheelsetData wheelset;
};

inline VehicleDescription makeBodyOnTwoPairs(const BodyOnTwoPairs& p) {
  const WheelsetData& w = p.wheelset;
  std::string text =
      openRobot("body_on_two_pairs") + "<link name=\"body\"><inertial><origin xyz=\"0 " +
      formatNumber(p.centre_y_m) + " " + formatNumber(p.height_m) + "\"/><mass value=\"" +
      formatNumber(p.mass_kg) + "\"/><inertia ixx=\"" + formatNumber(p.roll_inertia_kg_m2) +
      "\" ixy=\"0\" ixz=\"0\" iyy=\"" + formatNumber(p.pitch_inertia_kg_m2) +
      "\" iyz=\"0\" izz=\"" + formatNumber(p.pitch_inertia_kg_m2) + "\"/></inertial></link>\n";
  const std::string spring_z = formatNumber(p.height_m - p.drop_m);
  for (const auto& [name, x] :
       {std::pair<const char*, double>{"rear", -p.half_base_m}, {"front", p.half_base_m}}) {
    text += "<link name=\"" + std::string(name) + "\"><inertial><origin xyz=\"0 0 " +
            formatNumber(w.r0_m) + "\"/><mass value=\"" + formatNumber(w.mass_kg) +
            "\"/><inertia ixx=\"" + formatNumber(w.yaw_inertia_kg_m2) +
            "\" ixy=\"0\" ixz=\"0\" iyy=\"100\" iyz=\"0\" izz=\"" +
            formatNumber(w.yaw_inertia_kg_m2) + "\"/></inertial></link>\n" + "<joint name=\"to_" +
            name + "\" type=\"floating\"><parent link=\"body\"/><child link=\"" + name +
            "\"/><origin xyz=\"" + formatNumber(x) + " 0 0\"/></joint>\n";
    text += p.kalker
                ? "<rail:wheelset link=\"" + std::string(name) + "\" rolling_radius=\"" +
                      formatNumber(w.r0_m) + "\" contact_half_distance=\"" + formatNumber(w.l0_m) +
                      "\" conicity=\"" + formatNumber(w.conicity) + "\"/>\n"
                : formatContact(name, w);
    const std::string bar =
        p.roll_stiffness_N_m_per_rad > 0.0
            ? "\" roll_stiffness=\"" + formatNumber(p.roll_stiffness_N_m_per_rad)
            : "";
    text += "<rail:spring_damper name=\"" + std::string(name) + "_pair\" stiffness=\"" +
            formatNumber(p.stiffness_N_per_m) + "\" damping=\"0\" half_spacing=\"" +
            formatNumber(p.half_spacing_m) + bar + "\"><rail:upper link=\"body\" xyz=\"" +
            formatNumber(x) + " 0 " + spring_z + "\"/><rail:lower link=\"" + name +
            "\" xyz=\"0 0 " + spring_z + "\"/></rail:spring_damper>\n";
  }
  return loadVehicleFromString(text + "</robot>\n", "body_on_two_pairs.urdf");
}

// Replaces the model text's element block that opens with `opening` (up to its closing tag
// </tag>) by `replacement`; fails the test if it is not there.
inline std::string replaceElement(std::string text, const std::string& opening,
                                  const std::string& tag, const std::string& replacement) {
  const size_t at = text.find(opening);
  EXPECT_NE(at, std::string::npos) << opening;
  if (at == std::string::npos) return text;
  const std::string closing = "</" + tag + ">";
  const size_t end = text.find(closing, at) + closing.size();
  return text.replace(at, end - at, replacement);
}

// One side of the Manchester vehicle's front secondary, at y from the centre plane.
inline std::string formatSecondarySide(const std::string& tag, const std::string& name,
                                       const std::string& values, double y) {
  const std::string dy = formatNumber(y);
  return "<" + tag + " name=\"" + name + "\" " + values +
         "><rail:upper link=\"carbody\" xyz=\"-9.5 " + dy +
         " 1.0\"/><rail:lower link=\"bogie_1\" xyz=\"0 " + dy + " 1.0\"/></" + tag + ">\n";
}

// The Manchester vehicle made asymmetric (issue 20): its carbody's centre of mass 0.05 m to the
// left, the front secondary's left side 30 % stiffer and its right side 30 % softer than the
// pair's mean; with `air_springs`, on air springs (makeManchesterOnAirSpringsText) whose front
// right one has failed instead (its bag deflated: a stiffer main spring, a softer upper spring,
// little damping; our choice of values).
inline VehicleDescription makeAsymmetricManchester(bool air_springs) {
  std::string text = air_springs ? makeManchesterOnAirSpringsText() : readManchesterText();
  const std::string centre = "<origin xyz=\"0 0 2.0\"/><mass value=\"32000\"/>";
  const size_t at = text.find(centre);
  EXPECT_NE(at, std::string::npos);
  if (at == std::string::npos) return {};
  text.replace(at, centre.size(), "<origin xyz=\"0 0.05 2.0\"/><mass value=\"32000\"/>");
  const std::string lateral =
      "lateral_stiffness=\"160000\" lateral_damping=\"16000\" longitudinal_stiffness=\"160000\"";
  if (!air_springs) {
    const std::string tag = "rail:spring_damper";
    return loadVehicleFromString(
        replaceElement(
            text, "<rail:spring_damper name=\"secondary_1\"", tag,
            formatSecondarySide(tag, "secondary_1_left",
                                "stiffness=\"559000\" damping=\"20000\" " + lateral, 1.0) +
                formatSecondarySide(tag, "secondary_1_right",
                                    "stiffness=\"301000\" damping=\"20000\" " + lateral, -1.0)),
        "asymmetric.urdf");
  }
  const std::string tag = "rail:nishimura_air_spring";
  return loadVehicleFromString(
      replaceElement(text, "<rail:nishimura_air_spring name=\"secondary_1\"", tag,
                     formatSecondarySide(tag, "secondary_1_left",
                                         "stiffness=\"33700\" upper_stiffness=\"1370000\" "
                                         "lower_stiffness=\"575400\" damping=\"29400\" " +
                                             lateral,
                                         1.0) +
                         formatSecondarySide(tag, "secondary_1_right",
                                             "stiffness=\"400000\" upper_stiffness=\"800000\" "
                                             "lower_stiffness=\"575400\" damping=\"2000\" " +
                                                 lateral,
                                             -1.0)),
      "failed_air_spring.urdf");
}

}  // namespace railsim::test
