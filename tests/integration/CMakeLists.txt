# End-to-end road tests: real processes over DDS on loopback.
roadtest_test(NAME road_test_test SRCS road_test_test.cc DEPS nlohmann_json::nlohmann_json LABELS integration)
foreach(dep roadtest roadtest-reference-vessel)
  if(TARGET ${dep})
    add_dependencies(road_test_test ${dep})
  endif()
endforeach()
