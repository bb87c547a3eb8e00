#include "walkvio/legs/joint_interpolation.hpp"

#include "walkvio/core/errors.hpp"

namespace walkvio::legs {

Eigen::VectorXd interpolateJointPositions(const JointState& a, const JointState& b, TimeNs t_ns) {
  if (!(a.t_ns < b.t_ns) || t_ns < a.t_ns || t_ns > b.t_ns ||
      a.position_rad.size() != b.position_rad.size()) {
    throw InvalidArgument("interpolateJointPositions: need t_a < t_b, t in [t_a, t_b], equal sizes");
  }
  const double h = nsToSeconds(b.t_ns - a.t_ns);
  const double s = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  const Eigen::Index n = a.position_rad.size();
  if (a.velocity_rad_s.size() != n || b.velocity_rad_s.size() != n) {
    return (1.0 - s) * a.position_rad + s * b.position_rad;
  }
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * a.position_rad + (s3 - 2 * s2 + s) * h * a.velocity_rad_s +
         (-2 * s3 + 3 * s2) * b.position_rad + (s3 - s2) * h * b.velocity_rad_s;
}

}  // namespace walkvio::legs
