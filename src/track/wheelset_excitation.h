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
