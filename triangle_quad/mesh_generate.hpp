// mesh_generate.hpp: constrained Delaunay quality triangulation of a validated PSLG.
#ifndef PAKFSI_MESH_GENERATE_HPP
#define PAKFSI_MESH_GENERATE_HPP

#include "mesh_files.hpp"
#include "pslg.hpp"
#include "size_field.hpp"

namespace pk {

/// Splits every segment longer than the local size into equal pieces (--split-boundary). New
/// nodes are appended after the input nodes; each segment is replaced, in place and in order, by
/// its pieces from its first to its second node; pieces keep the segment's marker and line.
///   pslg      [inout] validated input graph
///   field     [in]    size field
///   max_nodes [in]    refuse (bad input) if the boundary would get more nodes than this
void split_long_segments(Pslg& pslg, const SizeField& field, double max_nodes);

/// Meshes the domain: CGAL constrained Delaunay triangulation of the nodes and segments, holes
/// removed, interior refined to the size field and angle bound without ever splitting a segment.
/// Output nodes 1..N are the input nodes in input order (coordinates unchanged), then the
/// interior (Steiner) nodes; the boundary edges are the segments in input order.
///   pslg          [in] validated input graph
///   field         [in] size field
///   max_triangles [in] refuse (bad input) a mesh estimated or found to exceed this many triangles
TriMesh generate_trimesh(const Pslg& pslg, const SizeField& field, double max_triangles);

}  // namespace pk

#endif
