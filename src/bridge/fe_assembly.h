// Sparse assembly of an FeModel: global K and M over every node dof, then
// the supports and links eliminated by a sparse transformation,
// u_full = T u, so that K = T' K_full T and M = T' M_full T are the
// matrices of the independent dofs. A dof in which no element, spring or
// mass puts stiffness or mass (a rotation of a node carried only by solids)
// is no independent dof: T has no column for it.
#pragma once

#include "bridge/fe_model.h"

#include <Eigen/SparseCore>

namespace tb {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct FeSystem {
    SparseMatrix K, M;  // over the independent dofs
    SparseMatrix T;     // full dofs (6 per node) from independent dofs
};

// Throws InputError (naming model.source and the element) for references
// out of range, non-positive properties, zero-length beams, shells and solids
// of impossible geometry, and link chains.
FeSystem assembleFeSystem(const FeModel& model);

}  // namespace tb
