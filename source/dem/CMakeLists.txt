# permeate_dem: the DEM core. Pure C++17 + Eigen, no deal.II header.
add_library(permeate_dem STATIC
  force_models.cc
  neighbour_search.cc
  parameters.cc
  particle_system.cc
  wall_geometry.cc
)
target_include_directories(permeate_dem PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_features(permeate_dem PUBLIC cxx_std_17)
target_link_libraries(permeate_dem PUBLIC Eigen3::Eigen)
set_target_properties(permeate_dem PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(permeate_dem PRIVATE -Wall -Wextra)
endif()
