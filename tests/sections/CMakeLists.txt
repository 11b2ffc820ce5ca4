# Every kernel section declared once (kernel/src/input/sections.hpp): `vfsim schema`,
# `vfsim describe` and the deck validation must see exactly the sections of the table, each with
# exactly its keys and defaults. dump_sections prints the table itself; check_sections.py holds
# the three readers against it (label "cli", about 10 s).
add_executable(vfsim_dump_sections dump_sections.cpp)
target_link_libraries(vfsim_dump_sections PRIVATE vfsim::kernel_internal)
set_target_properties(vfsim_dump_sections PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
vfsim_warnings(vfsim_dump_sections)
add_test(NAME sections_one_table
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sections.py
          $<TARGET_FILE:vfsim_dump_sections> $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(sections_one_table PROPERTIES LABELS cli TIMEOUT 300)
