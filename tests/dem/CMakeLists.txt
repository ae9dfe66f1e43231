# DEM unit tests: plain executables that print what they compare and return
# non-zero on failure. Every test is labelled `quick` or `long`.
function(permeate_dem_test name source label)
  add_executable(test_dem_${name} ${source})
  target_link_libraries(test_dem_${name} PRIVATE permeate_dem)
  add_test(NAME dem.${name} COMMAND test_dem_${name})
  set_tests_properties(dem.${name} PROPERTIES
    LABELS "${label}"
    ENVIRONMENT "${PERMEATE_TEST_ENVIRONMENT}"
    TIMEOUT 600)
endfunction()

permeate_dem_test(restitution test_restitution.cc quick)
