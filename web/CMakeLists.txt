# The web page's npm packages, pinned in web/package-lock.json: `npm ci`
# installs them into web/node_modules/, and tools/vendor.mjs copies the
# browser builds into web/vendor/, which the server serves at /vendor/.
find_program(WECOPT_NPM npm)
find_program(WECOPT_NODE node)
if(NOT WECOPT_NPM OR NOT WECOPT_NODE)
  message(WARNING "npm or node not found: the web page's chart library is not installed "
                  "and its tests are not registered")
  return()
endif()
set(_web ${CMAKE_CURRENT_SOURCE_DIR})
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp ${_web}/vendor/echarts.esm.min.js
  COMMAND ${WECOPT_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${WECOPT_NODE} tools/vendor.mjs
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp
  WORKING_DIRECTORY ${_web}
  DEPENDS ${_web}/package.json ${_web}/package-lock.json ${_web}/tools/vendor.mjs
  COMMENT "web: npm ci, then the chart library into web/vendor/"
  VERBATIM)
add_custom_target(wecopt_web ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp)
