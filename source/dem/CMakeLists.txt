# permeate_dem: the DEM core. Pure C++17 + Eigen, no deal.II header.
#
# deal_ii_initialize_cached_variables() empties CMAKE_CXX_FLAGS_RELEASE (the
# deal.II targets get their flags from deal_ii_setup_target), so the DEM
# targets set their own optimisation flags: -O3 -DNDEBUG in Release, -O0 -g
# in Debug. permeate_dem_optimise() is reused by tests/dem and benchmarks/dem.
function(permeate_dem_optimise target)
  target_compile_options(${target} PRIVATE
    $<$<CONFIG:Release>:-O3>
    $<$<CONFIG:Release>:-DNDEBUG>
    $<$<CONFIG:Debug>:-O0>
    $<$<CONFIG:Debug>:-g>)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
endfunction()

# The deal.II-free part of core/ that the DEM uses (input errors, the
# parameter table) is compiled here, once; permeate_lib links this library.
add_library(permeate_dem STATIC
  ../core/input_error.cc
  ../core/parameter_table.cc
  force_models.cc
  neighbour_search.cc
  parameter_entries.cc
  parameters.cc
  particle_feed.cc
  particle_forces.cc
  particle_input.cc
  particle_integration.cc
  particle_state.cc
  particle_system.cc
  wall_geometry.cc
)
target_include_directories(permeate_dem PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_features(permeate_dem PUBLIC cxx_std_17)
target_link_libraries(permeate_dem PUBLIC Eigen3::Eigen)
set_target_properties(permeate_dem PROPERTIES POSITION_INDEPENDENT_CODE ON)
permeate_dem_optimise(permeate_dem)
