// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapError.h"
#include "tubemapPatientOrientation.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;

TEST(PatientOrientation, SupinePlaneIsCoronalFromTheFront)
{
  const ViewPlane p = SupineViewPlane();
  EXPECT_TRUE(p.Right.isApprox(Vec3(1, 0, 0)));  // patient's left on the viewer's right
  EXPECT_TRUE(p.Up.isApprox(Vec3(0, 0, 1)));     // head up
  EXPECT_TRUE(p.Normal.isApprox(Vec3(0, -1, 0))); // viewer in front (anterior)
}

TEST(PatientOrientation, AxesAreRotationsForEveryPosition)
{
  for (const char* pos : { "HFS", "HFP", "FFS", "FFP", "HFDL", "HFDR", "FFDL", "FFDR" })
  {
    for (double tilt : { 0.0, 17.0, -30.0 })
    {
      const Eigen::Matrix3d a = AxialImageAxes(pos, tilt);
      EXPECT_NEAR((a.transpose() * a - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12) << pos;
      EXPECT_NEAR(a.determinant(), 1.0, 1e-12) << pos;
      // Axial slices: without tilt the slice normal is the head-feet axis.
      if (tilt == 0.0)
      {
        EXPECT_NEAR(std::abs(a.col(2).z()), 1.0, 1e-12) << pos;
      }
    }
  }
  // The standard HFS orientation 1\0\0\0\1\0.
  const Eigen::Matrix3d hfs = AxialImageAxes("HFS");
  EXPECT_TRUE(hfs.col(0).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(hfs.col(1).isApprox(Vec3(0, 1, 0)));
}

TEST(PatientOrientation, PlaneIsTheSameInPatientCoordinatesForAnyScannerFrame)
{
  // A world frame rotated like an HFP scanner: expressed back in patient coordinates the
  // plane must be the anatomical one.
  const Eigen::Matrix3d axes = AxialImageAxes("HFP", 12.0);
  const ViewPlane inWorld = SupineViewPlane(axes);
  EXPECT_TRUE((axes * inWorld.Right).isApprox(Vec3(1, 0, 0), 1e-12));
  EXPECT_TRUE((axes * inWorld.Up).isApprox(Vec3(0, 0, 1), 1e-12));
}

TEST(PatientOrientation, BadInputIsRefused)
{
  EXPECT_THROW(AxialImageAxes("XYZ"), Error);
  EXPECT_THROW(AxialImageAxes("HFS", std::nan("")), Error);
  EXPECT_FALSE(IsKnownPatientPosition("hfs"));
  EXPECT_TRUE(IsKnownPatientPosition("HFDR"));
}
