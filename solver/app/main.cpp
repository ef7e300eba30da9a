// The `freerun` command: run, check and mesh a case deck; sweep a deck key over values; gci
// of results on three grids.
// The only place that prints to the console and chooses exit codes (docs/architecture.md): 0
// success, 2 bad input, 3 diverged, 4 interrupted.

#include "CaptiveCommand.hpp"
#include "GciCommand.hpp"
#include "ManoeuvreCommand.hpp"
#include "PropellerCommand.hpp"
#include "SheddingCommand.hpp"
#include "SweepCommand.hpp"
#include "solver/run/BodySetup.hpp"
#include "solver/run/CaseSetup.hpp"
#include "solver/run/Restart.hpp"
#include "solver/run/Runner.hpp"

#include "mesh/MeshSize.hpp"
#include "mesh/Quality.hpp"
#include "mesh/readers/FoamPolyMesh.hpp"
#include "postproc/Gci.hpp"
#include "postproc/Oscillation.hpp"
#include "solver/io/DeckSchema.hpp"
#include "solver/io/PropellerDeck.hpp"
#include "solver/io/VtkWriter.hpp"
#include "solver/manoeuvring/ManoeuvreDeck.hpp"
#include "solver/manoeuvring/ManoeuvringError.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <omp.h>
#include <optional>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

const char* kUsage = R"(freerun: incompressible RANS flow and 6-DOF motion of underwater vehicles

usage:
  freerun run   CASE.yaml [--np N] [--threads T] [--set key.path=value ...] [--restart FILE]
  mpirun -np N freerun run CASE.yaml ...
  freerun check CASE.yaml [--set key.path=value ...]
  freerun mesh  CASE.yaml [--set key.path=value ...] [--openfoam DIR]
  freerun sweep CASE.yaml --key KEY.PATH (--values v1,v2,... | --range a:b:n)
                [--collect PATH[,PATH...]] [--np N] [--threads T] [--reference FILE.csv]
                [--output DIR] [--set key.path=value ...]
  freerun captive CASE.yaml [--np N] [--threads T] [--output DIR] [--fit-only]
                [--set key.path=value ...]
  freerun gci --key KEY.PATH FINE/summary.json MEDIUM/summary.json COARSE/summary.json
  freerun shedding FORCES.csv [--lift COLUMN] [--drag COLUMN] [--from T] [--length L]
  freerun manoeuvre DECK.yaml [--check] [--set key.path=value ...]
  freerun propeller DECK.yaml [--check] [--set key.path=value ...]
  freerun deck-reference          print the deck reference (docs/deck-reference.md)
  freerun manoeuvre-deck-reference  print docs/manoeuvre-deck-reference.md
  freerun propeller-deck-reference  print docs/propeller-deck-reference.md
  freerun --help | --version

commands:
  run     validate the deck and the mesh, solve, and write results to output.directory
          (default: results/ next to the deck): summary.json, residuals.csv, forces.csv,
          fields.pvd (+.vtu), surfaces.pvd (+.vtp), lines/*.csv, checkpoint.h5
  check   validate the deck and the mesh and print the resolved settings; writes nothing
  mesh    build or read the mesh, print a quality report (checkMesh-like) and write
          mesh.vtu (with non-orthogonality and skewness) to the output directory;
          --openfoam DIR also writes DIR/constant/polyMesh for OpenFOAM
  sweep   run the deck once per value of a key (e.g. the inlet speed), collect numbers
          of each run's summary.json (default: the first force group's force x) into
          sweep.csv and plot sweep.png; options in freerun sweep --help
  captive  virtual captive tests of a hull deck: straight drift and rotating arm runs, then
          the manoeuvring derivatives by least squares with their standard errors
          (captive.csv, derivatives.json, a vehicle-file fragment); freerun captive --help
  gci     grid convergence index (Celik et al. 2008) of a summary.json value on three
          grids, fine to coarse; options in freerun gci --help
  shedding  Strouhal number, mean drag and lift amplitude of vortex shedding from the
          forces.csv of a transient run; options in freerun shedding --help
  manoeuvre  turning circle, zig-zag, vertical trapezoid, spiral, acceleration, drift and
          linear stability of a vehicle given by its coefficients; writes <name>.csv
          histories and summary.json to output.directory; freerun manoeuvre --help
  propeller  a propeller (B-series or blade table, hub, duct) as a CAD solid: <case>.step,
          <case>.stl and summary.json with the geometry measured back; freerun propeller --help

options:
  --set key.path=value   override a deck value (repeatable), type-checked like the deck,
                         e.g. --set fluid.kinematic_viscosity=1e-3 --set mesh.cells=[64,64,1]
  --np N                 (run, check) N MPI ranks: freerun starts itself under mpirun
                         (as root with --allow-run-as-root); the same as
                         mpirun -np N freerun run ...; the mesh is partitioned by METIS
  --threads T            OpenMP threads per rank (default: OMP_NUM_THREADS or all cores)
  --restart FILE         (run) continue from a checkpoint.h5 written by an earlier run of
                         this case on the same mesh and in the same mode (steady/transient):
                         the iteration/step count continues, residuals.csv and forces.csv
                         are appended to and fields.pvd goes on. Checkpoints are written at
                         the end of every run, when interrupted (Ctrl-C, SIGTERM) and every
                         output.checkpoint_interval iterations or steps. The rest of the
                         deck may change (e.g. solver.max_iterations, time.end).

exit codes: 0 success, 2 bad input (deck, mesh, options), 3 diverged, 4 interrupted
)";

struct Args {
    std::string command;
    std::string deck;
    std::vector<std::string> overrides;
    int threads = 0;
    int np = 0;
    std::string openfoamDir;
    std::string restart;
};

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

Args parse(int argc, char** argv) {
    Args a;
    std::vector<std::string> v(argv + 1, argv + argc);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string& s = v[i];
        auto value = [&](const char* opt) {
            if (i + 1 >= v.size()) throw UsageError(std::string(opt) + " needs a value");
            return v[++i];
        };
        auto count = [&](const char* opt, long most) {
            const std::string t = value(opt);
            char* end = nullptr;
            const long n = std::strtol(t.c_str(), &end, 10);
            if (!end || *end || n < 1 || n > most)
                throw UsageError(std::string(opt) + ": found '" + t +
                                 "', expected a whole number >= 1");
            return static_cast<int>(n);
        };
        if (s == "--help" || s == "-h") {
            a.command = "--help";
            return a;
        }
        if (s == "--version") {
            a.command = "--version";
            return a;
        }
        if (s == "--set")
            a.overrides.push_back(value("--set"));
        else if (s.rfind("--set=", 0) == 0)
            a.overrides.push_back(s.substr(6));
        else if (s == "--threads")
            a.threads = count("--threads", 4096);
        else if (s == "--np")
            a.np = count("--np", 65536);
        else if (s == "--restart")
            a.restart = value("--restart");
        else if (s == "--openfoam")
            a.openfoamDir = value("--openfoam");
        else if (!s.empty() && s[0] == '-')
            throw UsageError("unknown option '" + s + "'");
        else if (a.command.empty())
            a.command = s;
        else if (a.deck.empty())
            a.deck = s;
        else
            throw UsageError("unexpected argument '" + s + "'");
    }
    return a;
}

void onSignal(int) {
    freerun::run::interruptRequested = true;
}

// Started by mpirun (Open MPI, or any launcher speaking PMI)?
bool launchedByMpi() {
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") ||
           std::getenv("PMIX_RANK");
}

// `--np N` outside mpirun: run `mpirun -np N <this program> <args>` without --np as a child
// and return the ranks' exit code. mpirun itself reports 1 when it was signalled, so rank 0
// leaves its exit code in FREERUN_EXIT_FILE; SIGINT/SIGTERM sent to this process are passed
// on to mpirun, which forwards them to the ranks (they finish the step, write a checkpoint
// and exit 4).
pid_t mpirunChild = -1;
void forwardSignal(int sig) {
    if (mpirunChild > 0) kill(mpirunChild, sig);
}

int runUnderMpirun(int np, int argc, char** argv) {
    std::vector<std::string> args{"mpirun"};
    if (geteuid() == 0) args.push_back("--allow-run-as-root");
    // --quiet: the ranks report their own errors; mpirun's notices would only repeat them
    args.insert(args.end(), {"--quiet", "--oversubscribe", "-np", std::to_string(np)});
    char self[4096];
    const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    args.push_back(len > 0 ? std::string(self, static_cast<std::size_t>(len)) : argv[0]);
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--np") {
            ++i;
            continue;
        }
        args.push_back(s);
    }
    std::vector<char*> cargs;
    for (auto& s : args) cargs.push_back(s.data());
    cargs.push_back(nullptr);
    const std::string exitFile =
        (std::filesystem::temp_directory_path() / ("freerun-exit-" + std::to_string(getpid())))
            .string();
    std::filesystem::remove(exitFile);
    setenv("FREERUN_EXIT_FILE", exitFile.c_str(), 1);
    std::cout.flush();
    mpirunChild = fork();
    if (mpirunChild < 0)
        throw std::runtime_error(std::string("--np: fork: ") + std::strerror(errno));
    if (mpirunChild == 0) {
        execvp("mpirun", cargs.data());
        std::cerr << "freerun: --np: cannot start mpirun: " << std::strerror(errno)
                  << " (install openmpi-bin)\n";
        _exit(2);
    }
    std::signal(SIGINT, forwardSignal);
    std::signal(SIGTERM, forwardSignal);
    int status = 0;
    while (waitpid(mpirunChild, &status, 0) < 0 && errno == EINTR) {
    }
    int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    std::ifstream in(exitFile);
    int ranks = -1;
    if (in >> ranks) code = ranks;
    in.close();
    std::filesystem::remove(exitFile);
    return code;
}

// The gradients a mesh with curved wall layers runs with, and a warning where an explicit
// choice is the one that fails there (docs/verification.md, "Hull meshes").
std::string curvedWallLayersNote(const freerun::run::CaseSetup& s) {
    std::string note = "curved wall layers: gradient " + s.gradient + ", convection gradient " +
                       s.convectionGradient;
    if (s.gradient == "least_squares")
        note += "; warning: the unweighted least-squares pressure gradient makes SIMPLE diverge "
                "on such meshes (schemes.gradient auto takes gauss)";
    if (s.convectionGradient == "least_squares_weighted")
        note += "; warning: the weighted convection gradient amplifies face values on such "
                "meshes (schemes.convection_gradient auto takes gauss)";
    return note;
}

int runCommand(const Args& a, const freerun::mesh::Communicator& world) {
    using namespace freerun;
    if (a.deck.empty()) throw UsageError("'" + a.command + "' needs a case deck (CASE.yaml)");
    if (!a.restart.empty() && a.command != "run")
        throw UsageError("--restart is an option of 'run' only");
    if (a.np > 0 && a.np != world.size())
        throw UsageError("--np " + std::to_string(a.np) + " under an MPI launch of " +
                         std::to_string(world.size()) + " ranks");
    const io::Deck deck = io::Deck::load(a.deck, a.overrides);
    if (a.command == "mesh") {
        if (!world.master()) return 0; // a serial tool: rank 0 does it
        auto m = run::buildMesh(deck, {}, run::MeshUse::meshOnly);
        const auto q = mesh::assessQuality(*m);
        std::cout << mesh::formatQualityReport(q);
        const auto dir = deck.resolve(deck.root()["output"]["directory"].string());
        std::filesystem::create_directories(dir);
        io::writeMeshVtu(
            *m, dir / "mesh.vtu",
            {{"nonOrthogonality", q.nonOrthogonality, {}}, {"skewness", q.skewness, {}}});
        std::cout << "wrote " << (dir / "mesh.vtu").string() << "\n";
        if (!a.openfoamDir.empty()) {
            mesh::writeFoamPolyMesh(*m, a.openfoamDir);
            std::cout << "wrote " << a.openfoamDir << "/constant/polyMesh\n";
        }
        return 0;
    }
    run::CaseSetup setup = run::setupCase(deck, world);
    if (a.command == "check") {
        std::cout << deck.resolvedYaml() << "\n";
        std::cout << "# mesh: " << setup.mesh->nGlobalCells << " cells, "
                  << setup.mesh->nGlobalFaces << " faces, " << setup.mesh->patches.size()
                  << " patches";
        if (world.parallel()) std::cout << ", " << world.size() << " ranks";
        std::cout << "\n";
        if (setup.curvedWallLayers) std::cout << "# " << curvedWallLayersNote(setup) << "\n";
        std::cout << run::describeFreeSurface(setup);
        std::cout << run::describeSources(setup);
        std::cout << run::describeBodies(setup);
        std::cout << "# deck OK\n";
        return 0;
    }
    std::optional<io::CheckpointData> restart;
    if (!a.restart.empty()) {
        restart = run::loadCheckpoint(a.restart, setup);
    }
    if (a.threads > 0) omp_set_num_threads(a.threads);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::cout << "freerun: case " << setup.name << ", " << setup.mesh->nGlobalCells << " cells, "
              << (setup.transient ? "transient" : "steady");
    if (world.parallel()) std::cout << ", " << world.size() << " ranks";
    std::cout << ", results in " << setup.outputDirectory.string() << "\n";
    if (setup.curvedWallLayers) std::cout << "freerun: " << curvedWallLayersNote(setup) << "\n";
    if (restart)
        std::cout << "freerun: restarting from " << a.restart << " after "
                  << (setup.transient ? "step " : "iteration ") << restart->iteration
                  << (setup.transient ? ", t = " + std::to_string(restart->time) + " s" : "")
                  << "\n";
    const auto r = run::runCase(deck, setup, omp_get_max_threads(), std::cout, isatty(1),
                                restart ? &*restart : nullptr);
    std::cout << "freerun: " << r.status << "\n";
    return r.exitCode;
}

// An allocation that failed: bad input (a mesh, count or size too large for the memory this
// process has), exit code 2, with what the machine has; never the C++ exception's text.
int outOfMemory(const freerun::mesh::Communicator& world, const std::string& what) {
    const auto limit = freerun::mesh::availableMemory();
    std::cerr.clear();
    std::cerr << "freerun: error"
              << (world.parallel() ? " on rank " + std::to_string(world.rank()) : std::string())
              << ": " << what << " (bad input: the deck or mesh asks for more memory than "
              << (limit.known ? limit.what : std::string("this machine has"))
              << "; use a smaller mesh or smaller counts"
              << (world.parallel() ? ", or fewer ranks per node" : "") << ")\n";
    if (world.parallel()) MPI_Abort(MPI_COMM_WORLD, 2);
    return 2;
}

/// `freerun NAME DECK.yaml [--check] [--set key.path=value ...]` of a command with a deck
/// of its own (manoeuvre, propeller): --help prints `usage`, --check validates only, --set
/// overrides a deck key as for `freerun run`.
int deckCommand(const std::string& name, int argc, char** argv, const char* usage,
                int (*run)(const std::string&, const std::vector<std::string>&, std::ostream&),
                int (*check)(const std::string&, const std::vector<std::string>&, std::ostream&)) {
    const std::vector<std::string> all(argv + 2, argv + argc);
    std::vector<std::string> args, overrides;
    bool checkOnly = false;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const std::string& s = all[i];
        if (s == "--help" || s == "-h") {
            std::cout << usage;
            return 0;
        }
        if (s == "--check") {
            checkOnly = true;
        } else if (s == "--set") {
            if (i + 1 >= all.size() || all[i + 1].empty())
                throw UsageError("--set needs key.path=value");
            overrides.push_back(all[++i]);
        } else if (s.rfind("--set=", 0) == 0) {
            overrides.push_back(s.substr(6));
        } else {
            args.push_back(s);
        }
    }
    if (args.size() != 1 || args[0].empty() || args[0][0] == '-')
        throw UsageError("usage: freerun " + name +
                         " DECK.yaml [--check] [--set key.path=value ...]");
    return checkOnly ? check(args[0], overrides, std::cout) : run(args[0], overrides, std::cout);
}

} // namespace

int main(int argc, char** argv) {
    using namespace freerun;
    mesh::Communicator world;
    try {
        // a serial post-processing tool with options of its own
        if (argc > 1 && std::string(argv[1]) == "gci")
            return app::runGci(std::vector<std::string>(argv + 2, argv + argc), std::cout);
        if (argc > 1 && std::string(argv[1]) == "sweep") {
            // a serial driver of runs, each of which may start mpirun itself (--np)
            if (launchedByMpi())
                throw UsageError("'sweep' starts its runs itself: run it without mpirun and "
                                 "give --np N for N ranks per run");
            return app::runSweep(std::vector<std::string>(argv + 2, argv + argc), std::cout,
                                 std::cerr);
        }
        if (argc > 1 && std::string(argv[1]) == "captive") {
            if (launchedByMpi())
                throw UsageError("'captive' starts its runs itself: run it without mpirun and "
                                 "give --np N for N ranks per run");
            return app::runCaptive(std::vector<std::string>(argv + 2, argv + argc), std::cout,
                                   std::cerr);
        }
        if (argc > 1 && std::string(argv[1]) == "shedding")
            return app::runShedding(std::vector<std::string>(argv + 2, argv + argc), std::cout);
        if (argc > 1 && std::string(argv[1]) == "manoeuvre")
            return deckCommand("manoeuvre", argc, argv, app::manoeuvreUsage(),
                               app::runManoeuvreDeck, app::checkManoeuvreDeck);
        if (argc > 1 && std::string(argv[1]) == "propeller")
            return deckCommand("propeller", argc, argv, app::propellerUsage(),
                               app::runPropellerDeck, app::checkPropellerDeck);
        if (argc > 1 && std::string(argv[1]) == "propeller-deck-reference") {
            std::cout << io::propellerDeckReferenceMarkdown();
            return 0;
        }
        if (argc > 1 && std::string(argv[1]) == "manoeuvre-deck-reference") {
            std::cout << manoeuvring::manoeuvreDeckReferenceMarkdown();
            return 0;
        }
        const Args a = parse(argc, argv);
        if (launchedByMpi()) {
            world = mesh::Communicator(MPI_COMM_WORLD);
            // one voice: rank 0 prints; errors of bad input are the same on every rank
            if (!world.master()) {
                std::cout.setstate(std::ios::failbit);
                std::cerr.setstate(std::ios::failbit);
            }
        } else if (a.np > 1 && (a.command == "run" || a.command == "check")) {
            // bad decks and options fail here, before any rank starts
            if (a.deck.empty())
                throw UsageError("'" + a.command + "' needs a case deck (CASE.yaml)");
            (void)io::Deck::load(a.deck, a.overrides);
            return runUnderMpirun(a.np, argc, argv);
        }
        if (a.command.empty() || a.command == "--help" || a.command == "help") {
            std::cout << kUsage;
            return a.command.empty() ? 2 : 0;
        }
        if (a.command == "--version") {
            std::cout << "freerun 0.1.0\n";
            return 0;
        }
        if (a.command == "deck-reference") {
            std::cout << io::deckReferenceMarkdown();
            return 0;
        }
        if (a.command != "run" && a.command != "check" && a.command != "mesh")
            throw UsageError(
                "unknown command '" + a.command +
                "' (expected run, check, mesh, sweep, captive, gci, shedding, manoeuvre or "
                "propeller)");
        const int code = runCommand(a, world);
        if (const char* f = std::getenv("FREERUN_EXIT_FILE"); f && world.master())
            std::ofstream(f) << code << "\n";
        return code;
    } catch (const UsageError& e) {
        std::cerr << "freerun: " << e.what() << "\n(see freerun --help)\n";
        return 2;
    } catch (const app::CaptiveError& e) {
        std::cerr << "freerun captive: " << e.what() << "\n(see freerun captive --help)\n";
        return 2;
    } catch (const app::SweepError& e) {
        std::cerr << "freerun sweep: " << e.what() << "\n(see freerun sweep --help)\n";
        return 2;
    } catch (const postproc::GciError& e) {
        std::cerr << "freerun gci: " << e.what() << "\n(see freerun gci --help)\n";
        return 2;
    } catch (const postproc::OscillationError& e) {
        std::cerr << "freerun shedding: " << e.what() << "\n(see freerun shedding --help)\n";
        return 2;
    } catch (const io::DeckError& e) {
        std::cerr << "freerun: error: " << e.what() << "\n";
        return 2;
    } catch (const manoeuvring::ManoeuvringError& e) { // a vehicle file (freerun manoeuvre)
        std::cerr << "freerun: error: " << e.what() << "\n";
        return 2;
    } catch (const app::ManoeuvreFailed& e) {
        std::cerr << "freerun manoeuvre: failed: " << e.what() << "\n";
        return 3;
    } catch (const io::CheckpointError& e) {
        std::cerr << "freerun: restart error: " << e.what() << "\n";
        return 2;
    } catch (const mesh::MeshError& e) {
        std::cerr << "freerun: mesh error: " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        // what the input asked for did not fit (the checks before allocating missed it)
        return outOfMemory(world, "out of memory");
    } catch (const std::length_error&) {
        return outOfMemory(world, "an input size beyond what can be allocated");
    } catch (const std::exception& e) {
        if (world.parallel()) {
            // may have happened on this rank alone, while the others wait in a collective
            std::cerr.clear();
            std::cerr << "freerun: error on rank " << world.rank() << ": " << e.what() << "\n";
            MPI_Abort(MPI_COMM_WORLD, 1);
        }
        std::cerr << "freerun: error: " << e.what() << "\n";
        return 1;
    }
}
