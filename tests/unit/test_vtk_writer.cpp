#include "../TestFiles.hpp"
#include "mesh/MeshBuilder.hpp"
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
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <unistd.h>

using namespace freerun;
using namespace freerun::io;
using mesh::Label;
using mesh::Mesh;
using mesh::Vec3;
namespace fs = std::filesystem;

namespace {

fs::path scratchDir(const std::string& name) {
    return freerun::testing::scratch("vtk/" + name);
}

vtkSmartPointer<vtkUnstructuredGrid> readVtu(const fs::path& p) {
    auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    r->SetFileName(p.c_str());
    r->Update();
    return r->GetOutput();
}

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& p) {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(p.c_str());
    r->Update();
    return r->GetOutput();
}

/// Volume enclosed by the faces VTK itself reports for the cell (divergence theorem over a
/// fan triangulation of each face around its vertex average). Negative if inside out.
double vtkCellVolume(vtkCell* cell) {
    double vol = 0;
    for (int f = 0; f < cell->GetNumberOfFaces(); ++f) {
        vtkCell* face = cell->GetFace(f);
        const vtkIdType n = face->GetNumberOfPoints();
        std::vector<Vec3> p(static_cast<std::size_t>(n));
        Vec3 c = Vec3::Zero();
        for (vtkIdType k = 0; k < n; ++k) {
            face->GetPoints()->GetPoint(k, p[static_cast<std::size_t>(k)].data());
            c += p[static_cast<std::size_t>(k)];
        }
        c /= static_cast<double>(n);
        for (std::size_t k = 0; k < p.size(); ++k) {
            const Vec3& a = p[k];
            const Vec3& b = p[(k + 1) % p.size()];
            vol += c.dot(a.cross(b)) / 6.0; // tetrahedron (origin, c, a, b)
        }
    }
    return vol;
}

/// The point ids of each mesh cell (non-periodic meshes), sorted.
std::vector<std::vector<Label>> cellPointSets(const Mesh& m) {
    std::vector<std::set<Label>> s(static_cast<std::size_t>(m.nCells));
    for (Label f = 0; f < m.nFaces(); ++f) {
        for (Label p : m.face(f)) s[m.owner[f]].insert(p);
        if (f < m.nInternalFaces())
            for (Label p : m.face(f)) s[m.neighbour[f]].insert(p);
    }
    std::vector<std::vector<Label>> out;
    for (const auto& x : s) out.emplace_back(x.begin(), x.end());
    return out;
}

std::vector<Label> vtkCellPoints(vtkUnstructuredGrid* g, vtkIdType c) {
    auto ids = vtkSmartPointer<vtkIdList>::New();
    g->GetCellPoints(c, ids);
    std::vector<Label> v;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        v.push_back(static_cast<Label>(ids->GetId(k)));
    std::sort(v.begin(), v.end());
    return v;
}

struct Collection {
    std::vector<double> times;
    std::vector<std::string> files;
};

Collection readPvd(const fs::path& p) {
    auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
    parser->SetFileName(p.c_str());
    Collection c;
    if (!parser->Parse()) return c;
    vtkXMLDataElement* root = parser->GetRootElement();
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
    if (!coll) return c;
    for (int k = 0; k < coll->GetNumberOfNestedElements(); ++k) {
        vtkXMLDataElement* e = coll->GetNestedElement(k);
        EXPECT_STREQ(e->GetName(), "DataSet");
        double t = -1;
        e->GetScalarAttribute("timestep", t);
        c.times.push_back(t);
        c.files.emplace_back(e->GetAttribute("file"));
    }
    return c;
}

void expectNoTemporaries(const fs::path& d) {
    for (const auto& e : fs::directory_iterator(d))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

Mesh gradedBox() {
    mesh::BoxSpec s;
    s.min = Vec3(-1, 0, 0.5);
    s.max = Vec3(2, 1, 1.25);
    s.cells = {4, 3, 2};
    s.grading = {2.0, 0.5, 1.5};
    return mesh::makeBox(s);
}

/// Disconnected cells of every kind: tet, pyramid, prism, hex, and two polyhedra (a cube
/// with its top split into two triangles; a pentagonal prism).
Mesh mixedCells() {
    std::vector<Vec3> pts;
    auto add = [&](Vec3 p) {
        pts.push_back(p);
        return static_cast<Label>(pts.size() - 1);
    };
    using L = std::vector<Label>;
    L tet{add({0, 0, 0}), add({1, 0, 0}), add({0, 1, 0}), add({0, 0, 1})};
    const Vec3 o1(3, 0, 0);
    L pyr{add(o1 + Vec3(0, 0, 0)), add(o1 + Vec3(1, 0, 0)), add(o1 + Vec3(1, 1, 0)),
          add(o1 + Vec3(0, 1, 0)), add(o1 + Vec3(0.5, 0.5, 1))};
    const Vec3 o2(6, 0, 0);
    L pri{add(o2 + Vec3(0, 0, 0)), add(o2 + Vec3(1, 0, 0)), add(o2 + Vec3(0, 1, 0)),
          add(o2 + Vec3(0, 0, 2)), add(o2 + Vec3(1, 0, 2)), add(o2 + Vec3(0, 1, 2))};
    const Vec3 o3(9, 0, 0);
    L hex;
    for (Vec3 q : {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
                   Vec3(2, 0, 1), Vec3(2, 1, 1), Vec3(0, 1, 1)})
        hex.push_back(add(o3 + q));
    const Vec3 o4(0, 4, 0);
    L cube;
    for (Vec3 q : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
                   Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)})
        cube.push_back(add(o4 + q));
    const Vec3 o5(4, 4, 0);
    L pent;
    for (int layer = 0; layer < 2; ++layer)
        for (int k = 0; k < 5; ++k) {
            const double a = 2 * M_PI * k / 5;
            pent.push_back(add(o5 + Vec3(std::cos(a), std::sin(a), 0.7 * layer)));
        }

    mesh::MeshBuilder b(pts);
    b.setDefaultPatch("walls", mesh::PatchType::wall);
    b.addCell(mesh::CellShape::tetrahedron, tet);
    b.addCell(mesh::CellShape::pyramid, pyr);
    b.addCell(mesh::CellShape::prism, pri);
    b.addCell(mesh::CellShape::hexahedron, hex);
    const auto& c = cube;
    b.addPolyhedron({{c[0], c[3], c[2], c[1]},
                     {c[0], c[1], c[5], c[4]},
                     {c[1], c[2], c[6], c[5]},
                     {c[2], c[3], c[7], c[6]},
                     {c[3], c[0], c[4], c[7]},
                     {c[4], c[5], c[6]},
                     {c[4], c[6], c[7]}});
    std::vector<std::vector<Label>> pf{{pent[0], pent[1], pent[2], pent[3], pent[4]},
                                       {pent[5], pent[6], pent[7], pent[8], pent[9]}};
    for (int k = 0; k < 5; ++k)
        pf.push_back({pent[k], pent[(k + 1) % 5], pent[5 + (k + 1) % 5], pent[5 + k]});
    b.addPolyhedron(pf);
    return b.build();
}

std::vector<double> xCentres(const Mesh& m) {
    std::vector<double> x;
    for (const auto& c : m.C) x.push_back(c.x());
    return x;
}

std::vector<Vec3> velocity(const Mesh& m, double t) {
    std::vector<Vec3> u;
    for (const auto& c : m.C) u.emplace_back(c.y() * t, -c.x(), 0.1 + c.z() * c.z());
    return u;
}

/// Cell arrays match exactly (binary output), types and geometry as VTK sees them.
void checkVolumeFile(const Mesh& m, vtkUnstructuredGrid* g, const std::vector<int>& expectTypes,
                     bool checkPointSets) {
    ASSERT_EQ(g->GetNumberOfCells(), m.nCells);
    ASSERT_EQ(g->GetNumberOfPoints(), static_cast<vtkIdType>(m.points.size()));
    for (std::size_t p = 0; p < m.points.size(); ++p) {
        double x[3];
        g->GetPoint(static_cast<vtkIdType>(p), x);
        EXPECT_EQ(Vec3(x[0], x[1], x[2]), m.points[p]);
    }
    const auto sets = checkPointSets ? cellPointSets(m) : std::vector<std::vector<Label>>{};
    for (Label c = 0; c < m.nCells; ++c) {
        EXPECT_EQ(g->GetCellType(c), expectTypes[static_cast<std::size_t>(c)]) << "cell " << c;
        // volume from VTK's own faces: wrong point order or inward faces change it
        EXPECT_NEAR(vtkCellVolume(g->GetCell(c)), m.V[c], 1e-12 * m.V[c]) << "cell " << c;
        if (checkPointSets) {
            EXPECT_EQ(vtkCellPoints(g, c), sets[static_cast<std::size_t>(c)]);
        }
        double bounds[6];
        g->GetCell(c)->GetBounds(bounds);
        for (int a = 0; a < 3; ++a) {
            EXPECT_LT(bounds[2 * a], m.C[c][a]);
            EXPECT_GT(bounds[2 * a + 1], m.C[c][a]);
        }
    }
}

bool pythonHasVtk() {
    return std::system("/usr/bin/python3 -c 'import vtk' > /dev/null 2>&1") == 0;
}

} // namespace

TEST(VtkWriter, CellSeriesRoundTripsThroughVtkReader) {
    const fs::path d = scratchDir("vtk_cells");
    const Mesh m = gradedBox();
    VtkSeries series(d, "fields");
    const auto x = xCentres(m);
    const auto u0 = velocity(m, 0.5), u1 = velocity(m, 1.25);
    series.writeCells(m, 0.5, 0, {{"x", x, {}}, {"U", {}, u0}, {"volume", m.V, {}}});
    series.writeCells(m, 1.25, 10, {{"x", x, {}}, {"U", {}, u1}, {"volume", m.V, {}}});

    for (int step : {0, 10}) {
        const auto g = readVtu(d / ("fields_" + std::to_string(step) + ".vtu"));
        checkVolumeFile(m, g, std::vector<int>(static_cast<std::size_t>(m.nCells), VTK_HEXAHEDRON),
                        true);
        vtkDataArray* ax = g->GetCellData()->GetArray("x");
        vtkDataArray* au = g->GetCellData()->GetArray("U");
        ASSERT_NE(ax, nullptr);
        ASSERT_NE(au, nullptr);
        ASSERT_EQ(au->GetNumberOfComponents(), 3);
        const auto& u = step == 0 ? u0 : u1;
        for (Label c = 0; c < m.nCells; ++c) {
            EXPECT_NEAR(ax->GetTuple1(c), m.C[c].x(), 1e-12);
            const double* t = au->GetTuple3(c);
            EXPECT_NEAR((Vec3(t[0], t[1], t[2]) - u[static_cast<std::size_t>(c)]).norm(), 0, 1e-12);
        }
        vtkDataArray* tv = g->GetFieldData()->GetArray("TimeValue");
        ASSERT_NE(tv, nullptr);
        EXPECT_EQ(tv->GetTuple1(0), step == 0 ? 0.5 : 1.25);
    }

    Collection pvd = readPvd(d / "fields.pvd");
    EXPECT_EQ(pvd.times, (std::vector<double>{0.5, 1.25}));
    EXPECT_EQ(pvd.files, (std::vector<std::string>{"fields_0.vtu", "fields_10.vtu"}));
    ASSERT_EQ(series.steps().size(), 2u);

    // writing an index again replaces its entry instead of listing it twice
    series.writeCells(m, 1.3, 10, {{"x", x, {}}});
    pvd = readPvd(d / "fields.pvd");
    EXPECT_EQ(pvd.times, (std::vector<double>{0.5, 1.3}));

    // a restarted run keeps the earlier steps up to its restart time
    VtkSeries restarted(d, "fields");
    restarted.resume(0.7);
    ASSERT_EQ(restarted.steps().size(), 1u);
    restarted.writeCells(m, 0.9, 11, {{"x", x, {}}});
    pvd = readPvd(d / "fields.pvd");
    EXPECT_EQ(pvd.times, (std::vector<double>{0.5, 0.9}));
    EXPECT_EQ(pvd.files, (std::vector<std::string>{"fields_0.vtu", "fields_11.vtu"}));
    expectNoTemporaries(d);
}

TEST(VtkWriter, PolyhedronPathGivesTheSameCells) {
    const fs::path d = scratchDir("vtk_poly");
    const Mesh m = gradedBox();
    VtkOptions o;
    o.nativeCellTypes = false;
    o.compression = VtkCompression::lz4;
    writeMeshVtu(m, d / "mesh.vtu", {{"volume", m.V, {}}}, o);
    const auto g = readVtu(d / "mesh.vtu");
    checkVolumeFile(m, g, std::vector<int>(static_cast<std::size_t>(m.nCells), VTK_POLYHEDRON),
                    true);
    for (Label c = 0; c < m.nCells; ++c) EXPECT_EQ(g->GetCell(c)->GetNumberOfFaces(), 6);
    expectNoTemporaries(d);
}

TEST(VtkWriter, MixedCellShapesMapToNativeTypesOrPolyhedra) {
    const fs::path d = scratchDir("vtk_mixed");
    const Mesh m = mixedCells();
    ASSERT_EQ(m.nCells, 6);
    writeMeshVtu(m, d / "mixed.vtu", {{"volume", m.V, {}}});
    const auto g = readVtu(d / "mixed.vtu");
    checkVolumeFile(
        m, g, {VTK_TETRA, VTK_PYRAMID, VTK_WEDGE, VTK_HEXAHEDRON, VTK_POLYHEDRON, VTK_POLYHEDRON},
        true);
    EXPECT_NEAR(m.V[4], 1.0, 1e-14);
    EXPECT_EQ(g->GetCell(4)->GetNumberOfFaces(), 7);
    EXPECT_EQ(g->GetCell(5)->GetNumberOfFaces(), 7);
}

TEST(VtkWriter, PeriodicCellsStayClosed) {
    const fs::path d = scratchDir("vtk_cyclic");
    mesh::BoxSpec s;
    s.cells = {4, 3, 2};
    s.patchTypes[0] = s.patchTypes[1] = mesh::PatchType::cyclic;
    const Mesh m = mesh::makeBox(s);
    ASSERT_EQ(m.cyclics.size(), 1u);
    writeMeshVtu(m, d / "cyclic.vtu", {});
    const auto g = readVtu(d / "cyclic.vtu");
    // cells next to the period use their own copy of the periodic face: still hexahedra
    checkVolumeFile(m, g, std::vector<int>(static_cast<std::size_t>(m.nCells), VTK_HEXAHEDRON),
                    false);
}

TEST(VtkWriter, SurfacesHoldTheChosenPatchFacesInOrder) {
    const fs::path d = scratchDir("vtk_surfaces");
    const Mesh m = gradedBox();
    const std::vector<int> patches{m.patchIndex("zmin"), m.patchIndex("xmax")};
    std::vector<Label> faces;
    for (int p : patches)
        for (Label f = m.patches[static_cast<std::size_t>(p)].start;
             f < m.patches[static_cast<std::size_t>(p)].start +
                     m.patches[static_cast<std::size_t>(p)].size;
             ++f)
            faces.push_back(f);
    std::vector<double> pressure;
    std::vector<Vec3> shear;
    for (Label f : faces) {
        pressure.push_back(m.Cf[f].x() + 10 * m.Cf[f].y() + 100 * m.Cf[f].z());
        shear.push_back(m.Sf[f]);
    }
    VtkSeries series(d, "surfaces");
    series.writeSurfaces(m, 0.25, 0, patches,
                         {{"p", pressure, {}}, {"wallShearStress", {}, shear}});
    series.writeSurfaces(m, 0.5, 1, patches, {{"p", pressure, {}}, {"wallShearStress", {}, shear}});

    const auto pd = readVtp(d / "surfaces_1.vtp");
    ASSERT_EQ(pd->GetNumberOfPolys(), static_cast<vtkIdType>(faces.size()));
    std::set<Label> used;
    for (Label f : faces)
        for (Label p : m.face(f)) used.insert(p);
    EXPECT_EQ(pd->GetNumberOfPoints(), static_cast<vtkIdType>(used.size()));
    vtkDataArray* ap = pd->GetCellData()->GetArray("p");
    vtkDataArray* as = pd->GetCellData()->GetArray("wallShearStress");
    vtkDataArray* apatch = pd->GetCellData()->GetArray("patch");
    ASSERT_NE(ap, nullptr);
    ASSERT_NE(as, nullptr);
    ASSERT_NE(apatch, nullptr);
    for (std::size_t k = 0; k < faces.size(); ++k) {
        const auto id = static_cast<vtkIdType>(k);
        EXPECT_NEAR(ap->GetTuple1(id), pressure[k], 1e-12);
        const double* t = as->GetTuple3(id);
        EXPECT_EQ(Vec3(t[0], t[1], t[2]), shear[k]);
        EXPECT_EQ(apatch->GetTuple1(id), m.patchOfFace(faces[k]));
        // the polygon has the face's points in the face's (outward) order
        vtkCell* poly = pd->GetCell(id);
        const auto fp = m.face(faces[k]);
        ASSERT_EQ(poly->GetNumberOfPoints(), static_cast<vtkIdType>(fp.size()));
        for (std::size_t j = 0; j < fp.size(); ++j) {
            double x[3];
            poly->GetPoints()->GetPoint(static_cast<vtkIdType>(j), x);
            EXPECT_EQ(Vec3(x[0], x[1], x[2]), m.points[fp[j]]);
        }
    }
    auto* names = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("patchNames"));
    ASSERT_NE(names, nullptr);
    EXPECT_EQ(names->GetValue(patches[1]), "xmax");

    const Collection pvd = readPvd(d / "surfaces.pvd");
    EXPECT_EQ(pvd.times, (std::vector<double>{0.25, 0.5}));
    EXPECT_EQ(pvd.files, (std::vector<std::string>{"surfaces_0.vtp", "surfaces_1.vtp"}));
    expectNoTemporaries(d);
}

// a run restarted on one rank continues the collection of a parallel run: its .pvtu
// (.pvtp) steps are kept and the new steps are .vtu (.vtp)
TEST(VtkWriter, ResumeKeepsTheStepsOfAParallelRun) {
    const fs::path d = scratchDir("vtk_resume_parallel");
    const Mesh m = gradedBox();
    auto pvd = [](const std::string& a, const std::string& b) {
        return "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
               "  <Collection>\n    <DataSet timestep=\"0.5\" file=\"" +
               a + "\"/>\n    <DataSet timestep=\"1\" file=\"" + b +
               "\"/>\n  </Collection>\n</VTKFile>\n";
    };
    freerun::testing::writeFile(d / "fields.pvd", pvd("fields_0.pvtu", "fields_1.pvtu"));
    freerun::testing::writeFile(d / "surfaces.pvd", pvd("surfaces_0.pvtp", "surfaces_1.pvtp"));
    VtkSeries fields(d, "fields"), surfaces(d, "surfaces");
    fields.resume(0.7);
    surfaces.resume(0.7);
    ASSERT_EQ(fields.steps().size(), 1u);
    EXPECT_EQ(fields.steps()[0].file, "fields_0.pvtu");
    EXPECT_THROW(surfaces.writeCells(m, 0.9, 2, {}), std::runtime_error); // holds surfaces
    fields.writeCells(m, 0.9, 2, {});
    surfaces.writeSurfaces(m, 0.9, 2, {0}, {});
    EXPECT_EQ(readPvd(d / "fields.pvd").files,
              (std::vector<std::string>{"fields_0.pvtu", "fields_2.vtu"}));
    EXPECT_EQ(readPvd(d / "surfaces.pvd").files,
              (std::vector<std::string>{"surfaces_0.pvtp", "surfaces_2.vtp"}));
}

TEST(VtkWriter, BadInputThrowsAndLeavesNoFiles) {
    const fs::path d = scratchDir("vtk_bad");
    const Mesh m = gradedBox();
    VtkSeries series(d, "fields");
    const std::vector<double> shortField(static_cast<std::size_t>(m.nCells) - 1, 0.0);
    const auto x = xCentres(m);
    const auto u = velocity(m, 1);
    EXPECT_THROW(series.writeCells(m, 0, 0, {{"x", shortField, {}}}), std::runtime_error);
    EXPECT_THROW(series.writeCells(m, 0, 0, {{"x", x, u}}), std::runtime_error);
    EXPECT_THROW(series.writeCells(m, 0, 0, {{"x", x, {}}, {"x", x, {}}}), std::runtime_error);
    EXPECT_THROW(series.writeCells(m, 0, 0, {{"", x, {}}}), std::runtime_error);
    EXPECT_THROW(series.writeSurfaces(m, 0, 0, {99}, {}), std::runtime_error);
    EXPECT_TRUE(series.steps().empty());
    // a series holds one kind of file
    series.writeCells(m, 0, 0, {{"x", x, {}}});
    EXPECT_THROW(series.writeSurfaces(m, 0, 1, {0}, {}), std::runtime_error);
    // unwritable target: the VTK writer's error becomes an exception
    EXPECT_THROW(writeMeshVtu(m, d / "missing_dir" / "m.vtu", {}), std::runtime_error);
    // the VTK writer itself fails (its temporary name is taken by a directory): its error
    // message becomes the exception, nothing is printed, and the temporary is removed
    fs::create_directory(d / ("m.vtu.tmp." + std::to_string(::getpid())));
    try {
        writeMeshVtu(m, d / "m.vtu", {});
        ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("m.vtu"), std::string::npos) << e.what();
    }
    expectNoTemporaries(d);
    int files = 0;
    for (const auto& e : fs::directory_iterator(d)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 2); // fields_0.vtu, fields.pvd
}

// ParaView's side: Debian's python3-vtk9 reads the files and computes cell volumes with
// its own filter (vtkCellSizeFilter), independent of this test's volume function.
TEST(VtkWriter, PythonVtkReadsFilesAndAgreesOnVolumes) {
    if (!pythonHasVtk()) GTEST_SKIP() << "/usr/bin/python3 cannot import vtk";
    const fs::path d = scratchDir("vtk_python");
    const Mesh box = gradedBox(), mixed = mixedCells();
    VtkSeries series(d, "fields");
    series.writeCells(box, 1.0, 0, {{"volume", box.V, {}}});
    writeMeshVtu(mixed, d / "mixed.vtu", {{"volume", mixed.V, {}}});
    VtkOptions poly;
    poly.nativeCellTypes = false;
    writeMeshVtu(box, d / "poly.vtu", {{"volume", box.V, {}}}, poly);
    VtkSeries surf(d, "surfaces");
    surf.writeSurfaces(box, 1.0, 0, {0, 1}, {});

    const fs::path script = d / "check.py";
    {
        std::ofstream py(script);
        py << R"PY(import sys, vtk
bad = 0
for name, ncells in (("fields_0.vtu", %d), ("mixed.vtu", 6), ("poly.vtu", %d)):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(sys.argv[1] + "/" + name)
    r.Update()
    g = r.GetOutput()
    if g.GetNumberOfCells() != ncells:
        print(name, "cells", g.GetNumberOfCells()); bad += 1
    f = vtk.vtkCellSizeFilter()
    f.SetInputData(g)
    f.ComputeVolumeOn()
    f.Update()
    vol = f.GetOutput().GetCellData().GetArray("Volume")
    ref = g.GetCellData().GetArray("volume")
    for c in range(ncells):
        if abs(vol.GetValue(c) - ref.GetValue(c)) > 1e-10 * abs(ref.GetValue(c)):
            print(name, "cell", c, vol.GetValue(c), ref.GetValue(c)); bad += 1
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(sys.argv[1] + "/surfaces_0.vtp")
r.Update()
if r.GetOutput().GetNumberOfPolys() != %d:
    print("polys", r.GetOutput().GetNumberOfPolys()); bad += 1
sys.exit(1 if bad else 0)
)PY";
    }
    // fill in the counts
    std::ifstream in(script);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    auto fill = [&](long v) {
        const auto pos = text.find("%d");
        ASSERT_NE(pos, std::string::npos);
        text.replace(pos, 2, std::to_string(v));
    };
    fill(box.nCells);
    fill(box.nCells);
    fill(box.patches[0].size + box.patches[1].size);
    std::ofstream(script) << text;
    const std::string cmd = "/usr/bin/python3 " + script.string() + " " + d.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}
