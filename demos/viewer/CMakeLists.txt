# fluid-viewer: the SDL2 window onto any registered scene. Added by the top-level CMakeLists.txt only
# when SDL2 and the scenes library are there; PNG screenshots through Debian's libstb, like fluid-demo.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(VIEWER_STB QUIET IMPORTED_TARGET GLOBAL stb)  # GLOBAL: tests/viewer uses it too
endif()
if(NOT VIEWER_STB_FOUND)
  message(STATUS "libstb (pkg-config stb) not found: no viewer")
  return()
endif()
# Everything but the window and its loop, in a library of its own so tests/viewer can test the pieces.
add_library(viewer_parts STATIC
  viewer_options.cpp
  camera.cpp
  bitmap_font.cpp
  particle_colors.cpp
  sdl_debug_draw.cpp
  body_drag.cpp
  fluid_pour.cpp
  hud.cpp
  screenshot.cpp
)
target_include_directories(viewer_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(viewer_parts PUBLIC scenes SDL2::SDL2 PRIVATE PkgConfig::VIEWER_STB)
add_executable(fluid-viewer main.cpp viewer_app.cpp)
target_link_libraries(fluid-viewer PRIVATE viewer_parts)
message(STATUS "SDL2 found: building fluid-viewer")
