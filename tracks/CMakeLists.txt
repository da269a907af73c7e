# flange::tracks — track macrogeometry and irregularity synthesis.
# Depends on formats/ only (plus FFTW, muparser, toml++).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
add_library(flange_tracks
  src/cubic_spline.cc
  src/switch_geometry.cc
  src/layout.cc
  src/geometry.cc
  src/plan_pieces.cc
  src/layout_file.cc
  src/spectrum.cc
  src/synthesis.cc
  src/irregularity.cc
  src/welch.cc
  src/realisation_spectra.cc
  src/file_data.cc)
add_library(flange::tracks ALIAS flange_tracks)
target_include_directories(flange_tracks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flange_tracks PUBLIC flange::formats
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::FFTW3 PkgConfig::MUPARSER)
flange_warnings(flange_tracks)

install(DIRECTORY data/ DESTINATION share/flange/tracks)
