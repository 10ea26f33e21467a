// carry_quad_labels: keeps boundary-face labels (boundary conditions) on the boundary through an edit.
//
// Operations rebuild quads: an atomic pillow on a boundary quad puts a new quad on the boundary and turns the
// old one inward; its inverse and the flips delete boundary quads and make new ones on the same vertices;
// an open-collapse can merge an interior quad into a boundary one, which leaves the interior quad's vertices
// at the boundary quad's points. After such an edit, read from its EditLog, every quad now on the boundary
// that the edit made or touched and that has no label takes the label of a quad on the same 4 vertices that
// the edit deleted, else of one it turned inward (which then drops it: the label belongs to the boundary),
// else of a deleted quad whose corners were at the same 4 points. An interior quad the edit rebuilt on the
// same vertices keeps its label (an internal surface); where an interior labelled quad comes to the boundary
// in place of a deleted labelled boundary quad (the inverse of a pillow whose two quads were both labelled),
// the boundary's label wins. Before all that, a quad the edit recorded as the successor of a deleted one
// (Edit::Kind::succeed_quad: a pillow's rebuilt face, a diced quad's first piece) takes its label; where the
// same edit replaced that successor in turn (a quad diced twice by a refinement), the label goes on down
// the chain to the one alive. A labelled quad deleted without a successor (a face shrink removed an interior
// quad that labelled an internal surface) loses its label; the lost labels are returned so that callers can
// say so.
#pragma once

#include <vector>

#include "hexdual/mesh/edit_log.h"
#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// Carries labels as above, recording the relabelling in the mesh's attached log; returns the labels lost,
/// one per quad that lost one. Reads the records after the last replacement of the whole mesh and after
/// the last carry (Edit::Kind::labels_carried, which it records in turn): in the log, and before it in the
/// logs of the runs it is nested in (EditLog::enclosing_run), so that a run that carries the labels of its
/// steps one by one (all_or_nothing_in_steps) carries each edit once, and a refinement inside a run those
/// before it. Does nothing (and allocates nothing) when the mesh has no quad labels.
std::vector<int> carry_quad_labels(HexMesh& mesh, const EditLog& log);

}  // namespace hexdual
