# Google Benchmark programs: one per *_bench.cpp. Results go to docs/BENCHMARKS.md.
find_package(benchmark REQUIRED)

# The paper comparison is its own driver, not a Google Benchmark program: it runs
# the paper's setups, the CGAL Boolean baseline and the scaling series, and writes
# docs/benchmarks/ (scripts/run_benchmarks.sh). Its helpers are benchmark-only code.
file(GLOB paper_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/boolean_baseline.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_library(geotext_bench_support STATIC ${paper_sources})
target_link_libraries(geotext_bench_support PUBLIC geotext_test_support CGAL::CGAL
  PRIVATE geotext_warnings)
add_executable(paper_bench ${CMAKE_CURRENT_SOURCE_DIR}/paper_bench.cpp)
target_link_libraries(paper_bench PRIVATE geotext_bench_support geotext_warnings)
# Benchmarks time what the executable does, its operator new included (editor/huge_pages.cpp).
target_link_libraries(paper_bench PRIVATE geotext_allocator)
set_target_properties(paper_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Cheap correctness tests of the benchmark's own helpers (the Boolean baseline).
file(GLOB bench_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(bench_tests)
  add_executable(geotext_bench_tests ${bench_tests})
  target_link_libraries(geotext_bench_tests PRIVATE geotext_bench_support GTest::gtest_main
    geotext_warnings)
  gtest_discover_tests(geotext_bench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/paper_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE geotext_test_support benchmark::benchmark)
  target_link_libraries(${name} PRIVATE geotext_allocator)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()

# The editor's UI-thread work per drag step: the GL-free editor logic
# (editor/app, as in geotext_editor_tests) and the paper benchmark's 346k model.
if(TARGET editor_drag_bench)
  file(GLOB editor_logic_for_bench CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/editor/app/*.cpp)
  target_sources(editor_drag_bench PRIVATE ${editor_logic_for_bench})
  target_link_libraries(editor_drag_bench PRIVATE geotext_bench_support)
endif()
