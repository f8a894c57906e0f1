# Particle fluid (Clavet et al. 2005) for Box2D games: core library, demos, tests, benchmarks.
cmake_minimum_required(VERSION 3.25)
project(box2d_fluid VERSION 0.1.0 LANGUAGES CXX)

# All on when this is the top-level project; off when a game pulls it in with add_subdirectory.
option(FLUID_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(FLUID_BUILD_DEMOS "Build the headless demo executables" ${PROJECT_IS_TOP_LEVEL})
option(FLUID_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(FLUID_BUILD_VIEWER "Build the SDL2 viewer when SDL2 is found" ${PROJECT_IS_TOP_LEVEL})
option(FLUID_NATIVE "Compile for the host's instruction set (-march=native)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

if(PROJECT_IS_TOP_LEVEL)
  add_compile_options(-Wall -Wextra)
endif()
if(FLUID_NATIVE)
  add_compile_options(-march=native)
endif()

add_subdirectory(fluid)
add_subdirectory(coupling)
if(FLUID_BUILD_DEMOS OR FLUID_BUILD_TESTS OR FLUID_BUILD_BENCH)
  add_subdirectory(demos)
endif()
if(FLUID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Installation: headers, both libraries and the CMake package b2fluid (b2fluid::fluid, b2fluid::coupling).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS fluid coupling EXPORT b2fluidTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY fluid/include/fluid coupling/include/coupling DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT b2fluidTargets NAMESPACE b2fluid:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/b2fluid)
configure_package_config_file(cmake/b2fluidConfig.cmake.in ${CMAKE_BINARY_DIR}/b2fluidConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/b2fluid)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/b2fluidConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/b2fluidConfig.cmake ${CMAKE_BINARY_DIR}/b2fluidConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/b2fluid)

if(FLUID_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The SDL2 viewer (demos/viewer) and its screenshot test under Xvfb (tests/viewer).
if(FLUID_BUILD_VIEWER)
  find_package(SDL2 QUIET)
  if(NOT SDL2_FOUND OR NOT TARGET SDL2::SDL2)
    message(STATUS "SDL2 not found: no viewer")
  elseif(NOT TARGET scenes)
    message(STATUS "the viewer needs the scenes library (FLUID_BUILD_DEMOS, _TESTS or _BENCH): no viewer")
  else()
    add_subdirectory(demos/viewer)
    if(FLUID_BUILD_TESTS AND TARGET fluid-viewer)
      add_subdirectory(tests/viewer)
    endif()
  endif()
endif()
