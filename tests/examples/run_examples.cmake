# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX=...
#       [-DCXX_FLAGS=...] [-DLINKER_FLAGS=...] -P run_examples.cmake
# Fails (a FATAL_ERROR) on the first step that does not succeed.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

function(expect text what)
  string(FIND "${output}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what} does not say '${text}':\n${output}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# A project of the user's: only find_package(stepwise), this build's compiler and flags
function(build_project name source)
  set(binary ${WORK_DIR}/${name})
  run("configuring ${name}" ${CMAKE_COMMAND} -S ${source} -B ${binary} -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
      "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
  run("building ${name}" ${CMAKE_COMMAND} --build ${binary})
endfunction()

build_project(header_check ${SOURCE_DIR}/tests/examples/header_check)

# (a) a user's method, registered: its test, the comparison, the command line
build_project(user_method ${SOURCE_DIR}/examples/user_method)
set(method ${WORK_DIR}/user_method)
run("ralston_test" ${CMAKE_CTEST_COMMAND} --test-dir ${method} --output-on-failure)
run("compare_ralston" ${method}/compare_ralston ${WORK_DIR}/ralston_out)
expect("ralston: global 2" "compare_ralston")
expect("cvode:adams:" "compare_ralston")
run("my_stepwise convergence" ${method}/my_stepwise convergence --problem kepler
    --method ralston,rk4 --until 2 --dt-max 1e-2 --dt-min 1e-4 --out ${WORK_DIR}/ralston_cli)
expect("ralston  2         -       2" "my_stepwise convergence")
run("my_stepwise stability" ${method}/my_stepwise stability --method euler,ralston
    --out ${WORK_DIR}/ralston_stability)
expect("ralston  x' = -k x  2            2" "my_stepwise stability")
run("my_stepwise simulate" ${method}/my_stepwise simulate ${prefix}/share/stepwise/scenes/pendulum.toml
    --method ralston --dt 1e-3 --until 0.1 --quiet --out ${WORK_DIR}/ralston_simulate)
expect("(ralston; effects:" "my_stepwise simulate")

# (b) a user's system through work-precision with three methods
build_project(user_system ${SOURCE_DIR}/examples/user_system)
run("lotka_volterra_cost" ${WORK_DIR}/user_system/lotka_volterra_cost ${WORK_DIR}/lv_out)
foreach(m rk4 dopri5 cvode:bdf)
  expect("  ${m} " "lotka_volterra_cost")
endforeach()
if(NOT EXISTS ${WORK_DIR}/lv_out/work-precision/work_precision.csv)
  message(FATAL_ERROR "lotka_volterra_cost wrote no work_precision.csv")
endif()

# The installed program finds its installed page template, not the source tree's
run("installed stepwise simulate" ${prefix}/bin/stepwise simulate
    ${prefix}/share/stepwise/scenes/pendulum.toml --until 0.05 --quiet --out ${WORK_DIR}/sim)
if(NOT EXISTS ${WORK_DIR}/sim/player.html)
  message(FATAL_ERROR "the installed stepwise wrote no player.html:\n${output}")
endif()
# The installed Python module, imported from the prefix alone
if(PYTHON_MODULE)
  file(WRITE ${WORK_DIR}/import_check.py
       "import stepwise\nprint(stepwise.__file__)\nprint(stepwise.solve('ode:gaussian', 'rk4', dt=0.01).status)\n")
  run("installed import stepwise" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_SITE}
      ${PYTHON} ${WORK_DIR}/import_check.py)
  expect("${prefix}/${PYTHON_SITE}/stepwise/__init__.py" "installed import stepwise")
  expect("ok" "installed import stepwise")
endif()
message(STATUS "the installed package builds and runs both examples")
