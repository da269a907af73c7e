# flange::analysis — post-processing of results and measured records:
# weightings, comfort indices, statistics and functionals. Depends on
# formats (and FFTW) only; the runtime never links it (docs/design.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
add_library(flange_analysis
  src/signal.cc
  src/weighting.cc
  src/functionals.cc
  src/comfort.cc
  src/sperling.cc
  src/comfort_report.cc)
add_library(flange::analysis ALIAS flange_analysis)
target_include_directories(flange_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flange_analysis PUBLIC flange::formats PRIVATE PkgConfig::FFTW3)
flange_warnings(flange_analysis)
