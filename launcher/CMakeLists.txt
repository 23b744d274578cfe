# The `ligfoam` command, installed into the build tree with its source and build paths.
set(LIGFOAM_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
set(LIGFOAM_BINARY_DIR "${PROJECT_BINARY_DIR}")
configure_file(ligfoam.in "${PROJECT_BINARY_DIR}/bin/ligfoam" @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
