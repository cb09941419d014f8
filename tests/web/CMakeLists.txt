# tests/web: the browser viewer (resources/web) in a real headless Chromium driven by
# puppeteer-core, against the real wvc-server on the small phantom study (label web).
# Fixture web_deps installs the pinned puppeteer-core into <build>/web-node (npm).
# The phone and tablet screenshots land in <build>/test-tmp/web-viewer (or WVC_SCREENSHOT_DIR);
# docs/images/web-viewer-{phone,tablet}.png are those, scaled to CSS pixels (ImageMagick's
# convert -resize 390x844 / 820x1180).
find_program(WVC_NODE node)
find_program(WVC_NPM npm)
find_program(WVC_CHROMIUM chromium)
if(NOT TARGET wvc-server OR NOT WVC_NODE OR NOT WVC_NPM OR NOT WVC_CHROMIUM)
  message(STATUS "tests/web: no node, npm or chromium (scripts/install-deps.sh installs them)")
  return()
endif()
add_test(NAME web_deps_setup
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/web-test-deps.sh ${CMAKE_BINARY_DIR}/web-node)
set_tests_properties(web_deps_setup PROPERTIES FIXTURES_SETUP web_deps LABELS web TIMEOUT 300)
add_test(NAME test_web_viewer
  COMMAND ${WVC_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/test_web_viewer.mjs)
set_tests_properties(test_web_viewer PROPERTIES LABELS web TIMEOUT 400
  FIXTURES_REQUIRED "web_deps;small_study"
  ENVIRONMENT "WVC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;WVC_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp;WVC_WEB_NODE=${CMAKE_BINARY_DIR}/web-node;WVC_CHROMIUM=${WVC_CHROMIUM};XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config")
