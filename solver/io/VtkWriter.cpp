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
#include <vtkPointSet.h>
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
#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <functional>
#include <optional>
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

/// Checks names, sizes and kinds of `fields` for `n` values each (or `nWithGhosts`, of which
/// the first n are written); returns each field's number of components, 0 where a field
/// has no values at all (n == 0: scalar or vector cannot be told).
std::vector<int> checkFields(const std::vector<FieldView>& fields, std::size_t n,
                             std::size_t nWithGhosts, const char* what) {
    std::set<std::string> names;
    std::vector<int> components;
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
        if ((s || v) ? got != n && got != nWithGhosts : n != 0)
            throw std::runtime_error("VTK output: field '" + f.name + "' has " +
                                     std::to_string(got) + " values for " + std::to_string(n) +
                                     " " + what + "s");
        components.push_back(v ? 3 : s ? 1 : 0);
    }
    return components;
}

/// Adds the first `n` values of each field, with `components[k]` components (0: a scalar).
void addFields(vtkFieldData* target, const std::vector<FieldView>& fields, std::size_t n,
               const std::vector<int>& components) {
    for (std::size_t k = 0; k < fields.size(); ++k) {
        const auto& f = fields[k];
        if (components[k] == 3)
            target->AddArray(viewArray(f.name.c_str(),
                                       f.vector.empty() ? nullptr : f.vector.data()->data(), n, 3));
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

/// VTK cell types, connectivity and polyhedron face streams of a mesh's owned cells; built
/// once per topology and shared by every later write.
struct CellTopology {
    const Mesh* mesh = nullptr;
    Label nCells = -1, nFaces = -1;
    std::size_t nFacePoints = 0, nPoints = 0;
    Ptr<vtkUnsignedCharArray> types;
    Ptr<vtkCellArray> cells;
    Ptr<vtkIdTypeArray> faceLocations, faces; ///< null when there is no polyhedron
    /// Mesh point of each written point; empty: all mesh points, in order (a serial mesh).
    /// A rank's part also holds points only its ghosts use (the far copy of a periodic
    /// processor face), which its piece leaves out.
    std::vector<Label> pointIds;
    bool compactPoints = false;

    bool matches(const Mesh& m) const {
        return mesh == &m && nCells == m.nCells && nFaces == m.nFaces() &&
               nFacePoints == m.facePoints.size() && nPoints == m.points.size() &&
               compactPoints == m.comm.parallel();
    }
    void build(const Mesh& m, bool nativeTypes);
};

void CellTopology::build(const Mesh& m, bool nativeTypes) {
    const Label nc = m.nCells, nf = m.nFaces(), ni = m.nInternalFaces();
    if (static_cast<Label>(m.faceOffsets.size()) != nf + 1 ||
        static_cast<Label>(m.neighbour.size()) != ni)
        throw std::runtime_error("VTK output: mesh face arrays are inconsistent");

    // cell -> faces; a face seen from its neighbour is stored as ~f. The owner of every face
    // is an owned cell; a processor face's neighbour is a ghost (>= nc), which is not
    // written, so the face belongs to its owner only.
    for (Label f = 0; f < nf; ++f)
        if (m.owner[f] < 0 || m.owner[f] >= nc)
            throw std::runtime_error("VTK output: face " + std::to_string(f) +
                                     " is not owned by a local cell");
    std::vector<Label> start(static_cast<std::size_t>(nc) + 1, 0);
    for (Label f = 0; f < nf; ++f) ++start[static_cast<std::size_t>(m.owner[f]) + 1];
    for (Label f = 0; f < ni; ++f)
        if (m.neighbour[f] < nc) ++start[static_cast<std::size_t>(m.neighbour[f]) + 1];
    for (Label c = 0; c < nc; ++c) start[c + 1] += start[c];
    std::vector<Label> list(static_cast<std::size_t>(start[nc]));
    {
        std::vector<Label> fill(start.begin(), start.end() - 1);
        for (Label f = 0; f < nf; ++f) list[fill[m.owner[f]]++] = f;
        for (Label f = 0; f < ni; ++f)
            if (m.neighbour[f] < nc) list[fill[m.neighbour[f]]++] = ~f;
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

    // a rank's piece: only the points its cells use, in mesh order
    const bool compact = m.comm.parallel();
    std::vector<Label> ids;
    if (compact) {
        std::vector<vtkIdType> local(m.points.size(), -1);
        for (vtkIdType p : conn) local[static_cast<std::size_t>(p)] = 0;
        for (std::size_t p = 0; p < local.size(); ++p)
            if (local[p] == 0) {
                local[p] = static_cast<vtkIdType>(ids.size());
                ids.push_back(static_cast<Label>(p));
            }
        for (vtkIdType& p : conn) p = local[static_cast<std::size_t>(p)];
        // face stream: per polyhedron its face count, then per face its size and points
        for (std::size_t k = 0; k < faceStream.size();) {
            const vtkIdType nFacesOfCell = faceStream[k++];
            for (vtkIdType f = 0; f < nFacesOfCell; ++f) {
                const vtkIdType n = faceStream[k++];
                for (vtkIdType j = 0; j < n; ++j, ++k)
                    faceStream[k] = local[static_cast<std::size_t>(faceStream[k])];
            }
        }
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
    pointIds = std::move(ids);
    compactPoints = compact;
}

Ptr<vtkUnstructuredGrid> makeGrid(const Mesh& m, const CellTopology& t,
                                  const std::vector<FieldView>& fields,
                                  const std::vector<int>& components) {
    auto grid = Ptr<vtkUnstructuredGrid>::New();
    auto pts = Ptr<vtkPoints>::New();
    if (!t.compactPoints) {
        pts->SetData(viewArray("Points", m.points.data()->data(), m.points.size(), 3));
    } else {
        auto xyz = Ptr<vtkDoubleArray>::New();
        xyz->SetName("Points");
        xyz->SetNumberOfComponents(3);
        xyz->SetNumberOfTuples(static_cast<vtkIdType>(t.pointIds.size()));
        for (std::size_t k = 0; k < t.pointIds.size(); ++k)
            xyz->SetTypedTuple(static_cast<vtkIdType>(k), m.points[t.pointIds[k]].data());
        pts->SetData(xyz);
    }
    grid->SetPoints(pts);
    if (t.faces)
        grid->SetCells(t.types, t.cells, t.faceLocations, t.faces);
    else
        grid->SetCells(t.types, t.cells);
    addFields(grid->GetCellData(), fields, static_cast<std::size_t>(m.nCells), components);
    return grid;
}

/// The patch range check of writeSurfaces; returns the number of faces and face points.
std::pair<std::size_t, std::size_t> countPatchFaces(const Mesh& m,
                                                    const std::vector<int>& patchIds) {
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
    return {nPoly, nConn};
}

/// One polygon per face of the patches `patchIds` (checked by countPatchFaces).
Ptr<vtkPolyData> makeSurface(const Mesh& m, double time, const std::vector<int>& patchIds,
                             const std::vector<FieldView>& faceFields,
                             const std::vector<int>& components) {
    const auto [nPoly, nConn] = countPatchFaces(m, patchIds);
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
    addFields(pd->GetCellData(), faceFields, nPoly, components);
    auto names = Ptr<vtkStringArray>::New();
    names->SetName("patchNames"); // indexed by the values of "patch"
    for (const auto& pa : m.patches) names->InsertNextValue(pa.name);
    pd->GetFieldData()->AddArray(names);
    addTimeValue(pd, time);
    return pd;
}

// ---------------------------------------------------------------- distributed output
//
// Each rank writes its piece with the serial writer, and rank 0 writes the summary
// (.pvtu/.pvtp) itself. VTK's parallel writers (vtkXMLPUnstructuredGridWriter, ...) learn
// which pieces the other ranks wrote only through a vtkMultiProcessController (VTK::ParallelMPI,
// not a dependency); without one, rank 0's summary lists only its own pieces. They also
// derive the pieces' names from the summary's file name, which would put the temporary name
// of an atomic write into every <Piece Source=...>. The summary holds no bulk data: the
// PDataArray declarations (copied from rank 0's piece, so they match what the pieces hold),
// the time as field data and the piece names.
//
// Every step that can fail on one rank is followed by an agreement, so all ranks either
// return or throw the same error together, and rank 0 never names a piece that was not
// written.

/// Runs `f`; returns the message of the exception it threw, empty if none.
template <class F> std::string attempt(F&& f) {
    try {
        f();
        return {};
    } catch (const std::exception& e) {
        const std::string what = e.what();
        return what.empty() ? std::string("VTK output: unknown error") : what;
    }
}

/// Collective: each rank brings its own error (empty: none). If any rank failed, every rank
/// throws the message of the lowest failing one.
void throwIfAnyFailed(const mesh::Communicator& comm, const std::string& error) {
    const auto first = comm.firstError(error);
    if (first.rank < 0) return;
    if (!comm.parallel()) throw std::runtime_error(first.message);
    throw std::runtime_error(first.message + " (rank " + std::to_string(first.rank) + " of " +
                             std::to_string(comm.size()) + ")");
}

/// Collective: the number of components of each field, agreed over the ranks (a rank with no
/// values of a field, e.g. no face on the written patches, cannot tell a scalar from a
/// vector, yet its piece must declare the same arrays). Throws on every rank if the ranks
/// pass different numbers of fields, or a field is a scalar on one rank and a vector on another.
std::vector<int> agreeComponents(const mesh::Communicator& comm, const std::vector<int>& mine) {
    const int n = static_cast<int>(mine.size());
    int count[2] = {n, -n}, countAll[2] = {0, 0};
    MPI_Allreduce(count, countAll, 2, MPI_INT, MPI_MAX, comm.comm());
    if (countAll[0] != -countAll[1])
        throw std::runtime_error("VTK output: the ranks pass between " +
                                 std::to_string(-countAll[1]) + " and " +
                                 std::to_string(countAll[0]) + " fields");
    // per field: the largest count, and minus the smallest non-zero one
    constexpr int none = 1000;
    std::vector<int> bounds(2 * mine.size()), all(bounds.size());
    for (std::size_t k = 0; k < mine.size(); ++k) {
        bounds[2 * k] = mine[k];
        bounds[2 * k + 1] = -(mine[k] == 0 ? none : mine[k]);
    }
    MPI_Allreduce(bounds.data(), all.data(), 2 * n, MPI_INT, MPI_MAX, comm.comm());
    std::vector<int> agreed(mine.size());
    for (std::size_t k = 0; k < mine.size(); ++k) {
        const int largest = all[2 * k], smallest = -all[2 * k + 1];
        if (smallest != none && smallest != largest)
            throw std::runtime_error("VTK output: field " + std::to_string(k) + " has " +
                                     std::to_string(smallest) + " components on some ranks and " +
                                     std::to_string(largest) + " on others");
        agreed[k] = largest;
    }
    return agreed;
}

const char* xmlTypeName(int vtkType) {
    switch (vtkType) {
    case VTK_DOUBLE:
        return "Float64";
    case VTK_FLOAT:
        return "Float32";
    case VTK_INT:
        return "Int32";
    case VTK_ID_TYPE:
        return sizeof(vtkIdType) == 8 ? "Int64" : "Int32";
    default:
        throw std::runtime_error("VTK output: no XML type for VTK data type " +
                                 std::to_string(vtkType));
    }
}

std::string pieceName(const std::string& stem, int rank, const char* ext) {
    return stem + "/" + stem + "_" + std::to_string(rank) + ext;
}

/// The summary file `file` naming the pieces of ranks 0..nPieces-1 and declaring the cell
/// arrays and points of `piece` (rank 0's).
void writeSummary(const std::filesystem::path& file, vtkPointSet* piece, bool cells,
                  const std::string& stem, int nPieces, std::optional<double> time) {
    const std::string type = cells ? "PUnstructuredGrid" : "PPolyData";
    const char* ext = cells ? ".vtu" : ".vtp";
    std::string t = "<?xml version=\"1.0\"?>\n<VTKFile type=\"" + type +
                    "\" version=\"1.0\" byte_order=\"" +
                    (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") +
                    "\">\n  <" + type + " GhostLevel=\"0\">\n";
    if (time)
        t += "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" "
             "NumberOfTuples=\"1\" format=\"ascii\">" +
             roundTrip(*time) + "</DataArray>\n    </FieldData>\n";
    auto declare = [&](vtkDataArray* a, const char* fallbackName) {
        const char* name = a->GetName() ? a->GetName() : fallbackName;
        t += std::string("      <PDataArray type=\"") + xmlTypeName(a->GetDataType()) +
             "\" Name=\"" + xmlEscape(name) + "\"";
        if (a->GetNumberOfComponents() != 1)
            t += " NumberOfComponents=\"" + std::to_string(a->GetNumberOfComponents()) + "\"";
        t += "/>\n";
    };
    t += "    <PCellData>\n";
    vtkCellData* cd = piece->GetCellData();
    for (int k = 0; k < cd->GetNumberOfArrays(); ++k) declare(cd->GetArray(k), "");
    t += "    </PCellData>\n    <PPoints>\n";
    declare(piece->GetPoints()->GetData(), "Points");
    t += "    </PPoints>\n";
    for (int r = 0; r < nPieces; ++r)
        t += "    <Piece Source=\"" + xmlEscape(pieceName(stem, r, ext)) + "\"/>\n";
    t += "  </" + type + ">\n</VTKFile>\n";
    writeTextAtomically(file, [&](std::ostream& out) { out << t; });
}

/// Collective over `comm`: writes this rank's piece `<dir>/<stem>/<stem>_<rank>.vtu` (.vtp
/// unless `cells`) from `make`, then rank 0 writes `<dir>/<stem>.pvtu` (.pvtp) naming all
/// pieces. Throws on every rank if any rank failed.
void writePieces(const mesh::Communicator& comm, const std::filesystem::path& dir,
                 const std::string& stem, bool cells, const std::function<Ptr<vtkPointSet>()>& make,
                 const VtkOptions& o, std::optional<double> time) {
    Ptr<vtkPointSet> data;
    std::string error = attempt([&] {
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec))
            throw std::runtime_error("VTK output: cannot write into " + dir.string() +
                                     ": the directory does not exist");
        const auto pieces = dir / stem;
        std::filesystem::create_directory(pieces, ec); // every rank: whoever comes first
        if (!std::filesystem::is_directory(pieces, ec))
            throw std::runtime_error("VTK output: cannot create directory " + pieces.string());
        data = make();
        Ptr<vtkXMLWriter> w;
        if (cells)
            w = Ptr<vtkXMLUnstructuredGridWriter>::New();
        else
            w = Ptr<vtkXMLPolyDataWriter>::New();
        w->SetInputDataObject(0, data);
        runWriter(w, dir / pieceName(stem, comm.rank(), cells ? ".vtu" : ".vtp"), o);
    });
    throwIfAnyFailed(comm, error);
    if (comm.master())
        error = attempt([&] {
            writeSummary(dir / (stem + (cells ? ".pvtu" : ".pvtp")), data, cells, stem, comm.size(),
                         time);
        });
    throwIfAnyFailed(comm, error);
}

/// Collective over m.comm: the cell pieces and summary `<dir>/<stem>.pvtu`.
void writeCellPieces(const Mesh& m, const std::function<const CellTopology&()>& topology,
                     const std::filesystem::path& dir, const std::string& stem,
                     const std::vector<FieldView>& fields, std::optional<double> time,
                     const VtkOptions& o) {
    std::vector<int> components;
    const std::string error = attempt([&] {
        components = checkFields(fields, static_cast<std::size_t>(m.nCells),
                                 static_cast<std::size_t>(m.nCellsWithGhosts()), "cell");
    });
    throwIfAnyFailed(m.comm, error);
    components = agreeComponents(m.comm, components);
    writePieces(
        m.comm, dir, stem, true,
        [&]() -> Ptr<vtkPointSet> {
            auto grid = makeGrid(m, topology(), fields, components);
            if (time) addTimeValue(grid, *time);
            return grid;
        },
        o, time);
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

const VtkSeries::Topology& VtkSeries::topology(const Mesh& m) {
    if (!topo_ || !topo_->matches(m)) {
        auto t = std::make_unique<Topology>();
        t->build(m, options_.nativeCellTypes);
        topo_ = std::move(t);
    }
    return *topo_;
}

void VtkSeries::writeCells(const Mesh& m, double time, int index,
                           const std::vector<FieldView>& cellFields) {
    if (kind_ == Kind::surfaces)
        throw std::runtime_error("VTK output: series '" + basename_ + "' holds surfaces");
    const std::string stem = basename_ + "_" + std::to_string(index);
    if (m.comm.parallel()) {
        writeCellPieces(
            m, [&]() -> const CellTopology& { return topology(m); }, dir_, stem, cellFields, time,
            options_);
        finishStep(m.comm, Kind::cells, index, time, stem + ".pvtu");
        return;
    }
    const auto components = checkFields(cellFields, static_cast<std::size_t>(m.nCells),
                                        static_cast<std::size_t>(m.nCellsWithGhosts()), "cell");
    auto grid = makeGrid(m, topology(m), cellFields, components);
    addTimeValue(grid, time);
    const std::string file = stem + ".vtu";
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
    const std::string stem = basename_ + "_" + std::to_string(index);
    if (m.comm.parallel()) {
        std::vector<int> components;
        const std::string error = attempt([&] {
            const auto nPoly = countPatchFaces(m, patchIds).first;
            components = checkFields(faceFields, nPoly, nPoly, "face");
        });
        throwIfAnyFailed(m.comm, error);
        components = agreeComponents(m.comm, components);
        writePieces(
            m.comm, dir_, stem, false,
            [&]() -> Ptr<vtkPointSet> {
                return makeSurface(m, time, patchIds, faceFields, components);
            },
            options_, time);
        finishStep(m.comm, Kind::surfaces, index, time, stem + ".pvtp");
        return;
    }
    const auto nPoly = countPatchFaces(m, patchIds).first;
    const auto components = checkFields(faceFields, nPoly, nPoly, "face");
    auto pd = makeSurface(m, time, patchIds, faceFields, components);
    const std::string file = stem + ".vtp";
    auto w = Ptr<vtkXMLPolyDataWriter>::New();
    w->SetInputData(pd);
    runWriter(w, dir_ / file, options_);
    kind_ = Kind::surfaces;
    addStep(index, time, file);
    writeCollection();
}

void VtkSeries::finishStep(const mesh::Communicator& comm, Kind kind, int index, double time,
                           const std::string& file) {
    // every rank keeps the same steps; rank 0 alone writes the collection
    kind_ = kind;
    addStep(index, time, file);
    throwIfAnyFailed(comm, comm.master() ? attempt([&] { writeCollection(); }) : std::string());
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

void VtkSeries::resume(double time, const mesh::Communicator& comm) {
    if (!comm.parallel()) {
        readCollection(time);
        return;
    }
    // rank 0 reads and rewrites the collection (the others may not even see the directory's
    // files yet) and sends them its steps: "kind\n" then "index time file\n" per step
    std::string packed, error;
    if (comm.master())
        error = attempt([&] {
            readCollection(time);
            packed = std::to_string(static_cast<int>(kind_)) + "\n";
            for (const auto& s : steps_)
                packed += std::to_string(s.index) + " " + roundTrip(s.time) + " " + s.file + "\n";
        });
    throwIfAnyFailed(comm, error);
    int length = static_cast<int>(packed.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, comm.comm());
    packed.resize(static_cast<std::size_t>(length));
    MPI_Bcast(packed.data(), length, MPI_CHAR, 0, comm.comm());
    if (comm.master()) return;
    steps_.clear();
    std::istringstream in(packed);
    std::string line;
    std::getline(in, line);
    kind_ = static_cast<Kind>(std::stoi(line));
    while (std::getline(in, line)) {
        const auto a = line.find(' '), b = line.find(' ', a + 1);
        Step s{std::stoi(line.substr(0, a)), 0.0, line.substr(b + 1)};
        std::from_chars(line.data() + a + 1, line.data() + b, s.time);
        steps_.push_back(s);
    }
}

void VtkSeries::readCollection(double time) {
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
        // a run may continue on another number of ranks: .vtu and .pvtu steps mix
        const std::string ext = f.substr(dot);
        const Kind k2 = ext == ".vtp" || ext == ".pvtp" ? Kind::surfaces : Kind::cells;
        if (kind_ != Kind::unset && kind_ != k2)
            throw std::runtime_error("VTK output: " + name + " mixes cells and surfaces");
        if (t <= time) {
            kind_ = k2;
            addStep(index, t, f);
        }
    }
    writeCollection();
}

std::filesystem::path writeMeshVtu(const Mesh& m, const std::filesystem::path& file,
                                   const std::vector<FieldView>& cellFields,
                                   const VtkOptions& options) {
    CellTopology topo;
    if (m.comm.parallel()) {
        const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
        const std::string stem = file.stem().string();
        writeCellPieces(
            m,
            [&]() -> const CellTopology& {
                topo.build(m, options.nativeCellTypes);
                return topo;
            },
            dir, stem, cellFields, std::nullopt, options);
        return dir / (stem + ".pvtu");
    }
    topo.build(m, options.nativeCellTypes);
    const auto components = checkFields(cellFields, static_cast<std::size_t>(m.nCells),
                                        static_cast<std::size_t>(m.nCellsWithGhosts()), "cell");
    auto grid = makeGrid(m, topo, cellFields, components);
    auto w = Ptr<vtkXMLUnstructuredGridWriter>::New();
    w->SetInputData(grid);
    runWriter(w, file, options);
    return file;
}

} // namespace freerun::io
