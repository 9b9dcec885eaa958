# The lab: lab.html, stepwise's own methods and particle scenes live in the
# browser.  lab_session is the same C++ in both builds: natively it is
# tested (tests/experiments/lab_session_test.cpp); compiled by Emscripten
# (the top-level CMakeLists.txt's EMSCRIPTEN branch) it becomes the page's
# WebAssembly, assembled with report/lab.html into one self-contained file.
add_library(stepwise_lab_session STATIC lab_session.cpp)
target_link_libraries(stepwise_lab_session
  PUBLIC stepwise::own_methods stepwise::particles
  PRIVATE $<BUILD_INTERFACE:stepwise::warnings>)

if(NOT EMSCRIPTEN)
  # The page, built by Emscripten from this same source tree into
  # build/<preset>/wasm/ when emcc is installed (Debian's emscripten): one
  # more build inside this one, run on every build (it does nothing when
  # nothing changed).  The page lands in build/<preset>/lab/lab.html.
  find_program(STEPWISE_EMCC emcc)
  set(lab_default OFF)
  if(STEPWISE_EMCC)
    set(lab_default ON)
  endif()
  option(STEPWISE_LAB "Build the lab page (lab.html) with Emscripten" ${lab_default})
  set(STEPWISE_LAB_PAGE ${PROJECT_BINARY_DIR}/lab/lab.html PARENT_SCOPE)
  if(NOT STEPWISE_LAB)
    return()
  endif()
  if(NOT STEPWISE_EMCC)
    message(FATAL_ERROR "STEPWISE_LAB needs Emscripten: apt-get install emscripten")
  endif()
  file(REAL_PATH ${STEPWISE_EMCC} emcc_real)
  get_filename_component(emscripten_root ${emcc_real} DIRECTORY)
  set(toolchain ${emscripten_root}/cmake/Modules/Platform/Emscripten.cmake)
  get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(GET eigen_include 0 eigen_include)
  get_target_property(toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  list(GET toml_include 0 toml_include)
  include(ExternalProject)
  # Debian's emcc runs its JavaScript optimizer with the machine's node,
  # which finds Debian's node-acorn only through NODE_PATH
  set(with_node_path ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs)
  ExternalProject_Add(stepwise_lab_wasm
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${PROJECT_BINARY_DIR}/wasm
    CONFIGURE_COMMAND ${with_node_path} ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}
                      -B ${PROJECT_BINARY_DIR}/wasm -G ${CMAKE_GENERATOR}
                      -DCMAKE_TOOLCHAIN_FILE=${toolchain} -DCMAKE_BUILD_TYPE=Release
                      -DSTEPWISE_EIGEN_INCLUDE=${eigen_include}
                      -DSTEPWISE_TOML_INCLUDE=${toml_include}/toml++
                      -DSTEPWISE_LAB_OUT=${PROJECT_BINARY_DIR}/lab
    BUILD_COMMAND ${with_node_path} ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}/wasm
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${PROJECT_BINARY_DIR}/lab/lab.html
    USES_TERMINAL_BUILD ON)
  install(FILES ${PROJECT_BINARY_DIR}/lab/lab.html DESTINATION ${CMAKE_INSTALL_DATADIR}/stepwise/lab)
  return()
endif()

file(GLOB scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/experiments/scenes/*.toml)
list(SORT scenes)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shipped_scenes.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/shipped_scenes.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake ${scenes}
  DEPENDS ${scenes} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake
  COMMENT "Embedding the shipped scenes in the lab")

add_executable(stepwise_lab lab_bindings.cpp ${CMAKE_CURRENT_BINARY_DIR}/shipped_scenes.cpp)
target_include_directories(stepwise_lab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stepwise_lab PRIVATE stepwise_lab_session stepwise::warnings)
# One script with the WebAssembly inlined (-sSINGLE_FILE): the loader's fetch
# of a separate .wasm fails from file:// pages and under newer node.
target_link_options(stepwise_lab PRIVATE
  --bind -fexceptions -sSINGLE_FILE=1 -sMODULARIZE=1 -sEXPORT_NAME=createStepwiseLab
  -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,node -sFILESYSTEM=0 -sWASM_ASYNC_COMPILATION=0)

# Where the page goes: beside the native build that started this one
set(STEPWISE_LAB_OUT ${PROJECT_BINARY_DIR}/lab CACHE PATH "the folder lab.html is written to")
set(page ${STEPWISE_LAB_OUT}/lab.html)
add_custom_command(
  OUTPUT ${page}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${STEPWISE_LAB_OUT}
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${PROJECT_SOURCE_DIR}/report/lab.html
          -DMODULE=$<TARGET_FILE:stepwise_lab> -DOUT=${page}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/assemble_page.cmake
  DEPENDS stepwise_lab ${PROJECT_SOURCE_DIR}/report/lab.html
          ${CMAKE_CURRENT_SOURCE_DIR}/assemble_page.cmake
  COMMENT "Assembling lab.html")
add_custom_target(stepwise_lab_page ALL DEPENDS ${page})
