# The viewer's screenshot test: fluid-viewer under Xvfb, checked by viewer-screenshot-check. Added by the
# top-level CMakeLists.txt only when fluid-viewer is built; registered only when xvfb-run is found.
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
