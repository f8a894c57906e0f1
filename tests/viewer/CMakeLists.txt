# The viewer's tests. Added by the top-level CMakeLists.txt only when fluid-viewer is built.
# viewer-tests: the pieces without a window (mouse tools, camera, font, colours, command line).
find_package(Catch2 REQUIRED)
include(Catch)
add_executable(viewer-tests ${PROJECT_SOURCE_DIR}/tests/main.cpp viewer_tools_test.cpp viewer_parts_test.cpp)
target_link_libraries(viewer-tests PRIVATE viewer_parts Catch2::Catch2)
catch_discover_tests(viewer-tests)

# The screenshot test: fluid-viewer under Xvfb, checked by viewer-screenshot-check; only with xvfb-run.
add_executable(viewer-screenshot-check screenshot_check.cpp)
target_include_directories(viewer-screenshot-check PRIVATE ${PROJECT_SOURCE_DIR}/demos/viewer)
target_link_libraries(viewer-screenshot-check PRIVATE PkgConfig::VIEWER_STB)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME "viewer screenshot shows the dam_break column"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_screenshot_test.sh $<TARGET_FILE:fluid-viewer>
                   $<TARGET_FILE:viewer-screenshot-check> ${XVFB_RUN})
  set_tests_properties("viewer screenshot shows the dam_break column" PROPERTIES TIMEOUT 30)
else()
  message(STATUS "xvfb-run not found: no viewer screenshot test")
endif()
