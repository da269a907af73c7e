# flange::formats — on-disk layouts (profile text, HDF5). No physics here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
add_library(flange_formats
  src/error.cc
  src/text_fields.cc
  src/atomic_file.cc
  src/profile_file.cc
  src/profile_dataset.cc
  src/h5_common.cc
  src/h5_writer.cc
  src/h5_reader.cc
  src/chunk_compressor.cc
  src/contact_table_file.cc
  src/csv_table.cc
  src/finite_values.cc
  src/column_file.cc
  src/track_file.cc
  src/irregularity_file.cc
  src/creep_curves_file.cc
  src/modes_file.cc
  src/critical_speed_file.cc
  src/scan_summary_file.cc
  src/path_selection.cc
  src/results_check.cc
  src/results_schema.cc
  src/toml_input.cc)
add_library(flange::formats ALIAS flange_formats)
target_include_directories(flange_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flange_formats PUBLIC hdf5::hdf5 tomlplusplus::tomlplusplus PRIVATE PkgConfig::LIBDEFLATE)
flange_warnings(flange_formats)
