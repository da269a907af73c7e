add_executable(profiles_bench profiles_bench.cc)
target_link_libraries(profiles_bench PRIVATE flange::profiles benchmark::benchmark)
target_compile_definitions(profiles_bench PRIVATE
  FLANGE_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/data/reference")
flange_warnings(profiles_bench)

add_executable(contact_bench contact_bench.cc)
target_link_libraries(contact_bench PRIVATE flange::contact flange::runtime benchmark::benchmark)
flange_warnings(contact_bench)

add_executable(tracks_bench tracks_bench.cc)
target_link_libraries(tracks_bench PRIVATE flange::tracks benchmark::benchmark)
flange_warnings(tracks_bench)

add_executable(runtime_bench runtime_bench.cc)
target_link_libraries(runtime_bench PRIVATE flange::runtime flange::contact flange::tracks benchmark::benchmark)
target_compile_definitions(runtime_bench PRIVATE FLANGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flange_warnings(runtime_bench)

add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE flange::renders benchmark::benchmark)
flange_warnings(render_bench)

add_executable(creep_bench creep_bench.cc)
target_link_libraries(creep_bench PRIVATE flange::runtime benchmark::benchmark)
flange_warnings(creep_bench)

add_executable(analysis_bench analysis_bench.cc)
target_link_libraries(analysis_bench PRIVATE flange::analysis benchmark::benchmark)
flange_warnings(analysis_bench)

add_executable(stability_bench stability_bench.cc)
target_link_libraries(stability_bench PRIVATE flange::stability flange::contact benchmark::benchmark)
target_compile_definitions(stability_bench PRIVATE FLANGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flange_warnings(stability_bench)

# flange scan: cases per minute at 1 and 2 workers (builds its inputs with flange)
add_executable(scan_bench scan_bench.cc)
target_link_libraries(scan_bench PRIVATE flange::scans benchmark::benchmark)
target_compile_definitions(scan_bench PRIVATE FLANGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLANGE_CLI="$<TARGET_FILE:flange>")
add_dependencies(scan_bench flange)
flange_warnings(scan_bench)
