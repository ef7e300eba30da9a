#include "Field.hpp"

#include "Threading.hpp"

namespace freerun::core {

namespace {
double symmetric(double pv, const Vec3&) {
    return pv;
}
Vec3 symmetric(const Vec3& pv, const Vec3& n) {
    return pv - pv.dot(n) * n;
}
} // namespace

// One parallel region over all patches; each patch's faces are shared out by a
// work-sharing loop without a barrier (every face writes only its own value), so the
// condition is still decided once per patch.
template <class T> void VolField<T>::correctBoundary(const std::vector<double>* phi) {
    const Mesh& m = *mesh_;
    const Label ni = m.nInternalFaces();
    const Label nb = m.nFaces() - ni;
#pragma omp parallel if (nb > minParallelLoop())
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        const auto& patch = m.patches[p];
        const auto& pf = patches[p];
        const BcKind kind = pf.kind;
#pragma omp for schedule(static) nowait
        for (Label i = 0; i < patch.size; ++i) {
            const Label f = patch.start + i;
            const T& pv = cells[static_cast<std::size_t>(m.owner[f])];
            T& b = boundary[static_cast<std::size_t>(f - ni)];
            switch (kind) {
            case BcKind::fixedValue:
                b = pf.value[static_cast<std::size_t>(i)];
                break;
            case BcKind::zeroGradient:
            case BcKind::empty:
                b = pv;
                break;
            case BcKind::symmetry:
                b = symmetric(pv, faceNormal(m, f));
                break;
            case BcKind::inletOutlet:
                b = (phi && (*phi)[static_cast<std::size_t>(f)] < 0)
                        ? pf.value[static_cast<std::size_t>(i)]
                        : pv;
                break;
            }
        }
    }
}

template class VolField<double>;
template class VolField<Vec3>;

} // namespace freerun::core
