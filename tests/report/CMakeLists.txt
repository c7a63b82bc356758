# The HTML report renders in headless Chromium (Debian's chromium package, installed by
# .ci/deps.sh), driven by playwright-core from the npm registry (installed into the build tree
# by the setup test). Node.js comes with the machine image.
if(NOT TARGET otg)
  return()
endif()
find_program(OTG_NODE node)
find_program(OTG_NPM npm)
find_program(OTG_CHROMIUM NAMES chromium chromium-browser)
set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(report_dir ${CMAKE_CURRENT_BINARY_DIR}/report)
if(NOT OTG_NODE OR NOT OTG_NPM OR NOT OTG_CHROMIUM)
  # fail loudly instead of skipping: the check is part of the product's tests
  add_test(NAME report_renders_in_chromium
           COMMAND ${CMAKE_COMMAND} -E echo "node, npm or chromium not found: run .ci/deps.sh")
  set_tests_properties(report_renders_in_chromium PROPERTIES WILL_FAIL ON)
  return()
endif()
add_test(NAME report_browser_setup
         COMMAND ${OTG_NPM} install --silent --no-audit --no-fund --prefix ${npm_dir} playwright-core@1)
set_tests_properties(report_browser_setup PROPERTIES FIXTURES_SETUP report_browser TIMEOUT 300)
add_test(NAME report_generate
         COMMAND ${CMAKE_COMMAND} -DOTG=$<TARGET_FILE:otg> -DOUT=${report_dir}
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/make_report.cmake)
set_tests_properties(report_generate PROPERTIES FIXTURES_SETUP report_page)
add_test(NAME report_renders_in_chromium
         COMMAND ${OTG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.mjs ${report_dir}
                 ${OTG_CHROMIUM} ${npm_dir}/node_modules)
set_tests_properties(report_renders_in_chromium PROPERTIES
  FIXTURES_REQUIRED "report_browser;report_page" TIMEOUT 120)
