#include "Checkpoint.hpp"

#include "AtomicFile.hpp"

#include <hdf5.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <functional>
#include <sstream>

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

void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& d) {
    quietHdf5();
    writeAtomically(path, [&](const std::filesystem::path& tmp) {
        Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
        if (!file.ok()) fail(tmp, "cannot create the file");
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
        for (const auto& [name, a] : d.arrays) {
            if (a.columns < 1 || a.values.size() % std::size_t(a.columns) != 0)
                fail(tmp, "dataset '" + name + "' is not a whole number of rows");
            const std::array<hsize_t, 2> dims{a.rows(), hsize_t(a.columns)};
            Handle space(H5Screate_simple(a.columns == 1 ? 1 : 2, dims.data(), nullptr), H5Sclose);
            Handle ds(H5Dcreate2(g, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                                 H5P_DEFAULT),
                      H5Dclose);
            if (!ds.ok() || H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                     a.values.empty() ? nullptr : a.values.data()) < 0)
                fail(tmp, "cannot write dataset '" + name + "'");
        }
        if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) fail(tmp, "cannot flush the file");
    });
}

CheckpointData readCheckpoint(const std::filesystem::path& path) {
    quietHdf5();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) fail(path, "no such file");
    if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file");
    Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) fail(path, "cannot open the HDF5 file");
    if (H5Aexists(file, "format") <= 0 || readString(file, "format", path) != kFormat)
        fail(path, "not a freerun checkpoint (no format attribute '" + std::string(kFormat) + "')");
    const std::int64_t version = readInt(file, "version", path);
    if (version != kVersion)
        fail(path, "checkpoint format version " + std::to_string(version) + ", expected " +
                       std::to_string(kVersion));
    CheckpointData d;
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
        Handle ds(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (!ds.ok()) fail(path, "/data/" + name + " is not a dataset");
        Handle space(H5Dget_space(ds), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space);
        std::array<hsize_t, 2> dims{0, 1};
        if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0)
            fail(path, "dataset /data/" + name + " is not of rank 1 or 2");
        CheckpointArray a;
        a.columns = rank == 1 ? 1 : static_cast<int>(dims[1]);
        a.values.resize(dims[0] * (rank == 1 ? 1 : dims[1]));
        if (!a.values.empty() &&
            H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()) < 0)
            fail(path, "cannot read dataset /data/" + name);
        d.arrays.emplace(std::move(name), std::move(a));
    }
    return d;
}

} // namespace freerun::io
