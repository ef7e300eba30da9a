#include "VtkWriter.hpp"

#include "AtomicFile.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkHexahedron.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPyramid.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTetra.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWedge.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLWriter.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace freerun::io {

using mesh::Label;
using mesh::Mesh;

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double),
              "Vector3d arrays are passed to VTK as flat double arrays");

namespace {

template <class T> using Ptr = vtkSmartPointer<T>;

// ---------------------------------------------------------------- cell shapes

/// A VTK linear cell type with its face table (VTK's own, outward faces).
struct Shape {
    int vtkType;
    int nPoints;
    int nFaces;
    int baseSize; ///< size of the face the point ordering starts from
    bool apex;    ///< one point off the base (tet, pyramid) vs. a second layer
    std::array<int, 6> faceSize;
    const vtkIdType* (*faceArray)(vtkIdType);
};

const Shape tetShape{VTK_TETRA, 4, 4, 3, true, {3, 3, 3, 3}, &vtkTetra::GetFaceArray};
const Shape pyramidShape{VTK_PYRAMID, 5, 5, 4, true, {4, 3, 3, 3, 3}, &vtkPyramid::GetFaceArray};
const Shape wedgeShape{VTK_WEDGE, 6, 5, 3, false, {3, 3, 4, 4, 4}, &vtkWedge::GetFaceArray};
const Shape hexShape{
    VTK_HEXAHEDRON, 8, 6, 4, false, {4, 4, 4, 4, 4, 4}, &vtkHexahedron::GetFaceArray};

using CanonFace = std::array<Label, 4>;

/// Rotates a face so its smallest point id comes first (keeps the orientation), padded.
CanonFace canonical(const Label* p, int n) {
    CanonFace c{-1, -1, -1, -1};
    int m = 0;
    for (int k = 1; k < n; ++k)
        if (p[k] < p[m]) m = k;
    for (int k = 0; k < n; ++k) c[static_cast<std::size_t>(k)] = p[(m + k) % n];
    return c;
}

/// Insertion sort of the first n entries (n <= 6; std::sort trips GCC 12's -Warray-bounds).
void sortFaces(std::array<CanonFace, 6>& a, int n) {
    for (int i = 1; i < n; ++i)
        for (int j = i;
             j > 0 && a[static_cast<std::size_t>(j)] < a[static_cast<std::size_t>(j - 1)]; --j)
            std::swap(a[static_cast<std::size_t>(j)], a[static_cast<std::size_t>(j - 1)]);
}

/// The faces of one cell, each listed outward, in reusable buffers.
struct CellFaces {
    std::vector<Label> pts;
    std::vector<int> off{0};
    std::vector<Label> unique; ///< sorted distinct point ids

    int nFaces() const { return static_cast<int>(off.size()) - 1; }
    int size(int f) const { return off[f + 1] - off[f]; }
    const Label* face(int f) const { return pts.data() + off[f]; }
};

/// Tries to express the cell as `shape`; on success fills `order` with the VTK point order.
bool matchShape(const CellFaces& cf, const Shape& shape, std::array<Label, 8>& order) {
    const int nf = cf.nFaces();
    int base = -1;
    for (int f = 0; f < nf && base < 0; ++f)
        if (cf.size(f) == shape.baseSize) base = f;
    if (base < 0) return false;

    std::array<CanonFace, 6> mine{};
    for (int f = 0; f < nf; ++f)
        mine[static_cast<std::size_t>(f)] = canonical(cf.face(f), cf.size(f));
    sortFaces(mine, nf);

    const Label* b = cf.face(base);
    const int k = shape.baseSize;
    auto inBase = [&](Label p) { return std::find(b, b + k, p) != b + k; };
    for (int reversed = 0; reversed < 2; ++reversed) {
        for (int i = 0; i < k; ++i)
            order[static_cast<std::size_t>(i)] = reversed ? b[(k - i) % k] : b[i];
        bool ok = true;
        if (shape.apex) {
            for (Label p : cf.unique)
                if (!inBase(p)) order[static_cast<std::size_t>(k)] = p;
        } else {
            // second layer: the point joined to base point i by an edge leaving the base
            for (int i = 0; i < k && ok; ++i) {
                const Label v = order[static_cast<std::size_t>(i)];
                Label found = -1;
                for (int f = 0; f < nf && ok; ++f) {
                    const Label* p = cf.face(f);
                    const int n = cf.size(f);
                    for (int j = 0; j < n; ++j) {
                        if (p[j] != v) continue;
                        for (Label w : {p[(j + 1) % n], p[(j + n - 1) % n]}) {
                            if (inBase(w)) continue;
                            if (found >= 0 && found != w) ok = false;
                            found = w;
                        }
                    }
                }
                if (found < 0) ok = false;
                order[static_cast<std::size_t>(k + i)] = found;
            }
        }
        if (!ok) continue;
        std::array<CanonFace, 6> theirs{};
        for (int f = 0; f < shape.nFaces; ++f) {
            const vtkIdType* local = shape.faceArray(f);
            std::array<Label, 4> g{};
            const int n = shape.faceSize[static_cast<std::size_t>(f)];
            for (int j = 0; j < n; ++j)
                g[static_cast<std::size_t>(j)] = order[static_cast<std::size_t>(local[j])];
            theirs[static_cast<std::size_t>(f)] = canonical(g.data(), n);
        }
        sortFaces(theirs, nf);
        if (std::equal(mine.begin(), mine.begin() + nf, theirs.begin())) return true;
    }
    return false;
}

const Shape* candidateShape(const CellFaces& cf) {
    const int nf = cf.nFaces();
    int tri = 0, quad = 0;
    for (int f = 0; f < nf; ++f) {
        if (cf.size(f) == 3)
            ++tri;
        else if (cf.size(f) == 4)
            ++quad;
        else
            return nullptr;
    }
    const auto np = cf.unique.size();
    if (nf == 4 && tri == 4 && np == 4) return &tetShape;
    if (nf == 5 && quad == 1 && tri == 4 && np == 5) return &pyramidShape;
    if (nf == 5 && quad == 3 && tri == 2 && np == 6) return &wedgeShape;
    if (nf == 6 && quad == 6 && np == 8) return &hexShape;
    return nullptr;
}

// ---------------------------------------------------------------- arrays

Ptr<vtkIdTypeArray> idArray(const std::vector<vtkIdType>& v) {
    auto a = Ptr<vtkIdTypeArray>::New();
    a->SetNumberOfValues(static_cast<vtkIdType>(v.size()));
    if (!v.empty()) std::memcpy(a->GetPointer(0), v.data(), v.size() * sizeof(vtkIdType));
    return a;
}

/// A VTK array viewing `n` tuples of `nc` doubles without copying (the writer only reads).
Ptr<vtkDoubleArray> viewArray(const char* name, const double* data, std::size_t n, int nc) {
    auto a = Ptr<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(nc);
    if (n > 0)
        a->SetArray(const_cast<double*>(data), static_cast<vtkIdType>(n) * nc,
                    1 /* caller keeps ownership */);
    return a;
}

void addFields(vtkFieldData* target, const std::vector<FieldView>& fields, std::size_t n,
               const char* what) {
    std::set<std::string> names;
    for (const auto& f : fields) {
        if (f.name.empty())
            throw std::runtime_error(std::string("VTK output: a ") + what + " field has no name");
        if (!names.insert(f.name).second)
            throw std::runtime_error("VTK output: " + std::string(what) + " field '" + f.name +
                                     "' given twice");
        const bool s = !f.scalar.empty(), v = !f.vector.empty();
        if (s && v)
            throw std::runtime_error("VTK output: field '" + f.name +
                                     "' has both scalar and vector data");
        const std::size_t got = s ? f.scalar.size() : f.vector.size();
        if ((s || v) ? got != n : n != 0)
            throw std::runtime_error("VTK output: field '" + f.name + "' has " +
                                     std::to_string(got) + " values for " + std::to_string(n) +
                                     " " + what + "s");
        if (v)
            target->AddArray(viewArray(f.name.c_str(), f.vector.data()->data(), n, 3));
        else
            target->AddArray(viewArray(f.name.c_str(), f.scalar.data(), n, 1));
    }
}

void addTimeValue(vtkDataObject* d, double time) {
    auto t = Ptr<vtkDoubleArray>::New();
    t->SetName("TimeValue"); // read by ParaView's XML readers as the data set's time
    t->SetNumberOfTuples(1);
    t->SetValue(0, time);
    d->GetFieldData()->AddArray(t);
}

/// Collects VTK error and warning messages instead of letting VTK print them.
class ErrorCatcher : public vtkCommand {
public:
    static ErrorCatcher* New() { return new ErrorCatcher; }
    void Execute(vtkObject*, unsigned long event, void* data) override {
        if (event == vtkCommand::ErrorEvent && data) {
            if (!messages.empty()) messages += "; ";
            messages += static_cast<const char*>(data);
        }
    }
    std::string messages;
};

void configure(vtkXMLWriter* w, const VtkOptions& o) {
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff(); // raw binary: no base64 cost
    w->SetHeaderTypeToUInt64(); // blocks larger than 4 GB
    switch (o.compression) {
    case VtkCompression::none:
        w->SetCompressorTypeToNone();
        break;
    case VtkCompression::zlib:
        w->SetCompressorTypeToZLib();
        w->SetCompressionLevel(std::clamp(o.compressionLevel, 1, 9));
        break;
    case VtkCompression::lz4:
        w->SetCompressorTypeToLZ4();
        w->SetCompressionLevel(std::clamp(o.compressionLevel, 1, 9));
        break;
    }
}

void runWriter(vtkXMLWriter* w, const std::filesystem::path& file, const VtkOptions& o) {
    configure(w, o);
    auto catcher = Ptr<ErrorCatcher>::New();
    // the pipeline executive reports a failed write separately from the writer
    for (vtkObject* o : {static_cast<vtkObject*>(w), static_cast<vtkObject*>(w->GetExecutive())}) {
        o->AddObserver(vtkCommand::ErrorEvent, catcher);
        o->AddObserver(vtkCommand::WarningEvent, catcher);
    }
    const auto parent = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(parent, ec))
        throw std::runtime_error("VTK output: cannot write " + file.string() + ": directory " +
                                 parent.string() + " does not exist");
    writeAtomically(file, [&](const std::filesystem::path& tmp) {
        w->SetFileName(tmp.c_str());
        const int ok = w->Write();
        if (ok != 1 || w->GetErrorCode() != 0 || !catcher->messages.empty())
            throw std::runtime_error(
                "VTK output: writing " + file.string() + " failed" +
                (catcher->messages.empty() ? std::string() : ": " + catcher->messages));
    });
}

std::string xmlEscape(const std::string& s) {
    std::string r;
    for (char c : s) {
        switch (c) {
        case '&':
            r += "&amp;";
            break;
        case '<':
            r += "&lt;";
            break;
        case '>':
            r += "&gt;";
            break;
        case '"':
            r += "&quot;";
            break;
        default:
            r += c;
        }
    }
    return r;
}

std::string roundTrip(double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

// ---------------------------------------------------------------- cell topology

/// VTK cell types, connectivity and polyhedron face streams of a mesh; built once per
/// topology and shared by every later write.
struct CellTopology {
    const Mesh* mesh = nullptr;
    Label nCells = -1, nFaces = -1;
    std::size_t nFacePoints = 0, nPoints = 0;
    Ptr<vtkUnsignedCharArray> types;
    Ptr<vtkCellArray> cells;
    Ptr<vtkIdTypeArray> faceLocations, faces; ///< null when there is no polyhedron

    bool matches(const Mesh& m) const {
        return mesh == &m && nCells == m.nCells && nFaces == m.nFaces() &&
               nFacePoints == m.facePoints.size() && nPoints == m.points.size();
    }
    void build(const Mesh& m, bool nativeTypes);
};

void CellTopology::build(const Mesh& m, bool nativeTypes) {
    const Label nc = m.nCells, nf = m.nFaces(), ni = m.nInternalFaces();
    if (static_cast<Label>(m.faceOffsets.size()) != nf + 1 ||
        static_cast<Label>(m.neighbour.size()) != ni)
        throw std::runtime_error("VTK output: mesh face arrays are inconsistent");

    // cell -> faces; a face seen from its neighbour is stored as ~f
    std::vector<Label> start(static_cast<std::size_t>(nc) + 1, 0);
    for (Label f = 0; f < nf; ++f) ++start[static_cast<std::size_t>(m.owner[f]) + 1];
    for (Label f = 0; f < ni; ++f) ++start[static_cast<std::size_t>(m.neighbour[f]) + 1];
    for (Label c = 0; c < nc; ++c) start[c + 1] += start[c];
    std::vector<Label> list(static_cast<std::size_t>(start[nc]));
    {
        std::vector<Label> fill(start.begin(), start.end() - 1);
        for (Label f = 0; f < nf; ++f) list[fill[m.owner[f]]++] = f;
        for (Label f = 0; f < ni; ++f) list[fill[m.neighbour[f]]++] = ~f;
    }
    // periodic faces: the neighbour's own copy of the face
    std::vector<std::int32_t> cycPair, cycSlot;
    if (!m.cyclics.empty()) {
        cycPair.assign(static_cast<std::size_t>(ni), -1);
        cycSlot.assign(static_cast<std::size_t>(ni), -1);
        for (std::size_t p = 0; p < m.cyclics.size(); ++p)
            for (std::size_t k = 0; k < m.cyclics[p].faces.size(); ++k) {
                cycPair[m.cyclics[p].faces[k]] = static_cast<std::int32_t>(p);
                cycSlot[m.cyclics[p].faces[k]] = static_cast<std::int32_t>(k);
            }
    }

    std::vector<unsigned char> typeOf(static_cast<std::size_t>(nc));
    std::vector<vtkIdType> offsets{0}, conn, faceLoc, faceStream;
    offsets.reserve(static_cast<std::size_t>(nc) + 1);
    conn.reserve(static_cast<std::size_t>(nc) * 8);
    bool anyPoly = false;
    CellFaces cf;
    std::array<Label, 8> order{};
    for (Label c = 0; c < nc; ++c) {
        cf.pts.clear();
        cf.off.resize(1);
        for (Label k = start[c]; k < start[c + 1]; ++k) {
            const Label e = list[k];
            if (e >= 0) {
                const auto p = m.face(e);
                cf.pts.insert(cf.pts.end(), p.begin(), p.end());
            } else {
                const Label f = ~e;
                if (!cycPair.empty() && cycPair[f] >= 0) {
                    const auto& cp = m.cyclics[static_cast<std::size_t>(cycPair[f])];
                    const auto s = static_cast<std::size_t>(cycSlot[f]);
                    cf.pts.insert(cf.pts.end(), cp.shadowPoints.begin() + cp.shadowOffsets[s],
                                  cp.shadowPoints.begin() + cp.shadowOffsets[s + 1]);
                } else {
                    const auto p = m.face(f);
                    cf.pts.insert(cf.pts.end(), p.rbegin(), p.rend());
                }
            }
            cf.off.push_back(static_cast<int>(cf.pts.size()));
        }
        cf.unique.assign(cf.pts.begin(), cf.pts.end());
        std::sort(cf.unique.begin(), cf.unique.end());
        cf.unique.erase(std::unique(cf.unique.begin(), cf.unique.end()), cf.unique.end());

        const Shape* shape = nativeTypes ? candidateShape(cf) : nullptr;
        if (shape && matchShape(cf, *shape, order)) {
            typeOf[c] = static_cast<unsigned char>(shape->vtkType);
            conn.insert(conn.end(), order.begin(), order.begin() + shape->nPoints);
            faceLoc.push_back(-1);
        } else {
            anyPoly = true;
            typeOf[c] = VTK_POLYHEDRON;
            conn.insert(conn.end(), cf.unique.begin(), cf.unique.end());
            faceLoc.push_back(static_cast<vtkIdType>(faceStream.size()));
            faceStream.push_back(cf.nFaces());
            for (int f = 0; f < cf.nFaces(); ++f) {
                faceStream.push_back(cf.size(f));
                faceStream.insert(faceStream.end(), cf.face(f), cf.face(f) + cf.size(f));
            }
        }
        offsets.push_back(static_cast<vtkIdType>(conn.size()));
    }

    types = Ptr<vtkUnsignedCharArray>::New();
    types->SetNumberOfValues(nc);
    if (nc > 0) std::memcpy(types->GetPointer(0), typeOf.data(), typeOf.size());
    cells = Ptr<vtkCellArray>::New();
    cells->SetData(idArray(offsets), idArray(conn));
    faceLocations = anyPoly ? idArray(faceLoc) : nullptr;
    faces = anyPoly ? idArray(faceStream) : nullptr;
    mesh = &m;
    nCells = nc;
    nFaces = nf;
    nFacePoints = m.facePoints.size();
    nPoints = m.points.size();
}

Ptr<vtkUnstructuredGrid> makeGrid(const Mesh& m, const CellTopology& t,
                                  const std::vector<FieldView>& fields) {
    auto grid = Ptr<vtkUnstructuredGrid>::New();
    auto pts = Ptr<vtkPoints>::New();
    pts->SetData(viewArray("Points", m.points.data()->data(), m.points.size(), 3));
    grid->SetPoints(pts);
    if (t.faces)
        grid->SetCells(t.types, t.cells, t.faceLocations, t.faces);
    else
        grid->SetCells(t.types, t.cells);
    addFields(grid->GetCellData(), fields, static_cast<std::size_t>(m.nCells), "cell");
    return grid;
}

} // namespace

struct VtkSeries::Topology : CellTopology {};

// ---------------------------------------------------------------- series

VtkSeries::VtkSeries(std::filesystem::path directory, std::string basename, VtkOptions options)
    : dir_(std::move(directory)), basename_(std::move(basename)), options_(options) {
    if (basename_.empty() || basename_.find('/') != std::string::npos)
        throw std::runtime_error("VTK output: invalid series name '" + basename_ + "'");
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec)
        throw std::runtime_error("VTK output: cannot create directory " + dir_.string() + ": " +
                                 ec.message());
}

VtkSeries::~VtkSeries() = default;
VtkSeries::VtkSeries(VtkSeries&&) noexcept = default;
VtkSeries& VtkSeries::operator=(VtkSeries&&) noexcept = default;

void VtkSeries::invalidateTopology() {
    topo_.reset();
}

void VtkSeries::writeCells(const Mesh& m, double time, int index,
                           const std::vector<FieldView>& cellFields) {
    if (kind_ == Kind::surfaces)
        throw std::runtime_error("VTK output: series '" + basename_ + "' holds surfaces");
    if (!topo_ || !topo_->matches(m)) {
        auto t = std::make_unique<Topology>();
        t->build(m, options_.nativeCellTypes);
        topo_ = std::move(t);
    }
    auto grid = makeGrid(m, *topo_, cellFields);
    addTimeValue(grid, time);
    const std::string file = basename_ + "_" + std::to_string(index) + ".vtu";
    auto w = Ptr<vtkXMLUnstructuredGridWriter>::New();
    w->SetInputData(grid);
    runWriter(w, dir_ / file, options_);
    kind_ = Kind::cells;
    addStep(index, time, file);
    writeCollection();
}

void VtkSeries::writeSurfaces(const Mesh& m, double time, int index,
                              const std::vector<int>& patchIds,
                              const std::vector<FieldView>& faceFields) {
    if (kind_ == Kind::cells)
        throw std::runtime_error("VTK output: series '" + basename_ + "' holds cells");
    std::size_t nPoly = 0, nConn = 0;
    for (int p : patchIds) {
        if (p < 0 || p >= static_cast<int>(m.patches.size()))
            throw std::runtime_error("VTK output: patch index " + std::to_string(p) +
                                     " out of range (mesh has " + std::to_string(m.patches.size()) +
                                     " patches)");
        const auto& pa = m.patches[static_cast<std::size_t>(p)];
        nPoly += static_cast<std::size_t>(pa.size);
        nConn +=
            static_cast<std::size_t>(m.faceOffsets[pa.start + pa.size] - m.faceOffsets[pa.start]);
    }
    // compact point numbering: only the points of the written faces
    std::vector<Label> local(m.points.size(), -1);
    std::vector<vtkIdType> offsets, conn;
    offsets.reserve(nPoly + 1);
    offsets.push_back(0);
    conn.reserve(nConn);
    auto xyz = Ptr<vtkDoubleArray>::New();
    xyz->SetNumberOfComponents(3);
    auto patch = Ptr<vtkIntArray>::New();
    patch->SetName("patch");
    patch->SetNumberOfValues(static_cast<vtkIdType>(nPoly));
    vtkIdType nLocal = 0, poly = 0;
    for (int p : patchIds) {
        const auto& pa = m.patches[static_cast<std::size_t>(p)];
        for (Label f = pa.start; f < pa.start + pa.size; ++f) {
            for (Label q : m.face(f)) {
                if (local[q] < 0) {
                    local[q] = static_cast<Label>(nLocal++);
                    xyz->InsertNextTuple(m.points[q].data());
                }
                conn.push_back(local[q]);
            }
            offsets.push_back(static_cast<vtkIdType>(conn.size()));
            patch->SetValue(poly++, p);
        }
    }
    auto pd = Ptr<vtkPolyData>::New();
    auto pts = Ptr<vtkPoints>::New();
    pts->SetData(xyz);
    pd->SetPoints(pts);
    auto polys = Ptr<vtkCellArray>::New();
    polys->SetData(idArray(offsets), idArray(conn));
    pd->SetPolys(polys);
    pd->GetCellData()->AddArray(patch);
    addFields(pd->GetCellData(), faceFields, nPoly, "face");
    auto names = Ptr<vtkStringArray>::New();
    names->SetName("patchNames"); // indexed by the values of "patch"
    for (const auto& pa : m.patches) names->InsertNextValue(pa.name);
    pd->GetFieldData()->AddArray(names);
    addTimeValue(pd, time);

    const std::string file = basename_ + "_" + std::to_string(index) + ".vtp";
    auto w = Ptr<vtkXMLPolyDataWriter>::New();
    w->SetInputData(pd);
    runWriter(w, dir_ / file, options_);
    kind_ = Kind::surfaces;
    addStep(index, time, file);
    writeCollection();
}

void VtkSeries::addStep(int index, double time, const std::string& file) {
    for (auto& s : steps_)
        if (s.index == index) {
            s.time = time;
            s.file = file;
            return;
        }
    steps_.push_back({index, time, file});
}

void VtkSeries::writeCollection() const {
    std::string text = "<?xml version=\"1.0\"?>\n"
                       "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                       "  <Collection>\n";
    for (const auto& s : steps_)
        text += "    <DataSet timestep=\"" + roundTrip(s.time) +
                "\" group=\"\" part=\"0\" file=\"" + xmlEscape(s.file) + "\"/>\n";
    text += "  </Collection>\n</VTKFile>\n";
    writeTextAtomically(collectionFile(), [&](std::ostream& out) { out << text; });
}

void VtkSeries::resume(double time) {
    steps_.clear();
    const auto pvd = collectionFile();
    if (!std::filesystem::exists(pvd)) return;
    auto parser = Ptr<vtkXMLDataParser>::New();
    auto catcher = Ptr<ErrorCatcher>::New();
    parser->AddObserver(vtkCommand::ErrorEvent, catcher);
    parser->AddObserver(vtkCommand::WarningEvent, catcher);
    const std::string name = pvd.string();
    parser->SetFileName(name.c_str());
    if (!parser->Parse() || !parser->GetRootElement())
        throw std::runtime_error("VTK output: cannot parse " + name +
                                 (catcher->messages.empty() ? "" : ": " + catcher->messages));
    vtkXMLDataElement* coll = parser->GetRootElement()->FindNestedElementWithName("Collection");
    if (!coll) throw std::runtime_error("VTK output: " + name + " has no <Collection>");
    const std::string prefix = basename_ + "_";
    for (int k = 0; k < coll->GetNumberOfNestedElements(); ++k) {
        vtkXMLDataElement* e = coll->GetNestedElement(k);
        double t = 0;
        const char* file = e->GetAttribute("file");
        if (!file || !e->GetScalarAttribute("timestep", t))
            throw std::runtime_error("VTK output: " + name + ": a DataSet lacks file or timestep");
        const std::string f = file;
        const auto dot = f.rfind('.');
        int index = 0;
        const bool named =
            f.rfind(prefix, 0) == 0 && dot != std::string::npos && dot > prefix.size();
        const auto r = named ? std::from_chars(f.data() + prefix.size(), f.data() + dot, index)
                             : std::from_chars_result{nullptr, std::errc::invalid_argument};
        if (r.ec != std::errc() || r.ptr != f.data() + dot)
            throw std::runtime_error("VTK output: " + name + ": unexpected file name '" + f + "'");
        const std::string ext = f.substr(dot);
        const Kind k2 = ext == ".vtp" ? Kind::surfaces : Kind::cells;
        if (kind_ != Kind::unset && kind_ != k2)
            throw std::runtime_error("VTK output: " + name + " mixes cells and surfaces");
        if (t <= time) {
            kind_ = k2;
            addStep(index, t, f);
        }
    }
    writeCollection();
}

void writeMeshVtu(const Mesh& m, const std::filesystem::path& file,
                  const std::vector<FieldView>& cellFields, const VtkOptions& options) {
    CellTopology topo;
    topo.build(m, options.nativeCellTypes);
    auto grid = makeGrid(m, topo, cellFields);
    auto w = Ptr<vtkXMLUnstructuredGridWriter>::New();
    w->SetInputData(grid);
    runWriter(w, file, options);
}

} // namespace freerun::io
