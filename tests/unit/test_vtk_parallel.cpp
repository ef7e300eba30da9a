// ctest-mpi-ranks: 3
// Parallel VTK output: each rank writes its owned cells (faces) as a piece, rank 0 the
// .pvtu (.pvtp) and the .pvd. Read back through VTK's parallel readers, the pieces must
// reproduce the whole mesh cell for cell: as many cells, each closed, once, with the
// volume and centre of the whole mesh's cell and the field values that belong to that
// centre, and the same totals as the serial output of the whole mesh. Partitions cut
// through periodic pairs, so the cyclic processor faces are covered.
#include "../TestFiles.hpp"
#include "mesh/Decompose.hpp"
#include "mesh/generators/BoxMesh.hpp"
#include "solver/io/VtkWriter.hpp"

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>

using namespace freerun;
using namespace freerun::io;
using mesh::Communicator;
using mesh::Label;
using mesh::Mesh;
using mesh::PatchType;
using mesh::Vec3;
namespace fs = std::filesystem;

namespace {

template <class T> using Ptr = vtkSmartPointer<T>;

/// A fresh folder, emptied by rank 0 before any rank writes into it.
fs::path sharedScratch(const Communicator& world, const std::string& name) {
    const auto d = fs::path(FREERUN_BINARY_DIR) / "tests" / "scratch" / "vtk_parallel" / name;
    if (world.master()) freerun::testing::scratch("vtk_parallel/" + name);
    MPI_Barrier(world.comm());
    return d;
}

template <class Reader> auto read(const fs::path& p) {
    auto r = Ptr<Reader>::New();
    r->SetFileName(p.c_str());
    r->Update();
    return Ptr<std::remove_pointer_t<decltype(r->GetOutput())>>(r->GetOutput());
}

// x periodic, walls at y, one cell thick: the mesh of test_decompose
Mesh periodic2D() {
    mesh::BoxSpec s;
    s.cells = {12, 10, 1};
    s.twoD = true;
    s.perturbation = 0.2;
    s.patchTypes = {PatchType::cyclic, PatchType::cyclic, PatchType::wall,
                    PatchType::wall,   PatchType::empty,  PatchType::empty};
    return mesh::makeBox(s);
}

// graded, periodic in x and z (planar faces: a centroid is the same by any decomposition)
Mesh periodic3D() {
    mesh::BoxSpec s;
    s.min = Vec3(-1, 0, 0.5);
    s.max = Vec3(2, 1, 1.5);
    s.cells = {6, 5, 4};
    s.grading = {2.0, 0.5, 1.5};
    s.patchTypes = {PatchType::cyclic, PatchType::cyclic, PatchType::wall,
                    PatchType::wall,   PatchType::cyclic, PatchType::cyclic};
    return mesh::makeBox(s);
}

/// Slabs of cells along x, one per rank: in the periodic 2D box the cells next to the period
/// land on ranks 0 and 2.
std::vector<int> xSlabs(const Mesh& whole, double xmin, double xmax) {
    std::vector<int> part(static_cast<std::size_t>(whole.nCells));
    for (Label c = 0; c < whole.nCells; ++c)
        part[c] = std::min(2, static_cast<int>(3.0 * (whole.C[c].x() - xmin) / (xmax - xmin)));
    return part;
}

double scalarAt(const Vec3& x) {
    return 1.0 + x.x() + 2.0 * x.y() - 0.5 * x.z() + x.x() * x.y();
}
Vec3 vectorAt(const Vec3& x) {
    return {x.y(), -x.x() * x.z(), 0.1 + x.z() * x.z()};
}

/// The owned cells' values, and NaN for the ghosts: a ghost value written shows up.
std::vector<double> scalarWithGhosts(const Mesh& m) {
    std::vector<double> s(static_cast<std::size_t>(m.nCellsWithGhosts()),
                          std::numeric_limits<double>::quiet_NaN());
    for (Label c = 0; c < m.nCells; ++c) s[c] = scalarAt(m.C[c]);
    return s;
}
std::vector<Vec3> vectorOwned(const Mesh& m) {
    std::vector<Vec3> v;
    for (Label c = 0; c < m.nCells; ++c) v.push_back(vectorAt(m.C[c]));
    return v;
}

struct CellGeometry {
    double volume = 0;
    Vec3 centre = Vec3::Zero();
    bool closed = true; ///< every edge is used once in each direction by the cell's faces
};

/// Volume and centroid enclosed by the faces VTK reports for the cell (tetrahedra from the
/// cell's first point to a fan of each face around its vertex average); negative volume if
/// inside out.
CellGeometry geometryOf(vtkCell* cell) {
    CellGeometry g;
    Vec3 p0;
    cell->GetPoints()->GetPoint(0, p0.data());
    std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
    for (int f = 0; f < cell->GetNumberOfFaces(); ++f) {
        vtkCell* face = cell->GetFace(f);
        const vtkIdType n = face->GetNumberOfPoints();
        std::vector<Vec3> p(static_cast<std::size_t>(n));
        Vec3 c = Vec3::Zero();
        for (vtkIdType k = 0; k < n; ++k) {
            face->GetPoints()->GetPoint(k, p[static_cast<std::size_t>(k)].data());
            c += p[static_cast<std::size_t>(k)];
            ++edges[{face->GetPointId(k), face->GetPointId((k + 1) % n)}];
        }
        c /= static_cast<double>(n);
        for (std::size_t k = 0; k < p.size(); ++k) {
            const Vec3& a = p[k];
            const Vec3& b = p[(k + 1) % p.size()];
            const double v = (c - p0).dot((a - p0).cross(b - p0)) / 6.0;
            g.volume += v;
            g.centre += v * (p0 + c + a + b) / 4.0;
        }
    }
    g.centre /= g.volume;
    for (const auto& [e, count] : edges) {
        const auto back = edges.find({e.second, e.first});
        if (count != 1 || back == edges.end() || back->second != 1) g.closed = false;
    }
    return g;
}

struct Polygon {
    Vec3 areaVector = Vec3::Zero(); ///< by the right-hand rule on the point order
    Vec3 centre = Vec3::Zero();
};

Polygon polygonOf(vtkCell* poly) {
    const vtkIdType n = poly->GetNumberOfPoints();
    std::vector<Vec3> p(static_cast<std::size_t>(n));
    Vec3 c = Vec3::Zero();
    for (vtkIdType k = 0; k < n; ++k) {
        poly->GetPoints()->GetPoint(k, p[static_cast<std::size_t>(k)].data());
        c += p[static_cast<std::size_t>(k)];
    }
    c /= static_cast<double>(n);
    Polygon g;
    double area = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Vec3 s = 0.5 * (p[k] - c).cross(p[(k + 1) % p.size()] - c);
        g.areaVector += s;
        area += s.norm(); // planar, convex faces: the triangles all face one way
        g.centre += s.norm() * (c + p[k] + p[(k + 1) % p.size()]) / 3.0;
    }
    g.centre /= area;
    return g;
}

struct Collection {
    std::vector<double> times;
    std::vector<std::string> files;
};

Collection readPvd(const fs::path& p) {
    auto parser = Ptr<vtkXMLDataParser>::New();
    parser->SetFileName(p.c_str());
    Collection c;
    if (!parser->Parse()) return c;
    vtkXMLDataElement* coll = parser->GetRootElement()->FindNestedElementWithName("Collection");
    for (int k = 0; coll && k < coll->GetNumberOfNestedElements(); ++k) {
        double t = -1;
        coll->GetNestedElement(k)->GetScalarAttribute("timestep", t);
        c.times.push_back(t);
        c.files.emplace_back(coll->GetNestedElement(k)->GetAttribute("file"));
    }
    return c;
}

/// What a summary file declares: the piece sources, and name -> components of PCellData.
struct Summary {
    std::string type;
    std::vector<std::string> sources;
    std::map<std::string, int> cellArrays;
    std::string pointsType;
};

Summary readSummary(const fs::path& p) {
    auto parser = Ptr<vtkXMLDataParser>::New();
    parser->SetFileName(p.c_str());
    Summary s;
    if (!parser->Parse()) return s;
    vtkXMLDataElement* root = parser->GetRootElement();
    s.type = root->GetAttribute("type");
    vtkXMLDataElement* data = root->GetNestedElement(0);
    for (int k = 0; k < data->GetNumberOfNestedElements(); ++k) {
        vtkXMLDataElement* e = data->GetNestedElement(k);
        const std::string name = e->GetName();
        if (name == "Piece") s.sources.emplace_back(e->GetAttribute("Source"));
        if (name == "PCellData")
            for (int j = 0; j < e->GetNumberOfNestedElements(); ++j) {
                int nc = 1;
                e->GetNestedElement(j)->GetScalarAttribute("NumberOfComponents", nc);
                s.cellArrays[e->GetNestedElement(j)->GetAttribute("Name")] = nc;
            }
        if (name == "PPoints") s.pointsType = e->GetNestedElement(0)->GetAttribute("type");
    }
    return s;
}

void expectNoTemporaries(const fs::path& d) {
    for (const auto& e : fs::recursive_directory_iterator(d))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

/// Every rank's value of `v`, on rank 0.
std::vector<int> gather(const Communicator& world, int v) {
    std::vector<int> all(static_cast<std::size_t>(world.size()));
    MPI_Gather(&v, 1, MPI_INT, all.data(), 1, MPI_INT, 0, world.comm());
    return all;
}

/// Totals of a volume file that must not depend on how the mesh was split.
struct VolumeTotals {
    double volume = 0, scalarSum = 0;
};

/// Checks every cell of `g` against the whole mesh: closed, the expected type, matched to
/// exactly one whole-mesh cell by its centroid, with that cell's volume, and with the field
/// values of that centre (`scalarName` scalar and "U" vector, when present).
VolumeTotals checkCells(const Mesh& whole, vtkUnstructuredGrid* g, int expectType,
                        const std::string& scalarName, bool hasVector) {
    VolumeTotals totals;
    EXPECT_EQ(g->GetNumberOfCells(), whole.nCells);
    vtkDataArray* s = g->GetCellData()->GetArray(scalarName.c_str());
    vtkDataArray* u = g->GetCellData()->GetArray("U");
    EXPECT_NE(s, nullptr);
    if (hasVector) {
        EXPECT_NE(u, nullptr);
        if (u) {
            EXPECT_EQ(u->GetNumberOfComponents(), 3);
        }
    }
    std::vector<int> matched(static_cast<std::size_t>(whole.nCells), 0);
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
        EXPECT_EQ(g->GetCellType(c), expectType) << "cell " << c;
        const CellGeometry geo = geometryOf(g->GetCell(c));
        EXPECT_TRUE(geo.closed) << "cell " << c;
        totals.volume += geo.volume;
        // the whole mesh's cell with this centre (brute force: 120 cells)
        Label best = -1;
        double dist = 1e300;
        for (Label w = 0; w < whole.nCells; ++w)
            if ((whole.C[w] - geo.centre).norm() < dist) {
                dist = (whole.C[w] - geo.centre).norm();
                best = w;
            }
        // centres are apart by far more than rounding: 1e-12 tells them apart
        EXPECT_LT(dist, 1e-12) << "cell " << c;
        if (best < 0) { // no centre at all (NaN): nothing to compare with
            ADD_FAILURE() << "cell " << c << " has no centre";
            continue;
        }
        ++matched[static_cast<std::size_t>(best)];
        EXPECT_NEAR(geo.volume, whole.V[best], 1e-13 * whole.V[best]) << "cell " << c;
        if (s) {
            EXPECT_NEAR(s->GetTuple1(c), scalarAt(geo.centre), 1e-12) << "cell " << c;
            totals.scalarSum += s->GetTuple1(c);
        }
        if (hasVector && u && u->GetNumberOfComponents() == 3) {
            const double* t = u->GetTuple3(c);
            EXPECT_LT((Vec3(t[0], t[1], t[2]) - vectorAt(geo.centre)).norm(), 1e-12)
                << "cell " << c;
        }
    }
    for (Label w = 0; w < whole.nCells; ++w)
        EXPECT_EQ(matched[static_cast<std::size_t>(w)], 1) << "whole-mesh cell " << w;
    return totals;
}

/// Each piece holds exactly the points its cells use, and as many cells as its rank owns.
void checkPieces(const fs::path& d, const std::string& stem, const std::vector<int>& nCells) {
    for (std::size_t r = 0; r < nCells.size(); ++r) {
        const fs::path piece = d / stem / (stem + "_" + std::to_string(r) + ".vtu");
        ASSERT_TRUE(fs::exists(piece)) << piece;
        const auto g = read<vtkXMLUnstructuredGridReader>(piece);
        EXPECT_EQ(g->GetNumberOfCells(), nCells[r]) << piece;
        std::set<vtkIdType> used;
        auto ids = Ptr<vtkIdList>::New();
        for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
            g->GetCellPoints(c, ids);
            for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) used.insert(ids->GetId(k));
        }
        EXPECT_EQ(static_cast<vtkIdType>(used.size()), g->GetNumberOfPoints()) << piece;
    }
}

/// Writes the distributed mesh `m` and the whole mesh (serially, rank 0) as two steps of a
/// series each, and checks the parallel files against the whole mesh and the serial files.
void checkDistributedCells(const Communicator& world, const Mesh& whole, const Mesh& m,
                           const std::string& name) {
    const fs::path d = sharedScratch(world, name);
    const auto s = scalarWithGhosts(m); // nCellsWithGhosts values
    const auto u = vectorOwned(m);      // nCells values
    VtkSeries series(d, "fields");
    series.writeCells(m, 0.5, 0, {{"f", s, {}}, {"U", {}, u}});
    series.writeCells(m, 1.25, 10, {{"f", s, {}}, {"U", {}, u}});
    // every rank keeps the steps (an ASSERT here could leave a rank out of the gather)
    EXPECT_EQ(series.steps().size(), 2u);
    EXPECT_EQ(series.steps().back().file, "fields_10.pvtu");
    const auto owned = gather(world, m.nCells);
    if (!world.master()) return;

    const fs::path ds = d / "serial";
    VtkSeries serial(ds, "fields");
    const auto ws = scalarWithGhosts(whole);
    const auto wu = vectorOwned(whole);
    serial.writeCells(whole, 0.5, 0, {{"f", ws, {}}, {"U", {}, wu}});
    ASSERT_TRUE(fs::exists(ds / "fields_0.vtu"));
    const auto reference = checkCells(
        whole, read<vtkXMLUnstructuredGridReader>(ds / "fields_0.vtu"), VTK_HEXAHEDRON, "f", true);

    for (const char* stem : {"fields_0", "fields_10"}) {
        SCOPED_TRACE(stem);
        const auto g = read<vtkXMLPUnstructuredGridReader>(d / (std::string(stem) + ".pvtu"));
        // periodic cells stay hexahedra: the cyclic faces close them from both sides
        const auto totals = checkCells(whole, g, VTK_HEXAHEDRON, "f", true);
        EXPECT_NEAR(totals.volume, whole.totalVolume(), 1e-13);
        EXPECT_NEAR(totals.volume, reference.volume, 1e-13);
        EXPECT_NEAR(totals.scalarSum, reference.scalarSum, 1e-11);
        vtkDataArray* tv = g->GetFieldData()->GetArray("TimeValue");
        ASSERT_NE(tv, nullptr);
        EXPECT_EQ(tv->GetTuple1(0), std::string(stem) == "fields_0" ? 0.5 : 1.25);
        checkPieces(d, stem, owned);

        const Summary sum = readSummary(d / (std::string(stem) + ".pvtu"));
        EXPECT_EQ(sum.type, "PUnstructuredGrid");
        EXPECT_EQ(sum.sources,
                  (std::vector<std::string>{std::string(stem) + "/" + stem + "_0.vtu",
                                            std::string(stem) + "/" + stem + "_1.vtu",
                                            std::string(stem) + "/" + stem + "_2.vtu"}));
        EXPECT_EQ(sum.cellArrays, (std::map<std::string, int>{{"f", 1}, {"U", 3}}));
        EXPECT_EQ(sum.pointsType, "Float64");
    }
    const Collection pvd = readPvd(d / "fields.pvd");
    EXPECT_EQ(pvd.times, (std::vector<double>{0.5, 1.25}));
    EXPECT_EQ(pvd.files, (std::vector<std::string>{"fields_0.pvtu", "fields_10.pvtu"}));
    expectNoTemporaries(d);
}

std::int64_t periodicProcessorFaces(const Communicator& world, const Mesh& m) {
    std::int64_t n = 0;
    for (const auto& cp : m.cyclics)
        for (Label f : cp.faces) n += m.neighbour[f] >= m.nCells;
    return world.sum(n);
}

} // namespace

TEST(VtkParallel, Periodic2DBoxCutThroughThePeriod) {
    const Communicator world(MPI_COMM_WORLD);
    ASSERT_EQ(world.size(), 3);
    const Mesh whole = periodic2D();
    const Mesh m = mesh::extractPart(whole, xSlabs(whole, 0.0, 1.0), world);
    ASSERT_GT(periodicProcessorFaces(world, m), 0) << "the test would not cover cyclic cuts";
    checkDistributedCells(world, whole, m, "periodic2d_slabs");
}

TEST(VtkParallel, Periodic2DBoxMetis) {
    const Communicator world(MPI_COMM_WORLD);
    checkDistributedCells(world, periodic2D(), mesh::distribute(periodic2D(), world),
                          "periodic2d_metis");
}

TEST(VtkParallel, Periodic3DBoxMetis) {
    const Communicator world(MPI_COMM_WORLD);
    const Mesh whole = periodic3D();
    const Mesh m = mesh::distribute(periodic3D(), world);
    EXPECT_GT(periodicProcessorFaces(world, m), 0) << "the test would not cover cyclic cuts";
    checkDistributedCells(world, whole, m, "periodic3d_metis");
}

// z slabs cut the z period of the 3D box; every cell as a VTK_POLYHEDRON exercises the
// renumbering of the face streams to the piece's own points
TEST(VtkParallel, MeshFileOfPolyhedraThroughZSlabs) {
    const Communicator world(MPI_COMM_WORLD);
    const fs::path d = sharedScratch(world, "mesh_poly");
    const Mesh whole = periodic3D();
    std::vector<int> part(static_cast<std::size_t>(whole.nCells));
    for (Label c = 0; c < whole.nCells; ++c)
        part[c] = std::min(2, static_cast<int>(3.0 * (whole.C[c].z() - 0.5)));
    const Mesh m = mesh::extractPart(whole, part, world);
    ASSERT_GT(periodicProcessorFaces(world, m), 0);
    VtkOptions o;
    o.nativeCellTypes = false;
    const auto s = scalarWithGhosts(m);
    const fs::path file = writeMeshVtu(m, d / "mesh.vtu", {{"f", s, {}}}, o);
    EXPECT_EQ(file, d / "mesh.pvtu");
    const auto owned = gather(world, m.nCells);
    if (!world.master()) return;
    EXPECT_FALSE(fs::exists(d / "mesh.vtu"));
    const auto g = read<vtkXMLPUnstructuredGridReader>(file);
    const auto totals = checkCells(whole, g, VTK_POLYHEDRON, "f", false);
    EXPECT_NEAR(totals.volume, whole.totalVolume(), 1e-13);
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
        EXPECT_EQ(g->GetCell(c)->GetNumberOfFaces(), 6);
    checkPieces(d, "mesh", owned);
    expectNoTemporaries(d);
}

namespace {

double faceScalarAt(const Vec3& x) {
    return 2.0 + x.x() - x.y() * x.x() + 0.25 * x.z();
}

struct SurfaceTotals {
    vtkIdType faces = 0;
    double weighted = 0; ///< sum of p * area
};

/// Every polygon of `pd`: "p" is the value at its centroid, "wallShearStress" (here the face
/// area vector) is the area vector of its point order, "patch" one of `patches`.
SurfaceTotals checkPolygons(vtkPolyData* pd, const std::map<int, Label>& patches) {
    SurfaceTotals totals;
    totals.faces = pd->GetNumberOfPolys();
    vtkDataArray* p = pd->GetCellData()->GetArray("p");
    vtkDataArray* tau = pd->GetCellData()->GetArray("wallShearStress");
    vtkDataArray* patch = pd->GetCellData()->GetArray("patch");
    EXPECT_NE(p, nullptr);
    EXPECT_NE(tau, nullptr);
    EXPECT_NE(patch, nullptr);
    if (!p || !tau || !patch) return totals;
    EXPECT_EQ(tau->GetNumberOfComponents(), 3);
    std::map<int, Label> count;
    for (vtkIdType k = 0; k < pd->GetNumberOfPolys(); ++k) {
        const Polygon g = polygonOf(pd->GetCell(k));
        EXPECT_NEAR(p->GetTuple1(k), faceScalarAt(g.centre), 1e-12) << "face " << k;
        if (tau->GetNumberOfComponents() == 3) {
            const double* t = tau->GetTuple3(k);
            EXPECT_LT((Vec3(t[0], t[1], t[2]) - g.areaVector).norm(), 1e-14) << "face " << k;
        }
        ++count[static_cast<int>(patch->GetTuple1(k))];
        totals.weighted += p->GetTuple1(k) * g.areaVector.norm();
    }
    EXPECT_EQ(count, patches);
    return totals;
}

/// Per local face of `patches`: p at the face centre, the area vector as wall shear.
void surfaceFields(const Mesh& m, const std::vector<int>& patches, std::vector<double>& p,
                   std::vector<Vec3>& tau) {
    for (int q : patches) {
        const auto& pa = m.patches[static_cast<std::size_t>(q)];
        for (Label f = pa.start; f < pa.start + pa.size; ++f) {
            p.push_back(faceScalarAt(m.Cf[f]));
            tau.push_back(m.Sf[f]);
        }
    }
}

} // namespace

TEST(VtkParallel, WallSurfacesOfThePeriodic2DBox) {
    const Communicator world(MPI_COMM_WORLD);
    const fs::path d = sharedScratch(world, "surfaces2d");
    const Mesh whole = periodic2D();
    const Mesh m = mesh::distribute(periodic2D(), world);
    const std::vector<int> walls{m.patchIndex("ymin"), m.patchIndex("ymax")};
    std::vector<double> p;
    std::vector<Vec3> tau;
    surfaceFields(m, walls, p, tau);
    VtkSeries series(d, "surfaces");
    series.writeSurfaces(m, 0.25, 0, walls, {{"p", p, {}}, {"wallShearStress", {}, tau}});
    series.writeSurfaces(m, 0.5, 1, walls, {{"p", p, {}}, {"wallShearStress", {}, tau}});
    if (!world.master()) return;

    std::vector<double> wp;
    std::vector<Vec3> wtau;
    surfaceFields(whole, walls, wp, wtau);
    VtkSeries serial(d / "serial", "surfaces");
    serial.writeSurfaces(whole, 0.25, 0, walls, {{"p", wp, {}}, {"wallShearStress", {}, wtau}});
    const std::map<int, Label> sizes{{walls[0], whole.patches[walls[0]].size},
                                     {walls[1], whole.patches[walls[1]].size}};
    const auto reference =
        checkPolygons(read<vtkXMLPolyDataReader>(d / "serial" / "surfaces_0.vtp"), sizes);
    double exact = 0;
    for (int q : walls)
        for (Label f = whole.patches[q].start; f < whole.patches[q].start + whole.patches[q].size;
             ++f)
            exact += faceScalarAt(whole.Cf[f]) * whole.magSf[f];

    for (const char* stem : {"surfaces_0", "surfaces_1"}) {
        SCOPED_TRACE(stem);
        const auto pd = read<vtkXMLPPolyDataReader>(d / (std::string(stem) + ".pvtp"));
        const auto totals = checkPolygons(pd, sizes);
        EXPECT_EQ(totals.faces, reference.faces);
        EXPECT_NEAR(totals.weighted, reference.weighted, 1e-12);
        EXPECT_NEAR(totals.weighted, exact, 1e-12);
        const Summary sum = readSummary(d / (std::string(stem) + ".pvtp"));
        EXPECT_EQ(sum.type, "PPolyData");
        EXPECT_EQ(sum.sources.size(), 3u);
        EXPECT_EQ(sum.sources[2], std::string(stem) + "/" + stem + "_2.vtp");
        EXPECT_EQ(sum.cellArrays,
                  (std::map<std::string, int>{{"patch", 1}, {"p", 1}, {"wallShearStress", 3}}));
    }
    const Collection pvd = readPvd(d / "surfaces.pvd");
    EXPECT_EQ(pvd.times, (std::vector<double>{0.25, 0.5}));
    EXPECT_EQ(pvd.files, (std::vector<std::string>{"surfaces_0.pvtp", "surfaces_1.pvtp"}));
    expectNoTemporaries(d);
}

// x slabs of a 3D box: only rank 2 has faces on xmax, so rank 0 (which writes the summary)
// has an empty piece and no values to tell the vector field from a scalar
TEST(VtkParallel, SurfacePiecesMayBeEmpty) {
    const Communicator world(MPI_COMM_WORLD);
    const fs::path d = sharedScratch(world, "surfaces_empty");
    mesh::BoxSpec spec;
    spec.cells = {6, 3, 2};
    spec.patchTypes = {PatchType::wall,  PatchType::wall,  PatchType::patch,
                       PatchType::patch, PatchType::patch, PatchType::patch};
    const Mesh whole = mesh::makeBox(spec);
    const Mesh m = mesh::extractPart(whole, xSlabs(whole, 0.0, 1.0), world);
    const std::vector<int> xmax{m.patchIndex("xmax")};
    std::vector<double> p;
    std::vector<Vec3> tau;
    surfaceFields(m, xmax, p, tau);
    const auto faces = gather(world, static_cast<int>(p.size()));
    VtkSeries series(d, "surfaces");
    series.writeSurfaces(m, 1.0, 0, xmax, {{"p", p, {}}, {"wallShearStress", {}, tau}});
    if (!world.master()) return;
    EXPECT_EQ(faces, (std::vector<int>{0, 0, whole.patches[xmax[0]].size}));
    const auto pd = read<vtkXMLPPolyDataReader>(d / "surfaces_0.pvtp");
    const auto totals = checkPolygons(pd, {{xmax[0], whole.patches[xmax[0]].size}});
    EXPECT_NEAR(totals.weighted, faceScalarAt(Vec3(1.0, 0.5, 0.5)) * 1.0, 1e-12);
    const Summary sum = readSummary(d / "surfaces_0.pvtp");
    EXPECT_EQ(sum.cellArrays,
              (std::map<std::string, int>{{"patch", 1}, {"p", 1}, {"wallShearStress", 3}}));
    for (int r = 0; r < 2; ++r)
        EXPECT_EQ(read<vtkXMLPolyDataReader>(d / "surfaces_0" /
                                             ("surfaces_0_" + std::to_string(r) + ".vtp"))
                      ->GetNumberOfPolys(),
                  0);
}

// a failure on one rank (here a field of the wrong size on rank 1) throws on every rank,
// and no summary names the missing piece; a restart continues the collection
TEST(VtkParallel, OneRankFailingFailsAllAndRestartContinues) {
    const Communicator world(MPI_COMM_WORLD);
    const fs::path d = sharedScratch(world, "failure");
    const Mesh m = mesh::distribute(periodic2D(), world);
    const auto s = scalarWithGhosts(m);
    const std::vector<double> wrong(static_cast<std::size_t>(world.rank() == 1 ? 3 : m.nCells),
                                    1.0);
    VtkSeries series(d, "fields");
    series.writeCells(m, 0.5, 0, {{"f", s, {}}});
    try {
        series.writeCells(m, 0.75, 1, {{"f", wrong, {}}});
        ADD_FAILURE() << "no exception on rank " << world.rank();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("rank 1 of 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'f'"), std::string::npos) << e.what();
    }
    EXPECT_EQ(series.steps().size(), 1u);
    series.writeCells(m, 1.0, 2, {{"f", s, {}}});
    MPI_Barrier(world.comm());
    if (world.master()) {
        EXPECT_FALSE(fs::exists(d / "fields_1.pvtu"));
        EXPECT_FALSE(fs::exists(d / "fields_1" / "fields_1_1.vtu"));
        EXPECT_EQ(readPvd(d / "fields.pvd").files,
                  (std::vector<std::string>{"fields_0.pvtu", "fields_2.pvtu"}));
    }

    VtkSeries restarted(d, "fields");
    restarted.resume(0.7, world);
    ASSERT_EQ(restarted.steps().size(), 1u); // every rank got rank 0's steps
    EXPECT_EQ(restarted.steps()[0].file, "fields_0.pvtu");
    EXPECT_EQ(restarted.steps()[0].time, 0.5);
    restarted.writeCells(m, 0.9, 3, {{"f", s, {}}});
    MPI_Barrier(world.comm());
    if (world.master()) {
        const Collection pvd = readPvd(d / "fields.pvd");
        EXPECT_EQ(pvd.times, (std::vector<double>{0.5, 0.9}));
        EXPECT_EQ(pvd.files, (std::vector<std::string>{"fields_0.pvtu", "fields_3.pvtu"}));
        expectNoTemporaries(d);
    }
}
