# The lab's dependencies under Emscripten: Debian's Eigen and toml++ headers,
# header-only, as imported targets of the names the native build finds.  The
# toolchain confines find_package to Emscripten's sysroot, so the folders
# are given (the native build passes the ones it found).  /usr/include itself
# must not be searched (glibc's headers would shadow Emscripten's libc), so
# toml++ is reached through a folder holding only a link to it.
set(STEPWISE_EIGEN_INCLUDE /usr/include/eigen3 CACHE PATH "the folder holding Eigen/")
set(STEPWISE_TOML_INCLUDE /usr/include/toml++ CACHE PATH "the toml++ header folder")
if(NOT EXISTS ${STEPWISE_EIGEN_INCLUDE}/Eigen/Core OR NOT EXISTS ${STEPWISE_TOML_INCLUDE}/toml.h)
  message(FATAL_ERROR "the lab needs Eigen's and toml++'s headers: apt-get install libeigen3-dev "
                      "libtomlplusplus-dev (or set STEPWISE_EIGEN_INCLUDE, STEPWISE_TOML_INCLUDE)")
endif()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/toml_include)
file(CREATE_LINK ${STEPWISE_TOML_INCLUDE} ${CMAKE_BINARY_DIR}/toml_include/toml++ SYMBOLIC)

add_library(Eigen3::Eigen INTERFACE IMPORTED)
set_target_properties(Eigen3::Eigen PROPERTIES
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${STEPWISE_EIGEN_INCLUDE}
  INTERFACE_INCLUDE_DIRECTORIES ${STEPWISE_EIGEN_INCLUDE})
add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
set_target_properties(tomlplusplus::tomlplusplus PROPERTIES
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/toml_include
  INTERFACE_INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/toml_include
  INTERFACE_COMPILE_DEFINITIONS TOML_HEADER_ONLY=1)

# One thread in the page (ThreadTeam runs every loop on the caller there)
add_library(Threads::Threads INTERFACE IMPORTED)

# The code throws (UsageError, SceneError) and catches: exceptions on in
# every object and the link
add_compile_options(-fexceptions)
add_link_options(-fexceptions)
