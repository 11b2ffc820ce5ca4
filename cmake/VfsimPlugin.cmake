set(VFSIM_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})
# vfsim_add_plugin(NAME SOURCES src... [OUTPUT_DIRECTORY dir])
# Builds lib<NAME>.so as a MODULE: hidden visibility, a linker version script that exports
# only the ABI entry point `vfsim_plugin_v1`, and the kernel's flags (so the build fingerprint
# matches). Shipped plugins land in the folder the executable searches first.
function(vfsim_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE vfsim::kernel)
  set_target_properties(${name} PROPERTIES
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    PREFIX "lib")
  if(P_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIRECTORY})
  else()
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VFSIM_PLUGIN_OUTPUT_DIR})
    install(TARGETS ${name} LIBRARY DESTINATION ${VFSIM_PLUGIN_SUBDIR})
  endif()
  target_link_options(${name} PRIVATE
    "-Wl,--version-script=${VFSIM_CMAKE_DIR}/plugin_exports.map" "-Wl,--no-undefined")
  vfsim_warnings(${name})
endfunction()
