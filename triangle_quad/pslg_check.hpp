// pslg_check.hpp: geometric and numeric validation of a PSLG before meshing.
#ifndef PAKFSI_PSLG_CHECK_HPP
#define PAKFSI_PSLG_CHECK_HPP

#include "pslg.hpp"

namespace pk {

/// Relative tolerance of the geometric checks, times the bounding-box diagonal.
constexpr double kGeometryRelTol = 1.0e-10;
/// Largest accepted min_angle [deg]: above it Delaunay refinement may not terminate.
constexpr double kMaxMinAngleDeg = 34.0;

/// Absolute tolerance of the geometric checks: kGeometryRelTol * diagonal of the nodes' box [m].
///   pslg [in] input graph (at least one node)
double pslg_tolerance(const Pslg& pslg);

/// Runs every check (sizes, duplicate nodes, zero-length segments, open boundary, crossing,
/// touching or overlapping segments, hole points); throws a bad-input error naming file, line and
/// problem at the first failure.
///   pslg [in] input graph
///   tol  [in] absolute geometric tolerance [m] (from pslg_tolerance)
void validate_pslg(const Pslg& pslg, double tol);

}  // namespace pk

#endif
