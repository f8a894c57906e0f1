# Core library `fluid`: no Box2D header anywhere below this folder.
add_library(fluid
  src/world.cpp
  src/world_energy.cpp
  src/world_debug_draw.cpp
  src/world_sources.cpp
  src/particle_sources.cpp
  src/emitter.cpp
  src/passes/mix_colors.cpp
  src/world_queries.cpp
  src/surface_extraction.cpp
  src/presets.cpp
  src/world_validation.cpp
  src/world_objects.cpp
  src/world_snapshot.cpp
  src/spring_store.cpp
  src/passes/apply_springs.cpp
  src/particle_store.cpp
  src/neighbor_grid.cpp
  src/material_table.cpp
  src/substep_planner.cpp
  src/lattice_fill.cpp
  src/nozzle.cpp
  src/profile.cpp
  src/substep_access.cpp
  src/boundary_kernel.cpp
  src/boundary_samples.cpp
  src/passes/apply_gravity.cpp
  src/passes/predict_positions.cpp
  src/passes/apply_viscosity.cpp
  src/passes/relax_double_density.cpp
  src/passes/coarse_projection.cpp
  src/passes/relax_position_based.cpp
  src/passes/collide_container.cpp
  src/passes/update_velocities.cpp
  src/thread_pool.cpp
)
add_library(fluid::fluid ALIAS fluid)
add_library(b2fluid::fluid ALIAS fluid)
target_include_directories(fluid
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The pair loops vectorise only when the compiler may reorder float sums and ignore errno; these
# flags stay on the hot pass files (same binary every run, so results stay deterministic).
# -ffinite-math-only (no NaN or infinity in these loops; a blow-up is caught by the velocity pass,
# another file) made dam_break 50k 109 -> 103 ns per particle and substep on one thread with
# bit-identical results in dam_break, goo_pour, floating_crates and jelly_drop.
set_source_files_properties(
  src/passes/apply_viscosity.cpp src/passes/relax_double_density.cpp src/passes/relax_position_based.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fassociative-math;-fno-signed-zeros;-ffinite-math-only")
# The pair loops also compiled for AVX2 and picked at start-up (src/passes/simd_dispatch.h): off with
# -march=native, and off on request for the same bits on every x86-64 CPU.
option(FLUID_SIMD_DISPATCH "Compile the pair loops for SSE2 and AVX2, chosen at start-up" ON)
if(FLUID_SIMD_DISPATCH AND NOT FLUID_NATIVE)
  target_compile_definitions(fluid PRIVATE FLUID_SIMD_DISPATCH)
endif()
# The built-in ThreadPool (src/thread_pool.cpp) uses std::thread.
find_package(Threads REQUIRED)
target_link_libraries(fluid PUBLIC Threads::Threads)
