# The README's code compiles and runs.
add_test(NAME readme_quickstart
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DINCLUDE=${PROJECT_SOURCE_DIR}/runtime/include -DCXX=${CMAKE_CXX_COMPILER}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_quickstart.cmake)
