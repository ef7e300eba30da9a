#pragma once
// A field sampled from a function, with exact fixed values on every non-empty patch: the
// input of operator tests whose exact answer is known.

#include "solver/core/Field.hpp"

#include <functional>

namespace freerun::testing {

/// Cell values f(C); every non-empty patch fixedValue with the exact face values f(Cf).
template <class T>
core::VolField<T> sampled(const core::Mesh& m, const std::function<T(const core::Vec3&)>& f) {
    core::VolField<T> x("x", m);
    for (core::Label c = 0; c < m.nCells; ++c) x.cells[c] = f(m.C[c]);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        if (x.patches[p].kind == core::BcKind::empty) continue;
        x.patches[p].kind = core::BcKind::fixedValue;
        const auto& pa = m.patches[p];
        for (core::Label i = 0; i < pa.size; ++i) x.patches[p].value[i] = f(m.Cf[pa.start + i]);
    }
    x.correctBoundary();
    return x;
}

} // namespace freerun::testing
