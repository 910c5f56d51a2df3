add_executable(kgcore_tests
  test_bvh_real_files.cpp
  test_bvh_refusals.cpp
  test_bvh_accept.cpp
  test_forward_kinematics.cpp
  test_rotation.cpp
  test_cli.cpp
  test_sample.cpp
  test_mapping.cpp
  test_notator.cpp
  test_score.cpp
  test_cli_notation.cpp
  test_synthesizer.cpp
  test_cli_synthesis.cpp
  test_hostile.cpp
  test_fuzz_regressions.cpp
  test_clipboard.cpp
  test_crashsafe.cpp
  test_capture.cpp
  test_suite.cpp
)
target_link_libraries(kgcore_tests PRIVATE kgcore kg_testgen kg_test_support Catch2::Catch2WithMain kg_warnings)
add_dependencies(kgcore_tests kinetograph-cli kg-make-sample)
target_compile_definitions(kgcore_tests PRIVATE KG_SAMPLEGEN_PATH="$<TARGET_FILE:kg-make-sample>")
# --warn NoTests: a test name ctest mangles (a ";" splits it) must fail, not pass empty.
catch_discover_tests(kgcore_tests EXTRA_ARGS --warn NoTests PROPERTIES LABELS core)
if(KG_WITH_QT)
  target_compile_definitions(kgcore_tests PRIVATE KG_CLI_HAS_RENDER)
endif()
