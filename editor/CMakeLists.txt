# The `geotext` executable: CLI verbs (editor/cli) and the GUI editor (editor/gui).
# Verbs register themselves statically, so their files are compiled straight into the
# executable (a static library would let the linker drop them).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
# GL-free editor logic (document, undo, autosave, camera, build job); also in the editor tests.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)

# GLSL from shaders/ embedded into the binary at build time.
file(GLOB shader_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(embedded_shaders ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
string(REPLACE ";" "|" shader_list "${shader_files}")  # a list would split the command
add_custom_command(
  OUTPUT ${embedded_shaders}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_shaders} -DSOURCES=${shader_list}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gui/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/gui/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)
if(NOT GEOTEXT_BUILD_EDITOR)
  # A CLI-only build (servers, CI without GL): no window, no shaders, no GL libraries.
  set(embedded_shaders "")
  set(gui_sources "")
endif()

# Large blocks on huge pages (huge_pages.cpp): the executable's own operator new, also in the
# benchmark programs so that they time what the executable does. A sanitizer build keeps the
# sanitizer's operator new, which checks every new against its delete.
add_library(geotext_huge_pages OBJECT huge_pages.cpp)
target_include_directories(geotext_huge_pages PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(geotext_huge_pages PRIVATE geotext_warnings)
# What the programs link: the allocator above (its object file, which an INTERFACE library
# only passes on as a source), or nothing in a sanitizer build.
add_library(geotext_allocator INTERFACE)
if(NOT GEOTEXT_SANITIZE)
  target_sources(geotext_allocator INTERFACE $<TARGET_OBJECTS:geotext_huge_pages>)
endif()

add_executable(geotext main.cpp ${cli_sources} ${gui_sources} ${app_sources} ${embedded_shaders})
target_link_libraries(geotext PRIVATE geotext_core geotext_warnings geotext_allocator)
target_include_directories(geotext PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(geotext PRIVATE GEOTEXT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
if(GEOTEXT_BUILD_EDITOR)
  target_link_libraries(geotext PRIVATE geotext_imgui PkgConfig::EPOXY)
  target_compile_definitions(geotext PRIVATE GEOTEXT_WITH_EDITOR=1)
else()
  target_compile_definitions(geotext PRIVATE GEOTEXT_WITH_EDITOR=0)
endif()
set_target_properties(geotext PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
