#include "dem/DemSession.hpp"

// LIGGGHTS headers: only here.
#include <atom.h>
#include <domain.h>
#include <fix.h>
#include <input.h>
#include <lammps.h>
#include <modify.h>
#include <neighbor.h>
#include <update.h>

#include <fmt/format.h>

#include <string>
#include <vector>

#include "dem/BedScript.hpp"

namespace ligfoam::dem {

struct DemSession::Impl {
    std::unique_ptr<LAMMPS_NS::LAMMPS> lmp;
    bool fluidForces = false;
};

namespace {

void throwIfProblems(const std::vector<std::string>& problems) {
    if (problems.empty()) return;
    std::string message = "DEM input rejected before it reached LIGGGHTS:";
    for (const auto& p : problems) message += "\n  " + p;
    throw DemInputError(message);
}

// A per-atom property registered by the coupling fixes. Its storage is reallocated as the atom
// arrays grow: look it up afresh every time, never cache the pointer across runs.
LAMMPS_NS::Fix& fluidProperty(LAMMPS_NS::LAMMPS& lmp, const char* name, const char* kind) {
    LAMMPS_NS::Fix* fix = lmp.modify->find_fix_property(name, "property/atom", kind, 0, 0, "ligfoam");
    if (fix == nullptr) {
        throw std::logic_error(fmt::format("DemSession: per-atom property '{}' missing", name));
    }
    return *fix;
}

}  // namespace

DemSession::DemSession(MPI_Comm comm, const std::filesystem::path& logFile) : impl_(new Impl), comm_(comm) {
    if (logFile.has_parent_path()) {
        std::filesystem::create_directories(logFile.parent_path());
    }
    const std::string log = logFile.string();
    const std::string screen = log + ".screen";
    std::vector<std::string> args{"liggghts", "-log", log, "-screen", screen, "-echo", "log"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    impl_->lmp = std::make_unique<LAMMPS_NS::LAMMPS>(static_cast<int>(argv.size()), argv.data(), comm);
}

DemSession::~DemSession() = default;

std::unique_ptr<DemSession> DemSession::emptyBed(MPI_Comm comm, const DemParameters& p,
                                                 const std::string& where,
                                                 const std::filesystem::path& logFile) {
    throwIfProblems(checkDemParameters(p, where));
    auto session = std::make_unique<DemSession>(comm, logFile);
    for (const auto& line : bedSetupCommands(p)) session->command(line);
    return session;
}

std::unique_ptr<DemSession> DemSession::restartedBed(MPI_Comm comm, const DemParameters& p,
                                                     const std::string& where,
                                                     const std::filesystem::path& restartFile,
                                                     const std::filesystem::path& logFile) {
    std::vector<std::string> problems = checkDemParameters(p, where);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(restartFile, ec)) {
        problems.push_back(fmt::format("{}: restart file '{}' does not exist (make it with the "
                                       "packed-bed command first)", where, restartFile.string()));
    } else if (std::filesystem::file_size(restartFile, ec) == 0) {
        problems.push_back(fmt::format("{}: restart file '{}' is empty", where, restartFile.string()));
    }
    throwIfProblems(problems);
    auto session = std::make_unique<DemSession>(comm, logFile);
    for (const auto& line : bedRestartCommands(p, restartFile)) session->command(line);
    const std::int64_t n = session->globalParticleCount();
    if (n != p.particleCount) {
        throw DemInputError(fmt::format("{}: restart file '{}' holds {} particles, the case expects "
                                        "particleCount = {}", where, restartFile.string(), n,
                                        p.particleCount));
    }
    session->setExpectedParticleCount(n);
    return session;
}

void DemSession::command(const std::string& line) { impl_->lmp->input->one(line.c_str()); }

void DemSession::addParticles(const std::vector<coupling::Point3>& centres, double diameter, double density) {
    const double* lo = impl_->lmp->domain->boxlo;
    const double* hi = impl_->lmp->domain->boxhi;
    for (std::size_t k = 0; k < centres.size(); ++k) {
        const coupling::Point3& x = centres[k];
        for (int a = 0; a < 3; ++a) {
            if (!(x[a] >= lo[a] && x[a] <= hi[a])) {
                throw DemInputError(fmt::format(
                    "DEM: particle {} of {} at ({:.6g} {:.6g} {:.6g}) m lies outside the box ({:g} {:g} {:g}) .. "
                    "({:g} {:g} {:g}) m; no particle was added",
                    k + 1, centres.size(), x[0], x[1], x[2], lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]));
            }
        }
    }
    std::int64_t id = globalParticleCount();
    for (const coupling::Point3& x : centres) {
        command(fmt::format("create_atoms 1 single {:.17g} {:.17g} {:.17g} units box", x[0], x[1], x[2]));
        command(fmt::format("set atom {} diameter {:.17g} density {:.17g}", ++id, diameter, density));
    }
}

void DemSession::run(std::int64_t steps, bool setup) {
    if (steps < 0) {
        throw std::invalid_argument("DemSession::run: negative step count " + std::to_string(steps));
    }
    const std::int64_t first = step();
    command("run " + std::to_string(steps) + (setup ? " pre yes post no" : " pre no post no"));
    if (expectedParticleCount_ > 0) {
        const std::int64_t n = globalParticleCount();
        if (n != expectedParticleCount_) {
            throw ParticleLossError(fmt::format(
                "DEM: {} of {} particles left the box between step {} and step {} (t = {:.6g} s); "
                "LIGGGHTS deleted them. Check the time step, the walls and the fluid forces.",
                expectedParticleCount_ - n, expectedParticleCount_, first, step(), simulatedTime()));
        }
    }
}

std::int64_t DemSession::step() const { return impl_->lmp->update->ntimestep; }
double DemSession::timeStep() const { return impl_->lmp->update->dt; }
double DemSession::simulatedTime() const { return impl_->lmp->update->get_cur_time(); }

std::int64_t DemSession::globalParticleCount() const {
    long long local = impl_->lmp->atom->nlocal, global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    return global;
}

std::size_t DemSession::localParticleCount() const {
    return static_cast<std::size_t>(impl_->lmp->atom->nlocal);
}

coupling::AxisAlignedBox DemSession::subdomain() const {
    const LAMMPS_NS::Domain& domain = *impl_->lmp->domain;
    return {{domain.sublo[0], domain.sublo[1], domain.sublo[2]}, {domain.subhi[0], domain.subhi[1], domain.subhi[2]}};
}

double DemSession::neighbourSkin() const { return impl_->lmp->neighbor->skin; }

void DemSession::readLocalParticles(coupling::ParticleBatch& batch) const {
    const LAMMPS_NS::Atom& atom = *impl_->lmp->atom;
    const auto n = static_cast<std::size_t>(atom.nlocal);
    batch.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        batch.id[i] = atom.tag[i];
        for (std::size_t k = 0; k < 3; ++k) {
            batch.position[3 * i + k] = atom.x[i][k];
            batch.velocity[3 * i + k] = atom.v[i][k];
        }
        batch.diameter[i] = 2.0 * atom.radius[i];
    }
}

void DemSession::enableFluidForces() {
    if (impl_->fluidForces) return;
    // couple_every 0: the coupled solver writes the fluid forces into the fixes' per-atom
    // properties itself (setFluidForces); with 1, couple/cfd's end_of_step logged "CFD Coupling
    // established" twice per DEM step (and its MPI data exchange does nothing in any case).
    command("fix cfdCoupling all couple/cfd couple_every 0 mpi");
    command("fix cfdForce all couple/cfd/force/implicit");
    impl_->fluidForces = true;
}

void DemSession::setFluidForces(const std::vector<double>& explicitForce,
                                const std::vector<double>& dragCoefficient,
                                const std::vector<double>& fluidVelocity) {
    if (!impl_->fluidForces) {
        throw std::logic_error("DemSession::setFluidForces before enableFluidForces()");
    }
    const std::size_t n = localParticleCount();
    if (explicitForce.size() != 3 * n || dragCoefficient.size() != n || fluidVelocity.size() != 3 * n) {
        throw std::invalid_argument(fmt::format(
            "DemSession::setFluidForces: {} local particles need 3n/n/3n values, got {}/{}/{}", n,
            explicitForce.size(), dragCoefficient.size(), fluidVelocity.size()));
    }
    LAMMPS_NS::LAMMPS& lmp = *impl_->lmp;
    double** force = fluidProperty(lmp, "dragforce", "vector").array_atom;
    double* ksl = fluidProperty(lmp, "Ksl", "scalar").vector_atom;
    double** uf = fluidProperty(lmp, "uf", "vector").array_atom;
    for (std::size_t i = 0; i < n; ++i) {
        ksl[i] = dragCoefficient[i];
        for (std::size_t k = 0; k < 3; ++k) {
            force[i][k] = explicitForce[3 * i + k];
            uf[i][k] = fluidVelocity[3 * i + k];
        }
    }
}

void DemSession::writeRestart(const std::filesystem::path& file) {
    const std::filesystem::path tmp = file.string() + ".tmp";
    command("write_restart " + tmp.string());
    MPI_Barrier(comm_);
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    if (rank == 0) std::filesystem::rename(tmp, file);
    MPI_Barrier(comm_);
}

}  // namespace ligfoam::dem
