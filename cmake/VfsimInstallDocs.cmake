# What an installed vfsim carries for plugin authors and users besides the SDK headers:
#   <prefix>/share/doc/vfsim/laws/<folder>/README.md   one per shipped law (what it is, its
#                                                      equations, parameters with units, sources)
#   <prefix>/share/vfsim/template/                      the out-of-tree plugin template
#                                                      (plugins/template: law, CMake project, tests)
#   <prefix>/share/vfsim/examples/out_of_tree_plugin/   a deck that runs the template's law once
#                                                      it is built (README.md says how)
foreach(kind materials flows contacts plugins/postprocessors)
  file(GLOB law_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/${kind}/*)
  foreach(dir ${law_dirs})
    if(EXISTS ${dir}/README.md)
      file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${dir})
      install(FILES ${dir}/README.md DESTINATION share/doc/vfsim/laws/${rel})
    endif()
  endforeach()
endforeach()
install(DIRECTORY ${CMAKE_SOURCE_DIR}/plugins/template/ DESTINATION share/vfsim/template)
install(FILES ${CMAKE_SOURCE_DIR}/plugins/template/example.toml ${CMAKE_SOURCE_DIR}/plugins/template/block.msh
              ${CMAKE_SOURCE_DIR}/inputs/examples/out_of_tree_plugin/README.md
  DESTINATION share/vfsim/examples/out_of_tree_plugin)
