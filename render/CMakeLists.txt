# flange::render — report figures (Cairo). Used by the tools only; the
# runtime never links it (layer rules: ../shared/DESIGN.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
add_library(flange_render src/figure.cc src/snapshot.cc)
add_library(flange::render ALIAS flange_render)
target_include_directories(flange_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OSMesa exports the GL API itself: no libGL
target_link_libraries(flange_render PRIVATE PkgConfig::CAIRO PkgConfig::OSMESA)
flange_warnings(flange_render)
