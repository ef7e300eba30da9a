#include "Restart.hpp"

#include <map>
#include <stdexcept>

namespace freerun::run {

namespace {

using io::CheckpointIndex;
using mesh::Vec3;

// What a row of each dataset is: written as the datasets' `index` attribute, and told to
// the reader for files from before the attribute.
const std::map<std::string, CheckpointIndex>& layout() {
    static const std::map<std::string, CheckpointIndex> l = [] {
        std::map<std::string, CheckpointIndex> m{
            {"U_cells", CheckpointIndex::cell},
            {"U_old", CheckpointIndex::cell},
            {"U_old_old", CheckpointIndex::cell},
            {"p_cells", CheckpointIndex::cell},
            {"grad_p", CheckpointIndex::cell},
            {"phi", CheckpointIndex::signedFace},
            {"phi_old", CheckpointIndex::signedFace},
            {"phi_old_old", CheckpointIndex::signedFace},
            {"U_boundary", CheckpointIndex::boundaryFace},
            {"U_patch_values", CheckpointIndex::boundaryFace},
            {"p_boundary", CheckpointIndex::boundaryFace},
            {"p_patch_values", CheckpointIndex::boundaryFace},
            {"nut_cells", CheckpointIndex::cell},
            {"nut_boundary", CheckpointIndex::boundaryFace},
            {"last_step", CheckpointIndex::global},
        };
        // the turbulence models' fields
        for (const char* f : {"nuTilda", "k", "omega"}) {
            const std::string n = f;
            m[n + "_cells"] = m[n + "_old"] = m[n + "_old_old"] = CheckpointIndex::cell;
            m[n + "_boundary"] = CheckpointIndex::boundaryFace;
        }
        return m;
    }();
    return l;
}

// By value: a state moved in is not held twice while the checkpoint is written.
io::CheckpointArray scalars(const std::string& name, std::vector<double> v) {
    return {1, std::move(v), layout().at(name)};
}

io::CheckpointArray vectors(const std::string& name, std::vector<Vec3> v) {
    io::CheckpointArray a{3, {}, layout().at(name)};
    a.values.reserve(3 * v.size());
    for (const Vec3& x : v) a.values.insert(a.values.end(), {x.x(), x.y(), x.z()});
    return a;
}

// Rows of the cell arrays: the local cells with or without ghosts (a checkpoint read on a
// mesh part has the ghosts, one made from a flow state may not).
std::size_t cellRows(const io::CheckpointData& d, const std::string& name, std::size_t owned,
                     std::size_t withGhosts) {
    const auto it = d.arrays.find(name);
    return it != d.arrays.end() && it->second.rows() == owned ? owned : withGhosts;
}

std::vector<double> scalarsOf(const io::CheckpointData& d, const std::string& name, std::size_t n) {
    return d.array(name, n, 1).values;
}

std::vector<Vec3> vectorsOf(const io::CheckpointData& d, const std::string& name, std::size_t n) {
    const auto& a = d.array(name, n, 3).values;
    std::vector<Vec3> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
    return v;
}

// The first n rows (the owned cells of a state with ghosts, for a flow that keeps none).
template <class T> void fitRows(std::vector<T>& v, std::size_t n) {
    if (n < v.size()) v.resize(n);
}

const char* algorithmName(flow::Algorithm a) {
    switch (a) {
    case flow::Algorithm::simple:
        return "simple";
    case flow::Algorithm::simplec:
        return "simplec";
    case flow::Algorithm::pimple:
        return "pimple";
    }
    return "?";
}

} // namespace

io::CheckpointData
makeCheckpoint(const flow::IncompressibleFlow& fl, turbulence::TurbulenceModel* tm,
               const CaseSetup& c, const RunLoopState& loop, const coupling::BodyCoupling* body,
               const std::vector<std::unique_ptr<coupling::PropulsorController>>* controllers) {
    io::CheckpointData d;
    d.mesh = c.meshIdentity;
    d.localMesh = c.mesh.get();
    d.transient = c.transient;
    d.algorithm = algorithmName(c.flow.algorithm);
    flow::FlowState st = fl.state(); // its arrays are moved into the checkpoint
    d.time = st.time;
    d.step = st.steps;
    d.iteration = loop.iteration;
    d.fieldWriteIndex = loop.fieldWriteIndex;
    d.nextWriteTime = loop.nextWriteTime;
    d.firstResidual = loop.firstResidual;
    d.kineticEnergyInitial = loop.kineticEnergyInitial;
    for (auto [name, v] : {std::pair{"U_cells", &st.U},
                           {"U_boundary", &st.Uboundary},
                           {"U_patch_values", &st.UpatchValues},
                           {"U_old", &st.Uold},
                           {"U_old_old", &st.UoldOld},
                           {"grad_p", &st.gradP}})
        d.arrays[name] = vectors(name, std::move(*v));
    for (auto [name, v] : {std::pair{"p_cells", &st.p},
                           {"p_boundary", &st.pboundary},
                           {"p_patch_values", &st.ppatchValues},
                           {"phi", &st.phi},
                           {"phi_old", &st.phiOld},
                           {"phi_old_old", &st.phiOldOld}})
        d.arrays[name] = scalars(name, std::move(*v));
    // the states of the sources, the body and its controllers (not mesh data: the same on
    // every rank)
    auto global = [&](const std::string& dataset, std::vector<double> v) {
        if (!v.empty()) d.arrays[dataset] = {1, std::move(v), CheckpointIndex::global};
    };
    for (const auto& src : c.sources) global("source_" + src->name(), src->state());
    if (body) global("body_" + body->name(), body->checkpointState());
    if (controllers)
        for (const auto& k : *controllers) global("controller_" + k->name(), k->checkpointState());
    // the size of the last step: the next step's BDF2 coefficients and adaptive size
    if (c.transient) d.arrays["last_step"] = scalars("last_step", {st.lastStep});
    if (tm) {
        const auto fields = tm->fields();
        const auto old = tm->oldFields();
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const std::string& n = fields[i]->name();
            d.arrays[n + "_cells"] = scalars(n + "_cells", fields[i]->cells);
            d.arrays[n + "_boundary"] = scalars(n + "_boundary", fields[i]->boundary);
            d.arrays[n + "_old"] = scalars(n + "_old", *old[2 * i]);
            d.arrays[n + "_old_old"] = scalars(n + "_old_old", *old[2 * i + 1]);
        }
        d.arrays["nut_cells"] = scalars("nut_cells", tm->nut());
        d.arrays["nut_boundary"] = scalars("nut_boundary", tm->nutBoundary());
    }
    return d;
}

io::CheckpointData loadCheckpoint(const std::filesystem::path& file, const CaseSetup& c) {
    io::CheckpointReadOptions options;
    options.mesh = &c.meshIdentity; // checked before any dataset is read
    options.untagged = layout();
    io::CheckpointData d = io::readCheckpoint(file, *c.mesh, options);
    const std::string where = "checkpoint '" + file.string() + "': ";
    if (d.transient != c.transient)
        throw io::CheckpointError(where + "a " + (d.transient ? "transient" : "steady") +
                                  " checkpoint (algorithm " + d.algorithm + ") for a " +
                                  (c.transient ? "transient" : "steady") + " case (algorithm " +
                                  algorithmName(c.flow.algorithm) + ")");
    // every dataset present with the mesh's sizes; the same file on every rank, so the same
    // outcome (any() keeps a rank from going on alone all the same)
    std::string error;
    try {
        (void)flowState(d);
    } catch (const io::CheckpointError& e) {
        error = where + e.what();
    }
    if (c.mesh->comm.any(!error.empty()))
        throw io::CheckpointError(
            !error.empty() ? error : where + "a dataset is malformed on another rank");
    return d;
}

flow::FlowState flowState(const io::CheckpointData& d) {
    std::size_t nc, ncg, nf, nb;
    if (d.localMesh) { // local rows of a mesh part
        const mesh::Mesh& m = *d.localMesh;
        nc = static_cast<std::size_t>(m.nCells);
        ncg = static_cast<std::size_t>(m.nCellsWithGhosts());
        nf = static_cast<std::size_t>(m.nFaces());
        nb = static_cast<std::size_t>(m.nFaces() - m.nInternalFaces());
    } else { // global rows of the file
        nc = ncg = static_cast<std::size_t>(d.mesh.cells);
        nf = static_cast<std::size_t>(d.mesh.faces);
        nb = static_cast<std::size_t>(d.mesh.faces - d.mesh.internalFaces);
    }
    auto cells = [&](const std::string& name) { return cellRows(d, name, nc, ncg); };
    flow::FlowState st;
    st.U = vectorsOf(d, "U_cells", cells("U_cells"));
    st.Uboundary = vectorsOf(d, "U_boundary", nb);
    st.UpatchValues = vectorsOf(d, "U_patch_values", nb);
    st.Uold = vectorsOf(d, "U_old", cells("U_old"));
    st.UoldOld = vectorsOf(d, "U_old_old", cells("U_old_old"));
    st.p = scalarsOf(d, "p_cells", cells("p_cells"));
    st.pboundary = scalarsOf(d, "p_boundary", nb);
    st.ppatchValues = scalarsOf(d, "p_patch_values", nb);
    st.phi = scalarsOf(d, "phi", nf);
    st.phiOld = scalarsOf(d, "phi_old", nf);
    st.phiOldOld = scalarsOf(d, "phi_old_old", nf);
    const auto it = d.arrays.find("grad_p");
    if (it != d.arrays.end() && !it->second.values.empty())
        st.gradP = vectorsOf(d, "grad_p", cells("grad_p"));
    st.time = d.time;
    st.steps = static_cast<int>(d.step);
    // absent from checkpoints written before adaptive steps: -1, the deck's step then
    const auto last = d.arrays.find("last_step");
    st.lastStep = last != d.arrays.end() && last->second.values.size() == 1
                      ? last->second.values[0]
                      : (st.steps > 0 ? -1.0 : 0.0);
    return st;
}

RunLoopState
applyCheckpoint(const io::CheckpointData& d, flow::IncompressibleFlow& fl,
                turbulence::TurbulenceModel* tm,
                const std::vector<std::unique_ptr<sources::MomentumSource>>* sources,
                coupling::BodyCoupling* body,
                std::vector<std::unique_ptr<coupling::PropulsorController>>* controllers) {
    // a participant's numbers, from its dataset; `missing`: why its absence is an error
    // (empty: the participant keeps its own state)
    auto restore = [&](const std::string& dataset, const std::string& missing, auto&& set) {
        const auto it = d.arrays.find(dataset);
        if (it == d.arrays.end()) {
            if (missing.empty()) return;
            throw io::CheckpointError(missing);
        }
        try {
            set(it->second.values);
        } catch (const std::invalid_argument& e) {
            throw io::CheckpointError("checkpoint dataset " + dataset + ": " + e.what());
        }
    };
    if (controllers)
        for (const auto& k : *controllers)
            restore("controller_" + k->name(),
                    "the checkpoint has no state of controller '" + k->name() + "'",
                    [&](const std::vector<double>& v) { k->setCheckpointState(v); });
    if (body)
        restore("body_" + body->name(),
                "the checkpoint has no state of body '" + body->name() + "' (dataset body_" +
                    body->name() + "): it was written by a run without that body",
                [&](const std::vector<double>& v) { body->setCheckpointState(v); });
    if (sources)
        for (const auto& src : *sources)
            restore("source_" + src->name(), "",
                    [&](const std::vector<double>& v) { src->setState(v); });
    flow::FlowState st = flowState(d);
    // the cell arrays as the flow keeps them: owned cells, or owned and ghosts
    const flow::FlowState now = fl.state();
    fitRows(st.U, now.U.size());
    fitRows(st.Uold, now.Uold.size());
    fitRows(st.UoldOld, now.UoldOld.size());
    fitRows(st.p, now.p.size());
    if (!st.gradP.empty()) fitRows(st.gradP, now.gradP.empty() ? now.p.size() : now.gradP.size());
    fl.setState(st);
    if (tm) {
        const mesh::Mesh& m = tm->mesh();
        const auto nc = static_cast<std::size_t>(m.nCells);
        const auto ncg = static_cast<std::size_t>(m.nCellsWithGhosts());
        const auto nb = static_cast<std::size_t>(m.nFaces() - m.nInternalFaces());
        // cell arrays as stored (owned, or owned and ghosts), then the ghosts refreshed
        auto cellArray = [&](const std::string& name) {
            std::vector<double> v = scalarsOf(d, name, cellRows(d, name, nc, ncg));
            v.resize(ncg, 0.0);
            m.halo.exchange(v);
            return v;
        };
        const auto fields = tm->fields();
        const auto old = tm->oldFields();
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const std::string& n = fields[i]->name();
            fields[i]->cells = cellArray(n + "_cells");
            fields[i]->boundary = scalarsOf(d, n + "_boundary", nb);
            *old[2 * i] = cellArray(n + "_old");
            *old[2 * i + 1] = cellArray(n + "_old_old");
        }
        tm->setViscosity(cellArray("nut_cells"), scalarsOf(d, "nut_boundary", nb), fl.U);
        fl.setEddyViscosity(tm->nut(), tm->nutBoundary());
    }
    RunLoopState loop;
    loop.iteration = static_cast<int>(d.iteration);
    loop.fieldWriteIndex = static_cast<int>(d.fieldWriteIndex);
    loop.nextWriteTime = d.nextWriteTime;
    loop.firstResidual = d.firstResidual;
    loop.kineticEnergyInitial = d.kineticEnergyInitial;
    return loop;
}

} // namespace freerun::run
