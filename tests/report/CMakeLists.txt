# The pages opened in headless Chromium (browser_check.py): the scene player
# and the report page.  Exit 77 is a skip: no chromium (or, for the page, no
# matplotlib).  Every child the script starts has a time limit below ctest's.
if(STEPWISE_PYTHON)
  add_test(NAME "player.html of the cloth loads in headless Chromium, draws, and its slider moves the frame"
           COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.py player
                   --stepwise $<TARGET_FILE:stepwise> --source ${PROJECT_SOURCE_DIR})
  add_test(NAME "index.html of stepwise report --quick shows every figure in headless Chromium"
           COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.py page
                   --stepwise $<TARGET_FILE:stepwise> --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(
    "player.html of the cloth loads in headless Chromium, draws, and its slider moves the frame"
    "index.html of stepwise report --quick shows every figure in headless Chromium"
    PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS browser)
  add_test(NAME "lab.html runs the scenes live from file:// and computes what stepwise simulate does"
           COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lab_check.py --lab ${STEPWISE_LAB_PAGE}
                   --stepwise $<TARGET_FILE:stepwise> --source ${PROJECT_SOURCE_DIR})
  set_tests_properties("lab.html runs the scenes live from file:// and computes what stepwise simulate does"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS browser)
  add_test(NAME "every report figure has labelled axes and exists as PDF, SVG and PNG"
           COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figures_check.py
                   --stepwise $<TARGET_FILE:stepwise> --source ${PROJECT_SOURCE_DIR})
  set_tests_properties("every report figure has labelled axes and exists as PDF, SVG and PNG"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  add_test(NAME "the figure scripts replace a file whole, through a temporary that follows no planted link"
           COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/atomic_files_check.py
                   --source ${PROJECT_SOURCE_DIR})
  add_test(NAME "every figure drawn from the fixture tables matches its baseline image"
           COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figures_baseline_check.py
                   --source ${PROJECT_SOURCE_DIR})
  add_test(NAME "plot_runs draws every kind of run whatever its folder's name, and names a folder it cannot draw"
           COMMAND ${STEPWISE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_runs_check.py
                   --stepwise $<TARGET_FILE:stepwise> --source ${PROJECT_SOURCE_DIR})
  set_tests_properties("every figure drawn from the fixture tables matches its baseline image"
                       "plot_runs draws every kind of run whatever its folder's name, and names a folder it cannot draw"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(STATUS "browser tests: no python3, not registered")
endif()
