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
        snapshotRate        | particle snapshots [Hz], 0: none | no | *
        snapshotFile        | HDF5 file (case-relative)       | no  | particles.h5
        particleForcesFile  | diagnostic: per-particle beta and drag of every step, text, one file per rank (case-relative) | no | none
        gasDensity          | rho_g [kg/m^3]                  | no  | *
        gasDynamicViscosity | mu_g [Pa s]                     | no  | *
        dragModel           | one of coupling/DragLaw.hpp's dragLawNames() | no  | Beetstra
        maxSolidsFraction   | clip of alpha_s in the drag law | no  | *
        minVoidFraction     | lower bound of eps in the gas   | no  | *
        maxCourant          | the run stops above this gas Courant number | no | *
        checkpointInterval  | simulated time between checkpoints [s], taken at field writes; 0: every write | no | *
        dem                 | DEM parameters (sub-dictionary) | no  | **
    \endtable

    *  the defaults and ranges of coupling::CouplingSettings and its key table
       couplingScalarKeys() (coupling/CouplingSettings.hpp), the one place
       they are written.
    ** dem::DemParameters (dem-side/include/dem/DemParameters.hpp);
       `ligfoam-dem-check --help` lists every key with its default.

    The dem sub-dictionary: box {width height thickness}, particleCount,
    particleDiameter, particleDensity, normalStiffness, tangentialStiffness,
    restitution, frictionCoefficient, wallRestitution,
    wallFrictionCoefficient, gravity, timeStep, minStepsPerCollision,
    stepsPerDampingRatio, randomSeed (SI units; defaults of
    dem::DemParameters). With particleSource list, particleCount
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
