# Demos: the `scenes` library (shared by fluid-demo, the tests and the benchmarks) and the headless runner.

# Scenes and the measures every scene takes the same way. Needs only the core library.
add_library(scenes STATIC
  scenes/json_writer.cpp
  scenes/state_checks.cpp
  scenes/interior_particles.cpp
  scenes/density_error.cpp
  scenes/run_measures.cpp
  scenes/linear_fit.cpp
  scenes/free_surface.cpp
  scenes/hydrostatic_fit.cpp
  scenes/surge_front.cpp
  scenes/scene.cpp
  scenes/scene_registry.cpp
  scenes/dam_break.cpp
  scenes/pool_at_rest.cpp
)
target_include_directories(scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scenes PUBLIC fluid::fluid)

# fluid-demo: runs any scene headless; PNG frames through Debian's libstb (pkg-config name `stb`).
if(FLUID_BUILD_DEMOS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  add_executable(fluid-demo
    fluid_demo/main.cpp
    fluid_demo/command_line.cpp
    fluid_demo/step_stats.cpp
    fluid_demo/run_report.cpp
    fluid_demo/canvas.cpp
    fluid_demo/frame_writer.cpp
  )
  target_link_libraries(fluid-demo PRIVATE scenes PkgConfig::STB)
endif()
