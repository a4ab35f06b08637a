# ctest Architecture.NoFolderSeesAHigherLayer: for every concept folder F of
# common/ and every folder G that F may not use (not F, not below it), a file
# including a header of G does not preprocess with F's include path
# (build/layers/F): the view the build compiles F with hides G. Run by CMake
# in script mode with LAYERS_FILE (the layer table CMake wrote), COMPILER,
# SOURCE (common/) and WORK (a scratch folder).
include(${LAYERS_FILE})
file(MAKE_DIRECTORY ${WORK})
set(checked 0)
foreach(folder ${TUNICA_LAYERS})
  foreach(other ${TUNICA_LAYERS})
    list(FIND TUNICA_USES_${folder} ${other} used)
    if(other STREQUAL folder OR NOT used EQUAL -1)
      continue()
    endif()
    file(GLOB headers ${SOURCE}/${other}/*.hpp)
    list(SORT headers)
    list(GET headers 0 header)
    get_filename_component(name ${header} NAME)
    set(probe ${WORK}/${folder}-sees-${other}.cpp)
    file(WRITE ${probe} "#include \"${other}/${name}\"\n")
    execute_process(COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C ${COMPILER} -std=c++17 -E -I${LAYERS_DIR}/${folder} ${probe}
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(rc EQUAL 0 OR NOT err MATCHES "${other}/${name}: No such file")
      message(FATAL_ERROR "common/${folder} can include common/${other}/${name}, a folder it may not use:\n${err}")
    endif()
    math(EXPR checked "${checked} + 1")
  endforeach()
endforeach()
if(checked LESS 10)
  message(FATAL_ERROR "only ${checked} forbidden pairs checked: is the layer table empty?")
endif()
message(STATUS "${checked} forbidden folder pairs: none visible")
