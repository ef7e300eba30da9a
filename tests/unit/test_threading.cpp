// OpenMP threading of the kernels (issue 3): every threaded kernel gathers per cell in a
// fixed face order, so results must be bit-identical for 1, 2 and 3 threads (restarts are
// bit-for-bit, docs/architecture.md, "Reliability rules"), and equal to the plain serial face loops
// (scatter form, reimplemented here as the reference) to round-off.

#include "mesh/generators/BoxMesh.hpp"
#include "solver/core/Gradient.hpp"
#include "solver/core/LinearSolver.hpp"
#include "solver/core/Operators.hpp"
#include "solver/core/Threading.hpp"
#include "solver/flow/IncompressibleFlow.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <tuple>

using namespace freerun;
using namespace freerun::core;
using Mat3 = Eigen::Matrix3d;

namespace {

// 24^3 = 13824 cells; every loop of more than 64 items is threaded here (the production
// threshold is higher, Threading.hpp), so the loops really are split between threads.
mesh::Mesh perturbedBox() {
    minParallelLoop() = 64;
    mesh::BoxSpec s;
    s.cells = {24, 24, 24};
    s.perturbation = 0.2;
    s.patchTypes = {mesh::PatchType::wall, mesh::PatchType::wall,     mesh::PatchType::wall,
                    mesh::PatchType::wall, mesh::PatchType::symmetry, mesh::PatchType::patch};
    return mesh::makeBox(s);
}

const mesh::Mesh& theMesh() {
    static const mesh::Mesh m = perturbedBox();
    return m;
}

// Smooth, non-polynomial fields so that no term is exact or zero.
double sfun(const Vec3& x) {
    return std::sin(2.0 * x[0]) * std::cos(1.5 * x[1]) + 0.3 * x[2] * x[2];
}
Vec3 vfun(const Vec3& x) {
    return {std::cos(x[1]) * x[2] + 0.5, std::sin(3.0 * x[0] * x[2]) - 0.2,
            x[0] * x[1] - 0.5 * x[2]};
}

/// Patch conditions cover every kind the operators distinguish (the empty kind aside, a 3D
/// mesh has none): fixed on xmin/ymin/ymax, zero gradient on xmax, symmetry on zmin,
/// inletOutlet on zmax.
template <class T> VolField<T> makeField(const Mesh& m, const std::function<T(const Vec3&)>& f) {
    VolField<T> x("x", m);
    for (Label c = 0; c < m.nCells; ++c) x.cells[c] = f(m.C[c]);
    const BcKind kinds[6] = {BcKind::fixedValue, BcKind::zeroGradient, BcKind::fixedValue,
                             BcKind::fixedValue, BcKind::symmetry,     BcKind::inletOutlet};
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        x.patches[p].kind = kinds[p];
        const auto& pa = m.patches[p];
        for (Label i = 0; i < pa.size; ++i) x.patches[p].value[i] = f(m.Cf[pa.start + i]);
    }
    return x;
}

// A flux with both signs on every patch (so inletOutlet and the upwind switch see both).
std::vector<double> testFlux(const Mesh& m) {
    std::vector<double> phi(static_cast<std::size_t>(m.nFaces()));
    for (Label f = 0; f < m.nFaces(); ++f)
        phi[f] = Vec3(std::sin(4.0 * m.Cf[f][1]), std::cos(3.0 * m.Cf[f][2]), m.Cf[f][0] - 0.5)
                     .dot(m.Sf[f]);
    return phi;
}

void put(std::vector<double>& out, double v) {
    out.push_back(v);
}
void put(std::vector<double>& out, const Vec3& v) {
    out.insert(out.end(), v.data(), v.data() + 3);
}
void put(std::vector<double>& out, const Mat3& v) {
    out.insert(out.end(), v.data(), v.data() + 9);
}
template <class T> void put(std::vector<double>& out, const std::vector<T>& v) {
    for (const auto& x : v) put(out, x);
}
template <class T> void put(std::vector<double>& out, const FvMatrix<T>& M) {
    put(out, M.A.diag);
    put(out, M.A.upper);
    put(out, M.A.lower);
    put(out, M.bDiag);
    put(out, M.source);
}

/// All threaded kernels applied to the test fields, flattened into one array.
std::vector<double> allKernels() {
    const Mesh& m = theMesh();
    auto s = makeField<double>(m, sfun);
    auto u = makeField<Vec3>(m, vfun);
    const auto phi = testFlux(m);
    s.correctBoundary(&phi);
    u.correctBoundary(&phi);
    std::vector<double> out;
    put(out, s.boundary);
    put(out, u.boundary);
    std::vector<Vec3> gs;
    std::vector<Mat3> gu;
    for (auto method : {GradientMethod::gauss, GradientMethod::leastSquares,
                        GradientMethod::leastSquaresWeighted})
        for (auto limiter : {GradientLimiter::none, GradientLimiter::barthJespersen,
                             GradientLimiter::venkatakrishnan}) {
            const GradientScheme g(m, method, limiter);
            gs = g(s);
            gu = g(u);
            put(out, gs);
            put(out, gu);
        }
    // two least-squares fits from one pass (the momentum predictor's grad U)
    for (auto limiter : {GradientLimiter::none, GradientLimiter::venkatakrishnan}) {
        const GradientScheme a(m, GradientMethod::leastSquares, limiter),
            b(m, GradientMethod::leastSquaresWeighted, limiter);
        const auto [ga, gb] = gradients(a, b, u);
        put(out, ga);
        put(out, gb);
    }
    const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 0.01);
    for (auto scheme :
         {ConvectionScheme::upwind, ConvectionScheme::linear, ConvectionScheme::linearUpwind,
          ConvectionScheme::limitedLinear, ConvectionScheme::vanLeer}) {
        put(out, fvm::div(phi, s, scheme, gs));
        put(out, fvm::div(phi, u, scheme, gu));
    }
    auto Ls = fvm::laplacian(gamma, s, gs);
    auto Lu = fvm::laplacian(gamma, u, gu);
    put(out, Ls);
    put(out, Lu);
    put(out, laplacianFlux(gamma, s, gs));
    put(out, fvc::flux(u));
    put(out, fvc::div(m, phi));
    put(out, fvc::interpolate(s));
    put(out, fvc::interpolate(u));
    put(out, fvm::ddt(u, u.cells, u.cells, TimeStep{0.1, 0.1, TimeScheme::bdf2}));
    FvMatrix<Vec3> E = fvm::div(phi, u, ConvectionScheme::linearUpwind, gu) - Lu;
    put(out, E.A.sumOffDiag());
    put(out, E.A.sumMagOffDiag());
    std::vector<double> y, xs = s.cells;
    E.A.multiply(xs, y);
    put(out, y);
    E.A.offDiagMultiply(xs, y);
    put(out, y);
    put(out, E.H(u.cells));
    E.relax(0.7, u.cells);
    put(out, E);
    put(out, E.centralCoeffs());
    return out;
}

/// Three SIMPLEC iterations of a lid-driven cavity on the perturbed box.
/// What the iterations are offered as grad U between them (the turbulence model's, Runner).
enum class Offer { none, sameScheme, zerosOfGauss, zerosOfSameScheme };

std::vector<double> simpleIterations(Offer offer = Offer::none) {
    const Mesh& m = theMesh();
    flow::FlowSettings st;
    st.nu = 0.01;
    st.algorithm = flow::Algorithm::simplec;
    st.alphaU = 0.9;
    st.alphaP = 1.0;
    st.nonOrthCorrectors = 1;
    flow::IncompressibleFlow fl(m, st);
    for (const char* wall : {"xmin", "xmax", "ymin", "zmin", "zmax"})
        fl.U.setPatch(static_cast<std::size_t>(m.patchIndex(wall)), BcKind::fixedValue,
                      Vec3::Zero());
    fl.U.setPatch(static_cast<std::size_t>(m.patchIndex("ymax")), BcKind::fixedValue,
                  Vec3(1, 0, 0));
    fl.initialise();
    std::vector<double> out;
    const GradientScheme same(m, st.gradient), gauss(m, GradientMethod::gauss);
    for (int it = 0; it < 3; ++it) {
        const std::vector<Mat3> zeros(static_cast<std::size_t>(m.nCellsWithGhosts()), Mat3::Zero());
        if (offer == Offer::sameScheme) fl.offerVelocityGradient(same, same(fl.U));
        if (offer == Offer::zerosOfGauss) fl.offerVelocityGradient(gauss, zeros);
        if (offer == Offer::zerosOfSameScheme) fl.offerVelocityGradient(same, zeros);
        const auto r = fl.iterate();
        put(out, r.Ux);
        put(out, r.p);
        put(out, r.continuity);
    }
    put(out, fl.U.cells);
    put(out, fl.p.cells);
    put(out, fl.phi);
    return out;
}

template <class Fn> std::vector<double> withThreads(int n, Fn&& fn) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(n);
    auto r = fn();
    omp_set_num_threads(saved);
    return r;
}

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

std::size_t countDifferent(const std::vector<double>& a, const std::vector<double>& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

void expectBitIdentical(const std::function<std::vector<double>()>& fn, const char* what) {
    const auto r1 = withThreads(1, fn);
    for (int t : {2, 3}) {
        const auto rt = withThreads(t, fn);
        ASSERT_EQ(r1.size(), rt.size());
        const std::size_t nd = countDifferent(r1, rt);
        std::printf("%s, %d threads vs 1: %zu values, %zu differ, max |diff| %.3g\n", what, t,
                    r1.size(), nd, maxAbsDiff(r1, rt));
        EXPECT_EQ(nd, 0u) << what << " with " << t << " threads";
    }
}

// ---- the serial face-loop (scatter) definitions, as the kernels were before threading

bool onEmpty(const Mesh& m, Label f) {
    return m.patches[static_cast<std::size_t>(m.patchOfFace(f))].type == mesh::PatchType::empty;
}

template <class T, class G> std::vector<G> gaussReference(const VolField<T>& x) {
    const Mesh& m = x.mesh();
    std::vector<G> g(static_cast<std::size_t>(m.nCells), G::Zero());
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const double w = m.weight[f];
        const T xf = w * x.cells[m.owner[f]] + (1 - w) * x.cells[m.neighbour[f]];
        G flux;
        if constexpr (std::is_same_v<T, double>)
            flux = m.Sf[f] * xf;
        else
            flux = m.Sf[f] * xf.transpose();
        g[m.owner[f]] += flux;
        g[m.neighbour[f]] -= flux;
    }
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        if (onEmpty(m, f)) continue;
        if constexpr (std::is_same_v<T, double>)
            g[m.owner[f]] += m.Sf[f] * x.bface(f);
        else
            g[m.owner[f]] += m.Sf[f] * x.bface(f).transpose();
    }
    for (Label c = 0; c < m.nCells; ++c) g[c] /= m.V[c];
    return g;
}

template <class T, class G> std::vector<G> leastSquaresReference(const VolField<T>& x) {
    const Mesh& m = x.mesh();
    std::vector<G> g(static_cast<std::size_t>(m.nCells), G::Zero());
    std::vector<Mat3> M(static_cast<std::size_t>(m.nCells), Mat3::Zero());
    auto add = [&](Label c, const Vec3& d, const T& dx) {
        M[c] += d * d.transpose() / d.squaredNorm();
        const Vec3 wd = d / d.squaredNorm();
        if constexpr (std::is_same_v<T, double>)
            g[c] += wd * dx;
        else
            g[c] += wd * dx.transpose();
    };
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const T dx = x.cells[m.neighbour[f]] - x.cells[m.owner[f]];
        add(m.owner[f], m.delta[f], dx);
        add(m.neighbour[f], m.delta[f], dx);
    }
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f)
        if (!onEmpty(m, f)) add(m.owner[f], m.delta[f], T(x.bface(f) - x.cells[m.owner[f]]));
    for (Label c = 0; c < m.nCells; ++c) g[c] = (M[c].inverse() * g[c]).eval();
    return g;
}

/// Upwind part of fvm::div plus the linear-upwind deferred correction (scalar).
FvMatrix<double> divReference(const std::vector<double>& phi, const ScalarField& x,
                              const std::vector<Vec3>& grad) {
    const Mesh& m = x.mesh();
    FvMatrix<double> M(m);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const double F = phi[f];
        M.A.diag[o] += std::max(F, 0.0);
        M.A.upper[f] += std::min(F, 0.0);
        M.A.diag[n] += std::max(-F, 0.0);
        M.A.lower[f] += -std::max(F, 0.0);
        const bool own = F >= 0;
        const Label u = own ? o : n;
        const Vec3 r = m.Cf[f] - (own ? Vec3::Zero() : m.neighbourShiftOf(f)) - m.C[u];
        const double corr = F * r.dot(grad[u]);
        M.source[o] -= corr;
        M.source[n] += corr;
    }
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        const auto kind = x.patches[p].kind;
        for (Label f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f) {
            const double F = phi[f];
            if (F > 0 && (kind == BcKind::zeroGradient || kind == BcKind::inletOutlet))
                M.A.diag[m.owner[f]] += F;
            else
                M.source[m.owner[f]] -= F * x.bface(f);
        }
    }
    return M;
}

/// fvm::laplacian of a scalar with the over-relaxed correction and fixed-value patches.
FvMatrix<double> laplacianReference(const std::vector<double>& gamma, const ScalarField& x,
                                    const std::vector<Vec3>& grad) {
    const Mesh& m = x.mesh();
    FvMatrix<double> M(m);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const Vec3& S = m.Sf[f];
        const double k = S.squaredNorm() / S.dot(m.delta[f]);
        const double a = gamma[f] * k;
        M.A.upper[f] += a;
        M.A.lower[f] += a;
        M.A.diag[o] -= a;
        M.A.diag[n] -= a;
        const double w = m.weight[f];
        const double c = gamma[f] * Vec3(S - m.delta[f] * k).dot(w * grad[o] + (1 - w) * grad[n]);
        M.source[o] -= c;
        M.source[n] += c;
    }
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        if (x.patches[p].kind != BcKind::fixedValue) continue;
        for (Label f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f) {
            const Label o = m.owner[f];
            const Vec3 nrm = m.Sf[f] / m.magSf[f];
            const double dn = nrm.dot(m.delta[f]);
            const double a = gamma[f] * m.magSf[f] / dn;
            M.A.diag[o] -= a;
            M.source[o] -= a * x.bface(f);
            M.source[o] += a * Vec3(m.delta[f] - dn * nrm).dot(grad[o]);
        }
    }
    return M;
}

/// Largest |a - b| relative to the largest |b| (the scale of the values compared).
template <class T> double relDiff(const std::vector<T>& a, const std::vector<T>& b) {
    std::vector<double> fa, fb;
    put(fa, a);
    put(fb, b);
    double scale = 0;
    for (double v : fb) scale = std::max(scale, std::abs(v));
    return maxAbsDiff(fa, fb) / (scale > 0 ? scale : 1.0);
}

// Gathers add the same terms as the scatter loops in the same order per cell, so they agree
// exactly; the bound allows round-off in case a compiler contracts differently.
constexpr double kRoundOff = 1e-13;

} // namespace

TEST(Threading, CellFaceAddressingIsIncreasingAndComplete) {
    const Mesh& m = theMesh();
    ASSERT_EQ(m.cellFaceOffsets.size(), static_cast<std::size_t>(m.nCells) + 1);
    EXPECT_EQ(m.cellFaces.size(), static_cast<std::size_t>(m.nFaces() + m.nInternalFaces()));
    std::vector<int> seenOwn(static_cast<std::size_t>(m.nFaces()), 0);
    std::vector<int> seenNei(static_cast<std::size_t>(m.nInternalFaces()), 0);
    for (Label c = 0; c < m.nCells; ++c) {
        Label prev = -1;
        for (Label k = m.cellFaceOffsets[c]; k < m.cellFaceOffsets[c + 1]; ++k) {
            const Label f = m.cellFaces[k];
            EXPECT_GT(f, prev);
            prev = f;
            if (m.cellFaceSign[k] > 0) {
                EXPECT_EQ(m.owner[f], c);
                ++seenOwn[f];
            } else {
                ASSERT_LT(f, m.nInternalFaces());
                EXPECT_EQ(m.neighbour[f], c);
                ++seenNei[f];
            }
        }
    }
    EXPECT_TRUE(std::all_of(seenOwn.begin(), seenOwn.end(), [](int v) { return v == 1; }));
    EXPECT_TRUE(std::all_of(seenNei.begin(), seenNei.end(), [](int v) { return v == 1; }));
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f)
        EXPECT_EQ(m.boundaryFacePatch[f - m.nInternalFaces()], m.patchOfFace(f));
}

TEST(Threading, KernelsBitIdenticalFor1To3Threads) {
    expectBitIdentical(allKernels, "kernels");
}

TEST(Threading, SimplecIterationsBitIdenticalFor1To3Threads) {
    expectBitIdentical([] { return simpleIterations(); }, "3 SIMPLEC iterations");
}

// The momentum predictor takes an offered grad U in place of its own, so it must be
// offered only what it would compute: of the present U with its scheme.
TEST(Threading, OfferedVelocityGradientIsTakenOnlyWhereItIsTheFlowsOwn) {
    const auto own = simpleIterations();
    auto same = [&](const std::vector<double>& o) {
        return o.size() == own.size() &&
               std::memcmp(o.data(), own.data(), own.size() * sizeof(double)) == 0;
    };
    EXPECT_TRUE(same(simpleIterations(Offer::sameScheme)));
    EXPECT_TRUE(same(simpleIterations(Offer::zerosOfGauss)));       // another scheme's: dropped
    EXPECT_FALSE(same(simpleIterations(Offer::zerosOfSameScheme))); // taken as it is
}

TEST(Threading, GathersEqualSerialFaceLoops) {
    const Mesh& m = theMesh();
    omp_set_num_threads(2);
    auto s = makeField<double>(m, sfun);
    auto u = makeField<Vec3>(m, vfun);
    const auto phi = testFlux(m);
    s.correctBoundary(&phi);
    u.correctBoundary(&phi);
    const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 0.01);

    const GradientScheme gauss(m, GradientMethod::gauss);
    const GradientScheme lsw(m, GradientMethod::leastSquaresWeighted);
    const auto gs = gauss(s);
    const double dGs = relDiff(gs, gaussReference<double, Vec3>(s));
    const double dGu = relDiff(gauss(u), gaussReference<Vec3, Mat3>(u));
    const auto ls = lsw(s);
    const double dLs = relDiff(ls, leastSquaresReference<double, Vec3>(s));
    const double dLu = relDiff(lsw(u), leastSquaresReference<Vec3, Mat3>(u));

    const auto D = fvm::div(phi, s, ConvectionScheme::linearUpwind, ls);
    const auto Dref = divReference(phi, s, ls);
    const double dDiv =
        std::max({relDiff(D.A.diag, Dref.A.diag), relDiff(D.A.upper, Dref.A.upper),
                  relDiff(D.A.lower, Dref.A.lower), relDiff(D.source, Dref.source)});
    // fixed values everywhere so every boundary face enters the reference laplacian
    ScalarField sf = s;
    for (auto& pf : sf.patches) pf.kind = BcKind::fixedValue;
    sf.correctBoundary();
    const auto L = fvm::laplacian(gamma, sf, gs);
    const auto Lref = laplacianReference(gamma, sf, gs);
    const double dLap = std::max({relDiff(L.A.diag, Lref.A.diag), relDiff(L.A.upper, Lref.A.upper),
                                  relDiff(L.source, Lref.source)});

    // y = A x and the off-diagonal sums of an asymmetric matrix, by face scatter
    const auto E = D - L;
    std::vector<double> y, yRef = E.A.diag, sumRef(yRef.size(), 0.0), magRef = sumRef;
    E.A.multiply(s.cells, y);
    for (std::size_t c = 0; c < yRef.size(); ++c) yRef[c] *= s.cells[c];
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        yRef[m.owner[f]] += E.A.upper[f] * s.cells[m.neighbour[f]];
        yRef[m.neighbour[f]] += E.A.lower[f] * s.cells[m.owner[f]];
        sumRef[m.owner[f]] += E.A.upper[f];
        sumRef[m.neighbour[f]] += E.A.lower[f];
        magRef[m.owner[f]] += std::abs(E.A.upper[f]);
        magRef[m.neighbour[f]] += std::abs(E.A.lower[f]);
    }
    const double dMul = relDiff(y, yRef);
    const double dSum =
        std::max(relDiff(E.A.sumOffDiag(), sumRef), relDiff(E.A.sumMagOffDiag(), magRef));
    std::vector<double> divRef(static_cast<std::size_t>(m.nCells), 0.0);
    for (Label f = 0; f < m.nFaces(); ++f) {
        divRef[m.owner[f]] += phi[f];
        if (f < m.nInternalFaces()) divRef[m.neighbour[f]] -= phi[f];
    }
    const double dFvcDiv = relDiff(fvc::div(m, phi), divRef);

    std::printf("gather vs face loop (relative to the largest value): Gauss %.2g/%.2g, "
                "least squares %.2g/%.2g, div %.2g, laplacian %.2g, A x %.2g, row sums %.2g, "
                "fvc::div %.2g\n",
                dGs, dGu, dLs, dLu, dDiv, dLap, dMul, dSum, dFvcDiv);
    for (double d : {dGs, dGu, dLs, dLu, dDiv, dLap, dMul, dSum, dFvcDiv}) EXPECT_LE(d, kRoundOff);
}

TEST(Threading, BlockedIncompleteFactorisationsBitIdenticalFor1To3Threads) {
    // DIC/DILU act in fixed blocks of 16384 cells that threads share out: a mesh of several
    // blocks (40 x 40 x 24 = 38400 cells, 3 blocks) solved with each; the solutions and the
    // iteration counts must not depend on the number of threads
    minParallelLoop() = 64; // thread every loop, the block loops included
    mesh::BoxSpec spec;
    spec.cells = {40, 40, 24};
    spec.perturbation = 0.2;
    spec.patchTypes = {mesh::PatchType::wall, mesh::PatchType::wall, mesh::PatchType::wall,
                       mesh::PatchType::wall, mesh::PatchType::wall, mesh::PatchType::wall};
    const mesh::Mesh m = mesh::makeBox(spec);
    auto s = makeField<double>(m, sfun);
    const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 1.0);
    const auto phi = testFlux(m);
    s.correctBoundary(&phi);
    const GradientScheme g(m, GradientMethod::leastSquares);
    const auto gs = g(s);
    FvMatrix<double> L = fvm::laplacian(gamma, s, {});
    FvMatrix<double> C = fvm::div(phi, s, ConvectionScheme::upwind, gs) - L; // asymmetric
    auto run = [&] {
        std::vector<double> out;
        for (auto [solver, pre, M] : {std::tuple{"cg", "ic", &L}, {"bicgstab", "ilu", &C}}) {
            LduMatrix A = M->A;
            std::vector<double> b(static_cast<std::size_t>(m.nCells)), x(b.size(), 0.0);
            for (Label c = 0; c < m.nCells; ++c) {
                A.diag[c] = (solver == std::string("cg") ? -1.0 : 1.0) * (A.diag[c] + M->bDiag[c]);
                b[c] = m.V[c] * sfun(m.C[c]);
            }
            if (solver == std::string("cg")) {
                for (auto& v : A.upper) v = -v;
                for (auto& v : A.lower) v = -v;
            }
            SolverSettings st;
            st.solver = solver;
            st.preconditioner = pre;
            st.relativeTolerance = 1e-8;
            const auto stats = solve(A, x, b, st);
            EXPECT_TRUE(stats.converged) << solver;
            out.push_back(stats.iterations);
            out.insert(out.end(), x.begin(), x.end());
        }
        return out;
    };
    ASSERT_GT(m.nCells, 2 * 16384);
    expectBitIdentical(run, "blocked DIC-CG and DILU-BiCGStab");
}
