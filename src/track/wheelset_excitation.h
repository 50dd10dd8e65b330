// The vertical motion the track imposes on each wheelset, as a function of time and already
// delayed by the wheelset's position along the vehicle. Both engines read it the same way.
#pragma once

namespace railsim {

struct WheelsetMotion {
  double z_m = 0.0;         // vertical displacement, up
  double zdot_m_s = 0.0;    // its time derivative
  double zddot_m_s2 = 0.0;  // and the second one
};

class WheelsetExcitation {
 public:
  virtual ~WheelsetExcitation() = default;
  // `wheelset` indexes the model's constrained coordinates (wheelsets in file order).
  virtual WheelsetMotion calcMotion(int wheelset, double time_s) const = 0;
};

// Track without irregularity: every wheelset stays at zero (equilibrium, linearization).
class NoExcitation : public WheelsetExcitation {
 public:
  WheelsetMotion calcMotion(int, double) const override { return {}; }
};

}  // namespace railsim

namespace railsim {

// The track under every wheelset (indexed as the layout's getWheelsets(), file order): its
// vertical profile (z_m, up), its alignment (z_m holds y_a [m], to the left) and its cross-level
// angle (z_m holds phi_c [rad], right-handed about x), each already delayed by the wheelset's
// position; a null member is a track without that irregularity. The forward speed enters the
// wheel-rail contact's creepages (the lateral plane and 3d need it positive and finite).
struct TrackExcitation {
  const WheelsetExcitation* vertical = nullptr;
  const WheelsetExcitation* alignment = nullptr;
  const WheelsetExcitation* cross_level = nullptr;
  double speed_m_s = 0.0;
};

}  // namespace railsim
