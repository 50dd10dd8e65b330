#include "model/model_loader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "model/element_law.h"
#include "model/free_free_beam.h"
#include "model/lateral_attributes.h"
#include "model/xml_reader.h"

namespace railsim {
namespace {

using tinyxml2::XMLElement;

constexpr int kMaxBendingModes = 10;

// Keeps urdfdom's console_bridge messages off the terminal and remembers the last error, so that a
// rejection by urdfdom still ends in one line of ours.
class UrdfMessageCapture : public console_bridge::OutputHandler {
 public:
  UrdfMessageCapture() { console_bridge::useOutputHandler(this); }
  ~UrdfMessageCapture() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) last_error = text;
  }
  std::string last_error;
};

// Rejects a non-zero rotation: the vertical model places links by translation only.
void requireNoRotation(const XmlReader& xml, const XMLElement& origin) {
  const Vec3 rpy = xml.optionalVec3(origin, "rpy", {0, 0, 0});
  if (rpy[0] != 0.0 || rpy[1] != 0.0 || rpy[2] != 0.0)
    xml.fail(origin,
             "attribute 'rpy' must be \"0 0 0\": the vertical model supports translated "
             "frames only");
}

Vec3 readOrigin(const XmlReader& xml, const XMLElement& parent) {
  const XMLElement* origin = parent.FirstChildElement("origin");
  if (origin == nullptr) return {0, 0, 0};
  xml.rejectUnknownAttributes(*origin, {"xyz", "rpy"});
  requireNoRotation(xml, *origin);
  return xml.optionalVec3(*origin, "xyz", {0, 0, 0});
}

// Checks a <link>'s inertial data with line numbers before urdfdom (which has none) reads it.
void checkLink(const XmlReader& xml, const XMLElement& link) {
  const XMLElement* inertial = link.FirstChildElement("inertial");
  if (inertial == nullptr) return;
  readOrigin(xml, *inertial);
  xml.requirePositive(xml.requireSingleChild(*inertial, "mass"), "value");
  const XMLElement& inertia = xml.requireSingleChild(*inertial, "inertia");
  for (const char* diagonal : {"ixx", "iyy", "izz"}) xml.requirePositive(inertia, diagonal);
  for (const char* product : {"ixy", "ixz", "iyz"}) xml.requireNumber(inertia, product);
}

// "floating" places a link; "fixed" also welds it to its parent (a rigid bogie's wheelsets, for
// the lateral model). Returns whether it is fixed.
bool checkJoint(const XmlReader& xml, const XMLElement& joint) {
  const std::string type = xml.requireString(joint, "type");
  if (type != "floating" && type != "fixed")
    xml.fail(joint,
             "attribute 'type' must be \"floating\" (joints place links, the vehicle model "
             "decides their motions) or \"fixed\" (welded to the parent)");
  xml.requireString(xml.requireSingleChild(joint, "parent"), "link");
  xml.requireString(xml.requireSingleChild(joint, "child"), "link");
  readOrigin(xml, joint);
  return type == "fixed";
}

Vec3 add(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 subtract(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

class Loader {
 public:
  Loader(const std::string& source_name, const LoadOptions& options)
      : xml_(source_name), options_(options) {}

  VehicleDescription load(const std::string& text) {
    tinyxml2::XMLDocument document;
    if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
      // ErrorStr() repeats the name and line before its detail ("...Line number=7: detail").
      const std::string detail = document.ErrorStr() ? document.ErrorStr() : "";
      const size_t colon = detail.find(": ");
      xml_.failAtLine(document.ErrorLineNum(),
                      std::string("malformed XML (") + document.ErrorName() + ")" +
                          (colon == std::string::npos ? "" : ": " + detail.substr(colon + 2)));
    }
    const XMLElement* robot = document.RootElement();
    if (robot == nullptr || std::strcmp(robot->Name(), "robot") != 0)
      xml_.failAtLine(robot ? robot->GetLineNum() : 1, "expected a URDF <robot> root element");
    description_.source_file = xml_.file();
    description_.name = xml_.requireString(*robot, "name");
    findRailPrefix(*robot);
    sortChildren(*robot);
    readUrdf(text);
    for (const XMLElement* wheelset : rail_elements_["wheelset"]) readWheelset(*wheelset);
    for (const XMLElement* ground : rail_elements_["ground"]) readGround(*ground);
    readWelds();
    requireInertialForFreeBodies();
    for (const char* kind : {"spring_damper", "nishimura_air_spring"})
      for (const XMLElement* element : rail_elements_[kind]) readElement(*element);
    for (const ElementLawType& type : getElementLawTypes())
      for (const XMLElement* element : rail_elements_[type.tag]) readElement(*element, &type);
    for (const XMLElement* flexible : rail_elements_["flexible_body"]) readFlexibleBody(*flexible);
    for (const XMLElement* curve : rail_elements_["damper_curve"]) readDamperCurve(*curve);
    for (const XMLElement* damper : rail_elements_["semi_active_damper"])
      readSemiActiveDamper(*damper);
    for (const XMLElement* point : rail_elements_["comfort_point"]) readComfortPoint(*point);
    return std::move(description_);
  }

 private:
  void findRailPrefix(const XMLElement& robot) {
    for (const tinyxml2::XMLAttribute* a = robot.FirstAttribute(); a; a = a->Next())
      if (std::strncmp(a->Name(), "xmlns:", 6) == 0 && std::strcmp(a->Value(), kRailNamespace) == 0)
        rail_prefix_ = std::string(a->Name() + 6) + ":";
    if (rail_prefix_.empty())
      xml_.fail(robot, std::string("missing the extension namespace, expected xmlns:rail=\"") +
                           kRailNamespace + "\"");
  }

  // Checks the URDF elements and files the extension elements by kind, in document order.
  void sortChildren(const XMLElement& robot) {
    static const std::set<std::string> kRailKinds = [] {
      std::set<std::string> kinds = {
          "wheelset",     "flexible_body",      "spring_damper", "nishimura_air_spring",
          "damper_curve", "semi_active_damper", "comfort_point", "ground"};
      for (const ElementLawType& type : getElementLawTypes()) kinds.insert(type.tag);
      return kinds;
    }();
    static const std::set<std::string> kUrdfIgnored = {"material", "transmission", "gazebo"};
    for (const XMLElement* child = robot.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      if (tag == "link" || tag == "joint") {
        const std::string name = xml_.requireString(*child, "name");
        std::map<std::string, int>& lines = tag == "link" ? link_lines_ : joint_lines_;
        if (!lines.emplace(name, child->GetLineNum()).second)
          xml_.fail(*child, "duplicate " + tag + " name \"" + name + "\" (first on line " +
                                std::to_string(lines[name]) + ")");
        if (tag == "link") {
          // urdfdom builds its tree recursively: thousands of nested links overflow its stack.
          if (link_order_.size() == kMaxLinks)
            xml_.fail(*child, "more than " + std::to_string(kMaxLinks) +
                                  " links; a vehicle model has a few dozen");
          checkLink(xml_, *child);
          link_order_.push_back(name);
          link_elements_[name] = child;
        } else {
          if (checkJoint(xml_, *child)) fixed_joints_.push_back(child);
          joint_elements_.push_back(child);
        }
      } else if (tag.compare(0, rail_prefix_.size(), rail_prefix_) == 0) {
        const std::string kind = tag.substr(rail_prefix_.size());
        if (kRailKinds.count(kind) == 0) {
          std::string expected;
          for (const std::string& k : kRailKinds)
            expected += (expected.empty() ? "<" : ", <") + rail_prefix_ + k + ">";
          xml_.fail(*child, "unknown element, expected one of " + expected);
        }
        rail_elements_[kind].push_back(child);
      } else if (kUrdfIgnored.count(tag) == 0 && tag.find(':') == std::string::npos) {
        xml_.fail(*child, "unknown element, expected <link>, <joint> or an <" + rail_prefix_ +
                              "...> extension");
      }
    }
    if (link_order_.empty()) xml_.fail(robot, "no <link> elements");
    for (const XMLElement* joint : joint_elements_)
      for (const char* end : {"parent", "child"}) {
        const XMLElement& link = *joint->FirstChildElement(end);
        if (link_lines_.count(link.Attribute("link")) == 0)
          xml_.fail(link, std::string("link \"") + link.Attribute("link") + "\" of joint \"" +
                              joint->Attribute("name") + "\" does not exist");
      }
    checkJointTree();
  }

  // Each link has at most one parent and no link is its own ancestor. urdfdom would reject the
  // first, but a cycle leaves links off its tree and leaks the model (a shared_ptr cycle).
  void checkJointTree() const {
    std::map<std::string, const XMLElement*> parent_joint;  // child link -> its joint
    for (const XMLElement* joint : joint_elements_) {
      const std::string child = joint->FirstChildElement("child")->Attribute("link");
      if (!parent_joint.emplace(child, joint).second)
        xml_.fail(*joint, "link \"" + child + "\" already has a parent (joint \"" +
                              parent_joint[child]->Attribute("name") + "\")");
    }
    // From each link up its parents: back at the start is a cycle through it. A walk longer
    // than the links only leads into a cycle, which its own links report.
    for (const auto& [start, first_joint] : parent_joint) {
      std::string link = start;
      for (size_t depth = 0; parent_joint.count(link) && depth <= link_order_.size(); ++depth) {
        link = parent_joint.at(link)->FirstChildElement("parent")->Attribute("link");
        if (link == start)
          xml_.fail(*first_joint,
                    "closes a cycle: link \"" + start + "\" would be its own ancestor");
      }
    }
  }

  // Bodies from urdfdom's model; positions compose the joint origins from the root link.
  void readUrdf(const std::string& text) {
    urdf::ModelInterfaceSharedPtr model;
    std::string urdf_error;
    {
      UrdfMessageCapture capture;
      model = urdf::parseURDF(text);
      urdf_error = capture.last_error;
    }
    if (!model) xml_.failAtLine(1, "urdfdom rejected the URDF: " + urdf_error);
    std::map<std::string, Vec3> frame_positions;
    addFramePositions(*model->getRoot(), {0, 0, 0}, frame_positions);
    for (const std::string& name : link_order_) {
      const urdf::LinkConstSharedPtr link = model->getLink(name);
      if (!link || frame_positions.count(name) == 0)
        xml_.fail(*link_elements_.at(name), "is not joined to the root link \"" +
                                                model->getRoot()->name +
                                                "\" (a second tree of links)");
      Body body;
      body.name = name;
      body.source_line = link_lines_[name];
      body.com_position_m = frame_positions.at(name);
      if (link->inertial) {
        const urdf::Vector3& p = link->inertial->origin.position;
        body.com_position_m = add(body.com_position_m, {p.x, p.y, p.z});
        body.mass_kg = link->inertial->mass;
        body.pitch_inertia_kg_m2 = link->inertial->iyy;
        body.roll_inertia_kg_m2 = link->inertial->ixx;
        body.yaw_inertia_kg_m2 = link->inertial->izz;
      }
      link_frames_[name] = frame_positions.at(name);
      description_.bodies.push_back(body);
    }
  }

  // Depth-first with an explicit stack: a file may chain any number of links.
  void addFramePositions(const urdf::Link& root, const Vec3& origin,
                         std::map<std::string, Vec3>& positions) {
    std::vector<std::pair<const urdf::Link*, Vec3>> stack = {{&root, origin}};
    while (!stack.empty()) {
      const auto [link, position] = stack.back();
      stack.pop_back();
      positions[link->name] = position;
      for (const urdf::LinkSharedPtr& child : link->child_links) {
        const urdf::Vector3& p = child->parent_joint->parent_to_joint_origin_transform.position;
        stack.emplace_back(child.get(), add(position, {p.x, p.y, p.z}));
      }
    }
  }

  int requireBody(const XMLElement& element) {
    const std::string link = xml_.requireString(element, "link");
    const int body = description_.findBody(link);
    if (body < 0) xml_.fail(element, "link \"" + link + "\" does not exist");
    return body;
  }

  void readWheelset(const XMLElement& element) {
    Body& body = description_.bodies[requireBody(element)];
    if (body.role == BodyRole::kWheelset) xml_.fail(element, "link is already a wheelset");
    body.role = BodyRole::kWheelset;
    body.contact = readWheelRailContact(xml_, element);
  }

  void readGround(const XMLElement& element) {
    xml_.rejectUnknownAttributes(element, {"link"});
    Body& body = description_.bodies[requireBody(element)];
    if (body.role != BodyRole::kFree)
      xml_.fail(element, "link \"" + body.name + "\" is already a wheelset or ground");
    body.role = BodyRole::kGround;
  }

  // A fixed joint welds its child to its parent: a wheelset or a free body to a free body.
  void readWelds() {
    for (const XMLElement* joint : fixed_joints_) {
      const int parent =
          description_.findBody(joint->FirstChildElement("parent")->Attribute("link"));
      const int child = description_.findBody(joint->FirstChildElement("child")->Attribute("link"));
      if (description_.bodies[parent].role != BodyRole::kFree ||
          description_.bodies[child].role == BodyRole::kGround)
        xml_.fail(*joint, "a fixed joint welds a wheelset or a free body to a free body");
      description_.bodies[child].welded_to = parent;
    }
    // A chain of welds ends at a body with its own motion.
    for (Body& body : description_.bodies)
      while (body.welded_to >= 0 && description_.bodies[body.welded_to].welded_to >= 0)
        body.welded_to = description_.bodies[body.welded_to].welded_to;
  }

  void requireInertialForFreeBodies() {
    int free_bodies = 0;
    for (const Body& body : description_.bodies) {
      if (body.role != BodyRole::kFree || body.welded_to >= 0) continue;
      ++free_bodies;
      if (body.mass_kg <= 0.0)
        xml_.fail(*link_elements_[body.name],
                  "a free body needs <inertial> with mass and inertia (only wheelsets, whose "
                  "motion is imposed, may omit it)");
    }
    // A lone wheelset in contact is a lateral model (Klingel's); otherwise a free body is needed.
    bool contact = false;
    for (const Body& body : description_.bodies) contact |= body.contact.present;
    if (free_bodies == 0 && !contact)
      xml_.failAtLine(1, "no free body: every link is a wheelset (or ground)");
  }

  ElementEnd readEnd(const XMLElement& parent, const char* tag, int& line) {
    const XMLElement& end = xml_.requireSingleChild(parent, (rail_prefix_ + tag).c_str());
    xml_.rejectUnknownAttributes(end, {"link", "xyz"});
    ElementEnd result;
    result.body = requireBody(end);
    const Body& body = description_.bodies[result.body];
    const Vec3 point = add(link_frames_[body.name], xml_.optionalVec3(end, "xyz", {0, 0, 0}));
    result.offset_from_com_m = subtract(point, body.com_position_m);
    line = end.GetLineNum();
    return result;
  }

  // Fails when `items` (elements, curves, dampers: each with a name and a source line) already
  // holds one called `name`.
  template <class Item>
  void requireNewName(const XMLElement& element, const std::vector<Item>& items,
                      const std::string& name, const char* what) const {
    for (const Item& other : items)
      if (other.name == name)
        xml_.fail(element, std::string("duplicate ") + what + " name \"" + name +
                               "\" (first on line " + std::to_string(other.source_line) + ")");
  }

  // The index of the item called `name`, or -1.
  template <class Item>
  static int findByName(const std::vector<Item>& items, const std::string& name) {
    for (size_t i = 0; i < items.size(); ++i)
      if (items[i].name == name) return static_cast<int>(i);
    return -1;
  }

  // An element of a built-in kind, or of the registered law `type` (element_law.h).
  void readElement(const XMLElement& element, const ElementLawType* type = nullptr) {
    const std::string kind = std::string(element.Name()).substr(rail_prefix_.size());
    SuspensionElement e;
    e.name = xml_.requireString(element, "name");
    e.source_line = element.GetLineNum();
    requireNewName(element, description_.elements, e.name, "element");
    if (type != nullptr) {
      std::vector<std::string> allowed = type->attributes;
      allowed.push_back("name");
      xml_.rejectUnknownAttributes(element, allowed);
      e.kind = ElementKind::kNonlinear;
      e.law = type->read(xml_, element);
      if (e.law->calcForce(0.0, 0.0) != 0.0 || e.law->calcPotentialEnergy(0.0) != 0.0)
        xml_.fail(element, std::string("a ") + e.law->getKindName() +
                               " must carry and store nothing at rest (the loaded equilibrium)");
      readEnds(element, e);
      return;
    }
    std::vector<std::string> lateral = getLateralAttributeNames();
    const bool has_lateral = readLateralProperties(xml_, element, e);
    if (kind == "spring_damper") {
      lateral.insert(lateral.end(), {"name", "stiffness", "damping"});
      xml_.rejectUnknownAttributes(element, lateral);
      e.kind = ElementKind::kSpringDamper;
      // An element for the lateral model alone (a yaw damper) may leave its vertical part out.
      const bool vertical = !has_lateral || element.Attribute("stiffness") != nullptr;
      e.stiffness_N_per_m = vertical ? xml_.requirePositive(element, "stiffness") : 0.0;
      e.damping_N_s_per_m = vertical || element.Attribute("damping") != nullptr
                                ? xml_.requireNonNegative(element, "damping")
                                : 0.0;
    } else {
      lateral.insert(lateral.end(),
                     {"name", "stiffness", "upper_stiffness", "lower_stiffness", "damping"});
      xml_.rejectUnknownAttributes(element, lateral);
      e.kind = ElementKind::kNishimuraAirSpring;
      e.stiffness_N_per_m = xml_.requirePositive(element, "stiffness");
      e.upper_stiffness_N_per_m = xml_.requirePositive(element, "upper_stiffness");
      e.lower_stiffness_N_per_m = xml_.requirePositive(element, "lower_stiffness");
      // The damper carries the internal state's dynamics (c dy/dt = ...): it must be positive.
      e.damping_N_s_per_m = xml_.requirePositive(element, "damping");
    }
    readEnds(element, e);
  }

  // The element's <rail:upper> and <rail:lower> (nothing else inside it); then it is filed.
  void readEnds(const XMLElement& element, SuspensionElement& e) {
    for (const XMLElement* child = element.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      if (tag != rail_prefix_ + "upper" && tag != rail_prefix_ + "lower")
        xml_.fail(*child, "unknown element, expected <" + rail_prefix_ + "upper> or <" +
                              rail_prefix_ + "lower>");
    }
    int upper_line = 0, lower_line = 0;
    e.upper = readEnd(element, "upper", upper_line);
    e.lower = readEnd(element, "lower", lower_line);
    if (e.upper.body == e.lower.body)
      xml_.failAtLine(lower_line, "<" + rail_prefix_ + "lower>: both ends of \"" + e.name +
                                      "\" are on the same link");
    description_.elements.push_back(e);
  }

  void readFlexibleBody(const XMLElement& element) {
    xml_.rejectUnknownAttributes(element, {"link", "length", "bending_stiffness", "modes"});
    FlexibleBody flexible;
    flexible.body = requireBody(element);
    const Body& body = description_.bodies[flexible.body];
    if (body.role != BodyRole::kFree) xml_.fail(element, "a wheelset cannot be flexible");
    for (const FlexibleBody& other : description_.flexible_bodies)
      if (other.body == flexible.body) xml_.fail(element, "link is already flexible");
    flexible.length_m = xml_.requirePositive(element, "length");
    flexible.linear_density_kg_m = body.mass_kg / flexible.length_m;
    const bool has_stiffness = element.Attribute("bending_stiffness") != nullptr;
    const double bending_stiffness =
        has_stiffness ? xml_.requirePositive(element, "bending_stiffness") : 0.0;
    const int file_modes = xml_.requireInteger(element, "modes", 1, kMaxBendingModes);
    const int mode_count = options_.bending_modes > 0 ? options_.bending_modes : file_modes;

    std::map<int, const XMLElement*> mode_elements;
    for (const XMLElement* child = element.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      if (rail_prefix_ + "mode" != child->Name())
        xml_.fail(*child, "unknown element, expected <" + rail_prefix_ + "mode>");
      xml_.rejectUnknownAttributes(*child, {"number", "angular_frequency", "damping_ratio"});
      const int number = xml_.requireInteger(*child, "number", 1, kMaxBendingModes);
      if (!mode_elements.emplace(number, child).second)
        xml_.fail(*child, "duplicate mode number " + std::to_string(number));
    }
    for (int i = 1; i <= mode_count; ++i) {
      if (mode_elements.count(i) == 0)
        xml_.fail(element, "uses " + std::to_string(mode_count) + " bending modes but has no <" +
                               rail_prefix_ + "mode number=\"" + std::to_string(i) + "\">");
      const XMLElement& mode_element = *mode_elements[i];
      BendingMode mode;
      mode.gamma_L = calcFreeFreeRoot(i);
      if (mode_element.Attribute("angular_frequency") != nullptr)
        mode.angular_frequency_rad_s = xml_.requirePositive(mode_element, "angular_frequency");
      else if (has_stiffness)
        mode.angular_frequency_rad_s = calcFreeFreeAngularFrequency(
            mode.gamma_L, flexible.length_m, flexible.linear_density_kg_m, bending_stiffness);
      else
        xml_.fail(mode_element,
                  "missing attribute 'angular_frequency' (needed when the "
                  "flexible body has no 'bending_stiffness')");
      mode.damping_ratio = xml_.requireNonNegative(mode_element, "damping_ratio");
      mode.modal_mass_kg =
          calcFreeFreeModalMass(mode.gamma_L, flexible.length_m, flexible.linear_density_kg_m);
      flexible.modes.push_back(mode);
    }
    requireAttachmentsOnBeam(flexible, element);
    description_.flexible_bodies.push_back(flexible);
  }

  void readDamperCurve(const XMLElement& element) {
    xml_.rejectUnknownAttributes(element, {"name", "min_damping", "knee_velocity", "knee_force",
                                           "plateau_slope", "time_constant"});
    DamperCurve c;
    c.name = xml_.requireString(element, "name");
    c.source_line = element.GetLineNum();
    requireNewName(element, description_.damper_curves, c.name, "damper curve");
    c.min_damping_N_s_per_m = xml_.requireNonNegative(element, "min_damping");
    c.knee_velocity_m_s = xml_.requirePositive(element, "knee_velocity");
    c.knee_force_N = xml_.requirePositive(element, "knee_force");
    c.plateau_slope_N_s_per_m = xml_.requireNonNegative(element, "plateau_slope");
    if (element.Attribute("time_constant") != nullptr)
      c.time_constant_s = xml_.requirePositive(element, "time_constant");
    if (element.FirstChildElement() != nullptr)
      xml_.fail(*element.FirstChildElement(), "unexpected child element in a damper curve");
    // The curve's shape (DamperCurve): concave below the knee, and never below F_min.
    const double secant = c.knee_force_N / c.knee_velocity_m_s;
    const double curvature = (c.plateau_slope_N_s_per_m * c.knee_velocity_m_s - c.knee_force_N) /
                             (c.knee_velocity_m_s * c.knee_velocity_m_s);
    if (!std::isfinite(secant) || !std::isfinite(curvature))
      xml_.fail(element, "knee_force / knee_velocity^2 overflows: the knee is out of any range");
    std::ostringstream secant_text;
    secant_text << secant;
    if (!(c.plateau_slope_N_s_per_m < secant))
      xml_.fail(element, "'plateau_slope' must be below knee_force / knee_velocity (" +
                             secant_text.str() + " N s/m) for a concave rise to the knee");
    if (!(c.min_damping_N_s_per_m < secant))
      xml_.fail(element, "'min_damping' must be below knee_force / knee_velocity (" +
                             secant_text.str() + " N s/m): F_max must exceed F_min");
    if (c.min_damping_N_s_per_m > c.plateau_slope_N_s_per_m)
      xml_.fail(element,
                "'min_damping' must not exceed 'plateau_slope': beyond the knee F_max would fall "
                "below F_min");
    description_.damper_curves.push_back(c);
  }

  void readSemiActiveDamper(const XMLElement& element) {
    xml_.rejectUnknownAttributes(element, {"name", "element", "curve", "direction"});
    if (element.FirstChildElement() != nullptr)
      xml_.fail(*element.FirstChildElement(), "unexpected child element in a semi-active damper");
    SemiActiveDamper d;
    d.name = xml_.requireString(element, "name");
    d.source_line = element.GetLineNum();
    requireNewName(element, description_.semi_active_dampers, d.name, "semi-active damper");
    const std::string element_name = xml_.requireString(element, "element");
    d.element = findByName(description_.elements, element_name);
    if (d.element < 0) xml_.fail(element, "element \"" + element_name + "\" does not exist");
    if (description_.bodies[description_.elements[d.element].upper.body].role != BodyRole::kFree)
      xml_.fail(element, "element \"" + element_name +
                             "\" has its upper end on a wheelset: a semi-active damper is "
                             "commanded from the body at its upper end (a bogie frame or the "
                             "carbody)");
    const char* direction = element.Attribute("direction");
    if (direction == nullptr || std::strcmp(direction, "vertical") == 0) {
      d.direction = DamperDirection::kVertical;
    } else if (std::strcmp(direction, "lateral") == 0) {
      d.direction = DamperDirection::kLateral;
    } else {
      xml_.fail(element, std::string("attribute 'direction' must be vertical or lateral, got \"") +
                             direction + "\"");
    }
    const ElementKind kind = description_.elements[d.element].kind;
    if (d.direction == DamperDirection::kVertical && kind != ElementKind::kSpringDamper)
      xml_.fail(element, "element \"" + element_name + "\" is not a <" + rail_prefix_ +
                             "spring_damper>: only its damper can be "
                             "replaced");
    if (d.direction == DamperDirection::kLateral && kind == ElementKind::kNonlinear)
      xml_.fail(element, "element \"" + element_name +
                             "\" is nonlinear: a lateral semi-active damper replaces the "
                             "lateral damper of a spring-damper or an air spring");
    for (const SemiActiveDamper& other : description_.semi_active_dampers)
      if (other.element == d.element && other.direction == d.direction)
        xml_.fail(element, "element \"" + element_name + "\" already has a " +
                               (d.direction == DamperDirection::kLateral ? "lateral" : "vertical") +
                               " semi-active damper (\"" + other.name + "\")");
    const std::string curve_name = xml_.requireString(element, "curve");
    d.curve = findByName(description_.damper_curves, curve_name);
    if (d.curve < 0)
      xml_.fail(element, "damper curve \"" + curve_name +
                             "\" does not exist (expected the name of a <" + rail_prefix_ +
                             "damper_curve>)");
    description_.semi_active_dampers.push_back(d);
  }

  void readComfortPoint(const XMLElement& element) {
    xml_.rejectUnknownAttributes(element, {"name", "link", "xyz"});
    if (element.FirstChildElement() != nullptr)
      xml_.fail(*element.FirstChildElement(), "unexpected child element in a comfort point");
    ComfortPointSpec c;
    c.name = xml_.requireString(element, "name");
    c.source_line = element.GetLineNum();
    requireNewName(element, description_.comfort_points, c.name, "comfort point");
    c.point.body = requireBody(element);
    const Body& body = description_.bodies[c.point.body];
    if (body.role != BodyRole::kFree)
      xml_.fail(element, "link \"" + body.name +
                             "\" is a wheelset: comfort is judged on a body "
                             "that moves with the suspension (the carbody)");
    const Vec3 at = add(link_frames_[body.name], xml_.optionalVec3(element, "xyz", {0, 0, 0}));
    c.point.offset_from_com_m = subtract(at, body.com_position_m);
    for (const FlexibleBody& flexible : description_.flexible_bodies)
      if (flexible.body == c.point.body &&
          std::abs(c.point.offset_from_com_m[0]) > 0.5 * flexible.length_m)
        xml_.fail(element, "the point lies outside the beam's length (" +
                               std::to_string(flexible.length_m) + " m about its centre of mass)");
    description_.comfort_points.push_back(c);
  }

  void requireAttachmentsOnBeam(const FlexibleBody& flexible, const XMLElement& element) {
    for (const SuspensionElement& e : description_.elements)
      for (const ElementEnd* end : {&e.upper, &e.lower})
        if (end->body == flexible.body &&
            std::abs(end->offset_from_com_m[0]) > 0.5 * flexible.length_m)
          xml_.fail(element, "element \"" + e.name + "\" is attached outside the beam's length");
  }

  XmlReader xml_;
  LoadOptions options_;
  VehicleDescription description_;
  std::string rail_prefix_;
  std::map<std::string, int> link_lines_;
  std::map<std::string, int> joint_lines_;
  std::map<std::string, const XMLElement*> link_elements_;
  std::vector<const XMLElement*> joint_elements_;
  std::vector<const XMLElement*> fixed_joints_;
  std::map<std::string, Vec3> link_frames_;
  static constexpr size_t kMaxLinks = 1000;
  std::vector<std::string> link_order_;
  std::map<std::string, std::vector<const XMLElement*>> rail_elements_;
};

}  // namespace

VehicleDescription loadVehicleFromString(const std::string& xml, const std::string& source_name,
                                         const LoadOptions& options) {
  return Loader(source_name, options).load(xml);
}

VehicleDescription loadVehicle(const std::string& path, const LoadOptions& options) {
  if (std::filesystem::is_directory(path))
    throw ModelError(path + ":0: is a directory, expected a model file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ":0: cannot open the model file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return loadVehicleFromString(text.str(), path, options);
}

}  // namespace railsim
