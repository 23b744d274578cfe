#include "coupling/DistributedExchange.hpp"

#include <fmt/format.h>

#include <array>
#include <numeric>
#include <utility>
#include <stdexcept>

namespace ligfoam::coupling {

namespace {

bool intersects(const AxisAlignedBox& a, const AxisAlignedBox& b) {
    for (int k = 0; k < 3; ++k) {
        if (a.lower[k] > b.upper[k] || b.lower[k] > a.upper[k]) return false;
    }
    return true;
}

bool contains(const AxisAlignedBox& outer, const AxisAlignedBox& inner) {
    for (int k = 0; k < 3; ++k) {
        if (inner.lower[k] < outer.lower[k] || inner.upper[k] > outer.upper[k]) return false;
    }
    return true;
}

std::array<double, 6> flatten(const AxisAlignedBox& b) {
    return {b.lower[0], b.lower[1], b.lower[2], b.upper[0], b.upper[1], b.upper[2]};
}

AxisAlignedBox unflatten(const double* v) { return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}}; }

std::vector<int> displacements(const std::vector<int>& counts, int perItem) {
    std::vector<int> d(counts.size(), 0);
    for (std::size_t n = 1; n < counts.size(); ++n) d[n] = d[n - 1] + counts[n - 1] * perItem;
    return d;
}

std::vector<int> scaled(const std::vector<int>& counts, int perItem) {
    std::vector<int> s(counts);
    for (int& c : s) c *= perItem;
    return s;
}

constexpr int particleRecord = 8;  // id, x(3), v(3), d
constexpr int interpolationRecord = 7;  // alpha_s, u(3), grad p(3)

}  // namespace

DistributedExchange::DistributedExchange(MPI_Comm comm, const MeshQuery& localMesh, const AxisAlignedBox& cfdBox,
                                         const AxisAlignedBox& demBox, double reach)
    : comm_(comm), mesh_(localMesh), reach_(reach) {
    int size = 1, rank = 0;
    MPI_Comm_size(comm_, &size);
    MPI_Comm_rank(comm_, &rank);
    rank_ = rank;
    AxisAlignedBox demReach = demBox;
    for (int k = 0; k < 3; ++k) {
        demReach.lower[k] -= reach;
        demReach.upper[k] += reach;
    }
    std::array<double, 12> mine{};
    const auto c = flatten(cfdBox), d = flatten(demReach);
    std::copy(c.begin(), c.end(), mine.begin());
    std::copy(d.begin(), d.end(), mine.begin() + 6);
    std::vector<double> all(12 * static_cast<std::size_t>(size));
    MPI_Allgather(mine.data(), 12, MPI_DOUBLE, all.data(), 12, MPI_DOUBLE, comm_);  // once, O(P)
    for (int r = 0; r < size; ++r) {
        const AxisAlignedBox theirCfd = unflatten(&all[12 * static_cast<std::size_t>(r)]);
        const AxisAlignedBox theirDem = unflatten(&all[12 * static_cast<std::size_t>(r) + 6]);
        if (intersects(demReach, theirCfd)) {
            cfdRanks_.push_back(r);
            cfdBoxes_.push_back(theirCfd);
        }
        if (intersects(theirDem, cfdBox)) ownerRanks_.push_back(r);
    }
    demReach_ = demReach;
    const auto nOut = static_cast<int>(cfdRanks_.size()), nIn = static_cast<int>(ownerRanks_.size());
    MPI_Dist_graph_create_adjacent(comm_, nIn, ownerRanks_.data(), MPI_UNWEIGHTED, nOut, cfdRanks_.data(),
                                   MPI_UNWEIGHTED, MPI_INFO_NULL, 0, &toCfd_);
    MPI_Dist_graph_create_adjacent(comm_, nOut, cfdRanks_.data(), MPI_UNWEIGHTED, nIn, ownerRanks_.data(),
                                   MPI_UNWEIGHTED, MPI_INFO_NULL, 0, &toOwner_);
}

DistributedExchange::~DistributedExchange() {
    if (toCfd_ != MPI_COMM_NULL) MPI_Comm_free(&toCfd_);
    if (toOwner_ != MPI_COMM_NULL) MPI_Comm_free(&toOwner_);
}

// One neighbourhood all-to-all of `perItem` doubles per item: counts are items per neighbour.
void DistributedExchange::neighbourExchange(const std::vector<double>& send, int perItem, std::vector<double>& recv,
                                            const std::vector<int>& sendItems, const std::vector<int>& recvItems,
                                            const std::vector<int>& destinations, MPI_Comm graph) {
    const auto sc = scaled(sendItems, perItem), rc = scaled(recvItems, perItem);
    const auto sd = displacements(sendItems, perItem), rd = displacements(recvItems, perItem);
    recv.resize(static_cast<std::size_t>(std::accumulate(rc.begin(), rc.end(), 0)));
    MPI_Neighbor_alltoallv(send.data(), sc.data(), sd.data(), MPI_DOUBLE, recv.data(), rc.data(), rd.data(),
                           MPI_DOUBLE, graph);
    traffic_.doublesSent += static_cast<long long>(send.size());
    for (std::size_t m = 0; m < destinations.size(); ++m) {
        if (destinations[m] != rank_) traffic_.offRankDoublesSent += sc[m];
    }
}

void DistributedExchange::forward(const std::vector<double>& send, int perItem, std::vector<double>& recv) {
    neighbourExchange(send, perItem, recv, sendCounts_, recvCounts_, cfdRanks_, toCfd_);
}

void DistributedExchange::backward(const std::vector<double>& send, int perItem, std::vector<double>& recv) {
    neighbourExchange(send, perItem, recv, recvCounts_, sendCounts_, ownerRanks_, toOwner_);
}

void DistributedExchange::route(const ParticleBatch& particles) {
    owner_ = &particles;
    traffic_ = ExchangeTraffic{};
    const std::size_t n = particles.size();
    sendCounts_.assign(cfdRanks_.size(), 0);
    // (neighbour, particle) of every copy, in particle order; grouped by neighbour below
    std::vector<std::pair<int, std::size_t>>& outgoing = copyScratch_;
    outgoing.clear();
    outgoing.reserve(n + n / 8);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = 0.5 * particles.diameter[i];
        const double* x = &particles.position[3 * i];
        const AxisAlignedBox bounds{{x[0] - r, x[1] - r, x[2] - r}, {x[0] + r, x[1] + r, x[2] + r}};
        if (!contains(demReach_, bounds)) {
            throw std::runtime_error(fmt::format(
                "DistributedExchange: particle {} at ({}, {}, {}) reaches beyond its DEM subdomain plus {} m; "
                "the exchange neighbourhood would miss ranks (raise the reach)",
                particles.id[i], x[0], x[1], x[2], reach_));
        }
        bool sent = false;
        for (std::size_t m = 0; m < cfdRanks_.size(); ++m) {
            if (intersects(bounds, cfdBoxes_[m])) {
                outgoing.emplace_back(static_cast<int>(m), i);
                ++sendCounts_[m];
                sent = true;
            }
        }
        if (!sent) {
            throw std::runtime_error(fmt::format("DistributedExchange: particle {} at ({}, {}, {}) overlaps no "
                                                 "CFD subdomain", particles.id[i], x[0], x[1], x[2]));
        }
    }
    // Counting sort by neighbour (stable: particle order within a neighbour, as before).
    std::vector<std::size_t> next(cfdRanks_.size(), 0);
    for (std::size_t m = 1; m < cfdRanks_.size(); ++m) next[m] = next[m - 1] + sendCounts_[m - 1];
    sendIndex_.resize(outgoing.size());
    for (const auto& [m, i] : outgoing) sendIndex_[next[static_cast<std::size_t>(m)]++] = i;
    traffic_.copiesSent = static_cast<long long>(outgoing.size());
    for (std::size_t m = 0; m < cfdRanks_.size(); ++m) {
        if (cfdRanks_[m] != rank_) traffic_.offRankCopiesSent += sendCounts_[m];
    }
    std::vector<double>& records = recordScratch_;
    records.resize(particleRecord * sendIndex_.size());
    for (std::size_t c = 0; c < sendIndex_.size(); ++c) {
        const std::size_t i = sendIndex_[c];
        double* rec = &records[particleRecord * c];
        rec[0] = static_cast<double>(particles.id[i]);  // exact below 2^53
        for (std::size_t k = 0; k < 3; ++k) {
            rec[1 + k] = particles.position[3 * i + k];
            rec[4 + k] = particles.velocity[3 * i + k];
        }
        rec[7] = particles.diameter[i];
    }
    recvCounts_.assign(ownerRanks_.size(), 0);
    MPI_Neighbor_alltoall(sendCounts_.data(), 1, MPI_INT, recvCounts_.data(), 1, MPI_INT, toCfd_);
    std::vector<double>& received = receivedScratch_;
    forward(records, particleRecord, received);
    const std::size_t copies = received.size() / particleRecord;
    routed_.resize(copies);
    for (std::size_t c = 0; c < copies; ++c) {
        const double* rec = &received[particleRecord * c];
        routed_.id[c] = static_cast<std::int64_t>(rec[0]);
        for (int k = 0; k < 3; ++k) {
            routed_.position[3 * c + k] = rec[1 + k];
            routed_.velocity[3 * c + k] = rec[4 + k];
        }
        routed_.diameter[c] = rec[7];
    }
    computeExchangeWeights(mesh_, routed_, weights_);  // reuses the storage of the last step
}

void DistributedExchange::interpolateToOwners(const std::vector<double>& cellField, int components,
                                              std::vector<double>& ownerField) {
    if (owner_ == nullptr) throw std::logic_error("DistributedExchange::interpolateToOwners before route()");
    // CFD side: this rank's share of each routed particle's interpolation.
    std::vector<double> partial, returned;
    interpolateToParticles(weights_, cellField, components, partial);
    backward(partial, components, returned);
    // Owner: the sums of the shares are the full interpolations.
    const auto m = static_cast<std::size_t>(components);
    ownerField.assign(m * owner_->size(), 0.0);
    for (std::size_t c = 0; c < sendIndex_.size(); ++c) {
        const std::size_t i = sendIndex_[c];
        for (std::size_t k = 0; k < m; ++k) ownerField[m * i + k] += returned[m * c + k];
    }
}

void DistributedExchange::forces(const std::vector<double>& cellSolidsFraction,
                                 const std::vector<double>& cellGasVelocity,
                                 const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                                 ParticleFluidForces& ownerForces, GasMomentumExchange& gas,
                                 const std::vector<double>& cellSolidsPerDiameter) {
    if (owner_ == nullptr) throw std::logic_error("DistributedExchange::forces before route()");
    // alpha_s, u, grad p (and alpha_s / d_32 for a size-corrected law) in one record per cell,
    // so one message carries them all.
    const std::size_t cells = cellSolidsFraction.size();
    const bool sauter = settings.law->usesLocalSauterDiameter();
    if (cellGasVelocity.size() != 3 * cells || cellPressureGradient.size() != 3 * cells ||
        (sauter && cellSolidsPerDiameter.size() != cells)) {
        throw std::invalid_argument(fmt::format(
            "DistributedExchange::forces: {} cells of alpha_s but {} gas-velocity and {} pressure-gradient "
            "values (3 per cell expected){}", cells, cellGasVelocity.size(), cellPressureGradient.size(),
            sauter ? fmt::format(" and {} of alpha_s / d_32 (1 per cell, drag law {})", cellSolidsPerDiameter.size(),
                                 settings.law->name())
                   : ""));
    }
    const std::size_t record = interpolationRecord + (sauter ? 1 : 0);
    std::vector<double> cellRecords(record * cells);
    for (std::size_t c = 0; c < cells; ++c) {
        double* rec = &cellRecords[record * c];
        rec[0] = cellSolidsFraction[c];
        for (std::size_t k = 0; k < 3; ++k) {
            rec[1 + k] = cellGasVelocity[3 * c + k];
            rec[4 + k] = cellPressureGradient[3 * c + k];
        }
        if (sauter) rec[interpolationRecord] = cellSolidsPerDiameter[c];
    }
    std::vector<double> atOwner;
    interpolateToOwners(cellRecords, static_cast<int>(record), atOwner);

    const ParticleBatch& own = *owner_;
    const std::size_t n = own.size();
    std::vector<double> ownPhi(n), ownU(3 * n), ownGradP(3 * n), ownPerDiameter(sauter ? n : 0);
    for (std::size_t i = 0; i < n; ++i) {
        const double* rec = &atOwner[record * i];
        ownPhi[i] = rec[0];
        for (std::size_t k = 0; k < 3; ++k) {
            ownU[3 * i + k] = rec[1 + k];
            ownGradP[3 * i + k] = rec[4 + k];
        }
        if (sauter) ownPerDiameter[i] = rec[interpolationRecord];
    }
    particleFluidForcesFromInterpolated(own, ownPhi, std::move(ownU), ownGradP, settings, ownerForces,
                                        ownPerDiameter);

    // Owner -> CFD: beta for every copy; CFD side accumulates K and S with the same weights.
    std::vector<double> beta(sendIndex_.size());
    for (std::size_t c = 0; c < sendIndex_.size(); ++c) beta[c] = ownerForces.dragCoefficient[sendIndex_[c]];
    ParticleFluidForces routedForces;
    forward(beta, 1, routedForces.dragCoefficient);
    accumulateGasMomentumExchange(weights_, routed_, routedForces, mesh_, gas);
}

}  // namespace ligfoam::coupling
