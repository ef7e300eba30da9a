// ctest-mpi-ranks: 3
// Every operator on a distributed mesh gives, in each owned cell and on each face, what it
// gives on the whole mesh (issue 3: "every boundary condition, operator ... works on any
// number of ranks, including cyclic patches and a partition boundary cutting through
// them"). A perturbed 3D box, periodic in x and split by METIS into 3 parts, carries every
// condition kind the operators distinguish; fields come from smooth functions.
#include "mesh/Decompose.hpp"
#include "mesh/generators/BoxMesh.hpp"
#include "solver/core/Gradient.hpp"
#include "solver/core/LinearSolver.hpp"
#include "solver/core/Operators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

using namespace freerun;
using namespace freerun::core;
using Mat3 = Eigen::Matrix3d;

namespace {

mesh::Mesh box() {
    mesh::BoxSpec s;
    s.cells = {12, 10, 8};
    s.perturbation = 0.2;
    s.patchTypes = {mesh::PatchType::cyclic, mesh::PatchType::cyclic,   mesh::PatchType::wall,
                    mesh::PatchType::wall,   mesh::PatchType::symmetry, mesh::PatchType::patch};
    return mesh::makeBox(s);
}

double sfun(const Vec3& x) {
    return std::sin(2.0 * x[0]) * std::cos(1.5 * x[1]) + 0.3 * x[2] * x[2];
}
Vec3 vfun(const Vec3& x) {
    return {std::cos(x[1]) * x[2] + 0.5, std::sin(3.0 * x[0] * x[2]) - 0.2,
            x[0] * x[1] - 0.5 * x[2]};
}

// fixed on ymin, zero gradient on ymax, symmetry on zmin, inletOutlet on zmax (the two
// cyclic patches are merged into internal faces)
template <class T>
VolField<T> makeField(const Mesh& m, const std::function<T(const Vec3&)>& f,
                      const std::vector<double>& phi) {
    VolField<T> x("x", m);
    for (Label c = 0; c < m.nCellsWithGhosts(); ++c) x.cells[c] = f(m.C[c]);
    const BcKind kinds[6] = {BcKind::zeroGradient, BcKind::zeroGradient, BcKind::fixedValue,
                             BcKind::zeroGradient, BcKind::symmetry,     BcKind::inletOutlet};
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        x.patches[p].kind = kinds[p];
        const auto& pa = m.patches[p];
        for (Label i = 0; i < pa.size; ++i) x.patches[p].value[i] = f(m.Cf[pa.start + i]);
    }
    x.correctBoundary(&phi);
    return x;
}

// a flux of both signs, defined on the whole mesh's faces; a part takes it by global face
std::vector<double> wholeFlux(const Mesh& w) {
    std::vector<double> phi(static_cast<std::size_t>(w.nFaces()));
    for (Label f = 0; f < w.nFaces(); ++f)
        phi[f] = Vec3(std::sin(4.0 * w.Cf[f][1]), std::cos(3.0 * w.Cf[f][2]), w.Cf[f][0] - 0.5)
                     .dot(w.Sf[f]);
    return phi;
}
std::vector<double> partFlux(const Mesh& m, const std::vector<double>& phiWhole) {
    std::vector<double> phi(static_cast<std::size_t>(m.nFaces()));
    for (Label f = 0; f < m.nFaces(); ++f)
        phi[f] = (m.faceFlipped[f] ? -1.0 : 1.0) * phiWhole[m.globalFace[f]];
    return phi;
}

double norm(double v) {
    return std::abs(v);
}
double norm(const Vec3& v) {
    return v.norm();
}
double norm(const Mat3& v) {
    return v.norm();
}

// max over owned cells of |part - whole| / max |whole| (and over ranks)
template <class T>
double cellDiff(const Mesh& m, const std::vector<T>& part, const std::vector<T>& whole) {
    double d = 0, s = 0;
    for (const auto& v : whole) s = std::max(s, norm(v));
    for (Label c = 0; c < m.nCells; ++c) d = std::max(d, norm(T(part[c] - whole[m.globalCell[c]])));
    return m.comm.max(d / std::max(s, 1e-300));
}

// the same per face, with the sign of oriented quantities flipped where the part stores
// the face reversed
template <class T>
double faceDiff(const Mesh& m, const std::vector<T>& part, const std::vector<T>& whole,
                bool oriented) {
    double d = 0, s = 0;
    for (const auto& v : whole) s = std::max(s, norm(v));
    for (Label f = 0; f < m.nFaces(); ++f) {
        const double sign = oriented && m.faceFlipped[f] ? -1.0 : 1.0;
        d = std::max(d, norm(T(part[f] - sign * whole[m.globalFace[f]])));
    }
    return m.comm.max(d / std::max(s, 1e-300));
}

// the matrix applied to x, (diag + bDiag) x + sum a_N x_N - source, per owned cell
template <class T> std::vector<T> action(const FvMatrix<T>& M, const std::vector<T>& x) {
    const Mesh& m = M.A.mesh();
    std::vector<T> r(static_cast<std::size_t>(m.nCells));
    const auto H = M.H(x); // source - off-diagonal products - (bDiag - avg) x
    const auto a = M.centralCoeffs();
    for (Label c = 0; c < m.nCells; ++c) r[c] = a[c] * x[c] - H[c];
    return r;
}

struct Parts {
    mesh::Communicator world{MPI_COMM_WORLD};
    Mesh whole = box();
    Mesh part = mesh::distribute(box(), world);
    std::vector<double> phiWhole = wholeFlux(whole);
    std::vector<double> phiPart = partFlux(part, phiWhole);
    // the same fields on the whole mesh (w) and on this rank's part (p)
    ScalarField sw = makeField<double>(whole, sfun, phiWhole);
    ScalarField sp = makeField<double>(part, sfun, phiPart);
    VectorField uw = makeField<Vec3>(whole, vfun, phiWhole);
    VectorField up = makeField<Vec3>(part, vfun, phiPart);
};

Parts& parts() {
    static Parts p;
    return p;
}

constexpr double kTol = 1e-12; // round-off: the same operations in another order at most

} // namespace

TEST(OperatorsParallel, PartitionCutsThePeriodicPair) {
    auto& P = parts();
    ASSERT_EQ(P.world.size(), 3);
    std::int64_t cut = 0;
    for (const auto& cp : P.part.cyclics)
        for (Label f : cp.faces) cut += P.part.neighbour[f] >= P.part.nCells;
    EXPECT_GT(P.world.sum(cut), 0);
}

TEST(OperatorsParallel, GradientsAndLimitersEqualTheWholeMesh) {
    auto& P = parts();
    const auto &sw = P.sw, &sp = P.sp;
    const auto &uw = P.uw, &up = P.up;
    for (auto method : {GradientMethod::gauss, GradientMethod::leastSquares,
                        GradientMethod::leastSquaresWeighted})
        for (auto limiter : {GradientLimiter::none, GradientLimiter::barthJespersen,
                             GradientLimiter::venkatakrishnan}) {
            const GradientScheme gw(P.whole, method, limiter), gp(P.part, method, limiter);
            const auto a = gp(sp), b = gw(sw);
            const auto c = gp(up), d = gw(uw);
            EXPECT_LE(cellDiff(P.part, a, b), kTol) << int(method) << " " << int(limiter);
            EXPECT_LE(cellDiff(P.part, c, d), kTol) << int(method) << " " << int(limiter);
            // the ghosts hold their owners' gradients
            double g = 0;
            for (Label k = P.part.nCells; k < P.part.nCellsWithGhosts(); ++k)
                g = std::max(g, (a[k] - b[P.part.globalCell[k]]).norm());
            EXPECT_LE(g, 1e-12);
        }
}

TEST(OperatorsParallel, MatricesAndFluxesEqualTheWholeMesh) {
    auto& P = parts();
    const auto &sw = P.sw, &sp = P.sp;
    const auto &uw = P.uw, &up = P.up;
    const GradientScheme gw(P.whole, GradientMethod::leastSquares),
        gp(P.part, GradientMethod::leastSquares);
    const auto gsw = gw(sw), gsp = gp(sp);
    const auto guw = gw(uw), gup = gp(up);
    double worst = 0;
    for (auto scheme :
         {ConvectionScheme::upwind, ConvectionScheme::linear, ConvectionScheme::linearUpwind,
          ConvectionScheme::limitedLinear, ConvectionScheme::vanLeer}) {
        const auto Dw = fvm::div(P.phiWhole, sw, scheme, gsw);
        const auto Dp = fvm::div(P.phiPart, sp, scheme, gsp);
        const auto Vw = fvm::div(P.phiWhole, uw, scheme, guw);
        const auto Vp = fvm::div(P.phiPart, up, scheme, gup);
        worst = std::max({worst, cellDiff(P.part, Dp.A.diag, Dw.A.diag),
                          cellDiff(P.part, Dp.source, Dw.source),
                          cellDiff(P.part, action(Dp, sp.cells), action(Dw, sw.cells)),
                          cellDiff(P.part, action(Vp, up.cells), action(Vw, uw.cells))});
    }
    EXPECT_LE(worst, kTol) << "convection";
    std::vector<double> gammaW(static_cast<std::size_t>(P.whole.nFaces()), 0.01),
        gammaP(static_cast<std::size_t>(P.part.nFaces()), 0.01);
    const auto Lw = fvm::laplacian(gammaW, sw, gsw), Lp = fvm::laplacian(gammaP, sp, gsp);
    const auto LUw = fvm::laplacian(gammaW, uw, guw), LUp = fvm::laplacian(gammaP, up, gup);
    EXPECT_LE(cellDiff(P.part, action(Lp, sp.cells), action(Lw, sw.cells)), kTol);
    EXPECT_LE(cellDiff(P.part, action(LUp, up.cells), action(LUw, uw.cells)), kTol);
    EXPECT_LE(cellDiff(P.part, Lp.A.sumMagOffDiag(), Lw.A.sumMagOffDiag()), kTol);
    const auto ddtw = fvm::ddt(uw, uw.cells, uw.cells, TimeStep{0.1, 0.1, TimeScheme::bdf2});
    const auto ddtp = fvm::ddt(up, up.cells, up.cells, TimeStep{0.1, 0.1, TimeScheme::bdf2});
    EXPECT_LE(cellDiff(P.part, ddtp.source, ddtw.source), kTol);
    // face quantities, with the orientation of reversed processor faces
    EXPECT_LE(faceDiff(P.part, fvc::flux(up), fvc::flux(uw), true), kTol);
    EXPECT_LE(
        faceDiff(P.part, laplacianFlux(gammaP, sp, gsp), laplacianFlux(gammaW, sw, gsw), true),
        kTol);
    EXPECT_LE(faceDiff(P.part, fvc::interpolate(sp), fvc::interpolate(sw), false), kTol);
    EXPECT_LE(cellDiff(P.part, fvc::div(P.part, P.phiPart), fvc::div(P.whole, P.phiWhole)), kTol);
}

TEST(OperatorsParallel, LinearSolversGiveTheWholeMeshSolution) {
    // a diffusion-reaction system with a fixed wall: SPD, solved to 1e-13 by every solver
    auto& P = parts();
    auto setUp = [](const Mesh& m, const std::vector<double>& phi) {
        auto x = makeField<double>(m, sfun, phi);
        const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 1.0);
        auto L = fvm::laplacian(gamma, x, {});
        LduMatrix A = L.A;
        std::vector<double> b(static_cast<std::size_t>(m.nCells));
        for (Label c = 0; c < m.nCells; ++c) {
            A.diag[c] = -(A.diag[c] + L.bDiag[c]) + m.V[c];
            b[c] = -L.source[c] + m.V[c] * sfun(m.C[c]);
        }
        for (auto& v : A.upper) v = -v;
        for (auto& v : A.lower) v = -v;
        return std::pair{A, b};
    };
    const auto [Aw, bw] = setUp(P.whole, P.phiWhole);
    const auto [Ap, bp] = setUp(P.part, P.phiPart);
    for (auto [solver, pre] : {std::pair{"cg", "ic"},
                               {"bicgstab", "ilu"},
                               {"cg", "amg"},
                               {"bicgstab", "amg"},
                               {"gauss_seidel", "none"}}) {
        SolverSettings s;
        s.solver = solver;
        s.preconditioner = pre;
        s.tolerance = 1e-13;
        s.relativeTolerance = 0;
        s.maxIterations = 5000;
        std::vector<double> xw(static_cast<std::size_t>(P.whole.nCells), 0.0),
            xp(static_cast<std::size_t>(P.part.nCellsWithGhosts()), 0.0);
        const auto sw = solve(Aw, xw, bw, s);
        const auto sp = solve(Ap, xp, bp, s);
        EXPECT_TRUE(sw.converged && sp.converged) << solver << "/" << pre;
        const double d = cellDiff(P.part, xp, xw);
        if (P.world.master())
            std::printf("%s/%s: %d iterations whole, %d on 3 ranks, max difference %.1e\n", solver,
                        pre, sw.iterations, sp.iterations, d);
        EXPECT_LE(d, 1e-9) << solver << "/" << pre;
        // the solution's ghosts are current
        double g = 0;
        for (Label k = P.part.nCells; k < P.part.nCellsWithGhosts(); ++k)
            g = std::max(g, std::abs(xp[k] - xw[P.part.globalCell[k]]));
        EXPECT_LE(g, 1e-9);
    }
}
