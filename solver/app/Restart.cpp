#include "Restart.hpp"

#include <stdexcept>

namespace freerun::app {

namespace {

using mesh::Vec3;

io::CheckpointArray scalars(const std::vector<double>& v) {
    return {1, v};
}

io::CheckpointArray vectors(const std::vector<Vec3>& v) {
    io::CheckpointArray a{3, {}};
    a.values.reserve(3 * v.size());
    for (const Vec3& x : v) a.values.insert(a.values.end(), {x.x(), x.y(), x.z()});
    return a;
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

io::CheckpointData makeCheckpoint(const flow::IncompressibleFlow& fl, const CaseSetup& c,
                                  const RunLoopState& loop) {
    io::CheckpointData d;
    d.mesh = c.meshIdentity;
    d.transient = c.transient;
    d.algorithm = algorithmName(c.flow.algorithm);
    const flow::FlowState st = fl.state();
    d.time = st.time;
    d.step = st.steps;
    d.iteration = loop.iteration;
    d.fieldWriteIndex = loop.fieldWriteIndex;
    d.nextWriteTime = loop.nextWriteTime;
    d.firstResidual = loop.firstResidual;
    d.kineticEnergyInitial = loop.kineticEnergyInitial;
    d.arrays["U_cells"] = vectors(st.U);
    d.arrays["U_boundary"] = vectors(st.Uboundary);
    d.arrays["U_patch_values"] = vectors(st.UpatchValues);
    d.arrays["U_old"] = vectors(st.Uold);
    d.arrays["U_old_old"] = vectors(st.UoldOld);
    d.arrays["p_cells"] = scalars(st.p);
    d.arrays["p_boundary"] = scalars(st.pboundary);
    d.arrays["p_patch_values"] = scalars(st.ppatchValues);
    d.arrays["phi"] = scalars(st.phi);
    d.arrays["phi_old"] = scalars(st.phiOld);
    d.arrays["phi_old_old"] = scalars(st.phiOldOld);
    d.arrays["grad_p"] = vectors(st.gradP);
    return d;
}

io::CheckpointData loadCheckpoint(const std::filesystem::path& file, const CaseSetup& c) {
    io::CheckpointData d = io::readCheckpoint(file);
    const std::string where = "checkpoint '" + file.string() + "': ";
    const io::MeshIdentity& here = c.meshIdentity;
    if (!(d.mesh == here))
        throw io::CheckpointError(where + "written on a different mesh (" + io::describe(d.mesh) +
                                  ") than the case's (" + io::describe(here) + ")");
    if (d.transient != c.transient)
        throw io::CheckpointError(where + "a " + (d.transient ? "transient" : "steady") +
                                  " checkpoint (algorithm " + d.algorithm + ") for a " +
                                  (c.transient ? "transient" : "steady") + " case (algorithm " +
                                  algorithmName(c.flow.algorithm) + ")");
    try {
        (void)flowState(d); // every dataset present with the mesh's sizes
    } catch (const io::CheckpointError& e) {
        throw io::CheckpointError(where + e.what());
    }
    return d;
}

flow::FlowState flowState(const io::CheckpointData& d) {
    const auto nc = static_cast<std::size_t>(d.mesh.cells);
    const auto nf = static_cast<std::size_t>(d.mesh.faces);
    const auto nb = static_cast<std::size_t>(d.mesh.faces - d.mesh.internalFaces);
    flow::FlowState st;
    st.U = vectorsOf(d, "U_cells", nc);
    st.Uboundary = vectorsOf(d, "U_boundary", nb);
    st.UpatchValues = vectorsOf(d, "U_patch_values", nb);
    st.Uold = vectorsOf(d, "U_old", nc);
    st.UoldOld = vectorsOf(d, "U_old_old", nc);
    st.p = scalarsOf(d, "p_cells", nc);
    st.pboundary = scalarsOf(d, "p_boundary", nb);
    st.ppatchValues = scalarsOf(d, "p_patch_values", nb);
    st.phi = scalarsOf(d, "phi", nf);
    st.phiOld = scalarsOf(d, "phi_old", nf);
    st.phiOldOld = scalarsOf(d, "phi_old_old", nf);
    const auto it = d.arrays.find("grad_p");
    if (it != d.arrays.end() && !it->second.values.empty()) st.gradP = vectorsOf(d, "grad_p", nc);
    st.time = d.time;
    st.steps = static_cast<int>(d.step);
    return st;
}

RunLoopState applyCheckpoint(const io::CheckpointData& d, flow::IncompressibleFlow& fl) {
    fl.setState(flowState(d));
    RunLoopState loop;
    loop.iteration = static_cast<int>(d.iteration);
    loop.fieldWriteIndex = static_cast<int>(d.fieldWriteIndex);
    loop.nextWriteTime = d.nextWriteTime;
    loop.firstResidual = d.firstResidual;
    loop.kineticEnergyInitial = d.kineticEnergyInitial;
    return loop;
}

} // namespace freerun::app
