#include "dem/BedPacking.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coupling/SphereBoxVolume.hpp"

namespace ligfoam::dem {

PackingReport measurePacking(MPI_Comm comm, const coupling::ParticleBatch& local, const DemParameters& p,
                             double slabHeight, double bulkLower, double bulkUpper) {
    if (!(slabHeight > 0) || !(bulkLower < bulkUpper)) {
        throw std::invalid_argument("measurePacking: slab height must be > 0 and bulkLower < bulkUpper");
    }
    const auto slabs = static_cast<std::size_t>(std::ceil(p.box.height / slabHeight));
    const std::size_t classes = sizeClassesInForce(p).size();
    std::vector<double> volume(slabs, 0.0);
    std::vector<double> classVolume(classes * slabs, 0.0), classCount(classes, 0.0);  // class-major
    double localStats[3] = {0.0, 0.0, 0.0};  // solids volume, sum of speeds, count
    double localMax[2] = {0.0, 0.0};         // highest top, max speed
    for (std::size_t i = 0; i < local.size(); ++i) {
        const double r = 0.5 * local.diameter[i];
        const coupling::Point3 c{local.position[3 * i], local.position[3 * i + 1], local.position[3 * i + 2]};
        const auto first = static_cast<std::size_t>(std::max(0.0, std::floor((c[1] - r) / slabHeight)));
        const auto last = std::min(slabs - 1, static_cast<std::size_t>(std::floor((c[1] + r) / slabHeight)));
        const std::size_t k = sizeClassOf(p, local.diameter[i]);
        classCount[k] += 1.0;
        for (std::size_t s = first; s <= last; ++s) {
            // the slab spans the whole section in x and z: only its y faces cut the sphere
            const coupling::AxisAlignedBox slab{{c[0] - 2 * r, s * slabHeight, c[2] - 2 * r},
                                                {c[0] + 2 * r, (s + 1) * slabHeight, c[2] + 2 * r}};
            const double v = coupling::sphereBoxVolume(c, r, slab);
            volume[s] += v;
            classVolume[k * slabs + s] += v;
        }
        const double* v = &local.velocity[3 * i];
        const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        localStats[0] += coupling::sphereVolume(r);
        localStats[1] += speed;
        localStats[2] += 1.0;
        localMax[0] = std::max(localMax[0], c[1] + r);
        localMax[1] = std::max(localMax[1], speed);
    }
    std::vector<double> total(slabs, 0.0);
    double stats[3], maxima[2];
    MPI_Allreduce(volume.data(), total.data(), static_cast<int>(slabs), MPI_DOUBLE, MPI_SUM, comm);
    MPI_Allreduce(localStats, stats, 3, MPI_DOUBLE, MPI_SUM, comm);
    MPI_Allreduce(localMax, maxima, 2, MPI_DOUBLE, MPI_MAX, comm);
    std::vector<double> classTotal(classVolume.size()), counts(classes);
    MPI_Allreduce(classVolume.data(), classTotal.data(), static_cast<int>(classTotal.size()), MPI_DOUBLE, MPI_SUM,
                  comm);
    MPI_Allreduce(classCount.data(), counts.data(), static_cast<int>(classes), MPI_DOUBLE, MPI_SUM, comm);

    PackingReport report{};
    report.slabHeight = slabHeight;
    const double section = p.box.width * p.box.thickness;
    double bulkVolume = 0.0, bulkHeight = 0.0;
    for (std::size_t s = 0; s < slabs; ++s) {
        report.solidsFraction.push_back(total[s] / (section * slabHeight));
        const double lo = s * slabHeight, hi = lo + slabHeight;
        if (lo >= bulkLower && hi <= bulkUpper) {
            bulkVolume += total[s];
            bulkHeight += slabHeight;
        }
    }
    report.bulkSolidsFraction = bulkHeight > 0 ? bulkVolume / (section * bulkHeight) : 0.0;
    report.bedHeight = report.bulkSolidsFraction > 0 ? stats[0] / (section * report.bulkSolidsFraction) : 0.0;
    report.highestParticleTop = maxima[0];
    report.meanSpeed = stats[2] > 0 ? stats[1] / stats[2] : 0.0;
    report.maxSpeed = maxima[1];
    report.classSolidsFraction.assign(classes, std::vector<double>(slabs));
    for (std::size_t k = 0; k < classes; ++k) {
        report.classCounts.push_back(static_cast<std::int64_t>(std::llround(counts[k])));
        for (std::size_t s = 0; s < slabs; ++s) {
            report.classSolidsFraction[k][s] = classTotal[k * slabs + s] / (section * slabHeight);
        }
    }
    return report;
}

}  // namespace ligfoam::dem
