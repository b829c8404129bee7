# terraplan_library(<folder> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One folder = one shared library terraplan_<folder> = one namespace terraplan::<folder>.
# Headers live in the folder, sources in its src/ (the OMPL layout). Everyone, inside the tree
# and out, includes them as <terraplan/<folder>/Header.h>: installed, they are
# <prefix>/include/terraplan/<folder>/; in the build tree, <build>/include/terraplan/<folder> is a
# symbolic link to the source folder. Only include/ is exported, so a consumer's own
# "maps/Types.h" cannot collide with ours.
function(terraplan_library folder)
  set(linkdir ${PROJECT_BINARY_DIR}/include/terraplan)
  file(MAKE_DIRECTORY ${linkdir})
  if(NOT EXISTS ${linkdir}/${folder})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${linkdir}/${folder} SYMBOLIC)
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;HEADERS;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target terraplan_${folder})
  add_library(${target} SHARED ${ARG_SOURCES})
  add_library(terraplan::${folder} ALIAS ${target})
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # OMPL: our wrapper target in the build tree; in the install, the terraplan::ompl that the
  # package config makes from the OMPL it finds on the consumer's machine (find_dependency).
  list(TRANSFORM ARG_PUBLIC_DEPS REPLACE "^terraplan_ompl$"
       "$<BUILD_INTERFACE:terraplan_ompl>;$<INSTALL_INTERFACE:terraplan::ompl>")
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  terraplan_warnings(${target})
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                             EXPORT_NAME ${folder})
  set_property(GLOBAL APPEND PROPERTY TERRAPLAN_LIBRARIES ${target})
  foreach(h ${ARG_HEADERS})
    install(FILES ${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/terraplan/${folder})
  endforeach()
endfunction()

function(terraplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(TERRAPLAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
