// pslg.hpp: the planar straight-line graph read by meshgen (format pakfsi-pslg 1, see
// docs/mesh_formats.md). Indices are 0-based in memory, 1-based in the file.
#ifndef PAKFSI_PSLG_HPP
#define PAKFSI_PSLG_HPP

#include <string>
#include <vector>

namespace pk {

/// An input node: coordinates [m] and the file line it came from.
struct PslgNode {
  double x = 0.0, y = 0.0;
  int line = 0;
};

/// An input segment between nodes a and b (0-based) with boundary-part marker (>= 1).
struct PslgSegment {
  int a = 0, b = 0;
  int marker = 0;
  int line = 0;
};

/// A point strictly inside a hole [m].
struct PslgHole {
  double x = 0.0, y = 0.0;
  int line = 0;
};

/// A refine entry: near the segments carrying marker, the size is h + g * max(0, d - r).
struct RefineEntry {
  int marker = 0;   ///< boundary part whose segments attract the refinement
  double h = 0.0;   ///< size at distance <= r [m]
  double r = 0.0;   ///< radius of the zone of constant size h [m]
  double g = 0.0;   ///< growth of the size with distance beyond r [m/m]
  int line = 0;
};

/// The whole input of meshgen.
struct Pslg {
  std::string file;                  ///< file name (for messages)
  std::vector<PslgNode> nodes;
  std::vector<PslgSegment> segments;
  std::vector<PslgHole> holes;
  double h_global = 0.0;             ///< global size bound [m]
  int size_line = 0;
  double min_angle_deg = 0.0;        ///< minimum angle bound [deg]
  int min_angle_line = 0;
  std::vector<RefineEntry> refine;
};

/// Reads a pakfsi-pslg 1 file; syntax errors (header, short/garbled line, ids, node index out of
/// range) are bad-input errors naming file and line.
///   path [in] file name
Pslg read_pslg(const std::string& path);

}  // namespace pk

#endif
