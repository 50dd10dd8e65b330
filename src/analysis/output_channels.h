// The channels every simulation records, in this order, so that the engines' histories can be
// compared column by column:
//   time_s; each wheelset's input "<wheelset>.z"; each free coordinate "<coord>" and its
//   acceleration "<coord>.acc"; each support point (an element end on a flexible body)
//   "<element>.<upper|lower>.z" and ".acc"; each element's force on its upper end
//   "<element>.force".
#pragma once

#include <string>
#include <vector>

#include "model/vehicle_description.h"
#include "statespace/state_space_model.h"

namespace railsim {

struct SupportPoint {
  int element;
  bool upper;
};

// Element ends on flexible bodies (the carbody's secondary-suspension points), in element order.
std::vector<SupportPoint> findSupportPoints(const VehicleDescription& vehicle);

std::vector<std::string> makeChannelNames(const VehicleDescription& vehicle,
                                          const StateSpaceModel& layout);

}  // namespace railsim
