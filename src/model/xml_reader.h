// Checked reads of XML attributes for the model loader. Every failure throws ModelError with the
// file, the element's line, the element (with its name attribute if it has one) and what was
// expected.
#pragma once

#include <tinyxml2.h>

#include <string>
#include <vector>

#include "model/model_error.h"
#include "model/vehicle_description.h"

namespace railsim {

// Every number of a model file is 0 or of a magnitude in [kMinModelNumber, kMaxModelNumber].
inline constexpr double kMinModelNumber = 1e-9;
inline constexpr double kMaxModelNumber = 1e12;

class XmlReader {
 public:
  explicit XmlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  // "<file>:<line>: <tag name="...">: <what>", thrown as ModelError.
  [[noreturn]] void fail(const tinyxml2::XMLElement& element, const std::string& what) const;
  [[noreturn]] void failAtLine(int line, const std::string& what) const;

  // The attribute's text; throws if it is missing or empty.
  std::string requireString(const tinyxml2::XMLElement& element, const char* attribute) const;
  // A plain decimal number within the model range; throws if missing, non-numeric, hexadecimal,
  // NaN, infinite, padded with spaces or out of range.
  double requireNumber(const tinyxml2::XMLElement& element, const char* attribute) const;
  double requirePositive(const tinyxml2::XMLElement& element, const char* attribute) const;
  double requireNonNegative(const tinyxml2::XMLElement& element, const char* attribute) const;
  int requireInteger(const tinyxml2::XMLElement& element, const char* attribute, int min,
                     int max) const;
  // Three finite numbers separated by spaces; `fallback` when the attribute is absent.
  Vec3 optionalVec3(const tinyxml2::XMLElement& element, const char* attribute,
                    const Vec3& fallback) const;
  // Throws if the element carries an attribute not in `allowed` (catches misspelt names).
  void rejectUnknownAttributes(const tinyxml2::XMLElement& element,
                               const std::vector<std::string>& allowed) const;
  // The only child element called `tag`: throws if it is missing or repeated.
  const tinyxml2::XMLElement& requireSingleChild(const tinyxml2::XMLElement& element,
                                                 const char* tag) const;

 private:
  double parseNumber(const tinyxml2::XMLElement& element, const char* attribute,
                     const char* text) const;

  std::string file_;
};

}  // namespace railsim
