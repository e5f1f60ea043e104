// SPDX-License-Identifier: BSD-3-Clause
// The skeletal correspondence (tubemapSkeletalCorrespondence.h) rebuilt from the per-vertex
// values a step filter stores on the disk, so that a chain of step filters hands the boundary
// placement and the radius the record ComputeSkeletalCorrespondence returned, bit for bit.
// (Its own header: the correspondence's is included by most of the pipeline.)
#ifndef tubemapSkeletalCorrespondenceRecord_h
#define tubemapSkeletalCorrespondenceRecord_h

#include "tubemapSkeletalCorrespondence.h"

namespace tubemap
{
// The correspondence back from its per-disk-vertex values (VertexParameter, VertexArcLength),
// as a step filter stores them on the disk: PathParameter and PathArcLength are those of the
// cut-path vertices (the originals, disk id = closed-mesh id), so the record equals the one
// ComputeSkeletalCorrespondence returned bit for bit; the figures (PickedPathVertices,
// RejectedMatches, SkeletonLength) are not stored per vertex and are left for the caller to set. Throws tubemap::Error when
// the sizes do not match the disk, a boundary vertex has no finite parameter, or a parameter
// lies outside [0, centerlinePoints - 1] (another centerline's correspondence).
SkeletalCorrespondence SkeletalCorrespondenceFromVertexValues(const SlicedSurface& sliced,
  std::vector<double> vertexParameter, std::vector<double> vertexArcLength,
  Index centerlinePoints);
}

#endif
