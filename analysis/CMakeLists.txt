# analysis/: no OpenFOAM, no LIGGGHTS. Targets arrive with the calibration issue.
