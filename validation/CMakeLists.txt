# Validation programs: long sweeps against analytic results, experiments and other codes
# (docs/validation.md). Not part of the test run; scripts/validate-*.sh run them.
file(GLOB validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_validation.cpp)
foreach(source ${validation_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE seakeep)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE SEAKEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
