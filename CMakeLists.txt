cmake_minimum_required(VERSION 3.18)
project(Tunica VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# make -f Makefile.cases test-sanitize (docs/reliability.md "Sanitizers"):
# every library, tool and test with AddressSanitizer and UndefinedBehaviorSanitizer.
option(TUNICA_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(TUNICA_SANITIZE)
  # Under ASan, Eigen allocates by hand-aligned malloc, while libgmsh's
  # inlined Eigen (built without it) frees with plain free: ASan then reports
  # a bad free inside gmsh (measured). glibc's and ASan's malloc align to 16.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets of every reader of outside input (tests/fuzz/; clang:
# cmake -DCMAKE_CXX_COMPILER=clang++ -DTUNICA_FUZZ=ON; make ... fuzz).
option(TUNICA_FUZZ "build the libFuzzer targets (clang), the library instrumented with ASan and UBSan" OFF)
if(TUNICA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TUNICA_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as TUNICA_SANITIZE, for libgmsh's Eigen
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# ---- Dependencies (order matters: MPI, then parallel HDF5, before VTK) ----
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Tunica needs the Open MPI flavour of HDF5 (libhdf5-openmpi-dev): PETSc links it")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CGAL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of provenance.json
find_package(GTest REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonComputationalGeometry IOXML IOLegacy IOImage RenderingCore
             RenderingFreeType)  # the last three: PNG plots without a display (io/curve_plot)

find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(gmsh::gmsh UNKNOWN IMPORTED)
set_target_properties(gmsh::gmsh PROPERTIES IMPORTED_LOCATION ${GMSH_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${GMSH_INCLUDE_DIR})

find_path(TINYXML2_INCLUDE_DIR tinyxml2.h REQUIRED)
find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# ---- The library: one folder per concept under common/, one target each ----
# The layers, lowest first (docs/architecture.md). A folder's target sees only
# its own headers and those of the folders it may use (a view of symlinks in
# the build tree), so an include from a higher layer fails to build; the
# targets link in the same order.
set(TUNICA_LAYERS core data material fem io geometry mesh centerline solver fiber scene interop report)
set(TUNICA_USES_core)
set(TUNICA_USES_data)
set(TUNICA_USES_material core)
set(TUNICA_USES_fem core data material)
set(TUNICA_USES_io core data material fem)
set(TUNICA_USES_geometry core data io)
set(TUNICA_USES_mesh core data fem geometry io)
set(TUNICA_USES_centerline core data)
set(TUNICA_USES_solver core data material fem io)
set(TUNICA_USES_fiber core data material fem io geometry mesh centerline)
set(TUNICA_USES_scene core data material fem io solver fiber geometry mesh centerline)
set(TUNICA_USES_interop core data material fem io geometry mesh solver)
set(TUNICA_USES_report core data io mesh)
set(TUNICA_EXTERNAL Eigen3::Eigen yaml-cpp CGAL::CGAL gmsh::gmsh nlohmann_json::nlohmann_json OpenSSL::Crypto ${TINYXML2_LIBRARY}
    ${VTK_LIBRARIES} PkgConfig::PETSC MPI::MPI_CXX ${HDF5_C_LIBRARIES})
foreach(folder ${TUNICA_LAYERS})
  # A layer may use only what lies below it: the list is checked here.
  list(FIND TUNICA_LAYERS ${folder} level)
  foreach(used ${TUNICA_USES_${folder}})
    list(FIND TUNICA_LAYERS ${used} used_level)
    if(NOT used_level LESS level)
      message(FATAL_ERROR "common/${folder} may not use common/${used}: it is not a lower layer")
    endif()
  endforeach()
  # Made anew only where it differs: a link made again at each configure
  # (every commit re-runs CMake) would make every source recompile.
  set(view ${CMAKE_BINARY_DIR}/layers/${folder})
  file(MAKE_DIRECTORY ${view})
  file(GLOB present RELATIVE ${view} ${view}/*)
  foreach(entry ${present})
    if(NOT entry IN_LIST TUNICA_USES_${folder} AND NOT entry STREQUAL folder)
      file(REMOVE_RECURSE ${view}/${entry})
    endif()
  endforeach()
  foreach(visible ${folder} ${TUNICA_USES_${folder}})
    set(target "")
    if(IS_SYMLINK ${view}/${visible})
      file(READ_SYMLINK ${view}/${visible} target)
    endif()
    if(NOT target STREQUAL "${CMAKE_SOURCE_DIR}/common/${visible}")
      file(REMOVE_RECURSE ${view}/${visible})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/common/${visible} ${view}/${visible} SYMBOLIC)
    endif()
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/common/${folder}/*.cpp)
  add_library(tunica_${folder} STATIC ${sources})
  target_include_directories(tunica_${folder} PRIVATE ${view} PUBLIC ${TINYXML2_INCLUDE_DIR} ${CLI11_INCLUDE_DIR}
                             ${HDF5_C_INCLUDE_DIRS})
  target_compile_definitions(tunica_${folder} PUBLIC TUNICA_VERSION="${PROJECT_VERSION}"
                                                     TUNICA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(tunica_${folder} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  set(used_targets)
  foreach(used ${TUNICA_USES_${folder}})
    list(APPEND used_targets tunica_${used})
  endforeach()
  target_link_libraries(tunica_${folder} PUBLIC ${used_targets} ${TUNICA_EXTERNAL})
  vtk_module_autoinit(TARGETS tunica_${folder} MODULES ${VTK_LIBRARIES})
endforeach()
# provenance.json's version: `git describe` of the source tree, refreshed at
# each commit (CMake re-runs when .git/logs/HEAD changes).
set(TUNICA_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE TUNICA_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(EXISTS ${CMAKE_SOURCE_DIR}/.git/logs/HEAD)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/.git/logs/HEAD)
  endif()
endif()
# In a generated source of its own, rewritten only when it changes (a
# per-source define would sit in the target's flags, and every file of
# core/ would recompile at each commit).
configure_file(${CMAKE_SOURCE_DIR}/common/core/git_describe.cpp.in ${CMAKE_BINARY_DIR}/generated/git_describe.cpp @ONLY)
target_sources(tunica_core PRIVATE ${CMAKE_BINARY_DIR}/generated/git_describe.cpp)
# The table for the test that no folder sees a higher one (tests/architecture).
set(layers_file "set(TUNICA_LAYERS ${TUNICA_LAYERS})\n")
foreach(folder ${TUNICA_LAYERS})
  string(APPEND layers_file "set(TUNICA_USES_${folder} ${TUNICA_USES_${folder}})\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/layers/table.cmake "${layers_file}")
# Tools and tests see the whole library.
add_library(tunica INTERFACE)
target_include_directories(tunica INTERFACE ${CMAKE_SOURCE_DIR}/common)
target_link_libraries(tunica INTERFACE tunica_scene tunica_interop tunica_report)

# ---- Executables: tools/<stage>/main.cpp -> bin/tunica-<stage> ----
file(GLOB TOOL_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tools/*)
foreach(dir ${TOOL_DIRS})
  if(EXISTS ${dir}/main.cpp)
    get_filename_component(stage ${dir} NAME)
    add_executable(tunica-${stage} ${dir}/main.cpp)
    target_link_libraries(tunica-${stage} PRIVATE tunica)
  endif()
endforeach()

# ---- Fuzz targets: one libFuzzer driver per reader (tests/fuzz/fuzz_targets.hpp) ----
if(TUNICA_FUZZ)
  foreach(target case_yaml simvascular_pth simvascular_ctgr faces_json mesh_msh waveform_table fibers_h5 prestress_h5
                 results_xdmf)
    add_executable(fuzz-${target} ${CMAKE_SOURCE_DIR}/tests/fuzz/libfuzzer/driver.cpp)
    target_compile_definitions(fuzz-${target} PRIVATE TUNICA_FUZZ_TARGET="${target}")
    # The layers the readers live in, not the whole library: less to build.
    target_include_directories(fuzz-${target} PRIVATE ${CMAKE_SOURCE_DIR}/common)
    target_link_libraries(fuzz-${target} PRIVATE tunica_solver tunica_mesh)
    target_link_options(fuzz-${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz-${target} PROPERTIES EXCLUDE_FROM_ALL ON)
    list(APPEND fuzz_drivers fuzz-${target})
  endforeach()
  add_custom_target(fuzz-all DEPENDS ${fuzz_drivers})
endif()

# ---- Tests: tests/<module>/*.cpp -> one GoogleTest binary per module ----
enable_testing()
include(GoogleTest)
file(GLOB TEST_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
foreach(dir ${TEST_DIRS})
  file(GLOB test_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(test_sources)
    get_filename_component(module ${dir} NAME)
    add_executable(test_${module} ${test_sources})
    target_link_libraries(test_${module} PRIVATE tunica GTest::gtest GTest::gtest_main)
    # The tests' own code at -O1 (the last -O wins): it drives the tools and
    # the library, which keep the build type's flags. -O3 on these 86 files
    # cost a third more compile time (test_solve_tool.cpp 16.9 s against
    # 12.8 s) and bought nothing in their run time (test_solver 81.6 s at -O3,
    # 83.6 s at -O1; test_mesh 35.1 and 34.1 s; test_fiber 62.0 and 62.2 s).
    target_compile_options(test_${module} PRIVATE -O1)
    target_compile_definitions(test_${module} PRIVATE
      TUNICA_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
      TUNICA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    # Label: the module; the stability suite is `hard` (ctest -L hard).
    set(label ${module})
    if(module STREQUAL "stability")
      set(label hard)
    endif()
    # COST orders a parallel ctest run on a fresh clone (no timings yet):
    # the modules of long pipeline and scene runs first, so that no long
    # test starts last beside an idle core.
    set(cost 1)
    if(module STREQUAL "scene" OR module STREQUAL "pipeline")
      set(cost 100)
    elseif(module STREQUAL "fiber" OR module STREQUAL "centerline" OR module STREQUAL "stability")
      set(cost 10)
    endif()
    gtest_discover_tests(test_${module} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                         PROPERTIES TIMEOUT 900 LABELS ${label} COST ${cost} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
add_test(NAME Architecture.NoFolderSeesAHigherLayer
         COMMAND ${CMAKE_COMMAND} -DLAYERS_FILE=${CMAKE_BINARY_DIR}/layers/table.cmake
                 -DLAYERS_DIR=${CMAKE_BINARY_DIR}/layers -DCOMPILER=${CMAKE_CXX_COMPILER}
                 -DSOURCE=${CMAKE_SOURCE_DIR}/common -DWORK=${CMAKE_BINARY_DIR}/architecture-probes
                 -P ${CMAKE_SOURCE_DIR}/tests/architecture/layers.cmake)
set_tests_properties(Architecture.NoFolderSeesAHigherLayer PROPERTIES LABELS architecture)
# docs/architecture.md 7: no function over 150 lines, no file over 700.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Architecture.NoFunctionOver150LinesNoFileOver700
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/architecture/sizes.py ${CMAKE_SOURCE_DIR}
                 --folder common --folder tools)
set_tests_properties(Architecture.NoFunctionOver150LinesNoFileOver700 PROPERTIES LABELS architecture)
# The sample runs of every tool's header, one chain (tests/pipeline/sample_runs.py).
add_test(NAME Tools.EverySampleRunInTheHeadersRuns
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/pipeline/sample_runs.py
                 --bin ${CMAKE_BINARY_DIR}/bin --source ${CMAKE_SOURCE_DIR})
set_tests_properties(Tools.EverySampleRunInTheHeadersRuns PROPERTIES LABELS pipeline TIMEOUT 900 COST 100)
