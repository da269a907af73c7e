# flange::runtime — the lean solver library. Links only formats (HDF5),
# Eigen, SUNDIALS, muparser (the rails' motion) and header-only helpers
# (layer rules: docs/design.md).
add_library(flange_runtime
  src/common/curve.cc
  src/integrator/integrator.cc src/integrator/block_matrix.cc src/integrator/partitioned_integrator.cc src/integrator/kinematic_solver.cc
  src/contact/contact_table.cc src/contact/creep_case.cc src/contact/creep_force.cc src/contact/creep_sweep.cc src/contact/friction.cc
  src/contact/hertz.cc src/contact/kalker_coefficients.cc src/contact/table_range.cc
  src/contact/wheel_rail_contact.cc src/contact/inertial_rail_contact.cc src/contact/contact_wrench.cc
  src/contact/wheel_variables.cc src/contact/kik_piotrowski.cc src/contact/multipoint_contact.cc
  src/track/rack_sections.cc src/track/rail_friction.cc src/track/rail_irregularities.cc src/track/rail_motion.cc src/track/rail_stiffness.cc
  src/track/rail_tables.cc src/track/track_geometry.cc src/track/track_stiffness.cc
  src/vehicle/coupling.cc src/vehicle/element_loads.cc src/vehicle/expression.cc src/vehicle/force_elements.cc
  src/vehicle/manchester_vehicle1.cc src/vehicle/run_conditions.cc src/vehicle/sensor.cc src/vehicle/speed_profile.cc
  src/vehicle/vehicle.cc src/vehicle/vehicle_motion.cc src/vehicle/brakes.cc src/vehicle/traction.cc src/vehicle/vehicle_axle_loads.cc src/vehicle/vehicle_block_jacobian.cc src/vehicle/vehicle_members.cc src/vehicle/vehicle_rest.cc src/vehicle/vehicle_inertial_rails.cc src/vehicle/vehicle_file.cc src/vehicle/vehicle_file_drives.cc
  src/vehicle/vehicle_layout.cc
  src/vehicle/gear.cc src/vehicle/joint_system.cc src/vehicle/vehicle_outputs.cc src/vehicle/vehicle_model.cc src/vehicle/wheel_form.cc src/vehicle/wheelset_dynamics.cc
  src/run/element_recorder.cc src/run/in_train_forces.cc src/run/recorder.cc src/run/results_file.cc src/run/results_layout.cc src/run/run_scenario.cc src/run/run_setup.cc src/run/run_conditions_setup.cc
  src/run/scenario_contact.cc src/run/scenario_brakes.cc src/run/scenario_rail_motion.cc src/run/scenario_initial.cc src/run/scenario_train.cc src/run/scenario_file.cc src/run/simulation_loop.cc src/run/start_forces.cc src/run/state_file.cc src/run/train_model.cc src/run/train_setup.cc
  src/run/wheelset_tables.cc)
add_library(flange::runtime ALIAS flange_runtime)
# the built-in Vehicle 1 is the shipped vehicle file, compiled in (one source)
set(FLANGE_VEHICLE1_TOML ${CMAKE_CURRENT_SOURCE_DIR}/vehicles/manchester_vehicle1.toml)
file(READ ${FLANGE_VEHICLE1_TOML} FLANGE_VEHICLE1_TEXT)
configure_file(src/vehicle/manchester_vehicle1_text.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/manchester_vehicle1_text.h
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FLANGE_VEHICLE1_TOML})
target_include_directories(flange_runtime PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(flange_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(SUNDIALS REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
target_link_libraries(flange_runtime PUBLIC flange::formats Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared PkgConfig::MUPARSER)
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
