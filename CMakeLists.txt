cmake_minimum_required(VERSION 3.25)
project(mfswarm VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes the C API

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MFSWARM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(MFSWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MFSWARM_BENCHMARKS "Build the Google Benchmark targets" ON)
option(MFSWARM_FUZZ "Build the libFuzzer targets of fuzz/ (clang; a build folder of its own)" OFF)

# --- dependencies: each failure names the Debian package that provides it ---------------------
find_package(PkgConfig REQUIRED)
macro(mfswarm_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "mfswarm needs ${what}: install the Debian package '${package}' "
                        "(or run scripts/setup.sh, which installs everything)")
  endif()
endmacro()

find_package(Eigen3 3.3 NO_MODULE QUIET)
mfswarm_require(Eigen3_FOUND "Eigen3" libeigen3-dev)
find_package(fcl QUIET)
mfswarm_require(fcl_FOUND "FCL (Flexible Collision Library)" libfcl-dev)
pkg_check_modules(CCD QUIET IMPORTED_TARGET ccd)
mfswarm_require(CCD_FOUND "libccd" libccd-dev)
find_package(HDF5 QUIET COMPONENTS C HL)
mfswarm_require(HDF5_FOUND "HDF5 (C API with the high-level library)" libhdf5-dev)
find_package(ZLIB QUIET)  # HDF5's own deflate; the writer compresses chunks with it in parallel
mfswarm_require(ZLIB_FOUND "zlib" zlib1g-dev)
find_package(CLI11 CONFIG QUIET)
mfswarm_require(CLI11_FOUND "CLI11" libcli11-dev)
find_package(yaml-cpp QUIET)
mfswarm_require(yaml-cpp_FOUND "yaml-cpp" libyaml-cpp-dev)
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
mfswarm_require(FFTW3_FOUND "FFTW3" libfftw3-dev)
pkg_check_modules(SLEEF QUIET IMPORTED_TARGET sleef)
mfswarm_require(SLEEF_FOUND "SLEEF (vectorised libm)" libsleef-dev)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h)
if(RANDOM123_INCLUDE_DIR)
  set(RANDOM123_FOUND TRUE)
endif()
mfswarm_require(RANDOM123_FOUND "Random123 (header-only)" librandom123-dev)
find_package(Threads REQUIRED)
find_package(GTest QUIET)
mfswarm_require(GTest_FOUND "GoogleTest" libgtest-dev)
if(MFSWARM_BENCHMARKS)
  find_package(benchmark QUIET)
  mfswarm_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()

# MPI (OpenMPI from Debian: libopenmpi-dev, openmpi-bin) is optional: without it mfswarm runs as
# one process, and `mpirun` is not needed. AUTO uses it when found.
set(MFSWARM_MPI AUTO CACHE STRING "Build with MPI: AUTO (when found), ON (required) or OFF")
set_property(CACHE MFSWARM_MPI PROPERTY STRINGS AUTO ON OFF)
set(MFSWARM_WITH_MPI OFF)
if(NOT MFSWARM_MPI STREQUAL "OFF")
  find_package(MPI QUIET COMPONENTS C)
  if(MFSWARM_MPI STREQUAL "ON")
    mfswarm_require(MPI_C_FOUND "MPI (with -DMFSWARM_MPI=ON)" libopenmpi-dev)
  endif()
  if(MPI_C_FOUND)
    set(MFSWARM_WITH_MPI ON)
  endif()
endif()
message(STATUS "mfswarm: MPI ${MFSWARM_WITH_MPI}")

# The Python module (python/, docs/python.md) needs pybind11 (Debian: pybind11-dev, python3-dev).
# AUTO builds it when pybind11 is found; never in the sanitizer and fuzzer builds, whose
# instrumented libraries a Python process cannot load.
set(MFSWARM_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 is found), ON, OFF")
set_property(CACHE MFSWARM_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(MFSWARM_WITH_PYTHON OFF)
if(NOT MFSWARM_PYTHON STREQUAL "OFF" AND NOT MFSWARM_FUZZ AND NOT MFSWARM_SANITIZE)
  # Debian's interpreter, which the tests and docs run (not whichever python3 PATH finds first).
  if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(MFSWARM_PYTHON STREQUAL "ON")
    mfswarm_require(pybind11_FOUND "pybind11 (with -DMFSWARM_PYTHON=ON)" pybind11-dev)
  endif()
  if(pybind11_FOUND)
    set(MFSWARM_WITH_PYTHON ON)
  endif()
endif()
message(STATUS "mfswarm: Python module ${MFSWARM_WITH_PYTHON}")

# --- compile flags ---------------------------------------------------------------------------
add_library(mfswarm_flags INTERFACE)
target_compile_options(mfswarm_flags INTERFACE -Wall -Wextra -Wpedantic)
if(MFSWARM_WITH_PYTHON)
  # The layer libraries go into the Python module (a shared object) as well as the executable:
  # position-independent code, with calls inside the library still bound (and inlined) at compile
  # time as in the executable's own code.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  target_compile_options(mfswarm_flags INTERFACE -fno-semantic-interposition)
endif()
if(MFSWARM_WERROR)
  target_compile_options(mfswarm_flags INTERFACE -Werror)
endif()
if(MFSWARM_SANITIZE)
  target_compile_options(mfswarm_flags INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(mfswarm_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

if(MFSWARM_FUZZ)  # ASan and UBSan everywhere, libFuzzer coverage where the fuzzers read input
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MFSWARM_FUZZ needs clang (Debian package 'clang'): configure a fresh "
                        "build folder with CC=clang CXX=clang++, or run scripts/fuzz.sh")
  endif()
  # Line tables are enough for the sanitizers' stack traces and much cheaper to build than -g.
  target_compile_options(mfswarm_flags INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -gline-tables-only)
  target_link_options(mfswarm_flags INTERFACE -fsanitize=address,undefined)
endif()
# The layers that parse untrusted input carry libFuzzer's coverage instrumentation; the numerical
# layers (channel, mfg, sim) do not, so that the unit tests of this build (scripts/test.sh) run
# at sanitizer speed rather than slowed by a callback on every comparison.
set(MFSWARM_FUZZ_COVERED core config policy io study cli)  # airframe: numerical, not covered
# --- the library, one static library per layer (ARCHITECTURE.md) ---------------------------
# A layer links only the layers below it, so an include that runs back up fails to link.
function(mfswarm_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(sources)
    add_library(mfswarm_${name} STATIC ${sources})
    set(scope PUBLIC)
  else()  # a layer of headers only
    add_library(mfswarm_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(mfswarm_${name} ${scope} ${PROJECT_SOURCE_DIR}/include
                             ${PROJECT_BINARY_DIR}/include)
  target_link_libraries(mfswarm_${name} ${scope} mfswarm_flags ${L_DEPS})
  if(MFSWARM_FUZZ AND sources AND name IN_LIST MFSWARM_FUZZ_COVERED)
    target_compile_options(mfswarm_${name} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

configure_file(include/mfswarm/core/version.hpp.in include/mfswarm/core/version.hpp @ONLY)

mfswarm_layer(core DEPS Eigen3::Eigen Threads::Threads PkgConfig::FFTW3)
target_include_directories(mfswarm_core SYSTEM PUBLIC ${RANDOM123_INCLUDE_DIR})
# The airframes' physics and the Hamiltonian seam (plain data in, no Scenario): below config,
# whose validation checks what an airframe can fly.
mfswarm_layer(airframe DEPS mfswarm_core)
mfswarm_layer(config DEPS mfswarm_core mfswarm_airframe yaml-cpp)
mfswarm_layer(channel DEPS mfswarm_core mfswarm_config)
mfswarm_layer(policy DEPS mfswarm_core)
mfswarm_layer(mfg DEPS mfswarm_core mfswarm_config mfswarm_channel mfswarm_policy PkgConfig::FFTW3)
mfswarm_layer(sim DEPS mfswarm_core mfswarm_config mfswarm_channel mfswarm_policy fcl PkgConfig::CCD
              PkgConfig::SLEEF)
# Exact pair predicates must round as brute force does (no FMA contraction); `omp simd` marks the
# collision kernels' reductions for the vectoriser (no OpenMP runtime).
target_compile_options(mfswarm_sim PRIVATE -ffp-contract=off -fopenmp-simd)
# SLEEF's AVX and AVX-512 kernels, called only on CPUs that have them (src/sim/vector_math.cpp).
set_source_files_properties(src/sim/vector_math_avx.cpp PROPERTIES COMPILE_OPTIONS -mavx)
set_source_files_properties(src/sim/vector_math_avx512.cpp PROPERTIES COMPILE_OPTIONS -mavx512f)
set_source_files_properties(src/sim/philox_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
# The deviator's pair sums take square roots of positive numbers only: without errno the loop
# vectorises (the same bits, see deviator_cost.cpp).
set_source_files_properties(src/study/deviator_cost.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# The Cucker–Smale pair loops vectorise their square roots only without errno (the arguments are
# positive, so nothing changes but the speed).
set_source_files_properties(src/sim/cucker_smale.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
mfswarm_layer(io DEPS mfswarm_core mfswarm_config mfswarm_policy mfswarm_sim ${HDF5_C_LIBRARIES}
              ${HDF5_HL_LIBRARIES} ZLIB::ZLIB)
get_target_property(io_type mfswarm_io TYPE)
if(io_type STREQUAL "INTERFACE_LIBRARY")
  set(io_scope INTERFACE)
else()
  set(io_scope PUBLIC)
endif()
target_include_directories(mfswarm_io SYSTEM ${io_scope} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(mfswarm_io ${io_scope} ${HDF5_DEFINITIONS})

# What is computed from many solves and runs: sweeps, the solve-then-fly pipeline, tuning, the
# reliability metrics.
mfswarm_layer(study DEPS mfswarm_core mfswarm_config mfswarm_channel mfswarm_policy mfswarm_mfg
              mfswarm_sim mfswarm_io)
# All of mfswarm except main(): what the executable, the tests and the benchmarks link.
mfswarm_layer(cli DEPS mfswarm_core mfswarm_config mfswarm_channel mfswarm_policy mfswarm_mfg
              mfswarm_sim mfswarm_io mfswarm_study CLI11::CLI11)
get_target_property(cli_sources mfswarm_cli SOURCES)
list(FILTER cli_sources EXCLUDE REGEX ".*/main\\.cpp$")
if(MFSWARM_WITH_MPI)  # the ranks of an MPI job (src/cli/ranks.hpp), or one rank
  list(FILTER cli_sources EXCLUDE REGEX ".*/ranks_serial\\.cpp$")
  target_link_libraries(mfswarm_cli PUBLIC MPI::MPI_C)
else()
  list(FILTER cli_sources EXCLUDE REGEX ".*/ranks_mpi\\.cpp$")
endif()
set_property(TARGET mfswarm_cli PROPERTY SOURCES ${cli_sources})
# The command files compiled a few to a translation unit: each alone spends most of its time on
# the header-only CLI11 and the same library headers.
set_target_properties(mfswarm_cli PROPERTIES UNITY_BUILD ON)
target_include_directories(mfswarm_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
add_library(mfswarm_lib INTERFACE)
target_link_libraries(mfswarm_lib INTERFACE mfswarm_cli)

add_executable(mfswarm src/cli/main.cpp)
target_link_libraries(mfswarm PRIVATE mfswarm_lib)

# --- tests: one gtest executable per layer, tests/<layer>_*.cpp ----------------------------
enable_testing()
include(GoogleTest)
# The paths the tests look up (tests/support/test_support.hpp).
set(mfswarm_test_paths
    MFSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MFSWARM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    MFSWARM_BINARY="$<TARGET_FILE:mfswarm>"
    MFSWARM_MPIEXEC="$<$<BOOL:${MFSWARM_WITH_MPI}>:${MPIEXEC_EXECUTABLE}>")
# The tests' shared helpers, compiled once for all the test executables.
add_library(mfswarm_test_support STATIC tests/support/test_support.cpp)
target_include_directories(mfswarm_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(mfswarm_test_support PRIVATE mfswarm_flags)
target_compile_definitions(mfswarm_test_support PRIVATE ${mfswarm_test_paths})
foreach(layer core airframe config channel policy mfg sim io study cli)
  file(GLOB layer_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${layer}_*.cpp)
  if(layer_tests)
    add_executable(test_${layer} ${layer_tests})
    target_link_libraries(test_${layer} PRIVATE mfswarm_${layer} mfswarm_test_support
                          GTest::gtest_main)
    target_compile_definitions(test_${layer} PRIVATE ${mfswarm_test_paths})
    # The test files of a layer compiled a few to a translation unit: each alone spends most of
    # its time on the same gtest and library headers and their inline code.
    set_target_properties(test_${layer} PROPERTIES UNITY_BUILD ON)
    if(layer STREQUAL "cli")
      add_dependencies(test_${layer} mfswarm)  # the CLI tests run the executable
    endif()
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
  endif()
endforeach()


# --- the Python module `mfswarm` over the same layer libraries, in <build>/python (python/),
# with its tests (tests/python/, pytest) ------------------------------------------------------
if(MFSWARM_WITH_PYTHON)
  add_subdirectory(python)
endif()

# --- docs: README.md and docs/*.md (docs/guide.md, "How the docs are checked") --------------
# Links and anchors resolve; every shell and Python example runs against the binary unless it is
# marked `<!-- not run: REASON -->`; docs/cli.md equals the binary's help. Label cli: they run
# the executable, so the sanitizer pass of scripts/test.sh leaves them out.
set(docs_check ${PROJECT_SOURCE_DIR}/scripts/check_docs.py)
add_test(NAME Docs.Links COMMAND /usr/bin/python3 ${docs_check} --links)
# With the Python module built, docs/python.md's examples run with it on PYTHONPATH.
set(docs_module)
if(MFSWARM_WITH_PYTHON)
  set(docs_module --module ${PROJECT_BINARY_DIR}/python)
endif()
add_test(NAME Docs.Examples
         COMMAND /usr/bin/python3 ${docs_check} --examples --binary $<TARGET_FILE:mfswarm>
                 ${docs_module})
add_test(NAME Docs.CliReferenceIsCurrent
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/cli_reference.py
                 $<TARGET_FILE:mfswarm> --check ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(Docs.Links Docs.Examples Docs.CliReferenceIsCurrent PROPERTIES LABELS cli)

# The kinetic airframe is the code before airframes, bit for bit: every dataset of a quick run
# and a small plane solve against stored hashes (tests/kinetic_bitwise_test.py).
add_test(NAME Airframe.KineticIsBitForBit
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/kinetic_bitwise_test.py
                 $<TARGET_FILE:mfswarm>)
set_tests_properties(Airframe.KineticIsBitForBit PROPERTIES LABELS cli)

# The airframe study's pipeline end to end (configs/study_airframes.yaml at 20 UAVs over 4 s,
# scripts/airframes.py): the sweep with its matched baselines, the table and the figure.
set(airframes_quick ${PROJECT_BINARY_DIR}/airframes-quick)
add_test(NAME Airframes.Quick
         COMMAND sh -c "rm -rf '${airframes_quick}' && mkdir -p '${airframes_quick}' \
                        && '$<TARGET_FILE:mfswarm>' sweep --config '${PROJECT_SOURCE_DIR}/configs/study_airframes.yaml' \
                           --set time.horizon=4 --set geometry.num_uavs=20 --set sim.replications=4 \
                           --set mfg.dx=1 -o '${airframes_quick}/study.h5' --threads 2 --quiet \
                        && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/airframes.py' '${airframes_quick}/study.h5' '${airframes_quick}' \
                        && grep -q '| rotary | collision |' '${airframes_quick}/airframes.md' && test -s '${airframes_quick}/fig_airframes.png'")
set_tests_properties(Airframes.Quick PROPERTIES LABELS cli)

# The regime study's quick version end to end (scripts/regimes.py --quick, docs/regimes.md): the
# ceiling map, one studied cell, the tables and figures; it fails when a saving exceeds its
# ceiling.
set(regimes_quick ${PROJECT_BINARY_DIR}/regimes-quick)
add_test(NAME Regimes.Quick
         COMMAND sh -c "rm -rf '${regimes_quick}' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/regimes.py' \
                        '$<TARGET_FILE:mfswarm>' '${regimes_quick}' --quick \
                        && test -s '${regimes_quick}/regimes.md' && test -s '${regimes_quick}/fig_regime_ceiling.png'")
set_tests_properties(Regimes.Quick PROPERTIES LABELS cli)

# The Cucker-Smale flock as a family of its own in scripts/figures.py (docs/cucker_smale.md): a
# tiny sweep of the table beside two flock strengths; both flock rows must be in summary.csv with
# control cucker_smale and N - 1 = 19 messages per UAV-step, the table's row with 0, and the
# family in claims.txt.
set(figures_cs ${PROJECT_BINARY_DIR}/figures-cucker-smale)
add_test(NAME Figures.CuckerSmale
         COMMAND sh -c "rm -rf '${figures_cs}' && mkdir -p '${figures_cs}' \
                        && '$<TARGET_FILE:mfswarm>' sweep --config '${PROJECT_SOURCE_DIR}/tests/data/cucker_smale_sweep.yaml' \
                           -o '${figures_cs}/s.h5' --threads 1 --quiet \
                        && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/figures.py' '${figures_cs}/s.h5' '${figures_cs}/fig' \
                        && test $(grep -c ',cucker_smale,cs_alignment,[0-9.]*,19.0,' '${figures_cs}/fig/summary.csv') -eq 2 \
                        && grep -q ',table,gamma,10.0,0.0,' '${figures_cs}/fig/summary.csv' \
                        && grep -q 'Cucker-Smale flock cucker_smale, cs_alignment varied, 19 msgs/UAV-step' '${figures_cs}/fig/claims.txt' \
                        && test -s '${figures_cs}/fig/fig5_pareto.png'")
set_tests_properties(Figures.CuckerSmale PROPERTIES LABELS cli)

# The long-horizon plane study's pipeline end to end (scripts/plane_long.py --quick,
# docs/plane_long.md): the sweep at a tenth of its horizons on a coarse grid, the tables and
# figures.
set(plane_long_quick ${PROJECT_BINARY_DIR}/plane-long-quick)
add_test(NAME PlaneLong.Quick
         COMMAND sh -c "rm -rf '${plane_long_quick}' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plane_long.py' \
                        --run '$<TARGET_FILE:mfswarm>' '${PROJECT_SOURCE_DIR}/configs/study_plane_long.yaml' \
                        '${plane_long_quick}' --quick \
                        && test -s '${plane_long_quick}/plane_long.md' && test -s '${plane_long_quick}/fig_long_horizon.png'")
set_tests_properties(PlaneLong.Quick PROPERTIES LABELS cli)
# Its comparisons (equal reliability, which baselines) on synthetic points. Label cli: no C++ to
# sanitize.
add_test(NAME PlaneLong.Comparisons
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/plane_long_test.py)
set_tests_properties(PlaneLong.Comparisons PROPERTIES LABELS cli)

# The ε-Nash study's pipeline end to end (scripts/nash.py --quick, docs/nash.md): mfswarm nash for
# both couplings on configs/quick.yaml's line, the table and the figure.
set(nash_quick ${PROJECT_BINARY_DIR}/nash-quick)
add_test(NAME Nash.Quick
         COMMAND sh -c "rm -rf '${nash_quick}' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/nash.py' \
                        '${nash_quick}' --quick --mfswarm '$<TARGET_FILE:mfswarm>' --threads 1 \
                        && grep -q 'mean-field gap -2' '${nash_quick}/nash.md' && test -s '${nash_quick}/fig_nash.png'")
set_tests_properties(Nash.Quick PROPERTIES LABELS cli)

# --- benchmarks: bench/bench_<layer>_*.cpp, one executable each, linking that layer ----------
if(MFSWARM_BENCHMARKS)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "^bench_([a-z]+)_.*$" "\\1" layer ${name})
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE mfswarm_${layer} benchmark::benchmark)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # shared scenes
    target_compile_definitions(${name} PRIVATE MFSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

if(MFSWARM_FUZZ)
  add_subdirectory(fuzz)
endif()
