# DEM benchmark: prints the cost per particle per sub-step (never a test).
add_executable(benchmark_dem benchmark_dem.cc)
target_link_libraries(benchmark_dem PRIVATE permeate_dem)
permeate_dem_optimise(benchmark_dem)
