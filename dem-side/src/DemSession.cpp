#include "dem/DemSession.hpp"

// LIGGGHTS headers: only here.
#include <atom.h>
#include <input.h>
#include <lammps.h>
#include <update.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace ligfoam::dem {

struct DemSession::Impl {
    std::unique_ptr<LAMMPS_NS::LAMMPS> lmp;
};

DemSession::DemSession(MPI_Comm comm, const std::filesystem::path& logFile) : impl_(new Impl) {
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

void DemSession::command(const std::string& line) { impl_->lmp->input->one(line.c_str()); }

void DemSession::run(std::int64_t steps, bool setup) {
    if (steps < 0) {
        throw std::invalid_argument("DemSession::run: negative step count " + std::to_string(steps));
    }
    command("run " + std::to_string(steps) + (setup ? " pre yes post no" : " pre no post no"));
}

std::int64_t DemSession::step() const { return impl_->lmp->update->ntimestep; }
double DemSession::timeStep() const { return impl_->lmp->update->dt; }
double DemSession::simulatedTime() const { return impl_->lmp->update->get_cur_time(); }
std::int64_t DemSession::globalParticleCount() const { return impl_->lmp->atom->natoms; }
std::size_t DemSession::localParticleCount() const {
    return static_cast<std::size_t>(impl_->lmp->atom->nlocal);
}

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

}  // namespace ligfoam::dem
