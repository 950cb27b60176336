# ompl_kef::collision: robot and scene geometry (URDF collision elements, assimp meshes, YAML scenes), the FCL
# collision checker with its allowed-collision matrix (SRDF) and padding, and the OMPL validity checker.
ompl_kef_add_library(collision PUBLIC ompl_kef::robots ompl::ompl
                     PRIVATE yaml-cpp tinyxml2::tinyxml2 fcl assimp::assimp)
