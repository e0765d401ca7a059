# The io tests build FBX, glTF and Collada scenes with assimp (a library dependency since
# read_motion; BSD-3-Clause) and export them with its exporters.
target_link_libraries(${target} PRIVATE assimp::assimp)
