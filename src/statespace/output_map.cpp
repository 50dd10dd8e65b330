#include "statespace/output_map.h"

#include <algorithm>
#include <stdexcept>

namespace railsim {

Eigen::MatrixXd calcOutputMap(const StateSpaceModel& model, double step_s) {
  const VehicleLayout& layout = model.getLayout();
  const VehicleDescription& vehicle = layout.getVehicle();
  const int n_f = model.getNumFree(), n_c = layout.getNumConstrained();
  const int n_v = model.getNumStates(), n_u = 2 * n_c, n_x = n_c + n_f;
  const int n_d = static_cast<int>(model.getControlledElements().size());
  const int n_q = n_v + 2 * n_u + n_d, uf = n_v + 2 * n_u;
  // Building blocks over q: x = {z_C; x_F}, its rate and its acceleration.
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n_x, n_q);
  Eigen::MatrixXd xdot = x, xddot = x;
  x.topRows(n_c).middleCols(n_v + n_c, n_c).setIdentity();
  x.bottomRows(n_f).middleCols(model.displacementOffset(), n_f).setIdentity();
  xdot.topRows(n_c).middleCols(n_v, n_c).setIdentity();
  xdot.bottomRows(n_f).middleCols(model.velocityOffset(), n_f).setIdentity();
  xddot.topRows(n_c).middleCols(n_v + n_u, n_c).setIdentity() /= step_s;
  xddot.bottomRows(n_f).leftCols(n_v) = model.getA().topRows(n_f);
  xddot.bottomRows(n_f).middleCols(n_v, n_u) = model.getBC().topRows(n_f);
  if (n_d > 0) xddot.bottomRows(n_f).rightCols(n_d) = model.getBF().topRows(n_f);

  const Eigen::MatrixXd& lambda = model.getElongationJacobian();
  const std::vector<Channel>& channels = layout.getChannels();
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(channels.size() - 1, n_q);
  for (size_t c = 1; c < channels.size(); ++c) {
    const int i = channels[c].index, row = static_cast<int>(c) - 1;
    switch (channels[c].kind) {
      case ChannelKind::kTime:
        break;
      case ChannelKind::kWheelsetInput:
        map.row(row) = x.row(i);
        break;
      case ChannelKind::kCoordinate:
        map.row(row) = x.row(n_c + i);
        break;
      case ChannelKind::kCoordinateAcceleration:
        map.row(row) = xddot.row(n_c + i);
        break;
      case ChannelKind::kSupportPosition:
      case ChannelKind::kSupportAcceleration: {
        const SupportPoint& p = layout.getSupportPoints()[i];
        const Eigen::RowVectorXd j = model.getEndJacobian(p.element, p.upper);
        map.row(row) = channels[c].kind == ChannelKind::kSupportPosition ? j * x : j * xddot;
        break;
      }
      case ChannelKind::kElementForce: {
        const SuspensionElement& element = vehicle.elements[i];
        switch (element.kind) {
          case ElementKind::kSpringDamper: {
            map.row(row) = -element.stiffness_N_per_m * lambda.row(i) * x;
            const int damper = layout.getDamperOfElement(i);
            if (damper < 0)
              map.row(row) -= element.damping_N_s_per_m * lambda.row(i) * xdot;
            else  // the semi-active damper's force is part of the element's
              map(row, uf + damper) += 1.0;
            break;
          }
          case ElementKind::kNishimuraAirSpring: {  // -k dL - k_U (dL - y)
            map.row(row) =
                -(element.stiffness_N_per_m + element.upper_stiffness_N_per_m) * lambda.row(i) * x;
            const std::vector<int>& air = model.getAirSpringElements();
            const int k = static_cast<int>(std::find(air.begin(), air.end(), i) - air.begin());
            map(row, model.airSpringOffset() + k) += element.upper_stiffness_N_per_m;
            break;
          }
          case ElementKind::kNonlinear:  // StateSpaceModel refuses it
            throw std::logic_error("a nonlinear element in the state-space outputs");
        }
        break;
      }
      case ChannelKind::kElementDamperForce:  // the -c dL' of kElementForce alone
        map.row(row) = -vehicle.elements[i].damping_N_s_per_m * lambda.row(i) * xdot;
        break;
      case ChannelKind::kDamperForce:
        map(row, uf + i) = 1.0;
        break;
      case ChannelKind::kDamperElongationRate:
        map.row(row) = lambda.row(model.getControlledElements()[i]) * xdot;
        break;
      case ChannelKind::kDamperRequiredForce:
      case ChannelKind::kDamperRequiredCurrent:
      case ChannelKind::kDamperCurrent:
        break;  // filled by the controlled engine
      case ChannelKind::kWheelsetAlignment:  // the lateral plane's (a vertical layout has none)
        throw std::logic_error("the vertical model has no channel " + channels[c].name);
    }
  }
  return map;
}

}  // namespace railsim
