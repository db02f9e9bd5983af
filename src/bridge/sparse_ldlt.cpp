#include "bridge/sparse_ldlt.h"

#include <cholmod.h>

#include <algorithm>
#include <new>
#include <stdexcept>
#include <string>

namespace tb {

struct SparseLdlt::Impl {
    cholmod_common common;
    cholmod_factor* factor = nullptr;
    int n = 0;
};

namespace {

// CHOLMOD's own failure, as the exception the callers expect: memory it could
// not have is an allocation failure like any other (exit 1, with the input's
// size to blame); anything else is a misuse of the library.
[[noreturn]] void throwCholmodFailure(const cholmod_common& c, const char* what) {
    if (c.status == CHOLMOD_OUT_OF_MEMORY || c.status == CHOLMOD_TOO_LARGE) throw std::bad_alloc();
    throw std::logic_error(std::string("CHOLMOD ") + what + " failed (status " + std::to_string(c.status) + ")");
}

}  // namespace

SparseLdlt::SparseLdlt() : impl_(new Impl) {
    cholmod_start(&impl_->common);
    impl_->common.supernodal = CHOLMOD_SIMPLICIAL;  // LDL' needs the simplicial method
    impl_->common.final_ll = 0;
    impl_->common.print = 0;
}

SparseLdlt::~SparseLdlt() {
    if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
    cholmod_finish(&impl_->common);
}

bool SparseLdlt::factorize(const Eigen::SparseMatrix<double>& A) {
    Eigen::SparseMatrix<double> upper = A.triangularView<Eigen::Upper>();
    upper.makeCompressed();
    cholmod_sparse view{};
    view.nrow = view.ncol = upper.rows();
    view.nzmax = upper.nonZeros();
    view.p = upper.outerIndexPtr();
    view.i = upper.innerIndexPtr();
    view.x = upper.valuePtr();
    view.stype = 1;  // symmetric, upper triangle stored
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1;
    view.packed = 1;

    cholmod_common* c = &impl_->common;
    if (impl_->factor) cholmod_free_factor(&impl_->factor, c);
    impl_->factor = cholmod_analyze(&view, c);  // fill-reducing ordering
    impl_->n = A.rows();
    if (!impl_->factor) throwCholmodFailure(*c, "analysis");
    cholmod_factorize(&view, impl_->factor, c);
    if (c->status < CHOLMOD_OK) throwCholmodFailure(*c, "factorisation");
    return impl_->factor->minor == impl_->factor->n;
}

void SparseLdlt::solve(const double* b, double* x) const {
    if (!impl_->factor) throw std::logic_error("SparseLdlt::solve before factorize");
    cholmod_common* c = &impl_->common;
    cholmod_dense rhs{};
    rhs.nrow = impl_->n;
    rhs.ncol = 1;
    rhs.nzmax = impl_->n;
    rhs.d = impl_->n;
    rhs.x = const_cast<double*>(b);
    rhs.xtype = CHOLMOD_REAL;
    rhs.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* sol = cholmod_solve(CHOLMOD_A, impl_->factor, &rhs, c);
    if (!sol || c->status < CHOLMOD_OK) {
        if (sol) cholmod_free_dense(&sol, c);
        throwCholmodFailure(*c, "solve");
    }
    const double* s = static_cast<const double*>(sol->x);
    std::copy(s, s + impl_->n, x);
    cholmod_free_dense(&sol, c);
}

int SparseLdlt::countNegativePivots() const {
    if (!impl_->factor) throw std::logic_error("SparseLdlt::countNegativePivots before factorize");
    // In a simplicial LDL' factor the first entry of column j is D(j, j).
    const int* p = static_cast<const int*>(impl_->factor->p);
    const double* x = static_cast<const double*>(impl_->factor->x);
    int negative = 0;
    for (int j = 0; j < impl_->n; ++j) negative += x[p[j]] < 0;
    return negative;
}

}  // namespace tb
