// Loads a vehicle from a model file: a URDF (read with urdfdom) whose links are the bodies, plus
// extension elements in the namespace kRailNamespace (read with tinyxml2) for what URDF cannot say.
// The elements and attributes are documented in models/README.md.
#pragma once

#include <string>

#include "model/vehicle_description.h"

namespace railsim {

inline constexpr const char* kRailNamespace = "urn:railsim:vehicle:1";

struct LoadOptions {
  // Number of bending modes of each flexible body; 0 keeps the file's `modes` attribute.
  int bending_modes = 0;
};

// Throws ModelError (one line: file, line, element, what was expected) for any bad input; never
// returns a partly filled description.
VehicleDescription loadVehicle(const std::string& path, const LoadOptions& options = {});

// As loadVehicle, from text; `source_name` stands for the file in messages.
VehicleDescription loadVehicleFromString(const std::string& xml, const std::string& source_name,
                                         const LoadOptions& options = {});

}  // namespace railsim
