"""The `ligfoam` launcher: the pipeline's stages as commands (launcher/README.md has the map).

Standard library only (h5py where a stage reads snapshots). Imported by the entry script
build/bin/ligfoam (launcher/ligfoam.in) and by the tests and checks that read case files or
exports (casefile, reproduce).
"""
