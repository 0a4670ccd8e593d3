# One GoogleTest executable per source folder, so a stage's tests build against that stage
# alone. Everything runs under one `ctest`.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(geotext_test_support STATIC ${support_sources})
target_link_libraries(geotext_test_support PUBLIC geotext_core GTest::gtest geotext_warnings)
target_include_directories(geotext_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(geotext_test_support PUBLIC
  GEOTEXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GEOTEXT_BINARY="$<TARGET_FILE:geotext>"
  GEOTEXT_WITH_EDITOR=$<BOOL:${GEOTEXT_BUILD_EDITOR}>)

# geotext_test_suite(NAME DIR LIBS...): every *_test.cpp under DIR becomes one executable.
function(geotext_test_suite name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  # The allocator's test is a program of its own (below): it replaces operator new.
  list(FILTER sources EXCLUDE REGEX "/huge_pages_test\\.cpp$")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE geotext_test_support GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(stage base mesh geodesic curve font logo layout cut patch export project)
  geotext_test_suite(geotext_${stage}_tests core/${stage} geotext_${stage})
endforeach()
# CLI tests run the real binary; editor tests exercise editor logic without a GL context.
geotext_test_suite(geotext_cli_tests cli)
if(TARGET geotext_cli_tests)
  add_dependencies(geotext_cli_tests geotext)
endif()
# The editor's logic (editor/app) is GL-free, so its tests run in a CLI-only build too.
file(GLOB editor_logic CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/editor/app/*.cpp)
geotext_test_suite(geotext_editor_tests editor)
if(TARGET geotext_editor_tests)
  target_sources(geotext_editor_tests PRIVATE ${editor_logic})
endif()
# The executable's operator new (editor/huge_pages.cpp), in a program of its own so that the
# other suites keep the default one (and, in a sanitizer build, the sanitizer's).
add_executable(geotext_huge_pages_tests ${CMAKE_CURRENT_SOURCE_DIR}/editor/huge_pages_test.cpp)
target_link_libraries(geotext_huge_pages_tests PRIVATE geotext_huge_pages GTest::gtest_main
  geotext_warnings)
gtest_discover_tests(geotext_huge_pages_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# The wall around core: no GL / GLFW / ImGui header in core, and no stage including a later
# one (tests/core/stage_wall_test.sh reads the order from docs/ARCHITECTURE.md).
add_test(NAME core.stage_wall
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core/stage_wall_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(core.stage_wall PROPERTIES TIMEOUT 60)
# The independent judge of output solids (tests/tools/check_solid.cpp): CGAL only, no
# GeoText code, so what it says about GeoText's files does not rest on GeoText's own checks.
add_executable(geotext_check_solid ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_solid.cpp)
target_link_libraries(geotext_check_solid PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json
  geotext_warnings)
set_target_properties(geotext_check_solid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
geotext_test_suite(geotext_tools_tests tools)
if(TARGET geotext_tools_tests)
  add_dependencies(geotext_tools_tests geotext geotext_check_solid)
  target_compile_definitions(geotext_tools_tests PRIVATE
    GEOTEXT_CHECK_SOLID="$<TARGET_FILE:geotext_check_solid>")
endif()
# Random placements (scripts/reliability_sweep.py, fixed seed) on the shared meshes when
# present and the procedural shapes, every output judged by geotext_check_solid: fails on a
# crash, hang, left file or invalid solid written with exit 0, or under 85 % valid solids.
# About a minute on 2 cores (RelWithDebInfo); a sanitizer build runs the first 8 placements
# of the same sweep (it is there for memory errors, and is several times slower), with five
# times the time per command. 77 = skipped (no numpy).
if(GEOTEXT_SANITIZE)
  set(sweep_command_timeout 300)
  set(sweep_count 8)
  set(sweep_timeout 1200)
else()
  set(sweep_command_timeout 60)
  set(sweep_count 30)
  set(sweep_timeout 480)
endif()
add_test(NAME reliability.sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/reliability_sweep_test.sh
                 $<TARGET_FILE:geotext> $<TARGET_FILE:geotext_check_solid>
                 ${CMAKE_CURRENT_BINARY_DIR}/reliability_sweep ${sweep_command_timeout}
                 ${sweep_count})
set_tests_properties(reliability.sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${sweep_timeout})
if(GEOTEXT_BUILD_EDITOR)
  # Real input under Xvfb with xdotool; exit code 77 = skipped (tools not installed).
  add_test(NAME gui.xdotool_three_points
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/xdotool_test.sh $<TARGET_FILE:geotext>)
  set_tests_properties(gui.xdotool_three_points PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
  # The editor's whole user workflow by real input (tests/gui/workflow_test.sh says which
  # steps); slow under a software GL driver on a loaded machine, hence the long timeout.
  add_test(NAME gui.workflow
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/workflow_test.sh $<TARGET_FILE:geotext>)
  set_tests_properties(gui.workflow PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # Opening a mesh by drag-and-drop (an XDND source in python3-xlib) and through the
  # File > Open browser (typed path, extension filter, Ctrl+O).
  add_test(NAME gui.drop
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/drop_test.sh $<TARGET_FILE:geotext>)
  add_test(NAME gui.file_dialog
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/file_dialog_test.sh $<TARGET_FILE:geotext>)
  # Text panel > Logo...: an SVG chosen in the file browser replaces the text, and "Use text"
  # brings it back.
  add_test(NAME gui.logo
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/logo_test.sh $<TARGET_FILE:geotext>)
  set_tests_properties(gui.drop gui.file_dialog gui.logo PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
  # The exact validity check in the editor: red faces, "Use" the largest valid offset,
  # undo, and the question before exporting an invalid solid.
  add_test(NAME gui.validity
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/validity_test.sh $<TARGET_FILE:geotext>)
  set_tests_properties(gui.validity PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

if(GEOTEXT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
