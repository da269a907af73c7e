# flange::scans — many runs from one scan file (§1.6): the cases of a
# factorial, the inputs prepared once per distinct combination, each case
# run and assessed, the journal and the summary. Depends on the runtime,
# analysis and formats; MPI stays in the scan tool (tools/scan_mpi.cc).
add_library(flange_scans
  src/scan_file.cc
  src/scan_cases.cc
  src/preparation.cc
  src/case_record.cc
  src/case_run.cc
  src/summary.cc
  src/local_pool.cc
  src/scan.cc)
add_library(flange::scans ALIAS flange_scans)
target_include_directories(flange_scans PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flange_scans PUBLIC flange::runtime flange::analysis flange::formats
  PRIVATE nlohmann_json::nlohmann_json)
flange_warnings(flange_scans)
# the example scan files, beside the shipped scenarios they name
# (share/flange/scans/examples/../../runtime/scenarios)
install(DIRECTORY examples DESTINATION share/flange/scans)
