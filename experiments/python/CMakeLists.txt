# `import stepwise`: the experiments as a Python module (pybind11, NumPy), for
# Debian's /usr/bin/python3.  Built into build/<preset>/python/stepwise/, so
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import stepwise"
# works from the build tree; `cmake --install` puts it in the prefix's
# dist-packages.
set(package ${PROJECT_BINARY_DIR}/python/stepwise)
pybind11_add_module(stepwise_python MODULE
  module.cpp
  python_errors.cpp
  python_system.cpp
  runs.cpp
  tables.cpp
)
set_target_properties(stepwise_python PROPERTIES OUTPUT_NAME _stepwise
                      LIBRARY_OUTPUT_DIRECTORY ${package})
target_include_directories(stepwise_python PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/experiments)
target_link_libraries(stepwise_python PRIVATE stepwise::experiments stepwise::warnings)
# The Python side of the package, beside the compiled module
foreach(file __init__.py results.py plot.py progress.py)
  configure_file(stepwise/${file} ${package}/${file} COPYONLY)
endforeach()

execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
  OUTPUT_VARIABLE stepwise_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(STEPWISE_PYTHON_SITE ${stepwise_python_site} CACHE INTERNAL "the module's folder under the prefix")
install(TARGETS stepwise_python LIBRARY DESTINATION ${stepwise_python_site}/stepwise)
install(FILES stepwise/__init__.py stepwise/results.py stepwise/plot.py stepwise/progress.py
        DESTINATION ${stepwise_python_site}/stepwise)
