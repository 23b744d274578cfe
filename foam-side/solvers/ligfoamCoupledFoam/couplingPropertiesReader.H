/*---------------------------------------------------------------------------*\
Function
    Foam::readCouplingProperties

Description
    Reads constant/couplingProperties into the core's settings structs
    (coupling::CouplingSettings and dem::DemParameters, which hold every
    default). Every key is range-checked; an unknown key is an error with a
    "did you mean" hint; the DEM parameters are checked with
    dem::checkDemParameters before LIGGGHTS starts. Every problem of the file
    is reported in one FatalIOError: each names the file, the key, the value
    given and what is allowed.

Usage
    \table
        Property            | Description                     | Required | Default
        particleSource      | restart or list                 | no  | restart
        restartFile         | packed-bed restart (case-relative) | if restart |
        particlePositions   | ((x y z) ...) [m], at rest      | if list |
        frozenParticles     | particles held fixed, no DEM advance | no | false
        snapshotRate        | particle snapshots [Hz], 0: none | no | 50
        snapshotFile        | HDF5 file (case-relative)       | no  | particles.h5
        particleForcesFile  | diagnostic: per-particle beta and drag of every step, text, one file per rank (case-relative) | no | none
        gasDensity          | rho_g [kg/m^3]                  | no  | 1.2
        gasDynamicViscosity | mu_g [Pa s]                     | no  | 1.8e-5
        dragModel           | Beetstra                        | no  | Beetstra
        maxSolidsFraction   | clip of alpha_s in the drag law | no  | 0.7
        minVoidFraction     | lower bound of eps in the gas   | no  | 0.3
        maxCourant          | the run stops above this gas Courant number | no | 1
        checkpointInterval  | simulated time between checkpoints [s], taken at field writes; 0: every write | no | 0
        dem                 | DEM parameters (sub-dictionary) | no  | Table 1
    \endtable

    The dem sub-dictionary: box {width height thickness}, particleCount,
    particleDiameter, particleDensity, normalStiffness, tangentialStiffness,
    restitution, frictionCoefficient, gravity, timeStep,
    minStepsPerCollision, stepsPerDampingRatio, randomSeed (SI units;
    defaults of dem::DemParameters). With particleSource list, particleCount
    defaults to the number of positions.

SourceFiles
    couplingPropertiesReader.C
\*---------------------------------------------------------------------------*/

#ifndef couplingPropertiesReader_H
#define couplingPropertiesReader_H

#include "dictionary.H"

#include "coupling/CouplingSettings.hpp"
#include "dem/DemParameters.hpp"

namespace Foam
{

struct couplingInput
{
    ligfoam::coupling::CouplingSettings settings;
    ligfoam::dem::DemParameters dem;
};

//- All settings of the run from `dict` (constant/couplingProperties).
couplingInput readCouplingProperties(const dictionary& dict);

} // End namespace Foam

#endif
