# The `flange` front door and its subcommands.
add_executable(flange
  main.cc
  cli_common.cc
  profile_command.cc
  contact_options.cc
  pair_command.cc
  conicity_command.cc
  contact_table_command.cc
  simplified_table_command.cc
  creep_command.cc
  comfort_command.cc
  stats_command.cc
  track_command.cc
  irregularities_command.cc
  run_command.cc
  modes_command.cc
  critical_speed_command.cc
  plot_command.cc
  render_command.cc)
target_link_libraries(flange PRIVATE flange::renders flange::analysis flange::stability flange::run_app flange::runtime flange::tracks flange::contact flange::profiles flange::formats nlohmann_json::nlohmann_json)
target_compile_definitions(flange PRIVATE FLANGE_VERSION="${PROJECT_VERSION}")
flange_warnings(flange)
install(TARGETS flange RUNTIME DESTINATION bin)
