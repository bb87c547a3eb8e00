#pragma once
// URDF -> KDL tree -> compiled chains (internal to the legs module; KDL appears only here).
//
// Each URDF joint becomes one KDL segment named after its child link: the joint origin
// T_parent_joint and, for revolute/continuous/prismatic joints, the axis in the parent frame
// (R_parent_joint * axis_joint). Floating and planar joints are kept as fixed segments in the
// tree and reported, so a chain that would need them is refused.

#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "walkvio/legs/detail/joint_chain.hpp"

namespace walkvio::legs::detail {

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();  ///< [rad] or [m]
  double upper = std::numeric_limits<double>::infinity();
};

struct KdlModel {
  KDL::Tree tree;
  std::map<std::string, JointLimits> movable_joints;  ///< every revolute/continuous/prismatic joint
  std::set<std::string> unsupported_joints;           ///< floating/planar joints (fixed in tree)
};

/// Parses `urdf_path` with urdfdom and builds the tree. Throws walkvio::ParseError naming the
/// file when it is missing, unreadable or not a valid URDF, or has a movable joint without axis.
KdlModel loadKdlModel(const std::string& urdf_path);

/// The chain from `root_link` down to `tip_link`; nullopt when either is not in the tree or
/// root_link is not an ancestor of tip_link (or equal to it: the empty chain).
std::optional<KDL::Chain> chainDownTo(const KDL::Tree& tree, const std::string& root_link,
                                      const std::string& tip_link);

/// Compiles a chain. q_index_of maps a movable joint name to its index in the joint vector.
template <typename IndexOf>
JointChain compileChain(const KDL::Chain& chain, IndexOf&& q_index_of);

/// Names of the movable joints of a chain, root to tip.
std::vector<std::string> movableJointNames(const KDL::Chain& chain);

/// Converts a KDL frame.
Rigid toRigid(const KDL::Frame& F);

template <typename IndexOf>
JointChain compileChain(const KDL::Chain& chain, IndexOf&& q_index_of) {
  std::vector<ChainJoint> joints;
  Rigid T_acc;  // fixed transform accumulated since the last motion
  for (const KDL::Segment& segment : chain.segments) {
    const KDL::Joint& joint = segment.getJoint();
    // Segment pose at q = 0 is the URDF joint origin T_parent_child; a motion acts about the
    // joint's axis line (origin o, direction a, both in the parent frame) before that pose.
    const Rigid T_parent_child = toRigid(segment.pose(0.0));
    if (joint.getType() == KDL::Joint::Fixed) {
      T_acc = T_acc * T_parent_child;
      continue;
    }
    const KDL::Vector o = joint.JointOrigin();
    const KDL::Vector a = joint.JointAxis();
    ChainJoint cj;
    cj.axis_joint = Eigen::Vector3d(a.x(), a.y(), a.z()).normalized();
    cj.q_index = q_index_of(joint.getName());
    Rigid T_parent_joint;
    Rigid T_joint_child = T_parent_child;
    const KDL::Joint::JointType type = joint.getType();
    if (type == KDL::Joint::TransAxis || type == KDL::Joint::TransX || type == KDL::Joint::TransY ||
        type == KDL::Joint::TransZ) {
      cj.type = ChainJoint::Type::kPrismatic;
    } else {
      cj.type = ChainJoint::Type::kRevolute;
      T_parent_joint.t = Eigen::Vector3d(o.x(), o.y(), o.z());
      T_joint_child.t -= T_parent_joint.t;
    }
    cj.T_prev_joint = T_acc * T_parent_joint;
    joints.push_back(cj);
    T_acc = T_joint_child;
  }
  return JointChain(std::move(joints), T_acc);
}

}  // namespace walkvio::legs::detail
