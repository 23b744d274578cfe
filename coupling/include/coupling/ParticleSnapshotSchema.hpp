#pragma once
// The HDF5 particle-snapshot schema: the one place that names its groups, datasets and
// attributes. The DEM-side writer and the analysis readers both use these names; the schema
// version changes whenever a name, a shape or a meaning does. Documented in docs/snapshot-schema.md.
//
// Layout (version 1). Particle data of all frames are appended to flat datasets; a frame becomes
// part of the file only when its row in /frames is written, after its particle data, and the file
// is flushed after every frame — a crash leaves every earlier frame complete and readable.
//
//   /                           attributes: schema = "ligfoam-particles", schema_version = 1,
//                               units (JSON object: dataset -> SI unit), case (JSON object of
//                               the case parameters), bed_size [W H Z] in m
//   /frames/time      (F)       double  simulated time [s]
//   /frames/step      (F)       int64   DEM step counter
//   /frames/offset    (F)       int64   first row of this frame in /particles/*
//   /frames/count     (F)       int64   number of particles in this frame
//   /particles/id       (N)     int64   particle id (>= 1), unique within a frame
//   /particles/position (N x 3) double  [m]
//   /particles/velocity (N x 3) double  [m/s]
//   /particles/diameter (N)     double  [m]
//
// Frame f holds rows [offset[f], offset[f] + count[f]) of every /particles dataset; rows are in
// no particular order (each MPI rank writes its own particles as one contiguous block).
#include <cstdint>

namespace ligfoam::coupling::snapshot_schema {

inline constexpr const char* schemaName = "ligfoam-particles";
inline constexpr std::int64_t version = 1;

// root attributes
inline constexpr const char* attrSchema = "schema";
inline constexpr const char* attrVersion = "schema_version";
inline constexpr const char* attrUnits = "units";
inline constexpr const char* attrCase = "case";
inline constexpr const char* attrBedSize = "bed_size";

// frame table
inline constexpr const char* framesGroup = "frames";
inline constexpr const char* frameTime = "frames/time";
inline constexpr const char* frameStep = "frames/step";
inline constexpr const char* frameOffset = "frames/offset";
inline constexpr const char* frameCount = "frames/count";

// particle rows
inline constexpr const char* particlesGroup = "particles";
inline constexpr const char* particleId = "particles/id";
inline constexpr const char* particlePosition = "particles/position";
inline constexpr const char* particleVelocity = "particles/velocity";
inline constexpr const char* particleDiameter = "particles/diameter";

// The units attribute, as written (JSON).
inline constexpr const char* unitsJson =
    R"({"frames/time":"s","frames/step":"1","particles/id":"1","particles/position":"m",)"
    R"("particles/velocity":"m/s","particles/diameter":"m","bed_size":"m"})";

}  // namespace ligfoam::coupling::snapshot_schema
