# cmake -DTEMPLATE=report/lab.html -DMODULE=stepwise_lab.js -DOUT=lab.html -P assemble_page.cmake
# The lab's page: its template with the compiled module (the WebAssembly
# inlined, -sSINGLE_FILE) in place of the placeholder, so the one file works
# from file:// and loads nothing.
file(READ "${TEMPLATE}" page)
file(READ "${MODULE}" module)
string(REPLACE "</script" "<\\/script" module "${module}")
string(FIND "${page}" "/*STEPWISE_LAB_MODULE*/" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${TEMPLATE} has no /*STEPWISE_LAB_MODULE*/ placeholder")
endif()
string(REPLACE "/*STEPWISE_LAB_MODULE*/" "${module}" page "${page}")
file(WRITE "${OUT}.tmp" "${page}")
file(RENAME "${OUT}.tmp" "${OUT}")
