#ifndef femxdem_tests_dem_contact_kinematics_h
#define femxdem_tests_dem_contact_kinematics_h

// Test helper: the kinematics of one pair whose normal is +x, with
// prescribed increments and lever arms, no frame rotation (the single
// contacts of the law tests, tests/dem/contact_law_test.cc and
// hertz_mindlin_test.cc).
#include "dem/laws/bonded_rolling_twisting.h"

#include <Eigen/Dense>

namespace femxdem::testing
{
  inline dem::ContactKinematics
  kinematics_along_x(const double           overlap,
                     const double           normal_increment,
                     const Eigen::Vector3d &shear_increment,
                     const Eigen::Vector3d &rolling_increment,
                     const double           twisting_increment,
                     const Eigen::Vector3d &lever_1,
                     const Eigen::Vector3d &lever_2)
  {
    dem::ContactKinematics k;
    k.normal             = Eigen::Vector3d::UnitX();
    k.overlap            = overlap;
    k.normal_increment   = normal_increment;
    k.shear_increment    = shear_increment;
    k.rolling_increment  = rolling_increment;
    k.twisting_increment = twisting_increment;
    k.frame_rotation     = Eigen::Matrix3d::Identity();
    k.lever_1            = lever_1;
    k.lever_2            = lever_2;
    return k;
  }
} // namespace femxdem::testing

#endif
