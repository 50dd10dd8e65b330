#include "model/xml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "model/number_text.h"

namespace railsim {
namespace {

std::string tagWithName(const tinyxml2::XMLElement& element) {
  std::string text = "<" + std::string(element.Name());
  if (const char* name = element.Attribute("name")) text += " name=\"" + std::string(name) + "\"";
  if (const char* link = element.Attribute("link")) text += " link=\"" + std::string(link) + "\"";
  return text + ">";
}

// The element, and for an anonymous one (<mass>, <inertia>) the nearest named ancestor.
std::string describe(const tinyxml2::XMLElement& element) {
  std::string text = tagWithName(element);
  if (element.Attribute("name") || element.Attribute("link")) return text;
  for (const tinyxml2::XMLNode* up = element.Parent(); up != nullptr; up = up->Parent()) {
    const tinyxml2::XMLElement* ancestor = up->ToElement();
    if (ancestor && (ancestor->Attribute("name") || ancestor->Attribute("link")) &&
        ancestor->Parent() != nullptr && ancestor->Parent()->ToDocument() == nullptr)
      return text + " in " + tagWithName(*ancestor);
  }
  return text;
}

}  // namespace

void XmlReader::fail(const tinyxml2::XMLElement& element, const std::string& what) const {
  throw ModelError(file_ + ":" + std::to_string(element.GetLineNum()) + ": " + describe(element) +
                   ": " + what);
}

void XmlReader::failAtLine(int line, const std::string& what) const {
  throw ModelError(file_ + ":" + std::to_string(line) + ": " + what);
}

std::string XmlReader::requireString(const tinyxml2::XMLElement& element,
                                     const char* attribute) const {
  const char* text = element.Attribute(attribute);
  if (text == nullptr) fail(element, "missing attribute '" + std::string(attribute) + "'");
  if (*text == '\0') fail(element, "attribute '" + std::string(attribute) + "' is empty");
  return text;
}

double XmlReader::parseNumber(const tinyxml2::XMLElement& element, const char* attribute,
                              const char* text) const {
  if (!isPlainDecimal(text))
    fail(element, "attribute '" + std::string(attribute) +
                      "' must be a decimal number (no spaces, no hexadecimal), got \"" + text +
                      "\"");
  const double value = std::strtod(text, nullptr);
  // One range for every number of a model (SI units): no vehicle needs more, and it keeps the
  // matrices built from them finite and their eigenvalues meaningful.
  const double magnitude = std::abs(value);
  if (magnitude > kMaxModelNumber || (magnitude > 0.0 && magnitude < kMinModelNumber))
    fail(element, "attribute '" + std::string(attribute) + "' must be 0 or of magnitude " +
                      formatNumber(kMinModelNumber) + " to " + formatNumber(kMaxModelNumber) +
                      " (SI units), got \"" + text + "\"");
  return value;
}

double XmlReader::requireNumber(const tinyxml2::XMLElement& element, const char* attribute) const {
  return parseNumber(element, attribute, requireString(element, attribute).c_str());
}

double XmlReader::requirePositive(const tinyxml2::XMLElement& element,
                                  const char* attribute) const {
  const double value = requireNumber(element, attribute);
  if (!(value > 0.0))
    fail(element, "attribute '" + std::string(attribute) + "' must be > 0, got \"" +
                      element.Attribute(attribute) + "\"");
  return value;
}

double XmlReader::requireNonNegative(const tinyxml2::XMLElement& element,
                                     const char* attribute) const {
  const double value = requireNumber(element, attribute);
  if (value < 0.0)
    fail(element, "attribute '" + std::string(attribute) + "' must be >= 0, got \"" +
                      element.Attribute(attribute) + "\"");
  return value;
}

int XmlReader::requireInteger(const tinyxml2::XMLElement& element, const char* attribute, int min,
                              int max) const {
  const std::string text = requireString(element, attribute);
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || value < min || value > max)
    fail(element, "attribute '" + std::string(attribute) + "' must be an integer from " +
                      std::to_string(min) + " to " + std::to_string(max) + ", got \"" + text +
                      "\"");
  return static_cast<int>(value);
}

Vec3 XmlReader::optionalVec3(const tinyxml2::XMLElement& element, const char* attribute,
                             const Vec3& fallback) const {
  const char* text = element.Attribute(attribute);
  if (text == nullptr) return fallback;
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  if (words.size() != 3)
    fail(element, "attribute '" + std::string(attribute) +
                      "' must be three numbers separated by spaces, got \"" + text + "\"");
  Vec3 value{};
  for (int k = 0; k < 3; ++k) value[k] = parseNumber(element, attribute, words[k].c_str());
  return value;
}

void XmlReader::rejectUnknownAttributes(const tinyxml2::XMLElement& element,
                                        const std::vector<std::string>& allowed) const {
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::find(allowed.begin(), allowed.end(), a->Name()) == allowed.end()) {
      std::string list;
      for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
      fail(element,
           "unknown attribute '" + std::string(a->Name()) + "' (expected one of: " + list + ")");
    }
  }
}

const tinyxml2::XMLElement& XmlReader::requireSingleChild(const tinyxml2::XMLElement& element,
                                                          const char* tag) const {
  const tinyxml2::XMLElement* child = element.FirstChildElement(tag);
  if (child == nullptr) fail(element, "missing child element <" + std::string(tag) + ">");
  if (child->NextSiblingElement(tag) != nullptr)
    fail(*child->NextSiblingElement(tag),
         "repeated <" + std::string(tag) + ">, expected exactly one");
  return *child;
}

}  // namespace railsim
