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

# The scan tool, a binary of its own so that MPI (OpenMPI, the Debian
# package) is linked here and nowhere else; `flange scan` hands over to it.
find_package(MPI REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
add_executable(flange-scan scan_main.cc scan_mpi.cc cli_common.cc)
target_link_libraries(flange-scan PRIVATE flange::scans flange::run_app MPI::MPI_C Threads::Threads nlohmann_json::nlohmann_json)
# the C API only (OpenMPI's deprecated C++ bindings are not linked)
target_compile_definitions(flange-scan PRIVATE FLANGE_VERSION="${PROJECT_VERSION}" OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
flange_warnings(flange-scan)
install(TARGETS flange-scan RUNTIME DESTINATION bin)
