// SPDX-License-Identifier: BSD-3-Clause
// Patient positions, image axes and the supine (coronal) view plane.
//
// World coordinates are DICOM patient coordinates (LPS, mm): +x towards the patient's left,
// +y towards the patient's back, +z towards the head. DICOM attaches this frame to the
// patient (PS3.3 C.7.6.2.1.1), so the anatomy has the same coordinates whether the patient
// lay supine, prone or on a side; PatientPosition (0018,5100) changes only how the scanner's
// image axes (ImageOrientationPatient) sit in that frame. The view plane the paper asks for
// ("parallel to and above the abdomen of a patient lying supine") is therefore anatomical:
// the coronal plane seen from the front, head up, patient's right on the viewer's left.
#ifndef tubemapPatientOrientation_h
#define tubemapPatientOrientation_h

#include "tubemapTypes.h"

#include <Eigen/Core>

#include <string>

namespace tubemap
{
// A view plane: orthonormal right and up vectors, and the normal pointing towards the viewer
// (Normal = Right x Up).
struct ViewPlane
{
  Vec3 Right;
  Vec3 Up;
  Vec3 Normal;
};

// The supine view plane in patient coordinates: Right = (1,0,0) (the patient's left appears
// on the viewer's right), Up = (0,0,1), Normal = (0,-1,0) (the viewer is anterior).
ViewPlane SupineViewPlane();

// The supine view plane in a frame whose axes, expressed in patient coordinates, are the
// columns of `patientFromWorld` (identity when world = patient coordinates).
ViewPlane SupineViewPlane(const Eigen::Matrix3d& patientFromWorld);

// True for HFS, HFP, FFS, FFP, HFDL, HFDR, FFDL, FFDR.
bool IsKnownPatientPosition(const std::string& position);

// The axial image axes a scanner writes for a patient position, as the columns of a rotation
// matrix in patient coordinates: column 0 = row direction (ImageOrientationPatient[0..2]),
// column 1 = column direction (IOP[3..5]), column 2 = slice normal (column 0 x column 1).
// `obliqueDegrees` tilts the slices about the row direction (a gantry tilt).
// Throws tubemap::Error for an unknown position or a non-finite angle.
Eigen::Matrix3d AxialImageAxes(const std::string& position, double obliqueDegrees = 0.0);
}

#endif
