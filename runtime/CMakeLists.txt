# flange::runtime — the lean solver library. Links only formats (HDF5),
# Eigen, SUNDIALS and header-only helpers (layer rules: docs/design.md).
add_library(flange_runtime
  src/contact_table.cc
  src/hertz.cc
  src/kalker_coefficients.cc
  src/creep_force.cc
  src/creep_case.cc
  src/integrator.cc
  src/wheel_rail_contact.cc
  src/wheelset_dynamics.cc
  src/vehicle_model.cc
  src/manchester_vehicle1.cc
  src/vehicle.cc
  src/element_loads.cc
  src/vehicle_layout.cc
  src/force_elements.cc
  src/scenario_file.cc
  src/run_setup.cc
  src/simulation_loop.cc
  src/run_scenario.cc
  src/friction.cc
  src/expression.cc
  src/vehicle_file.cc
  src/track_geometry.cc
  src/rail_irregularities.cc
  src/kinematic_solver.cc
  src/wheel_variables.cc
  src/results_writer.cc
  src/element_recorder.cc
  src/start_forces.cc
  src/state_file.cc
  src/speed_profile.cc
  src/wheel_form.cc
  src/sensor.cc
  src/rail_stiffness.cc
  src/rail_friction.cc
  src/wheelset_tables.cc
  src/rail_tables.cc)
add_library(flange::runtime ALIAS flange_runtime)
target_include_directories(flange_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(SUNDIALS REQUIRED)
target_link_libraries(flange_runtime PUBLIC flange::formats Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared)
flange_warnings(flange_runtime)
if(FLANGE_EIGEN_NO_MALLOC)
  target_compile_definitions(flange_runtime PUBLIC EIGEN_RUNTIME_NO_MALLOC)
endif()

# the run command's front end (options, signals, progress, summary), shared
# by flange-run and `flange run`
add_library(flange_run_app STATIC app/run_app.cc app/parse_error.cc app/cli_units.cc)
add_library(flange::run_app ALIAS flange_run_app)
target_include_directories(flange_run_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(flange_run_app PUBLIC flange::runtime PRIVATE nlohmann_json::nlohmann_json)
flange_warnings(flange_run_app)

add_executable(flange-run app/flange_run.cc)
target_link_libraries(flange-run PRIVATE flange::run_app)
target_compile_definitions(flange-run PRIVATE FLANGE_VERSION="${PROJECT_VERSION}")
flange_warnings(flange-run)
install(TARGETS flange-run RUNTIME DESTINATION bin)
install(DIRECTORY vehicles scenarios DESTINATION share/flange/runtime)
