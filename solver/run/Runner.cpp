#include "Runner.hpp"

#include "PythonScript.hpp"
#include "Restart.hpp"

#include "solver/core/Sampling.hpp"
#include "solver/coupling/BodyCoupling.hpp"
#include "solver/coupling/PropulsorAllocation.hpp"
#include "solver/coupling/PropulsorController.hpp"
#include "solver/flow/FlowDriver.hpp"
#include "solver/io/AtomicFile.hpp"
#include "solver/io/Csv.hpp"
#include "solver/io/Json.hpp"
#include "solver/io/VtkWriter.hpp"
#include "solver/sources/MomentumSource.hpp"

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace freerun::run {

std::atomic<bool> interruptRequested{false};

namespace {

using Clock = std::chrono::steady_clock;
using mesh::Vec3;
namespace fs = std::filesystem;

// Kinetic energy per unit density, 1/2 integral |U|^2 dV (m^5/s^2).
double kineticEnergy(const flow::IncompressibleFlow& fl) {
    double e = 0;
    const auto& m = fl.mesh();
    for (core::Label c = 0; c < m.nCells; ++c) e += 0.5 * fl.U.cells[c].squaredNorm() * m.V[c];
    return m.comm.sum(e);
}

io::Json vec(const Vec3& v) {
    io::Json a = io::Json::array();
    for (int i = 0; i < 3; ++i) a.push_back(v[i]);
    return a;
}

std::string formatDuration(double s) {
    if (!std::isfinite(s) || s < 0) return "--";
    char buf[32];
    if (s < 60)
        std::snprintf(buf, sizeof buf, "%.0fs", s);
    else if (s < 3600)
        std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
    else
        std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) / 60) % 60);
    return buf;
}

// First cell where a field is not finite (divergence report).
std::string firstBadCell(const flow::IncompressibleFlow& fl) {
    const auto& m = fl.mesh();
    for (core::Label c = 0; c < m.nCells; ++c) {
        const bool badU = !fl.U.cells[c].allFinite();
        const bool badP = !std::isfinite(fl.p.cells[c]);
        if (badU || badP) {
            std::ostringstream s;
            s << "field " << (badU ? "U" : "p") << " in cell " << c << " at (" << m.C[c].x() << ", "
              << m.C[c].y() << ", " << m.C[c].z() << ")";
            return s.str();
        }
    }
    return "residuals (fields still finite)";
}

// Unphysical growth without NaN: a cell faster than ten times the largest speed the deck
// sets (CaseSetup::speedScale). Potential flow round a body reaches 2-3 times the free
// stream and a vortex core no more; a flow ten times faster than anything driving it has
// drawn its energy from the discretisation. Empty if none (or no speed scale).
std::string unphysicalGrowth(const flow::IncompressibleFlow& fl, double speedScale) {
    constexpr double factor = 10;
    if (!(speedScale > 0)) return {};
    const auto& m = fl.mesh();
    core::Label worst = -1;
    double fastest = 0;
    for (core::Label c = 0; c < m.nCells; ++c) {
        const double u = fl.U.cells[c].norm();
        if (u > fastest) {
            fastest = u;
            worst = c;
        }
    }
    const double global = m.comm.max(fastest);
    if (!(global > factor * speedScale)) return {};
    std::ostringstream s;
    s << "unphysical growth: |U| = " << global << " m/s";
    if (worst >= 0 && fastest == global) {
        const Vec3& x = m.C[worst];
        s << " in cell " << worst << " at (" << x.x() << ", " << x.y() << ", " << x.z() << ")";
    }
    s << ", more than " << factor << " times the largest speed the deck sets (" << speedScale
      << " m/s: boundary and initial velocities, what the momentum sources can drive)";
    return s.str();
}

// A step whose body-flow coupling ended far from converged (its relative residual above
// 0.1 after the outer iterations, or not finite): the body's loads and motion disagree by
// a tenth, and the steps after it would build on that. Empty if the step is fine.
std::string couplingFailure(const coupling::BodyCoupling& b, const flow::StepResult& step) {
    constexpr double limit = 0.1;
    if (b.iterations() == 0 || b.residual() < limit) return {};
    const auto& s = b.state();
    std::ostringstream m;
    m << "the coupling of body '" << b.name() << "' did not converge in the step: residual "
      << b.residual() << " after " << step.outerIterations
      << " outer iterations (more solver.outer_correctors, a smaller time.step, or "
         "bodies.<i>.coupling.relaxation: iqn-ils); the body at ("
      << s.position.x() << ", " << s.position.y() << ", " << s.position.z() << ") m, velocity ("
      << s.linearVelocity.x() << ", " << s.linearVelocity.y() << ", " << s.linearVelocity.z()
      << ") m/s";
    return m.str();
}

// Time steps, Courant numbers and outer iterations of a transient run (this run's steps).
struct StepStatistics {
    int steps = 0, unconverged = 0, outerMax = 0;
    long outerSum = 0;
    double dtMin = 1e300, dtMax = 0, courantMax = 0, courantMeanSum = 0;

    void add(const flow::StepResult& r, double dt) {
        ++steps;
        dtMin = std::min(dtMin, dt);
        dtMax = std::max(dtMax, dt);
        courantMax = std::max(courantMax, r.courant.max);
        courantMeanSum += r.courant.mean;
        outerSum += r.outerIterations;
        outerMax = std::max(outerMax, r.outerIterations);
        if (!r.converged) ++unconverged;
    }
    void write(io::Json& s, const flow::StepResult& last, const CaseSetup& c) const {
        if (steps == 0) return;
        io::Json dt = io::Json::object();
        dt["adaptive"] = c.time.adaptive();
        dt["min"] = dtMin;
        dt["max"] = dtMax;
        s["time_step"] = dt;
        io::Json co = io::Json::object();
        co["max"] = last.courant.max; // of the last step
        co["mean"] = last.courant.mean;
        co["max_over_run"] = courantMax;
        co["mean_over_run"] = courantMeanSum / steps;
        if (c.time.adaptive()) co["target"] = c.time.maxCourant;
        s["courant"] = co;
        io::Json o = io::Json::object();
        o["correctors"] = c.flow.outerCorrectors;
        o["tolerance"] = c.flow.outerTolerance;
        o["mean"] = double(outerSum) / steps;
        o["max"] = outerMax;
        o["steps_not_converged"] = unconverged;
        s["outer_iterations"] = o;
    }
};

// The turbulence model in the flow's steps (FlowDriver stages): old time levels when a step
// begins, its equations with the final U and phi of each step or steady iteration, and the
// eddy viscosity for the next.
class TurbulenceStage : public flow::StepParticipant {
public:
    TurbulenceStage(turbulence::TurbulenceModel& tm, flow::IncompressibleFlow& fl)
        : tm_(tm), fl_(fl) {}
    void beginStep(const core::TimeStep&) override { tm_.storeOldTime(); }
    void endIteration(const core::TimeStep& ts, flow::Residuals& r) override {
        std::vector<Eigen::Matrix3d> gradU;
        for (const auto& t : tm_.correct(fl_.U, fl_.relativeFlux(), ts, &gradU)) {
            r.transport.emplace_back(t.field, t.residual);
            r.iterationsTransport = std::max(r.iterationsTransport, t.iterations);
        }
        fl_.setEddyViscosity(tm_.nut(), tm_.nutBoundary());
        // the flow's next outer iteration starts from this U (unless something changes it)
        fl_.offerVelocityGradient(tm_.gradientScheme(), std::move(gradU));
    }

private:
    turbulence::TurbulenceModel& tm_;
    flow::IncompressibleFlow& fl_;
};

// A restart from a checkpoint older than the history (a periodic checkpoint of a run that was
// killed later): drop the rows after it, so the continued history has each row once.
void trimHistory(const fs::path& file, double last) {
    if (!fs::exists(file)) return;
    io::CsvTable t;
    try {
        t = io::readCsv(file);
    } catch (const io::CsvError&) {
        return; // the append below checks the header and reports a mismatch
    }
    bool later = false;
    for (const auto& row : t.rows) later = later || row.at(0) > last;
    if (!later) return;
    io::writeAtomically(file, [&](const fs::path& tmp) {
        io::CsvWriter w(tmp, t.columns);
        for (const auto& row : t.rows)
            if (row.at(0) <= last) w.row(row);
    });
}

// The columns of motion.csv (Outputs::motionRow).
std::vector<std::string>
motionColumns(const coupling::BodyCoupling& body,
              const std::vector<std::unique_ptr<coupling::PropulsorController>>& controllers) {
    std::vector<std::string> c{"time", "x",  "y",  "z",  "roll", "pitch", "yaw", "qw",
                               "qx",   "qy", "qz", "u",  "v",    "w",     "p",   "q",
                               "r",    "du", "dv", "dw", "dp",   "dq",    "dr"};
    for (const char* part : {"fluid", "propulsor"})
        for (const char* k : {"X", "Y", "Z", "K", "M", "N"})
            c.push_back(std::string(k) + "_" + part);
    c.insert(c.end(), {"X_gravity", "Y_gravity", "Z_gravity"});
    // each applied load (point force, spring and damper) by its name
    for (const auto& l : body.appliedLoads())
        for (const char* k : {"X", "Y", "Z", "K", "M", "N"})
            c.push_back(std::string(k) + "_" + l.name);
    c.insert(c.end(), {"ramp", "outer_iterations", "coupling_residual", "relaxation_factor"});
    // each controller: its set point and measurement (SI: m, m/s, rad, rad/s), the thrust
    // it demanded in all (N) and its integral
    for (const auto& k : controllers)
        for (const char* part : {"setpoint", "measurement", "thrust", "integral"})
            c.push_back(k->name() + "_" + part);
    return c;
}

class Outputs {
public:
    /// `restartIteration` (iteration or step of the checkpoint, < 0 for a fresh run) and
    /// `restartTime`: continue the histories and the .pvd series instead of starting over.
    Outputs(const CaseSetup& c, const flow::IncompressibleFlow& fl, turbulence::TurbulenceModel* tm,
            const coupling::BodyCoupling* body,
            const std::vector<std::unique_ptr<coupling::PropulsorController>>* controllers,
            int restartIteration, double restartTime)
        : c_(c), fl_(fl), tm_(tm), body_(body), controllers_(controllers),
          fields_(c.outputDirectory, "fields"), surfaces_(c.outputDirectory, "surfaces"),
          locator_(*c.mesh) {
        const bool restart = restartIteration >= 0;
        // residuals.csv is by iteration or step, forces.csv and the series by iteration or time
        const double restartAt = c.transient ? restartTime : double(restartIteration);
        const auto mode = restart ? io::CsvWriter::Mode::append : io::CsvWriter::Mode::truncate;
        if (restart) { // collective
            fields_.resume(restartAt, c.mesh->comm);
            surfaces_.resume(restartAt, c.mesh->comm);
        }
        if (!c.mesh->comm.master()) return; // histories are written by rank 0
        if (restart) {
            trimHistory(c.outputDirectory / "residuals.csv", restartIteration);
            trimHistory(c.outputDirectory / "forces.csv", restartAt);
            trimHistory(c.outputDirectory / "propulsors.csv", restartAt);
            trimHistory(c.outputDirectory / "motion.csv", restartAt);
        }
        if (body_)
            motion_ = std::make_unique<io::CsvWriter>(c.outputDirectory / "motion.csv",
                                                      motionColumns(*body_, *controllers_), mode);
        std::vector<std::string> rc{c.transient ? "step" : "iteration"};
        if (c.transient) rc.push_back("time");
        rc.insert(rc.end(), {"Ux", "Uy", "Uz", "p"});
        for (const auto& name : transportNames()) rc.push_back(name);
        rc.insert(rc.end(), {"continuity", "iterations_U", "iterations_p"});
        if (tm_) rc.push_back("iterations_turbulence");
        if (c.transient)
            rc.insert(rc.end(), {"dt", "Co_max", "Co_mean", "outer_iterations", "outer_residual"});
        residuals_ = std::make_unique<io::CsvWriter>(c.outputDirectory / "residuals.csv", rc, mode);
        if (!c.forces.empty()) {
            std::vector<std::string> cols{c.transient ? "time" : "iteration"};
            for (const auto& g : c.forces)
                for (const char* part : {"Fx", "Fy", "Fz", "Fpx", "Fpy", "Fpz", "Fvx", "Fvy", "Fvz",
                                         "Mx", "My", "Mz", "Cx", "Cy", "Cz"})
                    cols.push_back(g.name + "_" + part);
            forces_ = std::make_unique<io::CsvWriter>(c.outputDirectory / "forces.csv", cols, mode);
        }
        if (!c.sources.empty()) {
            // every source's reported scalars, <name>_<quantity>
            std::vector<std::string> cols{c.transient ? "time" : "iteration"};
            for (const auto& src : c.sources)
                for (const auto& [key, value] : src->report())
                    cols.push_back(src->name() + "_" + key);
            if (cols.size() > 1)
                propulsors_ = std::make_unique<io::CsvWriter>(c.outputDirectory / "propulsors.csv",
                                                              cols, mode);
        }
    }

    /// One row of the histories; `step` (transient) adds the step's size, Courant number
    /// and outer iterations.
    void history(int it, double t, const flow::Residuals& r, const flow::StepResult* step,
                 double dt) {
        // forces are reductions: every rank computes them, rank 0 writes
        std::vector<flow::ForceResult> f;
        for (const auto& g : c_.forces) f.push_back(flow::computeForces(fl_, g));
        if (!residuals_) return;
        std::vector<double> row{double(it)};
        if (c_.transient) row.push_back(t);
        row.insert(row.end(), {r.Ux, r.Uy, r.Uz, r.p});
        for (const auto& name : transportNames()) {
            double v = 0;
            for (const auto& [n, value] : r.transport)
                if (n == name) v = value;
            row.push_back(v);
        }
        row.insert(row.end(), {r.continuity, double(r.iterationsU), double(r.iterationsP)});
        if (tm_) row.push_back(double(r.iterationsTransport));
        if (step)
            row.insert(row.end(), {dt, step->courant.max, step->courant.mean,
                                   double(step->outerIterations), step->lastResidual});
        residuals_->row(row);
        if (forces_) {
            std::vector<double> row{c_.transient ? t : double(it)};
            for (const auto& fg : f)
                for (const Vec3& v :
                     {fg.force(), fg.pressure, fg.viscous, fg.moment(), fg.coefficient})
                    row.insert(row.end(), {v.x(), v.y(), v.z()});
            forces_->row(row);
        }
        if (motion_) motionRow(t, step);
        if (propulsors_) {
            std::vector<double> row{c_.transient ? t : double(it)};
            for (const auto& src : c_.sources)
                for (const auto& [key, value] : src->report()) row.push_back(value);
            propulsors_->row(row);
        }
    }

    /// One row of motion.csv: the body's pose (Euler angles in degrees, ZYX), velocities and
    /// accelerations in body axes (m/s, deg/s; m/s^2, deg/s^2), the loads on it in body axes
    /// about the CG (N, N m): the fluid's (ramped, with the buoyancy), the propulsors'
    /// reactions, the weight and each applied load, and the coupling's numbers.
    void motionRow(double t, const flow::StepResult* step) {
        const auto& b = *body_;
        const auto& s = b.state();
        const Vec3 e = motion::eulerAnglesZyxDegrees(s.attitude);
        const double deg = 180 / M_PI;
        const auto& a = b.acceleration();
        std::vector<double> row{
            t,     s.position.x(), s.position.y(), s.position.z(), e.x(),         e.y(),
            e.z(), s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z()};
        for (int i = 0; i < 3; ++i) row.push_back(s.linearVelocity[i]);
        for (int i = 0; i < 3; ++i) row.push_back(s.angularVelocity[i] * deg);
        for (int i = 0; i < 6; ++i) row.push_back(a[i] * (i < 3 ? 1.0 : deg));
        for (const motion::Vector6& w : {b.hydrodynamicWrench(), b.propulsorWrench()})
            for (int i = 0; i < 6; ++i) row.push_back(w[i]);
        const motion::Vector6 g = b.gravityWrench();
        for (int i = 0; i < 3; ++i) row.push_back(g[i]);
        for (const motion::Vector6& w : b.appliedWrenches(t))
            for (int i = 0; i < 6; ++i) row.push_back(w[i]);
        row.insert(row.end(), {b.rampFactor(), double(step ? step->outerIterations : 0),
                               b.iterations() > 0 ? b.residual() : 0.0,
                               b.iterations() > 0 ? b.relaxationFactor() : 0.0});
        for (const auto& k : *controllers_)
            row.insert(row.end(),
                       {k->spec().setpoint, k->measurement(), k->output(), k->pid().integral()});
        motion_->row(row);
    }

    /// Per body in summary.json: the final state and the extrema over the run's steps.
    io::Json bodiesJson() const {
        io::Json all = io::Json::array();
        if (!body_) return all;
        const auto& s = body_->state();
        io::Json j = io::Json::object();
        j["name"] = body_->name();
        j["position"] = vec(s.position);
        j["euler_angles_deg"] = vec(motion::eulerAnglesZyxDegrees(s.attitude));
        j["quaternion"] =
            io::Json::array({s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z()});
        j["velocity"] = vec(s.linearVelocity);
        j["angular_velocity_deg_s"] = vec(s.angularVelocity * (180 / M_PI));
        const auto& f = body_->hydrodynamicWrench();
        j["fluid_force"] = vec(f.head<3>());
        j["fluid_moment"] = vec(f.tail<3>());
        const auto& pw = body_->propulsorWrench();
        j["propulsor_force"] = vec(pw.head<3>());
        j["propulsor_moment"] = vec(pw.tail<3>());
        j["buoyancy"] = vec(body_->buoyancy());
        io::Json x = io::Json::object();
        x["max_speed"] = body_->maxSpeed();
        x["displacement_max"] = body_->maxDisplacement();
        x["euler_angles_abs_max_deg"] = vec(body_->maxEulerAngles());
        j["extrema"] = x;
        all.push_back(j);
        return all;
    }

    void fields(double t, int index) {
        const auto ps = fl_.staticPressureCells();
        std::vector<double> prgh(fl_.p.cells.size());
        for (std::size_t i = 0; i < prgh.size(); ++i)
            prgh[i] = fl_.settings().density * fl_.p.cells[i];
        std::vector<io::FieldView> cellFields{
            {"U", {}, fl_.U.cells}, {"p", ps, {}}, {"p_rgh", prgh, {}}};
        // with a free surface p is absolute, and p_gauge = p - p_atm
        const std::vector<double> pGauge = gauge(ps);
        if (!pGauge.empty()) cellFields.push_back({"p_gauge", pGauge, {}});
        // in a rotating frame: the velocity in the earth frame, and the pressure without its
        // centrifugal part, p - rho |Omega x r|^2 / 2 (docs/rotating-frames.md)
        std::vector<Vec3> uAbsolute;
        std::vector<double> pReduced;
        if (c_.frame) {
            const auto& m = *c_.mesh;
            uAbsolute.resize(fl_.U.cells.size());
            pReduced.resize(ps.size());
            const double rho = fl_.settings().density;
            for (std::size_t i = 0; i < uAbsolute.size(); ++i) {
                uAbsolute[i] = fl_.U.cells[i] + c_.frame->frameVelocity(m.C[i]);
                pReduced[i] = ps[i] - rho * c_.frame->centrifugalPotential(m.C[i]);
            }
            cellFields.push_back({"U_absolute", {}, uAbsolute});
            cellFields.push_back({"p_reduced", pReduced, {}});
        }
        if (tm_) {
            for (const core::ScalarField* f : tm_->fields())
                cellFields.push_back({f->name(), f->cells, {}});
            cellFields.push_back({"nut", tm_->nut(), {}});
            cellFields.push_back({"wallDistance", tm_->wallDistance(), {}});
        }
        std::vector<Vec3> sourceForce;
        if (!c_.sources.empty()) {
            // the sources' force density on the fluid, N/m^3 (explicit part at the present U)
            const auto& m = *c_.mesh;
            std::vector<Vec3> su(static_cast<std::size_t>(m.nCells), Vec3::Zero());
            std::vector<double> sp(static_cast<std::size_t>(m.nCells), 0.0);
            for (const auto& src : c_.sources) src->add(su, sp);
            sourceForce.resize(static_cast<std::size_t>(m.nCellsWithGhosts()), Vec3::Zero());
            const double rho = fl_.settings().density;
            for (core::Label i = 0; i < m.nCells; ++i)
                sourceForce[i] = rho * (su[i] + sp[i] * fl_.U.cells[i]);
            cellFields.push_back({"propulsorForce", {}, sourceForce});
        }
        fields_.writeCells(*c_.mesh, t, index, cellFields);
        if (!c_.surfacePatches.empty()) {
            const SurfaceValues sv = surfaceValues();
            const std::vector<double> surfaceGauge = gauge(sv.p);
            std::vector<io::FieldView> surfaceFields{{"p", sv.p, {}},
                                                     {"wallShearStress", {}, sv.tau},
                                                     {"yPlus", sv.yPlus, {}},
                                                     {"Cf", sv.cf, {}}};
            if (!surfaceGauge.empty()) surfaceFields.push_back({"p_gauge", surfaceGauge, {}});
            surfaces_.writeSurfaces(*c_.mesh, t, index, c_.surfacePatches, surfaceFields);
        }
    }

    /// p - p_atm of static pressures p with a free surface; empty without one.
    std::vector<double> gauge(const std::vector<double>& p) const {
        const auto& s = fl_.settings();
        if (!s.freeSurfaceZ) return {};
        std::vector<double> g(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) g[i] = p[i] - s.atmosphericPressure;
        return g;
    }

    /// p (Pa), wall shear stress (Pa), y+ and Cf = |tau_w| / (rho U_ref^2 / 2) on the
    /// surface patches' faces, patch after patch.
    struct SurfaceValues {
        std::vector<double> p, yPlus, cf;
        std::vector<Vec3> tau;
    };
    SurfaceValues surfaceValues() const {
        SurfaceValues sv;
        const double q = 0.5 * fl_.settings().density * c_.referenceSpeed * c_.referenceSpeed;
        for (int p : c_.surfacePatches) {
            const auto pi = static_cast<std::size_t>(p);
            const auto& pa = c_.mesh->patches[pi];
            for (core::Label f = pa.start; f < pa.start + pa.size; ++f)
                sv.p.push_back(fl_.staticPressureFace(f));
            const auto tau = flow::wallShearStress(fl_, pi);
            const auto yp = flow::wallYPlus(fl_, pi);
            sv.tau.insert(sv.tau.end(), tau.begin(), tau.end());
            sv.yPlus.insert(sv.yPlus.end(), yp.begin(), yp.end());
            for (const Vec3& t : tau) sv.cf.push_back(t.norm() / q);
        }
        return sv;
    }

    /// Per surface patch: the face table walls/<patch>.csv (rank 0 gathers the faces in
    /// global face order) and the y+ summary (min, area-weighted mean, max).
    io::Json wallTables() const {
        io::Json all = io::Json::object();
        if (c_.surfacePatches.empty()) return all;
        const auto& m = *c_.mesh;
        const auto& comm = m.comm;
        const SurfaceValues sv = surfaceValues();
        if (comm.master()) fs::create_directories(c_.outputDirectory / "walls");
        std::size_t offset = 0;
        for (int p : c_.surfacePatches) {
            const auto& pa = m.patches[static_cast<std::size_t>(p)];
            constexpr int nv = 12;
            std::vector<double> rows;
            double ymin = 1e300, ymax = -1e300, ysum = 0, area = 0;
            for (core::Label i = 0; i < pa.size; ++i) {
                const core::Label f = pa.start + i;
                const std::size_t k = offset + static_cast<std::size_t>(i);
                const Vec3& x = m.Cf[f];
                const Vec3& t = sv.tau[k];
                rows.insert(rows.end(), {double(m.globalFace[f]), x.x(), x.y(), x.z(), m.magSf[f],
                                         sv.p[k], t.x(), t.y(), t.z(), sv.yPlus[k], sv.cf[k], 0.0});
                ymin = std::min(ymin, sv.yPlus[k]);
                ymax = std::max(ymax, sv.yPlus[k]);
                ysum += sv.yPlus[k] * m.magSf[f];
                area += m.magSf[f];
            }
            offset += static_cast<std::size_t>(pa.size);
            const auto gathered = comm.allGather(rows);
            ymin = comm.min(ymin);
            ymax = comm.max(ymax);
            ysum = comm.sum(ysum);
            area = comm.sum(area);
            if (!comm.master()) continue;
            io::Json y = io::Json::object();
            y["min"] = ymin;
            y["mean"] = area > 0 ? ysum / area : 0.0;
            y["max"] = ymax;
            all[pa.name] = y;
            std::vector<std::size_t> order(gathered.size() / nv);
            for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
            std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
                return gathered[nv * a] < gathered[nv * b];
            });
            io::CsvWriter w(c_.outputDirectory / "walls" / (pa.name + ".csv"),
                            {"x", "y", "z", "area", "p", "tau_x", "tau_y", "tau_z", "yPlus", "Cf"});
            for (std::size_t i : order)
                w.row(std::vector<double>(gathered.begin() + long(nv * i + 1),
                                          gathered.begin() + long(nv * i + 11)));
        }
        return all;
    }

    std::vector<std::string> transportNames() const {
        std::vector<std::string> n;
        if (tm_)
            for (const core::ScalarField* f : tm_->fields()) n.push_back(f->name());
        return n;
    }

    void lines() {
        if (c_.lines.empty()) return;
        const auto& comm = c_.mesh->comm;
        if (comm.master()) fs::create_directories(c_.outputDirectory / "lines");
        core::GradientScheme grad(*c_.mesh, fl_.settings().gradient);
        const auto gU = grad(fl_.U);
        const auto gp = grad(fl_.p);
        for (const auto& l : c_.lines) {
            // each point is sampled by the rank holding the nearest cell or wall face
            const auto points = core::linePoints(l.start, l.end, l.points);
            std::vector<double> values(4 * points.size());
            for (std::size_t i = 0; i < points.size(); ++i) {
                const Vec3& x = points[i];
                const Vec3 u = core::sampleAt(locator_, fl_.U, gU, x);
                const double pk = core::sampleAt(locator_, fl_.p, gp, x);
                const auto& s = fl_.settings();
                const double p = s.density * (pk + s.gravity.dot(x - s.referencePoint));
                if (comm.parallel()) {
                    // the rank with the nearest candidate; equally near: the smallest key,
                    // as PointLocator::find chooses within a rank
                    const auto hit = locator_.find(x);
                    const double best = comm.min(hit.distance);
                    const bool near = hit.distance <= best * (1 + 1e-10);
                    const double key = near ? static_cast<double>(hit.key) : 1e300;
                    if (comm.min(key) != key || !near) continue;
                }
                values[4 * i] = u.x();
                values[4 * i + 1] = u.y();
                values[4 * i + 2] = u.z();
                values[4 * i + 3] = p;
            }
            comm.sum(values.data(), static_cast<int>(values.size()));
            if (!comm.master()) continue;
            const fs::path file = c_.outputDirectory / "lines" / (l.name + ".csv");
            io::CsvWriter w(file, {"distance", "x", "y", "z", "Ux", "Uy", "Uz", "p"});
            for (std::size_t i = 0; i < points.size(); ++i) {
                const Vec3& x = points[i];
                w.row({(x - l.start).norm(), x.x(), x.y(), x.z(), values[4 * i], values[4 * i + 1],
                       values[4 * i + 2], values[4 * i + 3]});
            }
        }
    }

    /// The final values each source that reports (the propulsors) reports, and the force and moment
    /// (about its reference point: the origin) it puts on the fluid.
    io::Json sourcesJson() const {
        io::Json all = io::Json::object();
        for (const auto& src : c_.sources) {
            if (src->report().empty()) continue; // nothing that changes (pressure_gradient)
            const auto [force, moment] = src->load(*c_.mesh, Vec3::Zero(), fl_.settings().density);
            io::Json j = io::Json::object();
            j["type"] = src->type();
            j["description"] = src->describe(); // geometry, loading, mode, inflow method, body
            for (const auto& [key, value] : src->report())
                j[key] = std::isfinite(value) ? io::Json(value) : io::Json(nullptr);
            j["force_on_fluid"] = vec(force);
            j["moment_on_fluid"] = vec(moment);
            all[src->name()] = j;
        }
        return all;
    }

    io::Json forcesJson() const {
        io::Json all = io::Json::object();
        for (const auto& g : c_.forces) {
            const auto f = flow::computeForces(fl_, g);
            io::Json j = io::Json::object();
            j["force"] = vec(f.force());
            j["pressure"] = vec(f.pressure);
            j["viscous"] = vec(f.viscous);
            j["moment"] = vec(f.moment());
            j["coefficient"] = vec(f.coefficient);
            j["pressure_coefficient"] = vec(f.pressureCoefficient());
            j["viscous_coefficient"] = vec(f.viscousCoefficient());
            j["moment_coefficient"] = vec(f.momentCoefficient);
            j["wetted_area"] = f.wettedArea;
            all[g.name] = j;
        }
        return all;
    }

private:
    const CaseSetup& c_;
    const flow::IncompressibleFlow& fl_;
    turbulence::TurbulenceModel* tm_;
    const coupling::BodyCoupling* body_;
    const std::vector<std::unique_ptr<coupling::PropulsorController>>* controllers_;
    io::VtkSeries fields_, surfaces_;
    core::PointLocator locator_;
    std::unique_ptr<io::CsvWriter> residuals_, forces_, propulsors_, motion_;
};

} // namespace

RunResult runCase(const io::Deck& deck, CaseSetup& c, int threads, std::ostream& out, bool tty,
                  const io::CheckpointData* restart) {
    const auto t0 = Clock::now();
    auto fl = makeFlow(deck, c);
    auto tm = makeTurbulence(c, *fl);
    const mesh::Communicator& comm = c.mesh->comm;
    // a body carries the whole mesh (docs/coupling.md)
    std::unique_ptr<mesh::RigidMeshMotion> meshMotion;
    std::unique_ptr<coupling::BodyCoupling> body;
    std::vector<std::unique_ptr<coupling::PropulsorController>> controllers;
    if (!c.bodies.empty()) {
        meshMotion = std::make_unique<mesh::RigidMeshMotion>(*c.mesh);
        body = std::make_unique<coupling::BodyCoupling>(*fl, *meshMotion, c.bodies.front());
        for (const auto& src : c.sources)
            if (src->ridesOnBody()) body->addPropulsor(*src);
        for (const auto& k : c.controllers)
            controllers.push_back(std::make_unique<coupling::PropulsorController>(k.spec, *body));
    }
    RunLoopState loop;
    if (restart)
        loop = applyCheckpoint(*restart, *fl, tm.get(), &c.sources, body.get(), &controllers);
    // the controllers' demands shared by their propulsors: from their present outputs (0, or
    // the checkpoint's) on
    std::optional<coupling::PropulsorAllocation> allocation;
    if (!controllers.empty()) {
        std::vector<const coupling::PropulsorController*> ks;
        for (const auto& k : controllers) ks.push_back(k.get());
        std::vector<coupling::AllocatedPropulsor> ps;
        for (const auto& a : c.allocation)
            ps.push_back({c.sources[a.source].get(), a.weight, a.minThrust, a.maxThrust});
        allocation.emplace(c.bodies.front().initial, coupling::PropulsorAllocation::of(ks), ps);
    }
    if (restart && fl->lastStep() < 0) { // a checkpoint from before adaptive steps
        flow::FlowState st = fl->state();
        st.lastStep = c.time.step;
        fl->setState(st);
    }
    if (comm.master()) fs::create_directories(c.outputDirectory);
    if (comm.parallel()) MPI_Barrier(comm.comm());
    Outputs outputs(c, *fl, tm.get(), body.get(), &controllers, restart ? loop.iteration : -1,
                    fl->time());
    const double energy0 = restart ? loop.kineticEnergyInitial : kineticEnergy(*fl);

    // the flow and what takes part in its iterations and steps
    flow::FlowDriver driver(*fl);
    // the controllers and their allocation first (their demands hold for the step), then
    // the body: the mesh moves before anything reads it
    for (const auto& k : controllers) driver.add(*k);
    if (allocation) driver.add(*allocation);
    if (body) driver.add(*body);
    std::optional<TurbulenceStage> turbulenceStage;
    if (tm) {
        turbulenceStage.emplace(*tm, *fl);
        driver.add(*turbulenceStage);
    }
    sources::MomentumSources sourceStage(*fl, c.sources);
    if (tm) tm->setExternalSource(sources::turbulenceSource(c.sources));
    if (!c.sources.empty()) driver.add(sourceStage);
    std::optional<flow::TimeControl> control;
    if (c.transient) control.emplace(c.time);

    RunResult result;
    flow::Residuals r;
    flow::StepResult sr;
    StepStatistics stats;
    int it = loop.iteration, written = loop.fieldWriteIndex;
    double lastPrint = -1;
    const double startTime = fl->time();
    double firstMax = restart ? loop.firstResidual : -1;
    std::vector<Vec3> goodU = fl->U.cells;
    std::vector<double> goodP = fl->p.cells;
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };

    auto progress = [&](bool force) {
        if (!comm.master()) return;
        const double now = elapsed();
        if (!force && now - lastPrint < (tty ? 0.2 : 5.0)) return;
        const bool finished = force;
        lastPrint = now;
        std::ostringstream line;
        line << std::scientific << std::setprecision(2);
        double eta;
        if (c.transient) {
            // this run's rate (a restart starts at the checkpoint's time)
            const double done = fl->time() - startTime;
            eta = done > 0 ? now * (c.time.endTime - fl->time()) / done : NAN;
            line << "step " << it << "  t = " << std::defaultfloat << std::setprecision(6)
                 << fl->time() << " s" << std::scientific << std::setprecision(2) << "  dt "
                 << fl->lastStep() << "  Co " << std::fixed << sr.courant.max << " (mean "
                 << sr.courant.mean << ")" << std::scientific;
            if (c.flow.outerCorrectors > 1) line << "  outer " << sr.outerIterations;
        } else {
            // extrapolate the residual decay to the tolerance, capped by max_iterations
            const double rate = (firstMax > 0 && it > 1 && r.max() < firstMax)
                                    ? std::log(r.max() / firstMax) / (it - 1)
                                    : 0.0;
            double left = c.maxIterations - it;
            if (rate < 0) left = std::min(left, std::log(c.tolerance / r.max()) / rate);
            eta = it > 0 ? now / it * std::max(left, 0.0) : NAN;
            line << "iteration " << it << "/" << c.maxIterations;
        }
        if (finished) eta = 0;
        // linear iterations of the last solves (U: most of the components; p: all correctors)
        line << "  res U " << std::max({r.Ux, r.Uy, r.Uz}) << " (" << r.iterationsU << " its)  p "
             << r.p << " (" << r.iterationsP << " its)";
        for (const auto& [name, value] : r.transport) line << "  " << name << " " << value;
        line << "  ETA " << formatDuration(eta);
        if (tty)
            out << "\r" << line.str() << "   " << std::flush;
        else
            out << line.str() << "\n" << std::flush;
    };

    auto diverged = [&] {
        const bool nonFinite = !std::isfinite(r.max());
        const bool blowUp = firstMax > 0 && r.max() > 1e6 * std::max(firstMax, 1e-12);
        return comm.any(nonFinite || blowUp || !fl->U.cells[0].allFinite());
    };

    std::string where;
    const int maxIt = c.transient ? std::numeric_limits<int>::max() : c.maxIterations;
    double nextWrite = 0;
    if (c.transient) {
        nextWrite = restart ? loop.nextWriteTime : control->writeTimeAfter(fl->time());
        // a deck whose write interval changed since the checkpoint: the next write after now
        if (nextWrite < fl->time() + control->tolerance())
            nextWrite = control->writeTimeAfter(fl->time());
    }
    // the Courant number of the last step (a restart continues with its fluxes)
    double lastCourant = fl->lastStep() > 0 ? fl->courant(fl->lastStep()).max : 0.0;
    const fs::path checkpointFile = c.outputDirectory / "checkpoint.h5";
    auto checkpoint = [&](int iteration) {
        const RunLoopState s{iteration, written, nextWrite, firstMax, energy0};
        try {
            io::writeCheckpoint(checkpointFile,
                                makeCheckpoint(*fl, tm.get(), c, s, body.get(), &controllers));
        } catch (const io::CheckpointError& e) {
            // an output failure (disk full, permissions), not bad input: not exit code 2
            throw std::runtime_error(e.what());
        }
    };
    const int firstIt = loop.iteration + 1;
    if (c.transient && fl->time() >= c.time.endTime - control->tolerance())
        result = {0, "completed"};
    int lastStarted = firstIt - 1;
    for (it = firstIt; it <= maxIt && result.status.empty(); ++it) {
        lastStarted = it;
        std::string solverFailure;
        flow::NextStep next;
        try {
            if (c.transient) {
                next = control->next(fl->time(), fl->lastStep(), lastCourant, nextWrite);
                sr = driver.step(next.dt, next.end);
                r = sr.first;
                lastCourant = sr.courant.max;
            } else {
                r = driver.iterate();
            }
        } catch (const core::SolverError& e) {
            r.Ux = NAN;
            std::ostringstream s;
            s << e.what();
            if (e.row() >= 0 && e.row() < c.mesh->nCells) {
                const Vec3& x = c.mesh->C[e.row()];
                s << " in cell " << e.row() << " at (" << x.x() << ", " << x.y() << ", " << x.z()
                  << ")";
            }
            solverFailure = s.str();
        }
        if (firstMax < 0) firstMax = r.max();
        std::string growth = solverFailure.empty() ? unphysicalGrowth(*fl, c.speedScale) : "";
        if (growth.empty() && solverFailure.empty() && body) growth = couplingFailure(*body, sr);
        if (diverged() || !growth.empty()) {
            where = !solverFailure.empty() ? solverFailure
                    : !growth.empty()      ? growth
                                           : firstBadCell(*fl);
            // where it started: the fastest cell of the last good state
            std::size_t worst = 0;
            for (std::size_t i = 0; i < goodU.size(); ++i)
                if (goodU[i].squaredNorm() > goodU[worst].squaredNorm()) worst = i;
            std::ostringstream s;
            const Vec3& x = c.mesh->C[static_cast<core::Label>(worst)];
            s << "; the last good state has its largest |U| = " << goodU[worst].norm()
              << " m/s in cell " << worst << " at (" << x.x() << ", " << x.y() << ", " << x.z()
              << ")";
            where += s.str();
            fl->U.cells = goodU;
            fl->p.cells = goodP;
            fl->U.correctBoundary(&fl->relativeFlux());
            fl->p.correctBoundary();
            result = {3, "diverged"};
            break;
        }
        goodU = fl->U.cells;
        goodP = fl->p.cells;
        if (c.transient) stats.add(sr, fl->lastStep());
        outputs.history(it, fl->time(), r, c.transient ? &sr : nullptr, fl->lastStep());
        progress(false);
        if (c.transient) {
            if (next.write && !next.last) {
                outputs.fields(fl->time(), ++written);
                nextWrite = control->writeTimeAfter(fl->time());
            }
            if (next.last) {
                result = {0, "completed"};
                break;
            }
        } else {
            if (r.max() < c.tolerance) {
                result = {0, "converged"};
                break;
            }
            if (c.writeEvery > 0 && it % c.writeEvery == 0) outputs.fields(it, ++written);
        }
        if (c.checkpointInterval > 0 && it % c.checkpointInterval == 0) checkpoint(it);
        if (comm.any(interruptRequested)) { // every rank stops after the same iteration
            result = {4, "interrupted"};
            break;
        }
    }
    if (result.status.empty()) result = {0, "max_iterations"};
    it = lastStarted; // the loop may have run out (it = maxIt + 1) or never started
    progress(true);
    if (tty && comm.master()) out << "\n";

    outputs.fields(c.transient ? fl->time() : it, ++written);
    outputs.lines();
    // the end state, to continue from (not after divergence: the last periodic one stays)
    if (result.exitCode != 3) checkpoint(it);

    io::Json s = io::Json::object();
    s["case"] = c.name;
    s["status"] = result.status;
    if (c.transient) {
        s["steps"] = it;
        s["time"] = fl->time();
    } else {
        s["iterations"] = it;
    }
    s["wall_time_s"] = elapsed();
    s["cells"] = c.mesh->nGlobalCells;
    s["ranks"] = comm.size();
    s["threads"] = threads;
    io::Json res = io::Json::object();
    res["Ux"] = r.Ux;
    res["Uy"] = r.Uy;
    res["Uz"] = r.Uz;
    res["p"] = r.p;
    res["continuity"] = r.continuity;
    for (const auto& [name, value] : r.transport) res[name] = value;
    s["residuals"] = res;
    if (c.transient) stats.write(s, sr, c);
    if (tm) s["turbulence_model"] = c.turbulence.model;
    io::Json integrals = io::Json::object();
    integrals["kinetic_energy_initial"] = energy0;
    integrals["kinetic_energy"] = kineticEnergy(*fl);
    integrals["volume"] = c.mesh->totalVolume();
    s["volume_integrals"] = integrals;
    s["forces"] = outputs.forcesJson();
    if (!c.sources.empty()) s["propulsors"] = outputs.sourcesJson();
    s["y_plus"] = outputs.wallTables();
    s["bodies"] = outputs.bodiesJson();
    if (!where.empty()) s["diverged_at"] = where;
    if (comm.master()) io::writeJsonAtomically(c.outputDirectory / "summary.json", s);
    if (body && comm.master()) {
        // the trajectory and velocities (postproc/plot_motion.py), as freerun manoeuvre draws
        const std::string failed = runPythonScript(postprocScript("plot_motion.py"),
                                                   {(c.outputDirectory / "motion.csv").string()},
                                                   c.outputDirectory / "plots.log");
        if (!failed.empty()) out << "freerun: motion plot skipped: " << failed << "\n";
    }
    if (result.exitCode == 3 && comm.master()) {
        out << "freerun: diverged at " << (c.transient ? "step " : "iteration ") << it;
        if (c.transient) out << " (t = " << fl->time() << " s)";
        out << ": " << where << "; the last good state is written to " << c.outputDirectory.string()
            << "\n";
    }
    return result;
}

} // namespace freerun::run
