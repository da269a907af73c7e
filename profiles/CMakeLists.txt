# flange::profiles — profile geometry, standard profiles, generators, importers.
add_library(flange_profiles
  src/smoothing_spline.cc
  src/validate.cc
  src/profile.cc
  src/thin.cc
  src/piecewise.cc
  src/rail_generator.cc
  src/line_arc.cc
  src/line_arc_spec.cc
  src/flange_dimensions.cc
  src/standard/s1002.cc
  src/standard/rails_e1.cc
  src/standard/coned_wheel.cc
  src/standard/catalogue.cc
  src/import/miniprof.cc
  src/import/simpack.cc
  src/import/import.cc)
add_library(flange::profiles ALIAS flange_profiles)
target_include_directories(flange_profiles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flange_profiles PUBLIC flange::formats Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus)
flange_warnings(flange_profiles)

install(DIRECTORY data/ DESTINATION share/flange/profiles)

# flange::contact — wheel-rail contact geometry, pair analysis, conicity and
# contact tables. Ceres and CGAL stay in their own translation units here.
add_library(flange_contact
  src/contact/setup.cc
  src/contact/nearest.cc
  src/contact/two_point.cc
  src/contact/wheelset.cc
  src/contact/pair.cc
  src/contact/conicity.cc
  src/contact/fit.cc
  src/contact/table.cc
  src/contact/multipoint.cc
  src/contact/simplified_table.cc
  src/contact/roller_table.cc
  src/contact/penetration.cc)
add_library(flange::contact ALIAS flange_contact)
target_include_directories(flange_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Ceres REQUIRED)
find_package(CGAL REQUIRED)
target_link_libraries(flange_contact PUBLIC flange::profiles PRIVATE Ceres::ceres CGAL::CGAL)
flange_warnings(flange_contact)
