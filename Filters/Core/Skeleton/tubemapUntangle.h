// SPDX-License-Identifier: BSD-3-Clause
// Untangling (paper section 3.3): remove every self-intersection of the lengthened 2D
// skeleton while keeping its overall shape.
//
// Loop (paper): find all intersections, build the path-ordered list, classify consecutive
// pairs as abutment / loop / crossing, correct the first one of the highest priority
// (abutment, then loop, then crossing; tubemapTangles.h), search again, repeat until none is
// left. One iteration here, from a state with I intersections:
//   1. The paper's choice is tried in the paper's form and, with LengthPreserving (default),
//      in its length-preserving variants (reflection + joint repair; for an abutment the
//      mirrored and the retracted point, tubemapTangles.h). If the best of them (fewest
//      intersections; among those that lower the count the one losing least length) lowers
//      the count, it is applied.
//   2. Otherwise the FALLBACK candidates are tried, around the first 8 intersections in path
//      order: the first 12 classified events (all variants), for every intersection (A, B)
//      the reflection of points A+1..B through the line from the intersection point to the
//      span's median point and through the bisector of the two segments at the intersection
//      (which maps the way out onto the way back: locally the exact uncrossing), and the
//      averaging / mirroring / retracting of the four end points of A and B. The best one that
//      lowers the count is applied (FallbackCorrections counts these).
//   3. Otherwise, unless stalled, the paper's choice is applied anyway, as the paper does (it
//      may raise the count; later iterations usually recover).
//   4. Stalled (the same set of intersecting segment pairs seen more than StallRepeats times,
//      or no new minimum of the count for StallWindow iterations, automatically 50 + I0 / 2):
//      the best candidate that keeps the count and leads to an intersection set never met
//      before is applied (a lateral move, also counted as a fallback), and the stall
//      bookkeeping restarts. When no
//      candidate keeps the count, the best one that raises it (to a new set) is taken, at most
//      10 + I0 / 4 times per run (I0 = initial intersections).
//   With GuardPaperChoice = false step 2 is skipped (the strict paper order: its choice is
//   applied whenever there is one and no stall). On the 1000 random test curves that also ends
//   without intersections, but with 5 times as many corrections (41450 against 7983), 16 times
//   as many abutment averagings, and 45 curves losing more than 2 % of their length (max 7.6 %,
//   against 0.9 % with the guard), so the guard is the default.
// Speed: the intersections are kept up to date incrementally with a segment grid: after a
// (tried or applied) move every segment next to a moved point is re-tested, so a try costs
// O(moved points + intersections), not a full search. The record is exact (it equals a full
// recount): even pairs of segments reflected together are re-tested, since the reflection
// rounds the coordinates and exact predicates can then change their answer on grid-like input.
// A move that moves no point is never chosen. At most 12 * 3 + 8 * 16 = 164 moves are
// tried per iteration.
//
// Termination (always):
//   - at most MaxIterations corrections (0 = automatic: 200 + 20 * initial intersections),
//     and at most WorkBudget point moves made while trying and applying them (0 = automatic:
//     2000 n + 2e7 for n points; this caps the time on adversarial inputs such as a 2000-step
//     random walk with 1500 crossings, which needs about 17000 corrections), and at most
//     OperationBudget elementary steps (segment pairs tested or removed, intersections listed:
//     0 = automatic: 5000 n + 1e8, about 6 s + 0.3 ms n on one core; point moves alone
//     understate the time when segments cross many others, as in a centerline given out of
//     order, O(n^2) crossings, which ran for hours);
//   - when a bound is reached, or a stall finds no move at all, the LAST RESORT unbends the
//     skeleton: every turning angle is multiplied by f = 0.9, 0.8, ..., 0.1, 0 (segment lengths
//     kept) and the first f without intersections is taken; f = 0 is a straight line, which
//     never intersects itself (segments shorter than 1e-9 of the mean length are given that
//     length there). It changes the shape a lot, so it is reported (UnbendFactor < 1); it was
//     not needed on any of the 1000 random test curves nor on the real colon.
// So the result always has zero intersections unless options.Fallback is false, in which case
// only the paper's choice is applied (step 1 or 3) until none is left or the bound is reached,
// and FinalIntersections says how many remain.
//
// Length: reflections with joint repair and mirrored abutments keep every segment length;
// plain reflections shorten the two joint segments, averaging and retracting shorten the
// offending point's segments. After the last correction, LENGTH RECOVERY runs up to
// RecoverySweeps sweeps of position-based distance constraints: for every segment whose length
// differs from its input length (by more than 1e-6 relative), both end points are moved along
// it by half the difference each, one point at a time, unless the move would create an
// intersection. This gives most of the lost length back locally (a shortened chord becomes a
// slight bulge, its neighbours take up the rest) without creating intersections. The report
// gives the length before, after the corrections and after recovery.
//
// Degenerate input (fuzzer findings, Testing/Fuzz/README.md):
//   - REPEATED CONSECUTIVE POINTS (zero-length segments) cannot be untangled in place: a
//     zero-length segment k inside the curve is a point shared by segments k-1 and k+1, which
//     therefore always intersect. They are merged before untangling (one point per run of equal
//     consecutive points), the merged polyline is untangled, and the output still has ONE POINT
//     PER INPUT POINT (OriginalIndex, Radius copied by input index): a run of r + 1 equal points
//     becomes r + 1 points spread evenly over the first half of the untangled segment that
//     follows it (the last run: over the second half of the segment before it). They lie on the
//     untangled polyline, so its shape, length and intersections are unchanged; only the
//     lengths of the segments there differ from the input (r zero-length segments and one of
//     length L become r + 1 of length L / (2 (r + 1)) and one of L / 2).
//     MergedPoints counts them. If fewer than 3 distinct points remain, the merged polyline is a
//     single segment and needs no correction.
//   - EXACT RETRACES AND COLLINEAR OVERLAPS (a 180 degree fold-back, a path running back over
//     itself) are ordinary intersections for the loop. A correction may collapse a segment
//     (averaging the vertex of an exact fold-back puts it onto its neighbours and "removes" the
//     overlap by shrinking the curve to a point); it is allowed as an intermediate step
//     (forbidding or ranking such moves last made dense inputs, 58 points on a 3x3 grid with
//     633 intersections, run to the bound: 8040 corrections, 5.7 s, instead of 100), but a
//     result with a segment shorter than 1e-9 of its input length is not accepted: with the
//     fallback on the last resort runs and gives it its input length back (UnbendFactor < 1).
//   - STRANDS TOUCHING TO ROUNDING: a result in which two non-adjacent segments, apart by the
//     exact predicates, are closer than 1e-12 of the extent is intersection-free only by the
//     last bits of its coordinates (a reflection can lay one strand onto another); any later
//     rounding step (the layout's length-restoring scale) can make them cross. With the
//     fallback on it is not accepted: the last resort runs (its unbent candidates must be
//     clear of that too), and a length recovery that would create such a pair is not taken.
//     An input that already has such a pair is therefore unbent too (UnbendFactor < 1).
//   - With the fallback on, a result with intersections is never returned: if any were left
//     after the last resort (not expected: its straight line cannot intersect itself), Untangle
//     throws tubemap::Error "untangling: N self-intersections remain after the last resort".
#ifndef tubemapUntangle_h
#define tubemapUntangle_h

#include "tubemapError.h"
#include "tubemapSkeletonTypes.h"

namespace tubemap
{
struct UntangleOptions
{
  Index MaxIterations = 0;     // 0: 200 + 20 * initial intersections
  bool LengthPreserving = true; // also try the length-preserving variants (tubemapTangles.h)
  int StallRepeats = 3;
  Index StallWindow = 0;       // 0: 50 + initial intersections / 2
  bool Fallback = true;        // false: the paper's loop only, may end with intersections
  int RecoverySweeps = 50;     // length recovery sweeps after the last correction (0: none)
  Index WorkBudget = 0;        // point moves tried (0: 2000 n + 2e7), see Termination
  Index OperationBudget = 0;   // elementary steps (0: 5000 n + 1e8), see Termination
  bool GuardPaperChoice = true; // false: skip step 2 (the paper's choice is applied whenever
                                // there is one and no stall; the fallback only at stalls)
};

struct UntangleReport
{
  Index InitialIntersections = 0; // of the input as given (zero-length segments included)
  Index MergedPoints = 0;         // repeated consecutive input points merged (see above)
  Index FinalIntersections = 0; // verified by a full CountSelfIntersections
  Index Iterations = 0;         // corrections applied (paper's and fallback ones)
  Index IterationBound = 0;     // the MaxIterations used
  Index Abutments = 0;          // corrections by type (paper's choice and fallback)
  Index Loops = 0;
  Index Crossings = 0;
  Index Stalls = 0;              // stalls detected
  Index FallbackCorrections = 0; // corrections chosen by the fallback (steps 2 and 4)
  bool HitIterationBound = false; // the iteration bound or the work budget was reached
  Index Work = 0;                 // point moves made while trying and applying corrections
  Index Operations = 0;           // elementary steps (pairs tested, intersections listed)
  double UnbendFactor = 1.0;     // < 1 when the last resort was used
  double LengthBefore = 0.0;     // mm
  double LengthBeforeRecovery = 0.0; // mm, after the corrections
  Index RecoveryMoves = 0;
  double LengthAfter = 0.0;
};

// Untangles a 2D skeleton (normally the output of Lengthen). The output has one point per input
// point; OriginalIndex and Radius are copied, ArcLength is recomputed. Throws tubemap::Error for an invalid skeleton
// (ValidateSkeleton) or negative options; tubemap::Aborted when `progress` says stop.
Skeleton2 Untangle(const Skeleton2& input, const UntangleOptions& options = {},
  UntangleReport* report = nullptr, const ProgressCallback& progress = {});
}

#endif
