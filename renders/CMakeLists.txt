# flange::renders — the figures layer: the drawing library (Cairo figures,
# OSMesa snapshots) and the code that turns results, tables, tracks,
# irregularities and profiles into figures and the report. Used by the
# tools only; the runtime never links it (layer rules: docs/design.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
add_library(flange_renders
  src/figure.cc
  src/snapshot.cc
  src/results_figures.cc
  src/variable_caption.cc
  src/cant_ramp_ends.cc
  src/contact_figures.cc
  src/creep_figures.cc
  src/stability_figures.cc
  src/scan_figures.cc
  src/scan_report.cc
  src/comfort_figures.cc
  src/track_figures.cc
  src/profile_figures.cc
  src/report.cc
  src/report_tables.cc
  src/run_scenes.cc
  src/mode_scenes.cc)
add_library(flange::renders ALIAS flange_renders)
target_include_directories(flange_renders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OSMesa exports the GL API itself: no libGL
target_link_libraries(flange_renders
  PUBLIC flange::formats
  PRIVATE flange::analysis flange::runtime flange::tracks flange::profiles PkgConfig::CAIRO PkgConfig::OSMESA)
flange_warnings(flange_renders)
