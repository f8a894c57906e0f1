# Library `coupling`: the only code that includes Box2D headers. Links Debian's stock Box2D 2.4.1.
find_package(box2d 2.4 REQUIRED)
add_library(coupling
  src/coupled_world.cpp
  src/solid_pieces.cpp
  src/fixture_contact.cpp
  src/point_distance.cpp
  src/body_impulses.cpp
  src/body_forces.cpp
  src/contact_log.cpp
)
add_library(fluid::coupling ALIAS coupling)
add_library(b2fluid::coupling ALIAS coupling)
target_include_directories(coupling
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(coupling PUBLIC fluid box2d::box2d)
