#include "Checkpoint.hpp"

#include <hdf5.h>

#ifndef H5_HAVE_PARALLEL
#error "freerun needs the MPI build of HDF5 (libhdf5-openmpi-dev, HDF5_PREFER_PARALLEL)"
#endif

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace freerun::io {

namespace {

constexpr const char* kFormat = "freerun-checkpoint";
constexpr std::int64_t kVersion = 1;

// FNV-1a, 64 bit: enough to tell two meshes apart (not a cryptographic hash).
struct Fnv1a {
    std::uint64_t h = 14695981039346656037ull;
    void bytes(const void* p, std::size_t n) {
        const auto* c = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) {
            h ^= c[i];
            h *= 1099511628211ull;
        }
    }
    template <class T> void vec(const std::vector<T>& v) {
        const std::uint64_t n = v.size();
        bytes(&n, sizeof n);
        if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
    }
};

// Closes an HDF5 handle when it goes out of scope.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    ~Handle() {
        if (id_ >= 0) close_(id_);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    operator hid_t() const { return id_; }
    bool ok() const { return id_ >= 0; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

void quietHdf5() {
    // errors are reported through CheckpointError, not HDF5's stack dump on stderr
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
    throw CheckpointError("checkpoint '" + file.string() + "': " + what);
}

void writeAttr(hid_t loc, const char* name, hid_t type, const void* value,
               const std::filesystem::path& file) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.ok() || H5Awrite(a, type, value) < 0)
        fail(file, std::string("cannot write attribute ") + name);
}
void writeAttr(hid_t loc, const char* name, double v, const std::filesystem::path& f) {
    writeAttr(loc, name, H5T_NATIVE_DOUBLE, &v, f);
}
void writeAttr(hid_t loc, const char* name, std::int64_t v, const std::filesystem::path& f) {
    writeAttr(loc, name, H5T_NATIVE_INT64, &v, f);
}
void writeAttr(hid_t loc, const char* name, std::uint64_t v, const std::filesystem::path& f) {
    writeAttr(loc, name, H5T_NATIVE_UINT64, &v, f);
}
void writeAttr(hid_t loc, const char* name, const std::string& v, const std::filesystem::path& f) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, v.empty() ? 1 : v.size());
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    writeAttr(loc, name, type, v.empty() ? "" : v.data(), f);
}

void readAttr(hid_t loc, const char* name, hid_t type, void* value,
              const std::filesystem::path& file) {
    if (H5Aexists(loc, name) <= 0) fail(file, std::string("attribute '") + name + "' is missing");
    Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok() || H5Aread(a, type, value) < 0)
        fail(file, std::string("cannot read attribute '") + name + "'");
}
double readDouble(hid_t loc, const char* name, const std::filesystem::path& f) {
    double v = 0;
    readAttr(loc, name, H5T_NATIVE_DOUBLE, &v, f);
    return v;
}
std::int64_t readInt(hid_t loc, const char* name, const std::filesystem::path& f) {
    std::int64_t v = 0;
    readAttr(loc, name, H5T_NATIVE_INT64, &v, f);
    return v;
}
std::string readString(hid_t loc, const char* name, const std::filesystem::path& f) {
    if (H5Aexists(loc, name) <= 0) fail(f, std::string("attribute '") + name + "' is missing");
    Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    Handle type(H5Aget_type(a), H5Tclose);
    if (!a.ok() || H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0)
        fail(f, std::string("attribute '") + name + "' is not a fixed-length string");
    std::string s(H5Tget_size(type), '\0');
    if (H5Aread(a, type, s.data()) < 0) fail(f, std::string("cannot read attribute ") + name);
    s.resize(std::strlen(s.c_str()));
    return s;
}

} // namespace

MeshIdentity meshIdentity(const mesh::Mesh& m) {
    MeshIdentity id;
    id.cells = m.nCells;
    id.faces = m.nFaces();
    id.internalFaces = m.nInternalFaces();
    id.points = static_cast<std::int64_t>(m.points.size());
    Fnv1a h;
    for (const auto& p : m.points) {
        const std::array<double, 3> x{p.x(), p.y(), p.z()};
        h.bytes(x.data(), sizeof x);
    }
    h.vec(m.faceOffsets);
    h.vec(m.facePoints);
    h.vec(m.owner);
    h.vec(m.neighbour);
    for (const auto& p : m.patches) {
        h.bytes(p.name.data(), p.name.size());
        const std::array<std::int64_t, 2> range{p.start, p.size};
        h.bytes(range.data(), sizeof range);
    }
    id.checksum = h.h;
    return id;
}

std::string describe(const MeshIdentity& id) {
    std::ostringstream s;
    char sum[32];
    std::snprintf(sum, sizeof sum, "%016llx", static_cast<unsigned long long>(id.checksum));
    s << id.cells << " cells, " << id.faces << " faces (" << id.internalFaces << " internal), "
      << id.points << " points, geometry checksum " << sum;
    return s.str();
}

const CheckpointArray& CheckpointData::array(const std::string& name, std::size_t rows,
                                             int columns) const {
    const auto it = arrays.find(name);
    if (it == arrays.end()) throw CheckpointError("dataset '" + name + "' is missing");
    if (it->second.columns != columns || it->second.rows() != rows)
        throw CheckpointError("dataset '" + name + "' has " + std::to_string(it->second.rows()) +
                              " x " + std::to_string(it->second.columns) + " values, expected " +
                              std::to_string(rows) + " x " + std::to_string(columns));
    return it->second;
}

const char* toString(CheckpointIndex i) {
    switch (i) {
    case CheckpointIndex::global:
        return "global";
    case CheckpointIndex::cell:
        return "cell";
    case CheckpointIndex::face:
        return "face";
    case CheckpointIndex::signedFace:
        return "signed_face";
    case CheckpointIndex::boundaryFace:
        return "boundary_face";
    }
    return "?";
}

namespace {

using mesh::Label;
using Path = std::filesystem::path;

constexpr const char* kIndexAttribute = "index";

bool parseIndex(const std::string& s, CheckpointIndex& i) {
    for (auto k : {CheckpointIndex::global, CheckpointIndex::cell, CheckpointIndex::face,
                   CheckpointIndex::signedFace, CheckpointIndex::boundaryFace})
        if (s == toString(k)) {
            i = k;
            return true;
        }
    return false;
}

// ---- one outcome on every rank

/// Every rank learns whether any rank failed (`error` non-empty); then all throw the
/// message of the lowest failing rank. Collective; a serial run just throws its own.
void agree(const mesh::Communicator& comm, const std::string& error) {
    const auto first = comm.firstError(error);
    if (first.rank >= 0) throw CheckpointError(first.message);
}

/// Runs `f` and returns its error message (empty if none), for agree().
template <class F> std::string attempt(const Path& file, F&& f) {
    try {
        f();
    } catch (const CheckpointError& e) {
        return e.what();
    } catch (const std::exception& e) {
        return "checkpoint '" + file.string() + "': " + e.what();
    }
    return {};
}

/// The first rank's bytes, on every rank.
std::string broadcast(const mesh::Communicator& comm, std::string bytes) {
    auto length = static_cast<long long>(bytes.size());
    MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, comm.comm());
    bytes.resize(static_cast<std::size_t>(length));
    MPI_Bcast(bytes.data(), static_cast<int>(length), MPI_CHAR, 0, comm.comm());
    return bytes;
}

hid_t fileAccess(const mesh::Communicator& comm) {
    if (!comm.parallel()) return H5Pcreate(H5P_FILE_ACCESS);
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl >= 0) H5Pset_fapl_mpio(fapl, comm.comm(), MPI_INFO_NULL);
    return fapl;
}

// ---- rows: local ids on a rank, global ids in the file

/// The rows of one dataset a rank writes or reads: file rows in increasing order, the
/// local row of each, and whether to negate it on reading (signed values, flipped faces).
struct RowMap {
    hsize_t fileRows = 0;             ///< rows of the dataset in the file
    std::vector<hsize_t> file;        ///< increasing
    std::vector<Label> local;         ///< local row of file[k]
    std::vector<std::uint8_t> negate; ///< per k
    bool whole = false;               ///< file = local = 0 .. fileRows-1, nothing negated
};

struct RowEntry {
    std::int64_t file;
    Label local;
    std::uint8_t negate;
};

RowMap makeRowMap(std::vector<RowEntry> e, hsize_t fileRows) {
    std::sort(e.begin(), e.end(),
              [](const RowEntry& a, const RowEntry& b) { return a.file < b.file; });
    RowMap r;
    r.fileRows = fileRows;
    r.whole = e.size() == fileRows;
    r.file.reserve(e.size());
    r.local.reserve(e.size());
    r.negate.reserve(e.size());
    for (std::size_t k = 0; k < e.size(); ++k) {
        r.whole = r.whole && e[k].file == std::int64_t(k) && e[k].local == Label(k) && !e[k].negate;
        r.file.push_back(static_cast<hsize_t>(e[k].file));
        r.local.push_back(e[k].local);
        r.negate.push_back(e[k].negate);
    }
    if (r.whole) { // the lists are not read then; a plan per dataset is held while writing
        std::vector<hsize_t>().swap(r.file);
        std::vector<Label>().swap(r.local);
        std::vector<std::uint8_t>().swap(r.negate);
    }
    return r;
}

RowMap identityRows(hsize_t n) {
    RowMap r;
    r.fileRows = n;
    r.whole = true;
    return r;
}

const char* rowName(CheckpointIndex i) {
    switch (i) {
    case CheckpointIndex::cell:
        return "cell";
    case CheckpointIndex::face:
    case CheckpointIndex::signedFace:
        return "face";
    case CheckpointIndex::boundaryFace:
        return "boundary face";
    case CheckpointIndex::global:
        break;
    }
    return "row";
}

/// Rows of a mesh dataset in the file: one per cell, face or boundary face of the whole mesh.
std::int64_t globalRows(CheckpointIndex i, const mesh::Mesh& m) {
    switch (i) {
    case CheckpointIndex::cell:
        return m.nGlobalCells;
    case CheckpointIndex::face:
    case CheckpointIndex::signedFace:
        return m.nGlobalFaces;
    case CheckpointIndex::boundaryFace:
        return m.nGlobalFaces - m.nGlobalInternalFaces;
    case CheckpointIndex::global:
        break;
    }
    return 0;
}

Label boundaryFaces(const mesh::Mesh& m) {
    return m.nFaces() - m.nInternalFaces();
}

/// Rows a rank holds of a mesh dataset: its owned cells (cell arrays may have the ghosts
/// too), faces or boundary faces.
Label localRows(CheckpointIndex i, const mesh::Mesh& m) {
    return i == CheckpointIndex::cell           ? m.nCells
           : i == CheckpointIndex::boundaryFace ? boundaryFaces(m)
                                                : m.nFaces();
}

bool flipped(const mesh::Mesh& m, Label f) {
    return !m.faceFlipped.empty() && m.faceFlipped[static_cast<std::size_t>(f)] != 0;
}

std::string globalNumberingProblem(const mesh::Mesh& m) {
    if (m.globalCell.size() != static_cast<std::size_t>(m.nCellsWithGhosts()) ||
        m.globalFace.size() != static_cast<std::size_t>(m.nFaces()))
        return "the mesh has no global cell and face numbering (Mesh::computeGeometry)";
    return {};
}

/// The file rows of rank `m`'s local rows. Writing: its owned cells, the faces it counts
/// (stored in the global orientation) and its boundary faces; global data from rank 0 only.
/// Reading: all its local cells (ghosts included) and faces, signed faces negated where the
/// part stores them reversed; global data whole.
RowMap localRows(CheckpointIndex i, const mesh::Mesh& m, hsize_t rows, hsize_t fileRows,
                 bool reading) {
    std::vector<RowEntry> e;
    switch (i) {
    case CheckpointIndex::global:
        if (reading) return identityRows(fileRows);
        if (!m.comm.master()) return makeRowMap({}, fileRows);
        return identityRows(rows);
    case CheckpointIndex::cell:
        for (Label c = 0; c < (reading ? m.nCellsWithGhosts() : m.nCells); ++c)
            e.push_back({m.globalCell[c], c, 0});
        break;
    case CheckpointIndex::face:
    case CheckpointIndex::signedFace: {
        const bool sign = i == CheckpointIndex::signedFace;
        for (Label f = 0; f < m.nFaces(); ++f)
            if (reading)
                e.push_back({m.globalFace[f], f, std::uint8_t(sign && flipped(m, f))});
            else if (m.countsFace(f))
                e.push_back({m.globalFace[f], f, 0});
        break;
    }
    case CheckpointIndex::boundaryFace:
        for (Label b = 0; b < boundaryFaces(m); ++b)
            e.push_back({m.globalFace[m.nInternalFaces() + b] - m.nGlobalInternalFaces, b, 0});
        break;
    }
    return makeRowMap(std::move(e), fileRows);
}

/// Selects `rows` (all columns) of a dataset space of rank 1 ([n]) or 2 ([n, columns]).
/// Runs of consecutive rows become one hyperslab each (selected in increasing order, as a
/// list of points was): MPI-IO then gets a datatype block per run instead of per value,
/// which on 2 ranks of the 60^3 cavity took 31 MB of each rank's peak.
herr_t selectRows(hid_t space, const RowMap& rows, int rank, int columns) {
    (void)rank; // a rank-1 space reads the first entry of start and count only
    if (rows.file.empty()) return H5Sselect_none(space);
    herr_t status = 0;
    for (std::size_t k = 0; k < rows.file.size() && status >= 0;) {
        std::size_t j = k + 1;
        while (j < rows.file.size() && rows.file[j] == rows.file[j - 1] + 1) ++j;
        const hsize_t start[2] = {rows.file[k], 0};
        const hsize_t count[2] = {hsize_t(j - k), hsize_t(columns)};
        status = H5Sselect_hyperslab(space, k == 0 ? H5S_SELECT_SET : H5S_SELECT_OR, start, nullptr,
                                     count, nullptr);
        k = j;
    }
    return status;
}

/// A contiguous memory space of `n` values (none selected when n = 0).
hid_t memorySpace(std::size_t n) {
    const hsize_t dims = std::max<hsize_t>(n, 1);
    const hid_t space = H5Screate_simple(1, &dims, nullptr);
    if (space >= 0 && n == 0) H5Sselect_none(space);
    return space;
}

// ---- the header: what every rank must agree on before collective writes

template <class T> void appendBytes(std::string& s, const T& v) {
    s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void appendString(std::string& s, const std::string& v) {
    appendBytes(s, v.size());
    s += v;
}

/// Attributes and dataset list (names, columns, indices; rows of global arrays), as bytes.
std::string header(const CheckpointData& d) {
    std::string s;
    appendBytes(s, d.mesh.cells);
    appendBytes(s, d.mesh.faces);
    appendBytes(s, d.mesh.internalFaces);
    appendBytes(s, d.mesh.points);
    appendBytes(s, d.mesh.checksum);
    appendBytes(s, d.transient);
    appendString(s, d.algorithm);
    for (double v : {d.time, d.nextWriteTime, d.firstResidual, d.kineticEnergyInitial})
        appendBytes(s, v);
    for (std::int64_t v : {d.step, d.iteration, d.fieldWriteIndex}) appendBytes(s, v);
    for (const auto& [name, a] : d.arrays) {
        appendString(s, name);
        appendBytes(s, a.columns);
        appendBytes(s, a.index);
        if (a.index == CheckpointIndex::global) appendBytes(s, a.values.size());
    }
    return s;
}

struct Plan {
    const std::string* name;
    const CheckpointArray* array;
    std::shared_ptr<const RowMap> rows; ///< shared by the datasets of one index
};

/// Checks each array's rows against `m` (null: arrays hold global rows) and plans which
/// rows this rank writes where. Collective over comm; the same outcome on every rank.
std::vector<Plan> planWrite(const Path& path, const CheckpointData& d, const mesh::Mesh* m,
                            const mesh::Communicator& comm) {
    std::string error = attempt(path, [&] {
        if (m) {
            const std::string numbering = globalNumberingProblem(*m);
            if (!numbering.empty()) fail(path, numbering);
        }
        for (const auto& [name, a] : d.arrays) {
            if (a.columns < 1 || a.values.size() % std::size_t(a.columns) != 0)
                fail(path, "dataset '" + name + "' is not a whole number of rows");
            if (!m || a.index == CheckpointIndex::global || a.rows() == 0) continue;
            const auto rows = static_cast<Label>(a.rows());
            const bool withGhosts = a.index == CheckpointIndex::cell && m->nGhostCells > 0;
            if (rows != localRows(a.index, *m) && !(withGhosts && rows == m->nCellsWithGhosts())) {
                const std::string expected =
                    std::to_string(localRows(a.index, *m)) +
                    (withGhosts ? " or " + std::to_string(m->nCellsWithGhosts()) + " (with ghosts)"
                                : std::string());
                fail(path, "dataset '" + name + "' has " + std::to_string(rows) + " rows" +
                               (comm.parallel() ? " on rank " + std::to_string(comm.rank()) : "") +
                               ", expected one per " + rowName(a.index) + ": " + expected);
            }
        }
    });
    agree(comm, error);
    // a mesh dataset is empty (e.g. a gradient not computed yet) only if it is on all ranks
    std::vector<int> nonEmpty;
    for (const auto& [name, a] : d.arrays) nonEmpty.push_back(a.values.empty() ? 0 : 1);
    if (comm.parallel()) {
        const std::string mine = header(d);
        const bool same = broadcast(comm, mine) == mine;
        agree(comm, same ? std::string()
                         : "checkpoint '" + path.string() + "': rank " +
                               std::to_string(comm.rank()) +
                               " has other attributes or datasets (names, columns, indices) "
                               "than rank 0");
        if (!nonEmpty.empty())
            MPI_Allreduce(MPI_IN_PLACE, nonEmpty.data(), static_cast<int>(nonEmpty.size()), MPI_INT,
                          MPI_MAX, comm.comm());
    }
    std::vector<Plan> plans;
    // the rows a rank writes of a mesh dataset depend on its index and file size alone (faces
    // and signed faces alike): one map each, not one per dataset
    std::map<std::pair<CheckpointIndex, hsize_t>, std::shared_ptr<const RowMap>> written;
    error = attempt(path, [&] {
        std::size_t k = 0;
        for (const auto& [name, a] : d.arrays) {
            Plan p{&name, &a, {}};
            const bool any = nonEmpty[k++] != 0;
            if (!m) {
                p.rows = std::make_shared<const RowMap>(identityRows(a.rows()));
            } else if (a.index == CheckpointIndex::global) {
                p.rows = std::make_shared<const RowMap>(
                    localRows(a.index, *m, a.rows(), a.rows(), false));
            } else {
                const auto fileRows = static_cast<hsize_t>(any ? globalRows(a.index, *m) : 0);
                if (any && a.values.empty() && localRows(a.index, *m) > 0)
                    fail(path, "dataset '" + name + "' is empty on rank " +
                                   std::to_string(comm.rank()) + " but not on all ranks");
                const CheckpointIndex index =
                    a.index == CheckpointIndex::signedFace ? CheckpointIndex::face : a.index;
                auto& rows = written[{any ? index : CheckpointIndex::global, fileRows}];
                if (!rows)
                    rows = std::make_shared<const RowMap>(
                        any ? localRows(a.index, *m, a.rows(), fileRows, false)
                            : makeRowMap({}, 0));
                p.rows = rows;
            }
            plans.push_back(std::move(p));
        }
    });
    agree(comm, error);
    return plans;
}

void writeDataset(hid_t group, const Plan& p, hid_t transfer, const Path& tmp) {
    const CheckpointArray& a = *p.array;
    const int rank = a.columns == 1 ? 1 : 2;
    const std::array<hsize_t, 2> dims{p.rows->fileRows, hsize_t(a.columns)};
    Handle space(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose);
    Handle ds(H5Dcreate2(group, p.name->c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose);
    if (!ds.ok()) fail(tmp, "cannot create dataset '" + *p.name + "'");
    writeAttr(ds, kIndexAttribute, std::string(toString(a.index)), tmp);
    if (p.rows->fileRows == 0) return;
    herr_t rc;
    if (p.rows->whole) {
        rc = H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, transfer, a.values.data());
    } else {
        const std::size_t cols = std::size_t(a.columns), n = p.rows->file.size() * cols;
        std::vector<double> buffer(n);
        for (std::size_t k = 0; k < p.rows->file.size(); ++k)
            std::copy_n(a.values.data() + std::size_t(p.rows->local[k]) * cols, cols,
                        buffer.data() + k * cols);
        Handle memory(memorySpace(n), H5Sclose);
        if (selectRows(space, *p.rows, rank, a.columns) < 0)
            fail(tmp, "cannot select the rows of dataset '" + *p.name + "'");
        rc = H5Dwrite(ds, H5T_NATIVE_DOUBLE, memory, space, transfer,
                      buffer.empty() ? nullptr : buffer.data());
    }
    if (rc < 0) fail(tmp, "cannot write dataset '" + *p.name + "'");
}

void writeContents(hid_t file, const CheckpointData& d, const std::vector<Plan>& plans,
                   hid_t transfer, const Path& tmp) {
    writeAttr(file, "format", std::string(kFormat), tmp);
    writeAttr(file, "version", kVersion, tmp);
    writeAttr(file, "transient", std::int64_t(d.transient ? 1 : 0), tmp);
    writeAttr(file, "algorithm", d.algorithm, tmp);
    writeAttr(file, "time", d.time, tmp);
    writeAttr(file, "step", d.step, tmp);
    writeAttr(file, "iteration", d.iteration, tmp);
    writeAttr(file, "field_write_index", d.fieldWriteIndex, tmp);
    writeAttr(file, "next_write_time", d.nextWriteTime, tmp);
    writeAttr(file, "first_residual", d.firstResidual, tmp);
    writeAttr(file, "kinetic_energy_initial", d.kineticEnergyInitial, tmp);
    {
        Handle g(H5Gcreate2(file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!g.ok()) fail(tmp, "cannot create group /mesh");
        writeAttr(g, "cells", d.mesh.cells, tmp);
        writeAttr(g, "faces", d.mesh.faces, tmp);
        writeAttr(g, "internal_faces", d.mesh.internalFaces, tmp);
        writeAttr(g, "points", d.mesh.points, tmp);
        writeAttr(g, "checksum", d.mesh.checksum, tmp);
    }
    Handle g(H5Gcreate2(file, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail(tmp, "cannot create group /data");
    for (const Plan& p : plans) writeDataset(g, p, transfer, tmp);
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) fail(tmp, "cannot flush the file");
}

/// The writer: `m` null for arrays that hold global rows (serial).
void write(const Path& path, const CheckpointData& d, const mesh::Mesh* m) {
    quietHdf5();
    const mesh::Communicator comm = m ? m->comm : mesh::Communicator();
    const std::vector<Plan> plans = planWrite(path, d, m, comm);
    // rank 0 names the temporary file; it renames it once every rank has closed it
    long long pid = ::getpid();
    if (comm.parallel()) MPI_Bcast(&pid, 1, MPI_LONG_LONG, 0, comm.comm());
    Path tmp = path;
    tmp += ".tmp." + std::to_string(pid);
    auto removeTmp = [&] {
        std::error_code ec;
        if (comm.master()) std::filesystem::remove(tmp, ec);
    };
    std::string error;
    bool created = false;
    {
        Handle fapl(fileAccess(comm), H5Pclose);
        Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
        error = file.ok() ? "" : "checkpoint '" + tmp.string() + "': cannot create the file";
        created = comm.parallel() ? !comm.any(!file.ok()) : file.ok();
        if (created) {
            Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
            if (comm.parallel()) H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
            error = attempt(tmp, [&] { writeContents(file, d, plans, transfer, tmp); });
        }
    } // closed on every rank
    try {
        agree(comm, error);
        std::string renamed;
        if (comm.master()) {
            std::error_code ec;
            std::filesystem::rename(tmp, path, ec);
            if (ec)
                renamed = "checkpoint '" + path.string() + "': cannot rename " + tmp.string() +
                          ": " + ec.message();
        }
        agree(comm, renamed);
    } catch (...) {
        removeTmp();
        throw;
    }
}

void readContents(hid_t file, const Path& path, const mesh::Mesh* m, const CheckpointReadOptions& o,
                  CheckpointData& d) {
    if (H5Aexists(file, "format") <= 0 || readString(file, "format", path) != kFormat)
        fail(path, "not a freerun checkpoint (no format attribute '" + std::string(kFormat) + "')");
    const std::int64_t version = readInt(file, "version", path);
    if (version != kVersion)
        fail(path, "checkpoint format version " + std::to_string(version) + ", expected " +
                       std::to_string(kVersion));
    d.transient = readInt(file, "transient", path) != 0;
    d.algorithm = readString(file, "algorithm", path);
    d.time = readDouble(file, "time", path);
    d.step = readInt(file, "step", path);
    d.iteration = readInt(file, "iteration", path);
    d.fieldWriteIndex = readInt(file, "field_write_index", path);
    d.nextWriteTime = readDouble(file, "next_write_time", path);
    d.firstResidual = readDouble(file, "first_residual", path);
    d.kineticEnergyInitial = readDouble(file, "kinetic_energy_initial", path);
    {
        Handle g(H5Gopen2(file, "mesh", H5P_DEFAULT), H5Gclose);
        if (!g.ok()) fail(path, "group /mesh is missing");
        d.mesh.cells = readInt(g, "cells", path);
        d.mesh.faces = readInt(g, "faces", path);
        d.mesh.internalFaces = readInt(g, "internal_faces", path);
        d.mesh.points = readInt(g, "points", path);
        readAttr(g, "checksum", H5T_NATIVE_UINT64, &d.mesh.checksum, path);
    }
    if (o.mesh && !(d.mesh == *o.mesh))
        fail(path, "written on a different mesh (" + describe(d.mesh) + ") than this run's (" +
                       describe(*o.mesh) + ")");
    Handle g(H5Gopen2(file, "data", H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail(path, "group /data is missing");
    H5G_info_t info;
    if (H5Gget_info(g, &info) < 0) fail(path, "cannot list group /data");
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        const ssize_t len =
            H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        if (len < 0) fail(path, "cannot list group /data");
        std::string name(static_cast<std::size_t>(len) + 1, '\0');
        H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                           H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(len));
        const std::string where = "dataset /data/" + name;
        Handle ds(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (!ds.ok()) fail(path, "/data/" + name + " is not a dataset");
        Handle space(H5Dget_space(ds), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space);
        std::array<hsize_t, 2> dims{0, 1};
        if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0)
            fail(path, where + " is not of rank 1 or 2");
        CheckpointArray a;
        a.columns = rank == 1 ? 1 : static_cast<int>(dims[1]);
        if (H5Aexists(ds, kIndexAttribute) > 0) {
            const std::string index = readString(ds, kIndexAttribute, path);
            if (!parseIndex(index, a.index))
                fail(path, where + " has index '" + index +
                               "', expected global, cell, face, signed_face or boundary_face");
        } else if (const auto it = o.untagged.find(name); it != o.untagged.end()) {
            a.index = it->second;
        }
        RowMap rows;
        std::size_t rowsHere = dims[0];
        if (!m || a.index == CheckpointIndex::global) {
            rows = identityRows(dims[0]);
        } else {
            const std::int64_t expected = globalRows(a.index, *m);
            if (dims[0] != 0 && dims[0] != static_cast<hsize_t>(expected))
                fail(path, where + " has " + std::to_string(dims[0]) + " rows, expected one per " +
                               rowName(a.index) + " of the mesh: " + std::to_string(expected));
            rows = dims[0] == 0 ? makeRowMap({}, 0) : localRows(a.index, *m, 0, dims[0], true);
            rowsHere = dims[0] == 0                       ? 0
                       : a.index == CheckpointIndex::cell ? m->nCellsWithGhosts()
                                                          : localRows(a.index, *m);
        }
        const std::size_t cols = std::size_t(a.columns);
        a.values.resize(rowsHere * cols);
        if (rows.whole) {
            if (!a.values.empty() &&
                H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()) < 0)
                fail(path, "cannot read " + where);
        } else if (!rows.file.empty()) {
            std::vector<double> buffer(rows.file.size() * cols);
            Handle memory(memorySpace(buffer.size()), H5Sclose);
            if (selectRows(space, rows, rank, a.columns) < 0 ||
                H5Dread(ds, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, buffer.data()) < 0)
                fail(path, "cannot read " + where);
            for (std::size_t k = 0; k < rows.file.size(); ++k) {
                double* to = a.values.data() + std::size_t(rows.local[k]) * cols;
                const double* from = buffer.data() + k * cols;
                for (std::size_t j = 0; j < cols; ++j) to[j] = rows.negate[k] ? -from[j] : from[j];
            }
        }
        d.arrays.emplace(std::move(name), std::move(a));
    }
}

/// The reader: `m` null to read the whole file on this rank.
CheckpointData read(const Path& path, const mesh::Mesh* m, const CheckpointReadOptions& o) {
    quietHdf5();
    const mesh::Communicator comm = m ? m->comm : mesh::Communicator();
    agree(comm, attempt(path, [&] {
              if (m) {
                  const std::string numbering = globalNumberingProblem(*m);
                  if (!numbering.empty()) fail(path, numbering);
              }
              std::error_code ec;
              if (!std::filesystem::is_regular_file(path, ec)) fail(path, "no such file");
              if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file");
          }));
    CheckpointData d;
    std::string error;
    {
        Handle fapl(fileAccess(comm), H5Pclose);
        Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose);
        agree(comm,
              file.ok() ? "" : "checkpoint '" + path.string() + "': cannot open the HDF5 file");
        // independent reads only: a rank that fails here does not leave the others waiting
        // in a collective call; the file is closed (collectively) before the outcome is agreed
        error = attempt(path, [&] { readContents(file, path, m, o, d); });
    }
    agree(comm, error);
    d.localMesh = m;
    return d;
}

} // namespace

void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data,
                     const mesh::Mesh& m) {
    write(path, data, &m);
}

void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data) {
    write(path, data, data.localMesh);
}

CheckpointData readCheckpoint(const std::filesystem::path& path, const mesh::Mesh& m,
                              const CheckpointReadOptions& options) {
    return read(path, &m, options);
}

CheckpointData readCheckpoint(const std::filesystem::path& path) {
    return read(path, nullptr, {});
}

} // namespace freerun::io
