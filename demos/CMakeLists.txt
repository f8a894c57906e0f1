# Demos: the `scenes` library (shared by fluid-demo, the tests and the benchmarks) and the headless runner.

# Scenes and the measures every scene takes the same way. The scenes with bodies own a b2World and step
# it through the coupling (target `coupling`, defined in coupling/ before this folder is added); as a
# game would, they create their bodies with Box2D's own API, so Box2D is linked here too.
find_package(box2d REQUIRED)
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
  scenes/scene_flags.cpp
  scenes/dam_break.cpp
  scenes/pool_at_rest.cpp
  scenes/body_queries.cpp
  scenes/floating_crates.cpp
  scenes/water_wheel.cpp
  scenes/stirred_pool.cpp
  scenes/shape_recovery.cpp
  scenes/jelly_drop.cpp
  scenes/dough_press.cpp
  scenes/goo_pour.cpp
  scenes/energy.cpp
  scenes/heavy_crate.cpp
  scenes/projectile.cpp
  scenes/jelly_squeeze.cpp
  scenes/spawn_overlap.cpp
  scenes/zero_gravity.cpp
  scenes/soak_tank.cpp
)
target_include_directories(scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scenes PUBLIC fluid::fluid coupling box2d::box2d)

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
