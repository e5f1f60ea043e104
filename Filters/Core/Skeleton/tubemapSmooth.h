// SPDX-License-Identifier: BSD-3-Clause
// Intersection-safe iterative smoothing of a 2D skeleton (paper 3.3 end and 3.4 end: "the
// skeleton is iteratively smoothed to remove small sharp features").
//
// Each step computes, from the positions at its start, the target
//   t_k = p_k + f * ((p_{k-1} + p_{k+1}) / 2 - p_k)      (k = 1 .. n-2; ends fixed)
// and moves the points to their targets one at a time. Method Laplacian: one step with
// f = Factor per iteration; it shrinks every bend a little (a bend of radius R loses about
// Factor * h^2 / (2 R^2) of its length per iteration at spacing h). Method Taubin (default,
// Taubin 1995 "lambda|mu" smoothing): per iteration a step with f = Factor then one with
// f = InflateFactor < 0, which removes features a few samples long (sharp corners left by
// the corrections, noise) but keeps bends longer than about 13 samples, so the skeleton keeps
// its length and shape much better. Before each move the two segments of
// the point are tested (exactly, grid-accelerated) against every other segment; a move that
// would make them meet another segment is retried at half the step and otherwise rejected.
// So smoothing never introduces an intersection: an intersection-free input stays
// intersection-free, and on an input that has intersections the points on intersecting
// segments simply do not move. The length change is reported.
#ifndef tubemapSmooth_h
#define tubemapSmooth_h

#include "tubemapError.h"
#include "tubemapSkeletonTypes.h"

namespace tubemap
{
enum class SmoothMethod
{
  Laplacian,
  Taubin
};

struct SmoothOptions
{
  int Iterations = 10;          // >= 0
  double Factor = 0.5;          // lambda, in (0, 1]
  SmoothMethod Method = SmoothMethod::Taubin;
  double InflateFactor = -0.53; // mu (Taubin only), in [-1, 0), |mu| slightly above lambda
};

struct SmoothReport
{
  int Iterations = 0;
  Index MovesApplied = 0;
  Index MovesRejected = 0; // moves refused (also at half step) to avoid an intersection
  double LengthBefore = 0.0;
  double LengthAfter = 0.0;
};

// OriginalIndex and Radius are copied, ArcLength recomputed. Throws tubemap::Error for an
// invalid skeleton or options; tubemap::Aborted when `progress` says stop.
Skeleton2 Smooth(const Skeleton2& input, const SmoothOptions& options = {},
  SmoothReport* report = nullptr, const ProgressCallback& progress = {});
}

#endif
