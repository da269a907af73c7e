# flange::stability — linear modes, root locus and the critical speed of a
# vehicle model (§1.7): the runtime's own model linearised about its steady
# motion, and the runtime's runs for the nonlinear methods. Depends on the
# runtime (and Eigen); the runtime never links it.
add_library(flange_stability
  src/stability_case.cc
  src/linearisation.cc
  src/modes.cc
  src/root_locus.cc
  src/nonlinear_critical_speed.cc
  src/critical_speed_study.cc)
add_library(flange::stability ALIAS flange_stability)
target_include_directories(flange_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(flange_stability PUBLIC flange::runtime Eigen3::Eigen PRIVATE Threads::Threads)
flange_warnings(flange_stability)
