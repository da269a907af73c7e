include(GoogleTest)
flange_add_test(formats_test
  SOURCES formats/profile_file_test.cc formats/h5file_test.cc formats/atomic_file_test.cc
          formats/contact_table_file_test.cc formats/toml_input_test.cc formats/creep_curves_file_test.cc
          formats/modes_file_test.cc formats/path_selection_test.cc formats/h5_series_test.cc
          formats/scan_summary_file_test.cc formats/text_input_fuzz_test.cc formats/finite_values_test.cc
  LIBS flange::formats)
flange_add_test(profiles_test
  SOURCES profiles/smoothing_spline_test.cc profiles/piecewise_test.cc profiles/s1002_test.cc
          profiles/rails_e1_test.cc profiles/rail_generator_test.cc profiles/line_arc_test.cc
          profiles/coned_wheel_test.cc profiles/flange_dimensions_test.cc profiles/validate_test.cc
          profiles/thin_test.cc profiles/import_test.cc profiles/import_fuzz_test.cc
  LIBS flange::profiles)
# command-line behaviour: exit codes, one-line errors, outputs
# (one CTest entry per topic so that they run in parallel; the shared inputs
# are the "cli" fixture, made once)
set(FLANGE_CLI_ENV FLANGE=$<TARGET_FILE:flange> REFDIR=${PROJECT_SOURCE_DIR}/tests/data/reference
    SRCDIR=${PROJECT_SOURCE_DIR} INPUTS=${CMAKE_CURRENT_BINARY_DIR}/cli_inputs)
add_test(NAME tools_cli_inputs
  COMMAND ${CMAKE_COMMAND} -E env ${FLANGE_CLI_ENV} bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_inputs.sh)
set_tests_properties(tools_cli_inputs PROPERTIES FIXTURES_SETUP cli)
# the docs' shell blocks run as written (docs/guide.md, and the blocks of
# docs/commands/*.md marked runnable)
add_test(NAME docs_blocks
  COMMAND ${CMAKE_COMMAND} -E env FLANGE=$<TARGET_FILE:flange> FLANGE_RUN=$<TARGET_FILE:flange-run>
          SRCDIR=${PROJECT_SOURCE_DIR} bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/docs_blocks.sh)
# the runtime's rooms: layered, no include loop, no file over 400 lines
add_test(NAME runtime_rooms
  COMMAND ${CMAKE_COMMAND} -E env SRCDIR=${PROJECT_SOURCE_DIR} bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/runtime_rooms.sh)
# no function of runtime/ or tools/ over 150 lines
add_test(NAME function_length
  COMMAND ${CMAKE_COMMAND} -E env SRCDIR=${PROJECT_SOURCE_DIR} bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/function_length.sh)
foreach(topic profiles contact run figures creep assess stability scan conventions)
  add_test(NAME tools_cli_${topic}
    COMMAND ${CMAKE_COMMAND} -E env ${FLANGE_CLI_ENV} bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_${topic}.sh)
  set_tests_properties(tools_cli_${topic} PROPERTIES FIXTURES_REQUIRED cli)
endforeach()
flange_add_test(contact_test
  SOURCES profiles/contact/nearest_test.cc profiles/contact/conicity_test.cc profiles/contact/pair_test.cc
          profiles/contact/table_test.cc profiles/contact/simplified_table_test.cc profiles/contact/penetration_test.cc profiles/contact/multipoint_test.cc profiles/contact/roller_table_test.cc
  LIBS flange::contact flange::runtime)
target_include_directories(contact_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
flange_add_test(runtime_test
  SOURCES runtime/contact/contact_table_test.cc runtime/contact/hertz_test.cc runtime/contact/creep_force_test.cc runtime/contact/kik_piotrowski_test.cc runtime/contact/creep_case_test.cc runtime/contact/creep_sweep_test.cc runtime/vehicle/sensor_test.cc runtime/contact/friction_test.cc runtime/vehicle/expression_test.cc
          runtime/track/track_geometry_test.cc runtime/track/rail_irregularities_test.cc runtime/track/rail_motion_test.cc runtime/track/rack_sections_test.cc runtime/track/track_stiffness_test.cc runtime/integrator/integrator_test.cc runtime/integrator/block_matrix_test.cc runtime/integrator/partitioned_integrator_test.cc
          runtime/contact/wheel_variables_test.cc runtime/vehicle/speed_profile_test.cc
          runtime/vehicle/force_elements_test.cc runtime/vehicle/wheel_form_test.cc runtime/run/simulation_loop_test.cc
  LIBS flange::runtime)
# the block matrix is internal to the integrator; the closed forms are the tests' own
target_include_directories(runtime_test PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src ${CMAKE_CURRENT_SOURCE_DIR})
flange_add_test(tracks_test
  SOURCES tracks/geometry_test.cc tracks/layout_file_test.cc tracks/irregularity_test.cc tracks/layout_fuzz_test.cc
  LIBS flange::tracks)
flange_add_test(wheelset_dynamics_test
  SOURCES runtime/vehicle/wheelset_dynamics_test.cc runtime/vehicle/roller_rig_test.cc
  LIBS flange::runtime flange::contact)
flange_add_test(wheel_rail_contact_test
  SOURCES runtime/contact/wheel_rail_contact_test.cc runtime/contact/inertial_rail_contact_test.cc runtime/contact/roller_contact_test.cc runtime/contact/multipoint_contact_test.cc
  LIBS flange::runtime flange::contact)
flange_add_test(scenario_test
  SOURCES runtime/run/scenario_test.cc runtime/run/scenario_rails_test.cc runtime/run/scenario_rail_motion_test.cc runtime/run/scenario_initial_test.cc runtime/run/results_file_test.cc runtime/run/state_file_test.cc
  LIBS flange::run_app flange::runtime flange::contact)
# the shipped shaker rig's test draws its report and builds its table with the CLI
target_compile_definitions(scenario_test PRIVATE FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(scenario_test flange)
flange_add_test(vehicle_test
  SOURCES runtime/vehicle/vehicle_test.cc runtime/vehicle/run_conditions_test.cc runtime/vehicle/vehicle_track_test.cc runtime/vehicle/vehicle_tables_test.cc runtime/vehicle/vehicle_friction_test.cc runtime/vehicle/vehicle_bushing_test.cc runtime/vehicle/vehicle_rails_test.cc runtime/vehicle/vehicle_inertial_rail_test.cc runtime/vehicle/vehicle_multipoint_test.cc runtime/vehicle/brakes_test.cc runtime/vehicle/traction_test.cc runtime/vehicle/vehicle_model_test.cc runtime/vehicle/vehicle_file_test.cc runtime/vehicle/element_outputs_test.cc runtime/vehicle/joint_system_test.cc
  LIBS flange::runtime flange::contact)

flange_add_test(no_allocation_test
  SOURCES runtime/vehicle/no_allocation_test.cc
  LIBS flange::runtime flange::contact)

# runtime tests build their tables with the contact fixtures
foreach(t wheelset_dynamics_test wheel_rail_contact_test scenario_test vehicle_test no_allocation_test)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
flange_add_test(render_test
  SOURCES renders/figure_test.cc renders/snapshot_test.cc renders/variable_caption_test.cc renders/cant_ramp_ends_test.cc
  LIBS flange::renders PkgConfig::CAIRO)
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR}/renders/src)
# every file kind the figures read, malformed (inputs made by the CLI)
flange_add_test(figure_input_fuzz_test
  SOURCES renders/figure_input_fuzz_test.cc
  LIBS flange::renders)
target_compile_definitions(figure_input_fuzz_test PRIVATE FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(figure_input_fuzz_test flange)
# the shipped scenarios against their answer files (inputs made by the CLI)
flange_add_test(shipped_scenarios_test
  SOURCES runtime/run/shipped_scenarios_test.cc runtime/run/benchmark_peaks_test.cc runtime/run/table_reach_test.cc runtime/run/scenario_brakes_test.cc runtime/run/locomotive_test.cc runtime/run/cog_railway_test.cc runtime/run/roller_rig_scenario_test.cc runtime/run/freight_wagon_test.cc runtime/run/train_test.cc runtime/run/inertial_rail_curve_test.cc
  LIBS flange::runtime)
target_compile_definitions(shipped_scenarios_test PRIVATE FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(shipped_scenarios_test flange)
# malformed scenario and vehicle files (inputs made by the CLI)
flange_add_test(input_fuzz_test
  SOURCES runtime/run/input_fuzz_test.cc
  LIBS flange::runtime)
target_compile_definitions(input_fuzz_test PRIVATE FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(input_fuzz_test flange)
# malformed HDF5 inputs of a run (files made by the CLI)
flange_add_test(h5_input_fuzz_test
  SOURCES runtime/run/h5_input_fuzz_test.cc
  LIBS flange::runtime)
target_compile_definitions(h5_input_fuzz_test PRIVATE FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(h5_input_fuzz_test flange)
flange_add_test(analysis_test
  SOURCES analysis/weighting_test.cc analysis/functionals_test.cc analysis/comfort_test.cc
  LIBS flange::analysis)
# a run's results malformed, read as comfort and stats read them (inputs made by the CLI)
flange_add_test(results_input_fuzz_test
  SOURCES analysis/results_input_fuzz_test.cc
  LIBS flange::analysis)
target_compile_definitions(results_input_fuzz_test PRIVATE FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(results_input_fuzz_test flange)
# linear modes and critical speeds (inputs made by the CLI)
flange_add_test(stability_test
  SOURCES stability/linear_test.cc stability/nonlinear_test.cc stability/critical_speed_study_test.cc
  LIBS flange::stability flange::contact)
target_include_directories(stability_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(stability_test PRIVATE FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(stability_test flange)
# scans: scan files, their cases, the journal (the runs: tools/cli_scan.sh)
flange_add_test(scans_test
  SOURCES scans/scan_file_test.cc scans/summary_test.cc
  LIBS flange::scans)
target_include_directories(scans_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
