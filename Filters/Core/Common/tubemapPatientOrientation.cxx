// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPatientOrientation.h"

#include "tubemapError.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

namespace tubemap
{
ViewPlane SupineViewPlane()
{
  return SupineViewPlane(Eigen::Matrix3d::Identity());
}

ViewPlane SupineViewPlane(const Eigen::Matrix3d& patientFromWorld)
{
  // Express the anatomical directions (patient's left, head) in the world frame.
  const Eigen::Matrix3d worldFromPatient = patientFromWorld.inverse();
  ViewPlane plane;
  plane.Right = (worldFromPatient * Vec3(1, 0, 0)).normalized();
  plane.Up = (worldFromPatient * Vec3(0, 0, 1)).normalized();
  plane.Normal = plane.Right.cross(plane.Up).normalized();
  return plane;
}

bool IsKnownPatientPosition(const std::string& p)
{
  return p == "HFS" || p == "HFP" || p == "FFS" || p == "FFP" || p == "HFDL" || p == "HFDR" ||
    p == "FFDL" || p == "FFDR";
}

Eigen::Matrix3d AxialImageAxes(const std::string& position, double obliqueDegrees)
{
  if (!std::isfinite(obliqueDegrees))
  {
    throw Error("the oblique angle is not a finite number");
  }
  // Row and column directions of an axial slice as the scanner displays it: the screen's
  // right and down are the table's fixed axes, which land on different patient axes
  // depending on how the patient lies.
  Vec3 row, col;
  if (position == "HFS")
  {
    row = Vec3(1, 0, 0);
    col = Vec3(0, 1, 0);
  }
  else if (position == "HFP")
  {
    row = Vec3(-1, 0, 0);
    col = Vec3(0, -1, 0);
  }
  else if (position == "FFS")
  {
    row = Vec3(-1, 0, 0);
    col = Vec3(0, 1, 0);
  }
  else if (position == "FFP")
  {
    row = Vec3(1, 0, 0);
    col = Vec3(0, -1, 0);
  }
  else if (position == "HFDL")
  {
    row = Vec3(0, -1, 0);
    col = Vec3(1, 0, 0);
  }
  else if (position == "HFDR")
  {
    row = Vec3(0, 1, 0);
    col = Vec3(-1, 0, 0);
  }
  else if (position == "FFDL")
  {
    row = Vec3(0, 1, 0);
    col = Vec3(1, 0, 0);
  }
  else if (position == "FFDR")
  {
    row = Vec3(0, -1, 0);
    col = Vec3(-1, 0, 0);
  }
  else
  {
    throw Error("unknown patient position '" + position +
      "' (expected HFS, HFP, FFS, FFP, HFDL, HFDR, FFDL or FFDR)");
  }
  const double a = obliqueDegrees * M_PI / 180.0;
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(a, row).toRotationMatrix();
  Eigen::Matrix3d axes;
  axes.col(0) = row;
  axes.col(1) = tilt * col;
  axes.col(2) = row.cross(axes.col(1));
  return axes;
}
}
