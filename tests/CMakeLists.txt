# Test labels: every test carries `quick` (the default suite, run by CI, a few
# minutes in all) or `long` (validation runs: `ctest -L long`).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/CMakeLists.txt)
  add_subdirectory(dem)
endif()
