# One static library per pipeline stage (docs/ARCHITECTURE.md, "The parts"). A stage links
# only the stages its sources include, all of them above it in that list; the ctest
# core.stage_wall (tests/core/stage_wall_test.sh) fails on an include of a later stage. No
# GL, GLFW or ImGui include path is ever added here, and that test fails on such a header.

function(geotext_stage name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set(target geotext_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE geotext_warnings)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

geotext_stage(base     DEPS glm::glm nlohmann_json::nlohmann_json)
geotext_stage(mesh     DEPS geotext_base geotext_openmesh TinyGLTF::TinyGLTF)
geotext_stage(geodesic DEPS geotext_mesh embree Threads::Threads TBB::tbb)
geotext_stage(curve    DEPS geotext_geodesic)
geotext_stage(font     DEPS geotext_base Freetype::Freetype PkgConfig::HARFBUZZ PkgConfig::FONTCONFIG
                        PkgConfig::FRIBIDI)
geotext_stage(logo     DEPS geotext_font PkgConfig::LIBXML2 Boost::headers)
target_include_directories(geotext_logo SYSTEM PRIVATE ${SVGPP_INCLUDE_DIR})
geotext_stage(layout   DEPS geotext_curve geotext_font CGAL::CGAL)
geotext_stage(cut      DEPS geotext_layout CGAL::CGAL)
geotext_stage(patch    DEPS geotext_cut)
geotext_stage(export   DEPS geotext_mesh TinyGLTF::TinyGLTF geotext_lib3mf)
geotext_stage(project  DEPS geotext_patch geotext_export geotext_logo)

# Everything in core, for the editor, the CLI and the tests.
add_library(geotext_core INTERFACE)
target_link_libraries(geotext_core INTERFACE geotext_project)
