# Every dependency comes from Debian's packages (scripts/setup.sh installs them).
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)         # MPL-2.0, header-only: rotations and vectors
find_package(nlohmann_json 3.10 REQUIRED)           # MIT: JSON in and out
find_package(assimp 5 REQUIRED CONFIG)              # BSD-3: FBX, glTF 2.0, Collada in; glTF clips out
# (kissfft below)
find_package(PkgConfig REQUIRED)
pkg_check_modules(sndfile REQUIRED IMPORTED_TARGET sndfile)   # LGPL-2.1 (dynamic): WAV/FLAC/OGG/MP3
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET cairo)       # LGPL-2.1/MPL-1.1: PNG, SVG, PDF plots
pkg_check_modules(kissfft REQUIRED IMPORTED_TARGET kissfft-float) # BSD-3: FFT for onset strength and tempograms
pkg_check_modules(sqlite3 REQUIRED IMPORTED_TARGET sqlite3)    # public domain: the unit library (dancecut index)
pkg_check_modules(xxhash REQUIRED IMPORTED_TARGET libxxhash)   # BSD-2: the takes' content hash (XXH3)
if(DANCECUT_BUILD_CLI)
  find_package(CLI11 2.1 REQUIRED)                  # BSD-3: the command line
endif()
if(DANCECUT_BUILD_TESTS)
  find_package(GTest REQUIRED)                      # BSD-3
endif()
if(DANCECUT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)                  # Apache-2.0
endif()
